# The shared Python module python/pcdd (readers of LIGGGHTS and OpenFOAM output, tables, the
# checks' helpers) against hand-written files whose values the test states (data/).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME python.readers
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_readers.py)
