#pragma once
// A program of a coupled run started without mpirun (the tutorials' default: one DEM process,
// one gas process) is an MPI singleton. Open MPI 4 starts a singleton slowly: MPI_Init forks an
// orted daemon (≈ 0.15 s) and opens the UCX point-to-point layer (≈ 0.2 s) that only matters for
// messages to other ranks, which a singleton has none of. Measured with pcdd-liggghts on an
// empty input (bench/coupled/README.md, session 12): 0.42 s wall, 0.07 s with the defaults
// below. Over the short runs of a study that start-up is a tenth of the run time.
//
// Call before MPI_Init (pcdd-liggghts' main, pcddFoam's main). Only when this process was not
// started by a launcher (no OMPI_COMM_WORLD_SIZE, PMIX_RANK, PMI_RANK or PMI_SIZE in the
// environment) it sets, each unless the environment already has a value (the user's word wins):
//   OMPI_MCA_ess_singleton_isolated=1   no orted daemon for the singleton
//   OMPI_MCA_pml=ob1                    Open MPI's own point-to-point layer instead of UCX
//   OMPI_MCA_btl=self                   a singleton talks only to itself
// Under mpirun nothing is set: the launcher's and the cluster's settings apply. Other MPI
// implementations ignore the variables. Returns how many variables this call set.
namespace pcdd::coupling {

int default_singleton_mpi_startup();

}  // namespace pcdd::coupling
