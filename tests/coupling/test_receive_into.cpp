// The forms of the coupling API that write into storage the caller keeps (encode into a kept
// buffer, decode / Participant::receive into a kept struct, Transport::receive into a kept
// Frame): a struct that held an earlier, larger or smaller step must come out holding exactly
// the new message (values bitwise, lengths exact: nothing of the earlier step left over), and
// every check of the by-value forms (truncation, trailing bytes, array lengths named, wrong
// message type, peer error) must still fire. The reference is the message that was sent.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <thread>
#include <utility>
#include <unistd.h>
#include <vector>

#include "pcdd/coupling/coupling_error.hpp"
#include "pcdd/coupling/exchange_data.hpp"
#include "pcdd/coupling/in_process_transport.hpp"
#include "pcdd/coupling/participant.hpp"
#include "pcdd/coupling/socket_transport.hpp"
#include "pcdd/coupling/wire.hpp"
#include "reference_settings.hpp"

using namespace pcdd::coupling;

namespace {

using test_fixtures::cfd_settings;
using test_fixtures::dem_settings;

// n particles whose every value depends on (step, particle, component), with values that
// need all 64 bits (so a bitwise comparison means something).
ParticleState state(int n, int step) {
  ParticleState s;
  for (int i = 0; i < n; ++i) {
    s.id.push_back(1000 * step + 7 * i + 1);
    for (int k = 0; k < 3; ++k) {
      s.position.push_back(std::sqrt(2.0 + i + 0.1 * k) * 1e-3 + step / 3.0);
      s.velocity.push_back(std::sin(0.3 * i + k + step) / 7.0);
    }
    s.diameter.push_back(54e-6 * (1.0 + 1.0 / (3.0 + i)));
    s.porosity.push_back(1.0 - 1.0 / (11.0 + i + step));
  }
  return s;
}

FluidAtParticles fluid(const ParticleState& s, int step) {
  FluidAtParticles f;
  f.id = s.id;
  for (std::size_t i = 0; i < s.size(); ++i) {
    f.beta.push_back(1e-7 * s.porosity[i] / 3.0);
    for (int k = 0; k < 3; ++k) {
      f.gas_velocity.push_back(1.7 / (1.0 + k + i) + step);
      f.pressure_gradient.push_back(-10.0 / (3.0 + k + step));
    }
  }
  return f;
}

ExchangedMomentum momentum(const ParticleState& s) {
  ExchangedMomentum m;
  m.id = s.id;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (int k = 0; k < 3; ++k) m.impulse.push_back(s.velocity[3 * i + k] * 1e-13 / 3.0);
  return m;
}

void expect_same(const ParticleState& a, const ParticleState& b) {
  EXPECT_EQ(a.id, b.id);  // std::vector<double> == compares element by element, exactly
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.diameter, b.diameter);
  EXPECT_EQ(a.porosity, b.porosity);
}

void expect_same(const FluidAtParticles& a, const FluidAtParticles& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.beta, b.beta);
  EXPECT_EQ(a.gas_velocity, b.gas_velocity);
  EXPECT_EQ(a.pressure_gradient, b.pressure_gradient);
}

void expect_same(const ExchangedMomentum& a, const ExchangedMomentum& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.impulse, b.impulse);
}

// Particle counts over the steps: grow, shrink, none, grow again.
const std::vector<int> kCounts = {50, 300, 7, 0, 300, 301};

std::string protocol_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ProtocolError& e) {
    return e.what();
  }
  return "(no ProtocolError)";
}

// The arrays of `f` as the gas side hands them over (FluidAtParticlesView).
FluidAtParticlesView view_of(const FluidAtParticles& f) {
  FluidAtParticlesView v;
  v.n = f.size();
  v.id = f.id.data();
  v.beta = f.beta.data();
  v.gas_velocity = f.gas_velocity.data();
  v.pressure_gradient = f.pressure_gradient.data();
  return v;
}

// The particles message of `s` written array by array, without the encoder's length checks:
// for payloads whose arrays disagree in length.
std::vector<std::uint8_t> particles_payload_unchecked(const ParticleState& s) {
  WireWriter w;
  w.i64_array(s.id);
  w.f64_array(s.position);
  w.f64_array(s.velocity);
  w.f64_array(s.diameter);
  w.f64_array(s.porosity);
  return w.take();
}

