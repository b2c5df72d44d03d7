# The OpenFOAM gas solver (issue 4): pcddFoam, compiled against the distribution's OpenFOAM
# v1912 (headers from its source package, see cmake/FindOpenFOAM.cmake). The particle sources
# that need no OpenFOAM (file, socket, in-process, the particle distribution, the in-process
# DEM's loader) are plain C++ libraries: built everywhere; the rest only with OpenFOAM
# (PCDD_WITH_OPENFOAM, set by the top-level CMakeLists.txt).

# Particle sources that need no OpenFOAM headers (the coupling layer implements the same
# interface, include/pcdd/foam/particle_source.hpp).
add_library(pcdd_foam_particles src/particle_source.cpp src/file_particle_source.cpp)
add_library(pcdd::foam_particles ALIAS pcdd_foam_particles)
target_include_directories(pcdd_foam_particles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pcdd_foam_particles PUBLIC pcdd::core PRIVATE pcdd_warnings)

# The coupled DEM as a particle source (socket, the CFD participant of pcdd::coupling): plain
# C++ as well; the solver injects the parallel broadcast.
add_library(pcdd_foam_socket src/socket_particle_source.cpp)
add_library(pcdd::foam_socket ALIAS pcdd_foam_socket)
target_link_libraries(pcdd_foam_socket PUBLIC pcdd::foam_particles PRIVATE pcdd::coupling pcdd_warnings)

# The in-process transport's CFD side (issue 5): the particle distribution over the solver's
# ranks and the particle source the DEM's fix coupling/pcdd (transport inprocess) drives. Plain
# C++ and MPI; it implements coupling::CfdInProcess (pcdd/coupling/cfd_in_process.hpp) and needs
# nothing of LIGGGHTS or its plugin, so it builds and is tested everywhere.
add_library(pcdd_foam_inprocess src/particle_distribution.cpp src/in_process_particle_source.cpp
  src/in_process_dem.cpp)
add_library(pcdd::foam_inprocess ALIAS pcdd_foam_inprocess)
target_link_libraries(pcdd_foam_inprocess
  PUBLIC pcdd::foam_particles pcdd::coupling MPI::MPI_CXX PRIVATE ${CMAKE_DL_LIBS} pcdd_warnings)

# The in-process DEM itself (LIGGGHTS inside pcddFoam) is in-process/'s library, which
# pcddFoam loads at run time (src/in_process_dem.cpp): the path of the one built here is the
# default; without LIGGGHTS there is none and particleSource type inProcess is an input error.
if(TARGET pcdd::in_process)
  target_compile_definitions(pcdd_foam_inprocess PRIVATE
    PCDD_IN_PROCESS_LIBRARY="$<TARGET_FILE:pcdd_in_process>")
  set(PCDD_FOAM_HAVE_LIGGGHTS ON)
  message(STATUS "pcdd: pcddFoam with particleSource type inProcess (LIGGGHTS in the solver)")
else()
  set(PCDD_FOAM_HAVE_LIGGGHTS OFF)
  message(STATUS "pcdd: pcddFoam WITHOUT particleSource type inProcess (no LIGGGHTS plugin)")
endif()
set(PCDD_FOAM_HAVE_LIGGGHTS ${PCDD_FOAM_HAVE_LIGGGHTS} PARENT_SCOPE)

if(NOT PCDD_WITH_OPENFOAM)
  return()
endif()

# OpenFOAM-side particle <-> mesh operations, drag selection, kernel porosity and the
# seriesResistance face interpolation; used by pcddFoam, the benchmarks and (later) the
# coupling. Few OpenFOAM translation units: each takes a while on 2 cores; -O2 as wmake's Opt.
add_library(pcdd_foam_coupling STATIC
  src/particleMeshCoupling.C
  src/pcddDragModel.C
  src/halfCellFaces.C
  src/kernelPorosity.C
  src/gasAtLastParticles.C
)
add_library(pcdd::foam_coupling ALIAS pcdd_foam_coupling)
target_include_directories(pcdd_foam_coupling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pcdd_foam_coupling
  PUBLIC pcdd::foam_particles pcdd::coupling pcdd::core
         OpenFOAM::finiteVolume OpenFOAM::meshTools OpenFOAM::OpenFOAM
  PRIVATE pcdd_warnings)
target_compile_options(pcdd_foam_coupling PRIVATE -O2)

# The particle sources, selected by name (src/particleSources/particleSourceModel.H): compiled
# into pcddFoam itself, so that every type's registration in the run-time selection table is
# linked (a static library would drop the objects nothing references).
# The same for the project's linear solvers (src/linearSolvers: bandedLDLT), selected by name in
# fvSolution from OpenFOAM's own table.
file(GLOB PCDD_FOAM_PARTICLE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/particleSources/*.C)
file(GLOB PCDD_FOAM_LINEAR_SOLVERS CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/linearSolvers/*.C)
add_executable(pcddFoam pcddFoam/pcddFoam.C ${PCDD_FOAM_PARTICLE_SOURCES}
  ${PCDD_FOAM_LINEAR_SOLVERS})
target_include_directories(pcddFoam PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/pcddFoam
  ${CMAKE_CURRENT_SOURCE_DIR}/src/particleSources)
target_link_libraries(pcddFoam PRIVATE
  pcdd::foam_coupling pcdd::foam_socket pcdd::foam_inprocess pcdd::coupling
  OpenFOAM::phaseIncompressibleTurbulence pcdd_warnings)
if(TARGET pcdd::in_process)
  add_dependencies(pcddFoam pcdd_in_process)  # built with it, loaded only by type inProcess
endif()
target_compile_options(pcddFoam PRIVATE -O2)
set_target_properties(pcddFoam PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
