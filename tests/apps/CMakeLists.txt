# Post-processing tools run on small hand-made dumps whose answers are worked by hand.
add_executable(apps_test_liggghts_dump test_liggghts_dump.cpp)
target_link_libraries(apps_test_liggghts_dump PRIVATE pcdd_dump_reader GTest::gtest_main pcdd_warnings)
gtest_discover_tests(apps_test_liggghts_dump TEST_PREFIX "apps." DISCOVERY_TIMEOUT 60)

find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME apps.riser_stats_hand_worked
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_riser_stats.py
          $<TARGET_FILE:pcdd-riser-stats> ${CMAKE_CURRENT_BINARY_DIR}/riser_stats)

# The bottom-zone velocity figure of the riser report (pcdd-riser-stats + plot_riser_stats.py):
# plotting needs the distribution's python3 with matplotlib (tools/setup.sh installs it).
find_program(PCDD_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(PCDD_SYSTEM_PYTHON3)
  execute_process(COMMAND ${PCDD_SYSTEM_PYTHON3} -c "import matplotlib" RESULT_VARIABLE _mpl_missing
                  OUTPUT_QUIET ERROR_QUIET)
endif()
if(PCDD_SYSTEM_PYTHON3 AND NOT _mpl_missing)
  add_test(NAME apps.riser_bottom_velocity
    COMMAND ${PCDD_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_bottom_velocity.py
            $<TARGET_FILE:pcdd-riser-stats> ${PROJECT_SOURCE_DIR}/tools/plot_riser_stats.py
            ${CMAKE_CURRENT_BINARY_DIR}/bottom_velocity)
  set_tests_properties(apps.riser_bottom_velocity PROPERTIES TIMEOUT 120)
else()
  message(STATUS "apps.riser_bottom_velocity left out: /usr/bin/python3 with matplotlib not found")
endif()
