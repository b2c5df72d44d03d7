// Transports selected by the endpoint's scheme (pcdd/coupling/transport_registry.hpp): the
// built-in tcp: and unix: kinds carry frames through connect_endpoint / listen_endpoint, an
// unknown scheme is refused naming the endpoint and the forms known, and a kind registered at
// run time is reached by the same two calls (what the adapters call) with nothing else changed,
// the coupling's whole lifecycle (handshake, exchange, goodbye) running over it.
#include <gtest/gtest.h>

#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#include "pcdd/coupling/coupling_error.hpp"
#include "pcdd/coupling/in_process_transport.hpp"
#include "pcdd/coupling/participant.hpp"
#include "pcdd/coupling/transport_registry.hpp"
#include "reference_settings.hpp"

namespace {

using namespace pcdd::coupling;

TransportOptions quick() {
  TransportOptions o;
  o.connect_timeout = 5;
  o.read_timeout = 5;
  return o;
}

// One frame each way between the two ends; returns what the listening end received.
std::vector<std::uint8_t> ping(const std::string& endpoint) {
  auto listener = listen_endpoint(endpoint, false);
  std::unique_ptr<Transport> server;
  std::thread acc([&] { server = listener->accept(quick(), AcceptCheck::none); });
  auto client = connect_endpoint(listener->endpoint(), quick());
  acc.join();
  const std::vector<std::uint8_t> sent = {1, 2, 3, 250, 0, 7};
  client->send(MessageType::goodbye, sent);
  Frame got;
  server->receive(got);
  server->send(MessageType::goodbye, got.payload);
  Frame back;
  client->receive(back);
  EXPECT_EQ(back.payload, sent);
  return got.payload;
}

TEST(TransportRegistry, TheBuiltInKindsAreTcpAndUnix) {
  const auto kinds = transport_kinds();
  ASSERT_GE(kinds.size(), 2u);
  EXPECT_EQ(kinds[0].scheme, "tcp");
  EXPECT_EQ(kinds[1].scheme, "unix");
  // (declared first: before the run-time kind of the lifecycle test below is registered)
  EXPECT_EQ(endpoint_forms(), "tcp:HOST:PORT or unix:PATH");
}

TEST(TransportRegistry, TcpAndUnixCarryFramesThroughTheRegistry) {
  const std::vector<std::uint8_t> expected = {1, 2, 3, 250, 0, 7};
  EXPECT_EQ(ping("tcp:127.0.0.1:0"), expected);
  EXPECT_EQ(ping("unix:/tmp/pcdd-registry-" + std::to_string(getpid()) + ".sock"), expected);
}

TEST(TransportRegistry, AnUnknownSchemeIsRefusedNamingTheEndpointAndTheForms) {
  for (const std::string bad : {"udp:127.0.0.1:5000", "127.0.0.1:5000", "", "tcp"}) {
    try {
      connect_endpoint(bad, quick());
      ADD_FAILURE() << "'" << bad << "' was accepted";
    } catch (const CouplingError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("endpoint '" + bad + "'"), std::string::npos) << m;
      EXPECT_NE(m.find("tcp:HOST:PORT"), std::string::npos) << m;
      EXPECT_NE(m.find("unix:PATH"), std::string::npos) << m;
    }
    EXPECT_THROW(listen_endpoint(bad, false), CouplingError) << bad;
  }
}

// A transport of the test's own: "loop:NAME", the two ends of an in-process pair, the
// connecting end handed over by name.
class LoopListener final : public Listener {
 public:
  LoopListener(std::string endpoint, std::unique_ptr<Transport> mine)
      : endpoint_(std::move(endpoint)), mine_(std::move(mine)) {}
  const std::string& endpoint() const override { return endpoint_; }
  const std::string& run_token_file() const override { return none_; }
  std::unique_ptr<Transport> accept(const TransportOptions&, AcceptCheck) override {
    return std::move(mine_);
  }

