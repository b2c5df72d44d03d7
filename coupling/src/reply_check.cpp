#include "pcdd/coupling/reply_check.hpp"

#include <cmath>
#include <string>

#include "pcdd/coupling/coupling_error.hpp"
#include "pcdd/number_text.hpp"

namespace pcdd::coupling {

void check_reply(const ParticleState& sent, const FluidAtParticles& fl) {
  if (fl.size() != sent.size() || fl.beta.size() != sent.size() ||
      fl.gas_velocity.size() != 3 * sent.size() || fl.pressure_gradient.size() != 3 * sent.size())
    throw ProtocolError("the CFD side returned gas data for " + std::to_string(fl.size()) +
                        " particles (beta " + std::to_string(fl.beta.size()) +
                        ", u " + std::to_string(fl.gas_velocity.size()) + "/3, grad p " +
                        std::to_string(fl.pressure_gradient.size()) + "/3) for " +
                        std::to_string(sent.size()) + " sent");
  for (std::size_t j = 0; j < sent.size(); ++j) {
    if (fl.id[j] != sent.id[j])
      throw ProtocolError("the CFD side returned gas data for particle id " +
                          std::to_string(fl.id[j]) + " where particle id " +
                          std::to_string(sent.id[j]) + " was sent (same order expected)");
    if (!(fl.beta[j] >= 0.0) || !std::isfinite(fl.beta[j]))
      throw ProtocolError("the peer sent beta = " + number_text(fl.beta[j]) +
                          " for particle id " + std::to_string(sent.id[j]) +
                          " (must be finite and >= 0)");
  }
}

}  // namespace pcdd::coupling
