#pragma once
// Waiting for rank 0 without burning a core. In a coupled run only rank 0 of each program talks
// to the peer program; the other ranks wait in an MPI collective (the broadcast of what rank 0
// received) for as long as rank 0 waits for the peer — a whole gas step or a whole DEM
// interval. Open MPI busy-polls in a blocking collective, and its mpi_yield_when_idle
// (yield_when_idle.hpp) only calls sched_yield between polls, which still counts as CPU time
// and keeps the core busy whenever nothing else is runnable. Here the waiting ranks sleep
// instead: every rank enters a non-blocking barrier; rank 0 enters it when its exchange with
// the peer is done; the others test it between short sleeps that grow from 10 µs to
// kMaxSleepMicroseconds, so a long wait costs a few thousand wake-ups per second (~1 % of a
// core) and ends at most kMaxSleepMicroseconds late. Rank 0 does not sleep.
//
// Collective: every rank of `comm` calls it at the same point, before the collective that
// distributes rank 0's result. Header-only so that pcdd::coupling itself needs no MPI.
#include <mpi.h>
#include <time.h>

#include <algorithm>

namespace pcdd::coupling {

constexpr long kMaxSleepMicroseconds = 200;

inline void wait_for_root_idle(MPI_Comm comm, int root = 0) {
  int size = 1, rank = 0;
  MPI_Comm_size(comm, &size);
  if (size == 1) return;
  MPI_Comm_rank(comm, &rank);
  MPI_Request request;
  MPI_Ibarrier(comm, &request);
  if (rank == root) {
    MPI_Wait(&request, MPI_STATUS_IGNORE);  // the others are waiting already, or come soon
    return;
  }
  long sleep_us = 10;
  for (;;) {
    int done = 0;
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    const timespec pause{0, sleep_us * 1000};
    nanosleep(&pause, nullptr);
    sleep_us = std::min(2 * sleep_us, kMaxSleepMicroseconds);
  }
}

}  // namespace pcdd::coupling