// Both ends of a socket connection through `listener` (10 s time-outs): {client, server}.
std::pair<std::unique_ptr<SocketTransport>, std::unique_ptr<SocketTransport>> connect_pair(
    SocketListener& listener) {
  SocketOptions opt;
  opt.connect_timeout = 10;
  opt.read_timeout = 10;
  std::unique_ptr<SocketTransport> server;
  // Joined before anything is sent: the raw accept (the hello check is test_stray_connections).
  std::thread acceptor([&] { server = listener.accept(opt, AcceptCheck::none); });
  auto client = SocketTransport::connect(listener.endpoint(), opt);
  acceptor.join();
  return {std::move(client), std::move(server)};
}

}  // namespace

TEST(ReceiveInto, TheViewOfAFluidMessageEncodesToTheBytesOfTheByValueForm) {
  std::vector<std::uint8_t> buffer;
  for (std::size_t step = 0; step < kCounts.size(); ++step) {
    const FluidAtParticles f = fluid(state(kCounts[step], static_cast<int>(step)), 1);
    encode(view_of(f), buffer);
    EXPECT_EQ(buffer, encode(f)) << "step " << step;
  }
}

TEST(ReceiveInto, EncodeIntoAKeptBufferGivesTheBytesOfTheByValueForm) {
  std::vector<std::uint8_t> buffer;
  for (std::size_t step = 0; step < kCounts.size(); ++step) {
    const ParticleState s = state(kCounts[step], static_cast<int>(step));
    encode(s, buffer);
    EXPECT_EQ(buffer, encode(s)) << "step " << step;
    encode(fluid(s, 1), buffer);
    EXPECT_EQ(buffer, encode(fluid(s, 1))) << "step " << step;
    encode(momentum(s), buffer);
    EXPECT_EQ(buffer, encode(momentum(s))) << "step " << step;
  }
}

TEST(ReceiveInto, DecodeIntoAKeptStructHoldsExactlyTheNewMessage) {
  ParticleState s_out;
  FluidAtParticles f_out;
  ExchangedMomentum m_out;
  for (std::size_t step = 0; step < kCounts.size(); ++step) {
    const int n = kCounts[step];
    const ParticleState s = state(n, static_cast<int>(step));
    const auto bytes = encode(s);
    decode(bytes.data(), bytes.size(), s_out);
    expect_same(s_out, s);
    EXPECT_EQ(s_out.size(), static_cast<std::size_t>(n));
    const FluidAtParticles f = fluid(s, static_cast<int>(step));
    const auto fb = encode(f);
    decode(fb.data(), fb.size(), f_out);
    expect_same(f_out, f);
    const ExchangedMomentum m = momentum(s);
    const auto mb = encode(m);
    decode(mb.data(), mb.size(), m_out);
    expect_same(m_out, m);
  }
}

TEST(ReceiveInto, DecodeIntoAKeptStructRefusesTruncatedOversizedAndInconsistentPayloads) {
  ParticleState kept = state(300, 0);  // a struct that holds an earlier, larger step
  const auto bytes = encode(state(20, 1));
  // Every cut short of the whole payload is refused.
  for (std::size_t cut = 0; cut < bytes.size(); cut += 13)
    EXPECT_THROW(decode(bytes.data(), cut, kept), ProtocolError) << "cut at " << cut;
  // One byte more than the message: trailing bytes.
  std::vector<std::uint8_t> longer = bytes;
  longer.push_back(0);
  EXPECT_NE(protocol_error_of([&] { decode(longer.data(), longer.size(), kept); })
                .find("trailing bytes"),
            std::string::npos);
  // A length prefix larger than what is left (checked before anything is resized).
  std::vector<std::uint8_t> huge = bytes;
  const std::uint64_t n = std::uint64_t(1) << 40;
  std::memcpy(huge.data(), &n, sizeof n);
  EXPECT_NE(protocol_error_of([&] { decode(huge.data(), huge.size(), kept); }).find("exceeds"),
            std::string::npos);
  // Arrays of inconsistent lengths: the error names the array.
  ParticleState bad = state(20, 1);
  bad.velocity.pop_back();
  const auto bad_bytes = particles_payload_unchecked(bad);
  const std::string why = protocol_error_of([&] { decode(bad_bytes.data(), bad_bytes.size(), kept); });
  EXPECT_NE(why.find("'velocity'"), std::string::npos) << why;
  // The same for the other two messages.
  FluidAtParticles f = fluid(state(5, 0), 0);
  f.pressure_gradient.resize(14);
  WireWriter wf;
  wf.i64_array(f.id);
  wf.f64_array(f.beta);
  wf.f64_array(f.gas_velocity);
  wf.f64_array(f.pressure_gradient);
  const auto fb = wf.take();
  FluidAtParticles f_kept = fluid(state(300, 0), 0);
  EXPECT_NE(protocol_error_of([&] { decode(fb.data(), fb.size(), f_kept); })
                .find("'pressure_gradient'"),
            std::string::npos);
  ExchangedMomentum m = momentum(state(5, 0));
  m.impulse.push_back(1.0);
  WireWriter wm;
  wm.i64_array(m.id);
  wm.f64_array(m.impulse);
  const auto mb = wm.take();
  ExchangedMomentum m_kept;
  EXPECT_NE(protocol_error_of([&] { decode(mb.data(), mb.size(), m_kept); }).find("'impulse'"),
            std::string::npos);
}