 private:
  std::string endpoint_, none_;
  std::unique_ptr<Transport> mine_;
};

std::mutex loop_mutex;
std::map<std::string, std::unique_ptr<Transport>> loop_waiting;

TransportKind loop_kind() {
  TransportKind kind;
  kind.scheme = "loop";
  kind.form = "loop:NAME";
  kind.listen = [](const std::string& endpoint, bool) {
    auto [a, b] = make_in_process_pair(5.0);
    std::lock_guard<std::mutex> lock(loop_mutex);
    loop_waiting[endpoint] = std::move(b);
    return std::unique_ptr<Listener>(std::make_unique<LoopListener>(endpoint, std::move(a)));
  };
  kind.connect = [](const std::string& endpoint, const TransportOptions&) {
    std::lock_guard<std::mutex> lock(loop_mutex);
    auto it = loop_waiting.find(endpoint);
    if (it == loop_waiting.end()) throw TimeoutError("no loop listener at '" + endpoint + "'");
    auto end = std::move(it->second);
    loop_waiting.erase(it);
    return end;
  };
  return kind;
}

TEST(TransportRegistry, AKindRegisteredAtRunTimeRunsTheWholeLifecycle) {
  register_transport(loop_kind());
  EXPECT_NE(endpoint_forms().find("loop:NAME"), std::string::npos) << endpoint_forms();
  EXPECT_THROW(register_transport(loop_kind()), CouplingError);  // one kind per scheme

  auto listener = listen_endpoint("loop:riser", false);
  Participant cfd(test_fixtures::cfd_settings(), listener->accept(quick()));
  ExchangedMomentum returned;
  std::thread dem_side([&returned] {
    Participant dem(test_fixtures::dem_settings(), connect_endpoint("loop:riser", quick()));
    dem.handshake();
    ParticleState s;
    s.id = {4, 9};
    s.position = {1e-3, 2e-3, 0, 1.5e-3, 3e-2, 0};
    s.velocity = {0, 0.5, 0, 0, 1.1, 0};
    s.diameter = {54e-6, 54e-6};
    s.porosity = {0.91, 0.97};
    dem.send(s);
    const FluidAtParticles f = dem.receive_fluid_at_particles();
    ExchangedMomentum m;
    m.id = f.id;
    for (std::size_t j = 0; j < f.size(); ++j)
      for (int k = 0; k < 3; ++k) m.impulse.push_back(f.beta[j] * f.gas_velocity[3 * j + k]);
    dem.send(m);
    returned = m;
    dem.finalize();
  });
  cfd.handshake();
  const ParticleState got = cfd.receive_particle_state();
  ASSERT_EQ(got.id, (std::vector<std::int64_t>{4, 9}));
  EXPECT_EQ(got.porosity[1], 0.97);
  FluidAtParticles f;
  f.id = got.id;
  f.beta = {2e-8, 3e-8};
  f.gas_velocity = {0, 1.7, 0, 0, 1.8, 0};
  f.pressure_gradient = {0, -50, 0, 0, -60, 0};
  cfd.send(f);
  const ExchangedMomentum m = cfd.receive_exchanged_momentum();
  cfd.finalize();
  dem_side.join();
  EXPECT_EQ(m.id, returned.id);
  EXPECT_EQ(m.impulse, returned.impulse);  // bitwise: what one end sent is what the other got
  EXPECT_EQ(m.impulse[4], 3e-8 * 1.8);
}

TEST(TransportRegistry, AKindWithoutSchemeOrFunctionsIsRefused) {
  TransportKind no_scheme = loop_kind();
  no_scheme.scheme = "";
  EXPECT_THROW(register_transport(no_scheme), CouplingError);
  TransportKind no_connect = loop_kind();
  no_connect.scheme = "loop2";
  no_connect.connect = nullptr;
  EXPECT_THROW(register_transport(no_connect), CouplingError);
}

}  // namespace
