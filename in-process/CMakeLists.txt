# The place where the two codes meet in one program: the in-process DEM for LIGGGHTS, a shared
# library that a CFD program loads at run time (pcdd/coupling/dem_in_process.hpp) when the user
# asks for the in-process coupling (pcddFoam: particleSource { type inProcess; }). It depends on
# the LIGGGHTS plugin and on coupling; the CFD program depends on neither it nor LIGGGHTS.
add_library(pcdd_in_process SHARED src/run_liggghts_in_process.cpp)
add_library(pcdd::in_process ALIAS pcdd_in_process)
target_link_libraries(pcdd_in_process
  PRIVATE pcdd::liggghts pcdd::coupling LIGGGHTS::LIGGGHTS MPI::MPI_CXX pcdd_warnings)
