# The drag laws compared on flowing scenes (issue 14): each law of pcdd::core on the settling
# sphere against its own terminal velocity and RK4 history (pcdd_settling_reference).
# The project's beta of one law at given (eps, slip): the DPMFoam comparison (run_dpmfoam.py).
add_executable(pcdd_drag_beta drag_beta.cpp)
target_link_libraries(pcdd_drag_beta PRIVATE pcdd::core pcdd_warnings)
find_program(PCDD_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(PCDD_SYSTEM_PYTHON3)
  add_test(NAME drag_comparison.settling_every_law
    COMMAND ${PCDD_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_settling_laws.py
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
  # Eight runs of ~2 s; the limit is a hang guard.
  set_tests_properties(drag_comparison.settling_every_law PROPERTIES LABELS drag-comparison TIMEOUT 400
    ENVIRONMENT "${OpenFOAM_RUNTIME_ENV};PATH=${OpenFOAM_BIN_DIR}:$ENV{PATH};PCDD_FOAM_BIN=$<TARGET_FILE:pcddFoam>;PCDD_LIGGGHTS_BIN=$<TARGET_FILE:pcdd-liggghts>;PCDD_SETTLING_REFERENCE=$<TARGET_FILE:pcdd_settling_reference>")
  # The stock laws against the stock implementation (issue 14): the distribution's DPMFoam with
  # its sphereDrag, WenYuDrag, ErgunWenYuDrag on a settling sphere and two fixed beds, against
  # the laws of pcdd::core of the same name (doc/stock-drag-reference.md).
  find_program(PCDD_DPMFOAM DPMFoam HINTS ${OpenFOAM_BIN_DIR})
  if(PCDD_DPMFOAM)
    add_test(NAME drag_comparison.dpmfoam_stock_laws
      COMMAND ${PCDD_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/run_dpmfoam.py
              ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work-dpmfoam)
    # Six DPMFoam runs, ~7 s in all on 2 cores; the limit is a hang guard.
    set_tests_properties(drag_comparison.dpmfoam_stock_laws PROPERTIES LABELS drag-comparison TIMEOUT 120
      ENVIRONMENT "${OpenFOAM_RUNTIME_ENV};PATH=${OpenFOAM_BIN_DIR}:$ENV{PATH};PCDD_DRAG_BETA=$<TARGET_FILE:pcdd_drag_beta>;PCDD_SETTLING_REFERENCE=$<TARGET_FILE:pcdd_settling_reference>")
  endif()
endif()
