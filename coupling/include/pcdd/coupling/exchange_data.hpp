#pragma once
// The data of one coupling step, structure-of-arrays (vectors of 3 are x,y,z interleaved).
//   DEM → CFD  ParticleState      per particle: id, position, velocity, diameter, kernel ε_i
//   CFD → DEM  FluidAtParticles   per particle: drag coefficient β (F = β (u − v)), gas
//                                 velocity u and pressure gradient ∇p at the particle
//   DEM → CFD  ExchangedMomentum  per particle: the drag impulse the particle actually got
//                                 over the n DEM steps (the gas receives its negative)
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pcdd::coupling {

struct ParticleState {
  std::vector<std::int64_t> id;
  std::vector<double> position;  // 3n [m]
  std::vector<double> velocity;  // 3n [m/s]
  std::vector<double> diameter;  // n  [m]
  std::vector<double> porosity;  // n  kernel ε_i
  std::size_t size() const { return id.size(); }
};

struct FluidAtParticles {
  std::vector<std::int64_t> id;
  std::vector<double> beta;               // n  [kg/s]
  std::vector<double> gas_velocity;       // 3n [m/s]
  std::vector<double> pressure_gradient;  // 3n [Pa/m]
  std::size_t size() const { return id.size(); }
};

struct ExchangedMomentum {
  std::vector<std::int64_t> id;
  std::vector<double> impulse;  // 3n [N s], drag impulse on each particle over the step
  std::size_t size() const { return id.size(); }
};

// Encoding checks that every array has the length its particle count implies; decoding
// checks the same of what arrived (ProtocolError naming the array otherwise).
//
// The forms with an output argument write into storage the caller keeps from one coupling
// step to the next: `encode(x, out)` replaces the bytes of `out`, `decode(payload, n, out)`
// resizes the vectors of `out` to what arrived. Their capacity is kept, so a step with as
// many particles as the last allocates nothing (a fresh vector per message and per array
// cost most of the coupled run's page faults). On a throw the contents of `out` are
// unspecified. The by-value forms return the same values.
void encode(const ParticleState& s, std::vector<std::uint8_t>& out);
void encode(const FluidAtParticles& f, std::vector<std::uint8_t>& out);
void encode(const ExchangedMomentum& m, std::vector<std::uint8_t>& out);
void decode(const std::uint8_t* payload, std::size_t size, ParticleState& out);
void decode(const std::uint8_t* payload, std::size_t size, FluidAtParticles& out);
void decode(const std::uint8_t* payload, std::size_t size, ExchangedMomentum& out);

std::vector<std::uint8_t> encode(const ParticleState& s);
std::vector<std::uint8_t> encode(const FluidAtParticles& f);
std::vector<std::uint8_t> encode(const ExchangedMomentum& m);
ParticleState decode_particle_state(const std::vector<std::uint8_t>& payload);
FluidAtParticles decode_fluid_at_particles(const std::vector<std::uint8_t>& payload);
ExchangedMomentum decode_exchanged_momentum(const std::vector<std::uint8_t>& payload);

}  // namespace pcdd::coupling
