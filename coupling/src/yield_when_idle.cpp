#include "pcdd/coupling/yield_when_idle.hpp"

#include <cstdlib>

namespace pcdd::coupling {

bool default_mpi_yield_when_idle() {
  static const char* const kName = "OMPI_MCA_mpi_yield_when_idle";
  if (std::getenv(kName)) return false;
  return ::setenv(kName, "1", 0) == 0;
}

}  // namespace pcdd::coupling
