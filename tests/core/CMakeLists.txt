# Unit tests of pcdd::core: one executable per test file, each registered with ctest.
file(GLOB PCDD_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${PCDD_CORE_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(core_${name} ${src})
  # test_kernel_portable: the library built without the x86 pair sums (core/CMakeLists.txt).
  if(name STREQUAL "test_kernel_portable")
    target_link_libraries(core_${name} PRIVATE pcdd_core_portable GTest::gtest_main pcdd_warnings)
  else()
    target_link_libraries(core_${name} PRIVATE pcdd::core GTest::gtest_main pcdd_warnings)
  endif()
  gtest_discover_tests(core_${name} TEST_PREFIX "core." DISCOVERY_TIMEOUT 60)
endforeach()
