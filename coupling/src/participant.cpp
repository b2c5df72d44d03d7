#include "pcdd/coupling/participant.hpp"

#include <stdexcept>
#include <string>

#include "pcdd/coupling/coupling_error.hpp"

namespace pcdd::coupling {

Participant::Participant(CouplingSettings settings, std::unique_ptr<Transport> transport)
    : settings_(std::move(settings)), transport_(std::move(transport)) {
  if (!transport_) throw std::logic_error("Participant: no transport");
  for (Frame& f : frames_) f.type = MessageType::error;
}

Participant::~Participant() = default;

void Participant::require(State s, const char* call) const {
  if (state_ != s) {
    static const char* names[] = {"configured", "coupled", "finalized"};
    throw std::logic_error(std::string("Participant::") + call + " called in state '" +
                           names[static_cast<int>(state_)] + "', needs '" +
                           names[static_cast<int>(s)] + "'");
  }
}

const Frame& Participant::receive_expected(MessageType type) {
  Frame& f = frames_[static_cast<int>(type)];
  transport_->receive(f);
  if (f.type == MessageType::error)
    throw CouplingError("coupling peer stopped with an error: " +
                        std::string(f.payload.begin(), f.payload.end()));
  if (f.type != type)
    throw ProtocolError(std::string("expected a '") + to_string(type) + "' message, got '" +
                        to_string(f.type) + "'");
  return f;
}

const CouplingSettings& Participant::handshake() {
  require(State::configured, "handshake");
  // Both sides send first, then read: no ordering deadlock, and both see the same pair.
  transport_->send(MessageType::hello, encode_settings(settings_));
  const CouplingSettings theirs = decode_settings(receive_expected(MessageType::hello).payload);
  settings_ = agree_settings(settings_, theirs);
  state_ = State::coupled;
  return settings_;
}

const CouplingSettings& Participant::settings() const { return settings_; }

int Participant::dem_steps_per_coupling() const {
  require(State::coupled, "dem_steps_per_coupling");
  return coupling::dem_steps_per_coupling(settings_.cfd_time_step, settings_.dem_time_step);
}

void Participant::send(const ParticleState& s) {
  require(State::coupled, "send(ParticleState)");
  // encode(ParticleState)'s bytes handed to the transport in pieces (gather I/O on a socket):
  // the arrays are not copied into a message buffer first (≈ 590 kB per coupling step on the
  // riser).
  check_lengths(s);
  const std::size_t n = s.size();
  const std::uint64_t counts[5] = {n, 3 * n, 3 * n, n, n};
  const ConstBytes parts[10] = {
      {&counts[0], sizeof(std::uint64_t)}, {s.id.data(), n * sizeof(std::int64_t)},
      {&counts[1], sizeof(std::uint64_t)}, {s.position.data(), 3 * n * sizeof(double)},
      {&counts[2], sizeof(std::uint64_t)}, {s.velocity.data(), 3 * n * sizeof(double)},
      {&counts[3], sizeof(std::uint64_t)}, {s.diameter.data(), n * sizeof(double)},
      {&counts[4], sizeof(std::uint64_t)}, {s.porosity.data(), n * sizeof(double)}};
  transport_->send_parts(MessageType::particles, parts, 10);
}
void Participant::send(const FluidAtParticles& f) {
  require(State::coupled, "send(FluidAtParticles)");
  encode(f, encoded_);
  transport_->send(MessageType::fluid, encoded_);
}
void Participant::send(const ExchangedMomentum& m) {
  require(State::coupled, "send(ExchangedMomentum)");
  // encode(ExchangedMomentum)'s bytes in pieces, as send(ParticleState).
  check_lengths(m);
  const std::size_t n = m.size();
  const std::uint64_t counts[2] = {n, 3 * n};
  const ConstBytes parts[4] = {
      {&counts[0], sizeof(std::uint64_t)}, {m.id.data(), n * sizeof(std::int64_t)},
      {&counts[1], sizeof(std::uint64_t)}, {m.impulse.data(), 3 * n * sizeof(double)}};
  transport_->send_parts(MessageType::momentum, parts, 4);
}
void Participant::send(const FluidAtParticlesView& f) {
  require(State::coupled, "send(FluidAtParticles)");
  // encode(FluidAtParticlesView)'s bytes (each array's u64 length, then its elements),
  // handed to the transport in pieces: the arrays are not copied into a message buffer.
  const std::size_t n = f.size();
  const std::uint64_t counts[4] = {n, n, 3 * n, 3 * n};
  const ConstBytes parts[8] = {
      {&counts[0], sizeof(std::uint64_t)}, {f.id, n * sizeof(std::int64_t)},
      {&counts[1], sizeof(std::uint64_t)}, {f.beta, n * sizeof(double)},
      {&counts[2], sizeof(std::uint64_t)}, {f.gas_velocity, 3 * n * sizeof(double)},
      {&counts[3], sizeof(std::uint64_t)}, {f.pressure_gradient, 3 * n * sizeof(double)}};
  transport_->send_parts(MessageType::fluid, parts, 8);
}
void Participant::receive(ParticleStateView& out) {
  require(State::coupled, "receive(ParticleState)");
  const Frame& f = receive_expected(MessageType::particles);
  decode(f.payload.data(), f.payload.size(), out);
}
void Participant::receive(ExchangedMomentumView& out) {
  require(State::coupled, "receive(ExchangedMomentum)");
  const Frame& f = receive_expected(MessageType::momentum);
  decode(f.payload.data(), f.payload.size(), out);
}
void Participant::receive(ParticleState& out) {
  require(State::coupled, "receive(ParticleState)");
  const Frame& f = receive_expected(MessageType::particles);
  decode(f.payload.data(), f.payload.size(), out);
}
void Participant::receive(FluidAtParticles& out) {
  require(State::coupled, "receive(FluidAtParticles)");
  const Frame& f = receive_expected(MessageType::fluid);
  decode(f.payload.data(), f.payload.size(), out);
}
void Participant::receive(ExchangedMomentum& out) {
  require(State::coupled, "receive(ExchangedMomentum)");
  const Frame& f = receive_expected(MessageType::momentum);
  decode(f.payload.data(), f.payload.size(), out);
}
ParticleState Participant::receive_particle_state() {
  ParticleState s;
  receive(s);
  return s;
}
FluidAtParticles Participant::receive_fluid_at_particles() {
  FluidAtParticles f;
  receive(f);
  return f;
}
ExchangedMomentum Participant::receive_exchanged_momentum() {
  ExchangedMomentum m;
  receive(m);
  return m;
}

void Participant::finalize() {
  require(State::coupled, "finalize");
  transport_->send(MessageType::goodbye, {});
  receive_expected(MessageType::goodbye);
  transport_->close();
  state_ = State::finalized;
}

void Participant::abort(const std::string& why) noexcept {
  try {
    transport_->send(MessageType::error, std::vector<std::uint8_t>(why.begin(), why.end()));
  } catch (...) {
    // The peer may already be gone; closing is all that is left.
  }
  try {
    transport_->close();
  } catch (...) {
  }
  state_ = State::finalized;
}

}  // namespace pcdd::coupling