// The coupled loop with receive-into on both sides, over a given pair of transports: each
// side keeps one struct per message for all steps; what arrives must be what was sent.
void run_receive_into(std::unique_ptr<Transport> a, std::unique_ptr<Transport> b) {
  Participant dem(dem_settings(), std::move(a));
  Participant cfd(cfd_settings(), std::move(b));
  std::thread gas([&] {
    cfd.handshake();
    ParticleState s;
    ExchangedMomentum m;
    for (std::size_t step = 0; step < kCounts.size(); ++step) {
      cfd.receive(s);
      expect_same(s, state(kCounts[step], static_cast<int>(step)));
      // Odd steps: the reply from the gas side's own arrays (FluidAtParticlesView, sent in
      // pieces by Transport::send_parts), which must arrive as the by-value message does.
      const FluidAtParticles reply = fluid(s, static_cast<int>(step));
      if (step % 2) cfd.send(view_of(reply));
      else cfd.send(reply);
      cfd.receive(m);
      expect_same(m, momentum(state(kCounts[step], static_cast<int>(step))));
    }
    cfd.finalize();
  });
  dem.handshake();
  FluidAtParticles f;
  for (std::size_t step = 0; step < kCounts.size(); ++step) {
    const ParticleState s = state(kCounts[step], static_cast<int>(step));
    dem.send(s);
    dem.receive(f);
    expect_same(f, fluid(s, static_cast<int>(step)));
    dem.send(momentum(s));
  }
  dem.finalize();
  gas.join();
}

TEST(ReceiveInto, ParticipantRoundTripInProcess) {
  auto [a, b] = make_in_process_pair(10.0);
  run_receive_into(std::move(a), std::move(b));
}

// send(ParticleState) and send(ExchangedMomentum) hand the arrays to the transport in pieces
// (no message buffer): a state whose arrays disagree with its count is refused before any
// byte goes out, naming the array, and the connection carries the next message unharmed.
TEST(ReceiveInto, AMessageWithAnArrayOfTheWrongLengthIsRefusedBeforeSending) {
  auto [a, b] = make_in_process_pair(10.0);
  Participant dem(dem_settings(), std::move(a));
  Participant cfd(cfd_settings(), std::move(b));
  std::thread gas([&] {
    cfd.handshake();
    ParticleState s;
    cfd.receive(s);
    expect_same(s, state(5, 1));
    ExchangedMomentum m;
    cfd.receive(m);
    expect_same(m, momentum(state(5, 1)));
    cfd.finalize();
  });
  dem.handshake();
  ParticleState bad = state(5, 1);
  bad.velocity.pop_back();
  try {
    dem.send(bad);
    ADD_FAILURE() << "a state with 14 velocity values for 5 particles was sent";
  } catch (const ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find("'velocity'"), std::string::npos) << e.what();
  }
  ExchangedMomentum bad_m = momentum(state(5, 1));
  bad_m.impulse.push_back(0.0);
  EXPECT_THROW(dem.send(bad_m), ProtocolError);
  dem.send(state(5, 1));
  dem.send(momentum(state(5, 1)));
  dem.finalize();
  gas.join();
}

