# The drag laws compared on flowing scenes (issue 14): each law of pcdd::core on the settling
# sphere against its own terminal velocity and RK4 history (pcdd_settling_reference).
find_program(PCDD_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(PCDD_SYSTEM_PYTHON3)
  add_test(NAME drag_comparison.settling_every_law
    COMMAND ${PCDD_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_settling_laws.py
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
  # Eight runs of ~2 s; the limit is a hang guard.
  set_tests_properties(drag_comparison.settling_every_law PROPERTIES LABELS drag-comparison TIMEOUT 400
    ENVIRONMENT "${OpenFOAM_RUNTIME_ENV};PATH=${OpenFOAM_BIN_DIR}:$ENV{PATH};PCDD_FOAM_BIN=$<TARGET_FILE:pcddFoam>;PCDD_LIGGGHTS_BIN=$<TARGET_FILE:pcdd-liggghts>;PCDD_SETTLING_REFERENCE=$<TARGET_FILE:pcdd_settling_reference>")
endif()
