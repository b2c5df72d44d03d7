#include "pcdd/coupling/singleton_mpi_startup.hpp"

#include <cstdlib>
#include <initializer_list>

namespace pcdd::coupling {

int default_singleton_mpi_startup() {
  // Set by Open MPI's mpirun/orterun, by PMIx launchers (srun --mpi=pmix, prterun) and by the
  // PMI-1/2 launchers of MPICH-style runtimes for every process they start.
  for (const char* launched : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(launched)) return 0;
  int set = 0;
  const char* const defaults[][2] = {{"OMPI_MCA_ess_singleton_isolated", "1"},
                                     {"OMPI_MCA_pml", "ob1"},
                                     {"OMPI_MCA_btl", "self"}};
  for (const auto& d : defaults)
    if (!std::getenv(d[0]) && ::setenv(d[0], d[1], 0) == 0) ++set;
  return set;
}

}  // namespace pcdd::coupling