TEST(ReceiveInto, ParticipantRoundTripOverTcp) {
  SocketListener listener("tcp:127.0.0.1:0");
  auto [client, server] = connect_pair(listener);
  run_receive_into(std::move(client), std::move(server));
}

TEST(ReceiveInto, ParticipantRoundTripOverUnixSocket) {
  const std::string path = "/tmp/pcdd-receive-into-" + std::to_string(::getpid()) + ".sock";
  SocketListener listener("unix:" + path);
  auto [client, server] = connect_pair(listener);
  run_receive_into(std::move(client), std::move(server));
}

// A frame far larger than the socket buffers goes out in many partial sendmsg calls (header
// and payload gathered): it must arrive whole, into a Frame that held a larger one before,
// and the next small frame must not carry anything of it.
TEST(ReceiveInto, SocketFramesOfAnySizeIntoAKeptFrame) {
  SocketListener listener("tcp:127.0.0.1:0");
  auto [client, server] = connect_pair(listener);
  std::vector<std::vector<std::uint8_t>> payloads;
  for (std::size_t size : {std::size_t(24) << 20, std::size_t(3), std::size_t(0), std::size_t(1) << 20}) {
    std::vector<std::uint8_t> p(size);
    for (std::size_t i = 0; i < size; ++i) p[i] = static_cast<std::uint8_t>((i * 2654435761u) >> 13);
    payloads.push_back(std::move(p));
  }
  std::thread sender([&] {
    for (const auto& p : payloads) client->send(MessageType::particles, p);
  });
  Frame kept{MessageType::error, std::vector<std::uint8_t>(std::size_t(30) << 20, 0xAB)};
  for (const auto& p : payloads) {
    server->receive(kept);
    EXPECT_EQ(kept.type, MessageType::particles);
    EXPECT_EQ(kept.payload.size(), p.size());
    EXPECT_TRUE(kept.payload == p);
  }
  sender.join();
}

// The checks of Participant::receive into a kept struct: a payload of the wrong layout names
// the array, a message of another type or a peer's error report ends the step.
TEST(ReceiveInto, ParticipantReceiveIntoKeepsEveryCheck) {
  auto [a, b] = make_in_process_pair(2.0);
  Transport* raw = a.get();
  Participant dem(dem_settings(), std::move(a));
  Participant cfd(cfd_settings(), std::move(b));
  std::thread t([&] { dem.handshake(); });
  cfd.handshake();
  t.join();
  ParticleState kept = state(100, 0);
  // Truncated particles message: cut inside the last array's values, and inside its length.
  const auto whole = encode(state(10, 1));
  auto bytes = whole;
  bytes.resize(whole.size() - 9);
  raw->send(MessageType::particles, bytes);
  std::string why = protocol_error_of([&] { cfd.receive(kept); });
  EXPECT_NE(why.find("particles message: array of 10 elements exceeds"), std::string::npos) << why;
  bytes.assign(whole.begin(), whole.end() - 10 * 8 - 3);
  raw->send(MessageType::particles, bytes);
  why = protocol_error_of([&] { cfd.receive(kept); });
  EXPECT_NE(why.find("particles message: truncated"), std::string::npos) << why;
  // One value too few in 'porosity'.
  ParticleState bad = state(10, 1);
  bad.porosity.pop_back();
  raw->send(MessageType::particles, particles_payload_unchecked(bad));
  why = protocol_error_of([&] { cfd.receive(kept); });
  EXPECT_NE(why.find("array 'porosity' has 9 values for 10 particles"), std::string::npos) << why;
  // A momentum message where a particle state is due.
  raw->send(MessageType::momentum, encode(momentum(state(3, 0))));
  EXPECT_NE(protocol_error_of([&] { cfd.receive(kept); }).find("expected a 'particles'"),
            std::string::npos);
  // After all that, a good message still arrives whole in the same struct.
  dem.send(state(42, 5));
  cfd.receive(kept);
  expect_same(kept, state(42, 5));
  // The peer's error report.
  dem.abort("DEM side failed");
  try {
    cfd.receive(kept);
    FAIL() << "error report not raised";
  } catch (const CouplingError& e) {
    EXPECT_NE(std::string(e.what()).find("DEM side failed"), std::string::npos) << e.what();
  }
}
