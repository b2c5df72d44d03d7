# LIGGGHTS plugin: pcdd's styles for stock LIGGGHTS 3.8 (no patching, no rebuild of LIGGGHTS).
#   pcdd_liggghts  shared library with the styles and pcdd::liggghts::register_styles()
#   pcdd-liggghts  launcher = stock LIGGGHTS main + register_styles()
add_library(pcdd_liggghts SHARED
  src/register_styles.cpp
  src/keyword_parsing.cpp
  src/fix_cohesion_hamaker.cpp
  src/fix_porosity_kernel.cpp
  src/fix_coupling_pcdd.cpp
  src/fix_coupling_pcdd_checks.cpp
  src/fix_coupling_pcdd_restart.cpp
  src/fix_coupling_pcdd_options.cpp
  src/socket_cfd.cpp
  src/in_process.cpp
  src/coupling_startup_checks.cpp
  src/particle_state_checks.cpp
  src/wall_keyword.cpp
  src/restart_record.cpp
  src/fix_riser_feed.cpp
  src/riser_feed_velocity.cpp)
add_library(pcdd::liggghts ALIAS pcdd_liggghts)
target_include_directories(pcdd_liggghts
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pcdd_liggghts PUBLIC LIGGGHTS::LIGGGHTS PRIVATE pcdd::core pcdd::coupling pcdd_warnings)

add_executable(pcdd-liggghts app/pcdd_liggghts_main.cpp)
target_link_libraries(pcdd-liggghts PRIVATE pcdd_liggghts pcdd::coupling LIGGGHTS::LIGGGHTS pcdd_warnings)

# uniform_gas_peer: a mesh-free CFD participant (uniform gas) for single-particle studies.
add_subdirectory(peers)
