# The error-against-run-time study runner (tools/study): how settings are applied and the
# errors of bad specs (Python only), and the runner on the settling sphere (coupled, 3 short
# runs): the reference against itself gives 0, a variant that must differ does, the true error
# is the case's own |v - u_t| / u_t, every table and plot is written.
find_program(PCDD_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT PCDD_SYSTEM_PYTHON3)
  message(STATUS "study.* left out: /usr/bin/python3 (3.11, numpy, matplotlib) not found")
  return()
endif()
add_test(NAME study.apply
  COMMAND ${PCDD_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_study.py apply
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(study.apply PROPERTIES LABELS study TIMEOUT 60)
if(TARGET pcddFoam AND TARGET pcdd-liggghts AND TARGET pcdd_settling_reference)
  add_test(NAME study.settling
    COMMAND ${PCDD_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_study.py settling
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
  # Three runs of ~2 s each; the limit is a hang guard.
  set_tests_properties(study.settling PROPERTIES LABELS study TIMEOUT 300 ENVIRONMENT
    "${OpenFOAM_RUNTIME_ENV};PATH=${OpenFOAM_BIN_DIR}:$ENV{PATH};PCDD_FOAM_BIN=$<TARGET_FILE:pcddFoam>;PCDD_LIGGGHTS_BIN=$<TARGET_FILE:pcdd-liggghts>;PCDD_SETTLING_REFERENCE=$<TARGET_FILE:pcdd_settling_reference>")
endif()
