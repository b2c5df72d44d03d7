# The particle sources that need no OpenFOAM (openfoam-solver's plain C++ libraries: the socket
# source, the in-process source and its particle distribution, the loader of the in-process DEM
# library), tested against scripted peers: built and run on a machine without OpenFOAM too.
# Unit test of the socket particle source against a scripted DEM participant (no OpenFOAM).
find_package(Threads REQUIRED)
add_executable(particle_sources_test_socket_particle_source test_socket_particle_source.cpp)
target_link_libraries(particle_sources_test_socket_particle_source PRIVATE
  pcdd::foam_socket pcdd::coupling GTest::gtest_main Threads::Threads pcdd_warnings)
gtest_discover_tests(particle_sources_test_socket_particle_source TEST_PREFIX "particle_sources."
  DISCOVERY_TIMEOUT 60 PROPERTIES LABELS particle-sources TIMEOUT 60)

# pcddFoam's loader of the in-process DEM library (in-process/): loads, refuses what is not one.
add_executable(particle_sources_test_in_process_dem test_in_process_dem.cpp)
target_link_libraries(particle_sources_test_in_process_dem PRIVATE
  pcdd::foam_inprocess pcdd::coupling GTest::gtest_main pcdd_warnings)
if(TARGET pcdd_in_process)
  add_dependencies(particle_sources_test_in_process_dem pcdd_in_process)  # the library it loads
endif()
gtest_discover_tests(particle_sources_test_in_process_dem TEST_PREFIX "particle_sources."
  DISCOVERY_TIMEOUT 60 PROPERTIES LABELS particle-sources TIMEOUT 60)

# The in-process transport's CFD side (particle distribution, in-process source) against a
# scripted DEM and gas, no OpenFOAM: one process (the identity, bitwise) and two.
add_executable(particle_sources_test_in_process test_in_process_particle_source.cpp)
target_link_libraries(particle_sources_test_in_process PRIVATE
  pcdd::foam_inprocess pcdd::coupling GTest::gtest pcdd_warnings)
foreach(np 1 2)
  add_test(NAME particle_sources.in_process_source_np${np}
    COMMAND mpirun --allow-run-as-root --oversubscribe -np ${np}
            $<TARGET_FILE:particle_sources_test_in_process>)
  set_tests_properties(particle_sources.in_process_source_np${np} PROPERTIES
    LABELS particle-sources TIMEOUT 60 PROCESSORS ${np}
    ENVIRONMENT "OMPI_MCA_btl_vader_single_copy_mechanism=none")
endforeach()

