# Unit tests of pcdd::core: one executable per test file, each registered with ctest.
file(GLOB PCDD_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${PCDD_CORE_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(core_${name} ${src})
  target_link_libraries(core_${name} PRIVATE pcdd::core GTest::gtest_main pcdd_warnings)
  gtest_discover_tests(core_${name} TEST_PREFIX "core." DISCOVERY_TIMEOUT 60)
endforeach()
# test_kernel_targets runs each Highway target in turn through Highway's own test mock.
find_package(hwy REQUIRED CONFIG)
target_link_libraries(core_test_kernel_targets PRIVATE hwy::hwy)
target_compile_definitions(core_test_kernel_targets PRIVATE "${PCDD_HWY_TARGETS_DEFINITION}")
