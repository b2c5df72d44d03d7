# tutorials/fluidizedBed and fluidizedBed3D, short variants: pcddFoam + pcdd-liggghts over a
# socket, one inlet velocity above minimum fluidisation; the bed pressure drop vs the bed's
# weight per area (3D) or the model-A momentum balance (quasi-2D), 2 % (READMEs of the tutorials). pcdd_fluidized_bed_wen_yu prints pcdd::core's Wen-Yu U_mf.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_executable(pcdd_fluidized_bed_wen_yu wen_yu_umf.cpp)
target_link_libraries(pcdd_fluidized_bed_wen_yu PRIVATE pcdd::core pcdd_warnings)
add_test(NAME fluidized_bed.short
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fluidized_bed_check.py
          ${PROJECT_SOURCE_DIR}/tutorials/fluidizedBed ${CMAKE_CURRENT_BINARY_DIR}/work
          $<TARGET_FILE:pcddFoam> $<TARGET_FILE:pcdd-liggghts>
          $<TARGET_FILE:pcdd_fluidized_bed_wen_yu>)
add_test(NAME fluidized_bed_3d.short
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fluidized_bed_check.py
          ${PROJECT_SOURCE_DIR}/tutorials/fluidizedBed3D ${CMAKE_CURRENT_BINARY_DIR}/work
          $<TARGET_FILE:pcddFoam> $<TARGET_FILE:pcdd-liggghts>
          $<TARGET_FILE:pcdd_fluidized_bed_wen_yu>)
# v1912 finds its etc/ through WM_PROJECT_DIR (see cmake/FindOpenFOAM.cmake).
set_tests_properties(fluidized_bed.short fluidized_bed_3d.short PROPERTIES
  ENVIRONMENT "${OpenFOAM_RUNTIME_ENV};PATH=${OpenFOAM_BIN_DIR}:$ENV{PATH}"
  LABELS fluidized-bed PROCESSORS 2 TIMEOUT 150)
