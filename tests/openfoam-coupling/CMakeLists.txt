# Coupled runs of pcddFoam (particleSource type socket) with pcdd-liggghts (fix coupling/pcdd)
# on tutorials/settlingSphere: the short settling run with its checks (Schiller-Naumann terminal
# velocity, RK4 history, momentum conservation, the first interval's impulse in closed form), for
# both coupling schemes (sequential, concurrent; serial and the gas on 2 ranks), peer faults,
# handshake mismatches (coupling_scheme among them), bad input; OpenFOAM's profiling of the
# particle work (profiling: once per gas step each).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(_modes settling settling-mpi settling-concurrent settling-mpi-concurrent profiling dem-killed dem-stopped
    foam-killed mismatch-step-ratio mismatch-drag-law mismatch-coupling-scheme
    run-length-mismatch
    bad-endpoint missing-endpoint bad-timeout adjust-time-step bad-coupling-scheme concurrent-inprocess)
foreach(mode IN LISTS _modes)
  add_test(NAME openfoam_coupling.${mode}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/foam_coupling_check.py ${mode}
            ${PROJECT_SOURCE_DIR}/tutorials/settlingSphere ${CMAKE_CURRENT_BINARY_DIR}/work
            $<TARGET_FILE:pcddFoam> $<TARGET_FILE:pcdd-liggghts>
            $<TARGET_FILE:pcdd_settling_reference>)
  # v1912 finds its etc/ through WM_PROJECT_DIR (see cmake/FindOpenFOAM.cmake).
  set_tests_properties(openfoam_coupling.${mode} PROPERTIES
    ENVIRONMENT "${OpenFOAM_RUNTIME_ENV};PATH=${OpenFOAM_BIN_DIR}:$ENV{PATH}"
    LABELS openfoam-coupling TIMEOUT 150)
endforeach()
# Shared-memory transport without cross-memory attach (often not permitted in containers).
set_tests_properties(openfoam_coupling.settling-mpi openfoam_coupling.settling-mpi-concurrent PROPERTIES PROCESSORS 2 ENVIRONMENT
  "${OpenFOAM_RUNTIME_ENV};PATH=${OpenFOAM_BIN_DIR}:$ENV{PATH};OMPI_MCA_btl_vader_single_copy_mechanism=none")

# pcddFoam with LIGGGHTS inside it (particleSource type inProcess) on a short riser (from
# tutorials/microRiser): bitwise equal to the socket transport in serial; under mpirun -np 2
# particle count and momentum conserved and time averages within the run-to-run noise of np 1;
# bad input and DEM-side errors end the program non-zero.
if(PCDD_FOAM_HAVE_LIGGGHTS)
  set(_inprocess_modes vs-socket mpi missing-input input-not-file drag-law-mismatch
      coupling-scheme-mismatch dem-error dem-error-np2
      dem-ends-early dem-too-long no-parallel)
  foreach(mode IN LISTS _inprocess_modes)
    add_test(NAME openfoam_coupling.inprocess-${mode}
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/foam_inprocess_check.py ${mode}
              ${PROJECT_SOURCE_DIR}/tutorials/microRiser ${CMAKE_CURRENT_BINARY_DIR}/work-inprocess
              $<TARGET_FILE:pcddFoam> $<TARGET_FILE:pcdd-liggghts>
              ${PROJECT_SOURCE_DIR}/liggghts-plugin/tools/make_particles.py)
    set_tests_properties(openfoam_coupling.inprocess-${mode} PROPERTIES
      ENVIRONMENT "${OpenFOAM_RUNTIME_ENV};PATH=${OpenFOAM_BIN_DIR}:$ENV{PATH};OMPI_MCA_btl_vader_single_copy_mechanism=none"
      LABELS openfoam-coupling TIMEOUT 300)
  endforeach()
  # Two ranks. inprocess-mpi (three 2 ms riser runs) takes ~20 s on an idle machine; its
  # limit leaves room for a loaded one (2 MPI ranks slow down most when the cores are shared).
  set_tests_properties(openfoam_coupling.inprocess-mpi openfoam_coupling.inprocess-dem-error-np2
    openfoam_coupling.inprocess-no-parallel PROPERTIES PROCESSORS 2)
  set_tests_properties(openfoam_coupling.inprocess-mpi PROPERTIES TIMEOUT 800)
endif()

# tutorials/microRiser/Allrun: each bad setting (a negative friction, a restitution above 1, a
# mesh that is not NXxNY, ...) stops it before anything runs, with a message naming it.
add_test(NAME openfoam_coupling.riser_settings_refused
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/riser_settings_check.py
          ${PROJECT_SOURCE_DIR}/tutorials/microRiser ${CMAKE_CURRENT_BINARY_DIR}/work-settings
          $<TARGET_FILE:pcddFoam> $<TARGET_FILE:pcdd-liggghts> $<TARGET_FILE:pcdd-riser-stats>
          $<TARGET_FILE:pcdd-demo>)
set_tests_properties(openfoam_coupling.riser_settings_refused PROPERTIES LABELS openfoam-coupling TIMEOUT 300)
# Allrun twice in one folder: the second run takes only its own settings; Allclean restores the
# files Allrun edits.
add_test(NAME openfoam_coupling.riser_rerun
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/riser_rerun_check.py
          ${PROJECT_SOURCE_DIR}/tutorials/microRiser ${CMAKE_CURRENT_BINARY_DIR}/work-rerun
          $<TARGET_FILE:pcddFoam> $<TARGET_FILE:pcdd-liggghts> $<TARGET_FILE:pcdd-riser-stats>
          $<TARGET_FILE:pcdd-demo>)
set_tests_properties(openfoam_coupling.riser_rerun PROPERTIES LABELS openfoam-coupling TIMEOUT 600)
