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

// Messages read in place, and a message written from the caller's own arrays: one copy of
// each array between the payload and where the caller keeps its data (the gas side's particle
// set, its reply), instead of one into the structs above and another out of them.
// The views point into the payload they were decoded from and are valid while it is (for
// Participant::receive: until the next message of the same type arrives). Arrays are the
// wire's bytes: int64 and double, little-endian (the native order pcdd requires), contiguous;
// copy them out with std::memcpy (they need not be aligned for their type). Sizes: as the
// structs above (n ids, 3n positions, ...).
struct ParticleStateView {
  std::size_t n = 0;
  const std::uint8_t* id = nullptr;
  const std::uint8_t* position = nullptr;
  const std::uint8_t* velocity = nullptr;
  const std::uint8_t* diameter = nullptr;
  const std::uint8_t* porosity = nullptr;
  std::size_t size() const { return n; }
};

struct ExchangedMomentumView {
  std::size_t n = 0;
  const std::uint8_t* id = nullptr;
  const std::uint8_t* impulse = nullptr;
  std::size_t size() const { return n; }
};

// The caller's arrays of a FluidAtParticles message: id n int64, beta n doubles,
// gas_velocity and pressure_gradient 3n doubles each (x,y,z interleaved, e.g. the data() of
// a std::vector<std::array<double, 3>>). Encoded to the same bytes as FluidAtParticles.
struct FluidAtParticlesView {
  std::size_t n = 0;
  const std::int64_t* id = nullptr;
  const double* beta = nullptr;
  const void* gas_velocity = nullptr;
  const void* pressure_gradient = nullptr;
  std::size_t size() const { return n; }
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
// Every array has the length the particle count implies, else ProtocolError naming the
// array (what encode and decode check; for a caller that sends the arrays in pieces).
void check_lengths(const ParticleState& s);
void check_lengths(const FluidAtParticles& f);
void check_lengths(const ExchangedMomentum& m);
void encode(const ParticleState& s, std::vector<std::uint8_t>& out);
void encode(const FluidAtParticles& f, std::vector<std::uint8_t>& out);
void encode(const ExchangedMomentum& m, std::vector<std::uint8_t>& out);
void decode(const std::uint8_t* payload, std::size_t size, ParticleState& out);
void decode(const std::uint8_t* payload, std::size_t size, FluidAtParticles& out);
void decode(const std::uint8_t* payload, std::size_t size, ExchangedMomentum& out);
// In place (the same checks and error texts as the forms above).
void decode(const std::uint8_t* payload, std::size_t size, ParticleStateView& out);
void decode(const std::uint8_t* payload, std::size_t size, ExchangedMomentumView& out);
void encode(const FluidAtParticlesView& f, std::vector<std::uint8_t>& out);

std::vector<std::uint8_t> encode(const ParticleState& s);
std::vector<std::uint8_t> encode(const FluidAtParticles& f);
std::vector<std::uint8_t> encode(const ExchangedMomentum& m);
ParticleState decode_particle_state(const std::vector<std::uint8_t>& payload);
FluidAtParticles decode_fluid_at_particles(const std::vector<std::uint8_t>& payload);
ExchangedMomentum decode_exchanged_momentum(const std::vector<std::uint8_t>& payload);

}  // namespace pcdd::coupling
