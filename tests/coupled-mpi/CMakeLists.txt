# Both sides of the socket coupling under mpirun -np 2 (pcddFoam -parallel + pcdd-liggghts on
# 2 ranks each) on a short micro riser cut from tutorials/microRiser, against np 1+1: particle
# count (fix riser/feed) and momentum conserved, time-averaged outputs within their noise.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME coupled_mpi.riser_np2
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/riser_mpi_check.py
          ${PROJECT_SOURCE_DIR}/tutorials/microRiser
          ${PROJECT_SOURCE_DIR}/liggghts-plugin/tools/make_particles.py
          ${CMAKE_CURRENT_BINARY_DIR}/work $<TARGET_FILE:pcddFoam> $<TARGET_FILE:pcdd-liggghts>)
# v1912 finds its etc/ through WM_PROJECT_DIR (cmake/FindOpenFOAM.cmake); shared-memory MPI
# transport without cross-memory attach (often not permitted in containers).
set_tests_properties(coupled_mpi.riser_np2 PROPERTIES LABELS coupled-mpi TIMEOUT 240 PROCESSORS 2
  ENVIRONMENT "${OpenFOAM_RUNTIME_ENV};PATH=${OpenFOAM_BIN_DIR}:$ENV{PATH};OMPI_MCA_btl_vader_single_copy_mechanism=none")
