#pragma once
// How the gas solver's particle <-> mesh operations reduce per-particle sums when each rank
// holds only COPIES of the particles near its cells (the in-process transport, issue 5),
// instead of the same replicated list everywhere. Plain C++ (no OpenFOAM, no MPI types).
#include <cstddef>

namespace pcdd {
namespace foam {

class DistributedParticles {
 public:
  virtual ~DistributedParticles() = default;
  // values: n_copies × width partial sums (this rank's cells' share); replaced by the
  // particle's total over all ranks, the same on every copy. Collective.
  virtual void combine(double* values, std::size_t n_copies, int width) const = 0;
  // Whether this copy is the one that global diagnostics count (one per particle).
  virtual bool primary(std::size_t copy) const = 0;
};

}  // namespace foam
}  // namespace pcdd
