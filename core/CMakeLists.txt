# pcdd::core — the physics, free of LIGGGHTS and OpenFOAM. Needs only Eigen.
file(GLOB PCDD_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(pcdd_core ${PCDD_CORE_SOURCES})
add_library(pcdd::core ALIAS pcdd_core)
target_include_directories(pcdd_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pcdd_core PUBLIC Eigen3::Eigen PRIVATE pcdd_warnings)

# The kernel pair sums' AVX2 / AVX-512 code (core/src/porosity_pair_sums.cpp) is compiled on
# x86 only; OFF compiles the portable scalar code alone, as on any other CPU.
option(PCDD_X86_SIMD "Compile the x86 AVX2 / AVX-512 kernel pair sums (x86 only)" ON)
if(NOT PCDD_X86_SIMD)
  target_compile_definitions(pcdd_core PRIVATE PCDD_NO_X86_SIMD)
endif()
# The same library without the x86 code, built on every machine so that the fallback path of
# a non-x86 CPU compiles and is tested here too (tests/core/test_kernel_portable.cpp).
add_library(pcdd_core_portable STATIC ${PCDD_CORE_SOURCES})
target_include_directories(pcdd_core_portable PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pcdd_core_portable PUBLIC Eigen3::Eigen PRIVATE pcdd_warnings)
target_compile_definitions(pcdd_core_portable PRIVATE PCDD_NO_X86_SIMD)
