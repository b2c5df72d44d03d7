#pragma once
// A program of a coupled run spends much of its time waiting for its peer (or, under mpirun,
// for its own rank 0, which talks to the peer). Open MPI busy-polls inside a blocking call by
// default, so a waiting rank keeps a core at 100 % that the peer program, or this program's
// working rank, could use; on a machine with as many cores as ranks, the two programs then
// compete for cores. Open MPI's mpi_yield_when_idle makes a waiting rank call sched_yield
// between polls, so it hands its core to any other runnable process at once.
//
// Call before MPI_Init (pcdd-liggghts' main, pcddFoam's main): it sets
// OMPI_MCA_mpi_yield_when_idle=1 unless the environment already has a value (the user's word
// wins: OMPI_MCA_mpi_yield_when_idle=0 restores the busy poll). Other MPI implementations
// ignore the variable. Returns true if this call set it.
namespace pcdd::coupling {

bool default_mpi_yield_when_idle();

}  // namespace pcdd::coupling
