# LIGGGHTS integration tests: stock `liggghts` and `pcdd-liggghts` run short input scripts
# (inputs/), python3 scripts check the numbers against analytic values, stock runs or pcdd::core.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(_inputs ${CMAKE_CURRENT_SOURCE_DIR}/inputs)
set(_work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(_pcdd $<TARGET_FILE:pcdd-liggghts>)
# The stock tutorials of the liggghts-doc package (mesh files of the mesh test).
set(PCDD_LIGGGHTS_EXAMPLES /usr/share/doc/liggghts/examples/LIGGGHTS/Tutorials_public
    CACHE PATH "LIGGGHTS tutorials folder of liggghts-doc")

add_executable(pcdd_porosity_checker porosity_checker.cpp)
target_link_libraries(pcdd_porosity_checker PRIVATE pcdd::core pcdd_warnings)

macro(pcdd_liggghts_test name)
  add_test(NAME liggghts.${name} COMMAND ${ARGN})
  set_tests_properties(liggghts.${name} PROPERTIES TIMEOUT 300 LABELS liggghts)
endmacro()

# Stock behaviour untouched: the same stock tutorial through stock liggghts and pcdd-liggghts.
pcdd_liggghts_test(stock_equality_cohesion_tutorial
  ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_stock_equality.py
  ${LIGGGHTS_EXECUTABLE} ${_pcdd} ${_inputs}/in.stock_hertz_insert ${_work}/stock_equality)
pcdd_liggghts_test(stock_equality_mesh_tutorial
  ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_stock_equality.py
  ${LIGGGHTS_EXECUTABLE} ${_pcdd} ${_inputs}/in.stock_mesh_stream ${_work}/stock_equality_mesh
  meshdir=${PCDD_LIGGGHTS_EXAMPLES}/meshGran/meshes)
pcdd_liggghts_test(zero_hamaker_equals_stock
  ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_stock_equality.py
  ${LIGGGHTS_EXECUTABLE} ${_pcdd} ${_inputs}/in.stock_hertz_insert ${_work}/zero_hamaker
  ${_inputs}/in.zero_hamaker)

foreach(mode energy-pp energy-wall energy-pp-from-outside-skin equilibrium-pp equilibrium-wall
             energy-meshwall equilibrium-meshwall moving-meshwall)
  pcdd_liggghts_test(hamaker_${mode}
    ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_hamaker.py ${mode} ${_pcdd} ${_inputs}
    ${_work}/hamaker_${mode})
endforeach()

pcdd_liggghts_test(cohesion_forces_brute_force_and_mpi
  ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_cohesion_forces.py ${_pcdd} ${_inputs}
  ${_work}/cohesion_forces)
set_tests_properties(liggghts.cohesion_forces_brute_force_and_mpi PROPERTIES PROCESSORS 2)

foreach(mode lattice2d lattice3d)
  pcdd_liggghts_test(porosity_${mode}
    ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_porosity.py ${mode} ${_pcdd} ${_inputs}
    ${_work}/porosity_${mode})
endforeach()
pcdd_liggghts_test(porosity_equals_core
  ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_porosity.py core ${_pcdd} ${_inputs}
  ${_work}/porosity_core $<TARGET_FILE:pcdd_porosity_checker>)
pcdd_liggghts_test(porosity_group_equals_core
  ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_porosity.py core_group ${_pcdd} ${_inputs}
  ${_work}/porosity_group $<TARGET_FILE:pcdd_porosity_checker>)
pcdd_liggghts_test(porosity_mpi_np2_equals_np1
  ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_porosity.py mpi ${_pcdd} ${_inputs}
  ${_work}/porosity_mpi)
set_tests_properties(liggghts.porosity_mpi_np2_equals_np1 PROPERTIES PROCESSORS 2)
# The same with another kernel (keyword 'kernel'): the plugin's sums are the core's, and the
# ghosts reach Wendland C4's support 3.017h (the cut-offs ask the estimator, not 3h).
pcdd_liggghts_test(porosity_wendlandC2_equals_core
  ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_porosity.py core ${_pcdd} ${_inputs}
  ${_work}/porosity_core_wendlandC2 $<TARGET_FILE:pcdd_porosity_checker> wendlandC2)
pcdd_liggghts_test(porosity_mpi_np2_equals_np1_wendlandC4
  ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_porosity.py mpi ${_pcdd} ${_inputs}
  ${_work}/porosity_mpi_wendlandC4 wendlandC4)
set_tests_properties(liggghts.porosity_mpi_np2_equals_np1_wendlandC4 PROPERTIES PROCESSORS 2)
# A calibrated lambda survives write_restart / read_restart; epsilon_i bitwise as continuing.
pcdd_liggghts_test(porosity_restart_keeps_lambda
  ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_porosity_restart.py ${_pcdd} ${_inputs}
  ${_work}/porosity_restart)

# Checks of fix cohesion/hamaker and fix porosity/kernel in DEM-only runs (issue 13): the DEM
# step vs the vdW time scale at H0, lost particles, non-finite positions, h and lambda ranges;
# each against a number the script computes from the formula (check_run_checks.py).
foreach(mode vdw_ok vdw_advised vdw_stop vdw_stop_warn vdw_stop_off vdw_heavy_A lost
             lost_none_insert nan_cohesion nan_porosity h_small h_large lambda_given ranges_ok)
  pcdd_liggghts_test(run_checks.${mode}
    ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_run_checks.py ${mode} ${_pcdd} ${_inputs}
    ${_work}/run_checks)
endforeach()
foreach(mode lost_np2 nan_cohesion_np2 nan_porosity_np2)
  pcdd_liggghts_test(run_checks.${mode}
    ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_run_checks.py ${mode} ${_pcdd} ${_inputs}
    ${_work}/run_checks)
  set_tests_properties(liggghts.run_checks.${mode} PROPERTIES PROCESSORS 2)
endforeach()

include(${CMAKE_CURRENT_SOURCE_DIR}/bad_input_cases.cmake)
