#pragma once
// The DEM side's check of a CFD reply: the gas data must be for the particles sent, in the same
// order, each array of the right length, and every β finite and >= 0. Throws ProtocolError
// naming what is wrong (the first particle id, the value).
#include "pcdd/coupling/exchange_data.hpp"

namespace pcdd::coupling {

void check_reply(const ParticleState& sent, const FluidAtParticles& reply);

}  // namespace pcdd::coupling
