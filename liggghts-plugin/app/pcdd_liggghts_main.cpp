// pcdd-liggghts: stock LIGGGHTS (the distribution's libliggghts) with pcdd's styles registered.
// Same command line as `liggghts` (-in, -var, -log, -screen, -echo, ...); runs under mpirun.
// The body mirrors LIGGGHTS' own main.cpp, plus the one registration call.
#include <mpi.h>

#include "input.h"
#include "lammps.h"
#include "pcdd/coupling/singleton_mpi_startup.hpp"
#include "pcdd/coupling/yield_when_idle.hpp"
#include "pcdd_liggghts/register_styles.hpp"

int main(int argc, char** argv) {
  // Ranks waiting for the CFD side (or for rank 0, which talks to it) yield their core.
  pcdd::coupling::default_mpi_yield_when_idle();
  // Started without mpirun: a singleton's MPI_Init without orted and UCX (0.42 s -> 0.07 s).
  pcdd::coupling::default_singleton_mpi_startup();
  MPI_Init(&argc, &argv);
  auto* lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
  pcdd::liggghts::register_styles(lmp);
  lmp->input->file();
  delete lmp;
  MPI_Finalize();
  return 0;
}
