#include "pcdd/coupling/exchange_data.hpp"

#include <string>

#include "pcdd/coupling/coupling_error.hpp"
#include "pcdd/coupling/wire.hpp"

namespace pcdd::coupling {
namespace {

void check_length(const char* message, const char* array, std::size_t got, std::size_t n,
                  std::size_t per_particle) {
  if (got != n * per_particle)
    throw ProtocolError(std::string(message) + ": array '" + array + "' has " +
                        std::to_string(got) + " values for " + std::to_string(n) +
                        " particles (expected " + std::to_string(n * per_particle) + ")");
}

}  // namespace

// Every array has the length its particle count implies (checked on encoding and decoding).
void check_lengths(const ParticleState& s) {
  const std::size_t n = s.size();
  check_length("particles message", "position", s.position.size(), n, 3);
  check_length("particles message", "velocity", s.velocity.size(), n, 3);
  check_length("particles message", "diameter", s.diameter.size(), n, 1);
  check_length("particles message", "porosity", s.porosity.size(), n, 1);
}

void check_lengths(const FluidAtParticles& f) {
  const std::size_t n = f.size();
  check_length("fluid message", "beta", f.beta.size(), n, 1);
  check_length("fluid message", "gas_velocity", f.gas_velocity.size(), n, 3);
  check_length("fluid message", "pressure_gradient", f.pressure_gradient.size(), n, 3);
}

void check_lengths(const ExchangedMomentum& m) {
  check_length("momentum message", "impulse", m.impulse.size(), m.size(), 3);
}

namespace {

constexpr std::size_t kI64 = sizeof(std::int64_t), kF64 = sizeof(double);

}  // namespace

void encode(const ParticleState& s, std::vector<std::uint8_t>& out) {
  check_lengths(s);
  const std::size_t n = s.size();
  WireWriter w(out);
  w.reserve(WireWriter::array_bytes(n, kI64) + 2 * WireWriter::array_bytes(3 * n, kF64) +
            2 * WireWriter::array_bytes(n, kF64));
  w.i64_array(s.id);
  w.f64_array(s.position);
  w.f64_array(s.velocity);
  w.f64_array(s.diameter);
  w.f64_array(s.porosity);
}

void decode(const std::uint8_t* payload, std::size_t size, ParticleState& s) {
  WireReader r(payload, size, "particles message");
  r.i64_array(s.id);
  r.f64_array(s.position);
  r.f64_array(s.velocity);
  r.f64_array(s.diameter);
  r.f64_array(s.porosity);
  r.expect_end();
  check_lengths(s);
}

void encode(const FluidAtParticles& f, std::vector<std::uint8_t>& out) {
  check_lengths(f);
  const std::size_t n = f.size();
  WireWriter w(out);
  w.reserve(WireWriter::array_bytes(n, kI64) + WireWriter::array_bytes(n, kF64) +
            2 * WireWriter::array_bytes(3 * n, kF64));
  w.i64_array(f.id);
  w.f64_array(f.beta);
  w.f64_array(f.gas_velocity);
  w.f64_array(f.pressure_gradient);
}

void decode(const std::uint8_t* payload, std::size_t size, FluidAtParticles& f) {
  WireReader r(payload, size, "fluid message");
  r.i64_array(f.id);
  r.f64_array(f.beta);
  r.f64_array(f.gas_velocity);
  r.f64_array(f.pressure_gradient);
  r.expect_end();
  check_lengths(f);
}

void encode(const ExchangedMomentum& m, std::vector<std::uint8_t>& out) {
  check_lengths(m);
  const std::size_t n = m.size();
  WireWriter w(out);
  w.reserve(WireWriter::array_bytes(n, kI64) + WireWriter::array_bytes(3 * n, kF64));
  w.i64_array(m.id);
  w.f64_array(m.impulse);
}

void decode(const std::uint8_t* payload, std::size_t size, ExchangedMomentum& m) {
  WireReader r(payload, size, "momentum message");
  r.i64_array(m.id);
  r.f64_array(m.impulse);
  r.expect_end();
  check_lengths(m);
}

void decode(const std::uint8_t* payload, std::size_t size, ParticleStateView& s) {
  WireReader r(payload, size, "particles message");
  std::uint64_t n = 0, position = 0, velocity = 0, diameter = 0, porosity = 0;
  s.id = r.array_in_place(kI64, n);
  s.position = r.array_in_place(kF64, position);
  s.velocity = r.array_in_place(kF64, velocity);
  s.diameter = r.array_in_place(kF64, diameter);
  s.porosity = r.array_in_place(kF64, porosity);
  r.expect_end();
  s.n = n;
  // check_lengths(ParticleState)'s checks, in its order.
  check_length("particles message", "position", position, n, 3);
  check_length("particles message", "velocity", velocity, n, 3);
  check_length("particles message", "diameter", diameter, n, 1);
  check_length("particles message", "porosity", porosity, n, 1);
}

void decode(const std::uint8_t* payload, std::size_t size, ExchangedMomentumView& m) {
  WireReader r(payload, size, "momentum message");
  std::uint64_t n = 0, impulse = 0;
  m.id = r.array_in_place(kI64, n);
  m.impulse = r.array_in_place(kF64, impulse);
  r.expect_end();
  m.n = n;
  check_length("momentum message", "impulse", impulse, n, 3);
}

void encode(const FluidAtParticlesView& f, std::vector<std::uint8_t>& out) {
  const std::size_t n = f.size();
  WireWriter w(out);
  w.reserve(WireWriter::array_bytes(n, kI64) + WireWriter::array_bytes(n, kF64) +
            2 * WireWriter::array_bytes(3 * n, kF64));
  w.raw_array(n, f.id, n * kI64);
  w.raw_array(n, f.beta, n * kF64);
  w.raw_array(3 * n, f.gas_velocity, 3 * n * kF64);
  w.raw_array(3 * n, f.pressure_gradient, 3 * n * kF64);
}

std::vector<std::uint8_t> encode(const ParticleState& s) {
  std::vector<std::uint8_t> out;
  encode(s, out);
  return out;
}

std::vector<std::uint8_t> encode(const FluidAtParticles& f) {
  std::vector<std::uint8_t> out;
  encode(f, out);
  return out;
}

std::vector<std::uint8_t> encode(const ExchangedMomentum& m) {
  std::vector<std::uint8_t> out;
  encode(m, out);
  return out;
}

ParticleState decode_particle_state(const std::vector<std::uint8_t>& payload) {
  ParticleState s;
  decode(payload.data(), payload.size(), s);
  return s;
}

FluidAtParticles decode_fluid_at_particles(const std::vector<std::uint8_t>& payload) {
  FluidAtParticles f;
  decode(payload.data(), payload.size(), f);
  return f;
}

ExchangedMomentum decode_exchanged_momentum(const std::vector<std::uint8_t>& payload) {
  ExchangedMomentum m;
  decode(payload.data(), payload.size(), m);
  return m;
}

}  // namespace pcdd::coupling
