#pragma once
// Routing per-particle values between the ranks of one program (MPI_Alltoallv): e.g. the DEM's
// impulses back to the rank that passed each particle's state to an in-process CFD side, when
// particles changed rank within the coupling step. Header-only so that pcdd::coupling itself
// needs no MPI (as mpi_idle_wait.hpp).
#include <mpi.h>

#include <cstddef>
#include <vector>

namespace pcdd::coupling {

// Sends each rank's values to the ranks in `dest` (one per item, `per` values per item) and
// returns what this rank receives, in rank order (MPI_Alltoallv).
template <class T>
inline std::vector<T> route(const std::vector<T>& items, int per, const std::vector<int>& dest,
                            MPI_Datatype type, MPI_Comm world, int nprocs) {
  std::vector<int> send_n(nprocs, 0), send_displ(nprocs, 0), recv_n(nprocs), recv_displ(nprocs, 0);
  for (int d : dest) send_n[d] += per;
  for (int p = 1; p < nprocs; ++p) send_displ[p] = send_displ[p - 1] + send_n[p - 1];
  std::vector<T> sorted(items.size());
  std::vector<int> fill = send_displ;
  for (std::size_t j = 0; j < dest.size(); ++j)
    for (int k = 0; k < per; ++k) sorted[fill[dest[j]]++] = items[per * j + k];
  MPI_Alltoall(send_n.data(), 1, MPI_INT, recv_n.data(), 1, MPI_INT, world);
  for (int p = 1; p < nprocs; ++p) recv_displ[p] = recv_displ[p - 1] + recv_n[p - 1];
  std::vector<T> out(recv_displ[nprocs - 1] + recv_n[nprocs - 1]);
  MPI_Alltoallv(sorted.data(), send_n.data(), send_displ.data(), type, out.data(), recv_n.data(),
                recv_displ.data(), type, world);
  return out;
}

}  // namespace pcdd::coupling
