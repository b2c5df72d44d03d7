#include "pcdd/foam/particle_source.hpp"

#include <stdexcept>

namespace pcdd {
namespace foam {

// A source that cannot overlap with the gas (a fixed bed, the in-process DEM, which runs in
// the gas solver's own thread) is never asked: pcddFoam accepts couplingScheme concurrent only
// with particleSource type socket (src/particleSources/socketDem.H). Reaching these is a programming error.
void ParticleSource::send_gas(const GasAtParticles&) {
  throw std::logic_error("ParticleSource::send_gas: " + describe() +
                         " does not support the concurrent coupling scheme");
}

void ParticleSource::await_impulses() {
  throw std::logic_error("ParticleSource::await_impulses: " + describe() +
                         " does not support the concurrent coupling scheme");
}

}  // namespace foam
}  // namespace pcdd
