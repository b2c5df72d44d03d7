# Both sides of the socket coupling under mpirun -np 2 (pcddFoam -parallel + pcdd-liggghts on
# 2 ranks each) on a short micro riser cut from tutorials/microRiser, against np 1+1: particle
# count (fix riser/feed) and momentum conserved, time-averaged outputs within their noise; for
# both coupling schemes (riser_np2: sequential, riser_np2_concurrent).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(scheme sequential concurrent)
  set(_name coupled_mpi.riser_np2)
  if(scheme STREQUAL "concurrent")
    set(_name coupled_mpi.riser_np2_concurrent)
  endif()
  add_test(NAME ${_name}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/riser_mpi_check.py
            ${PROJECT_SOURCE_DIR}/tutorials/microRiser
            ${PROJECT_SOURCE_DIR}/liggghts-plugin/tools/make_particles.py
            ${CMAKE_CURRENT_BINARY_DIR}/work-${scheme} $<TARGET_FILE:pcddFoam>
            $<TARGET_FILE:pcdd-liggghts> ${scheme})
  # v1912 finds its etc/ through WM_PROJECT_DIR (cmake/FindOpenFOAM.cmake); shared-memory MPI
  # transport without cross-memory attach (often not permitted in containers).
  set_tests_properties(${_name} PROPERTIES LABELS coupled-mpi TIMEOUT 240 PROCESSORS 2
    ENVIRONMENT "${OpenFOAM_RUNTIME_ENV};PATH=${OpenFOAM_BIN_DIR}:$ENV{PATH};OMPI_MCA_btl_vader_single_copy_mechanism=none")
endforeach()
