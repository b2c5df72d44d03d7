file(GLOB PCDD_CORE_BENCH CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${PCDD_CORE_BENCH})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE pcdd::core benchmark::benchmark pcdd_warnings)
endforeach()
# Not a benchmark: writes / compares the porosity sums of two builds bit by bit (README.md).
add_executable(porosity_sums_dump porosity_sums_dump.cpp)
target_link_libraries(porosity_sums_dump PRIVATE pcdd::core pcdd_warnings)
