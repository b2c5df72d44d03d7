# Coupling peers that need no CFD mesh (they use pcdd::core and pcdd::coupling only).
# pcdd_uniform_gas: the uniform-gas physics, shared by uniform_gas_peer (socket) and the
# in-process CFD side of tests/liggghts-coupling.
add_library(pcdd_uniform_gas STATIC uniform_gas.cpp)
target_include_directories(pcdd_uniform_gas PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pcdd_uniform_gas PUBLIC pcdd::coupling PRIVATE pcdd::core pcdd_warnings)
set_target_properties(pcdd_uniform_gas PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(uniform_gas_peer uniform_gas_peer.cpp)
target_link_libraries(uniform_gas_peer PRIVATE pcdd_uniform_gas pcdd::coupling pcdd::core pcdd_warnings)
