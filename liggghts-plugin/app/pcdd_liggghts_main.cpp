// pcdd-liggghts: stock LIGGGHTS (the distribution's libliggghts) with pcdd's styles registered.
// Same command line as `liggghts` (-in, -var, -log, -screen, -echo, ...); runs under mpirun.
// The body mirrors LIGGGHTS' own main.cpp, plus the one registration call.
#include <mpi.h>

#include "input.h"
#include "lammps.h"
#include "pcdd_liggghts/register_styles.hpp"

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  auto* lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
  pcdd::liggghts::register_styles(lmp);
  lmp->input->file();
  delete lmp;
  MPI_Finalize();
  return 0;
}
