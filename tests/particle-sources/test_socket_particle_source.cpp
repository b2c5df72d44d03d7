// SocketParticleSource (the gas solver's side of the coupling) against a scripted DEM
// participant in another thread: ids and per-particle data round-trip, impulses are matched by
// id whatever their order, a particle missing from the reply received nothing, an unknown id,
// an id twice in one state or a changed gas step is an error, and the DEM learns the CFD settings at the handshake; with
// the concurrent scheme the gas data reach the DEM before the gas step is solved.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <future>
#include <string>
#include <thread>
#include <unistd.h>

#include "pcdd/coupling/coupling_error.hpp"
#include "pcdd/coupling/participant.hpp"
#include "pcdd/coupling/socket_transport.hpp"
#include "pcdd/foam/socket_particle_source.hpp"

namespace {

using pcdd::coupling::CouplingError;
using pcdd::coupling::ExchangedMomentum;
using pcdd::coupling::FluidAtParticles;
using pcdd::coupling::Participant;
using pcdd::coupling::ParticleState;
using pcdd::foam::SocketParticleSource;
using pcdd::foam::SocketSourceSettings;

std::string socket_path(const char* name) {
  return "unix:/tmp/pcdd-sps-" + std::to_string(::getpid()) + "-" + name + ".sock";
}

SocketSourceSettings settings(const std::string& endpoint) {
  SocketSourceSettings s;
  s.endpoint = endpoint;
  s.connect_timeout = 10;
  s.read_timeout = 10;
  s.cfd_time_step = 1e-4;
  s.drag_law = "WenYu";
  s.porosity_source = "kernel";
  return s;
}

// The DEM side: ids 7, 3, 11 with distinct data.
ParticleState three_particles() {
  ParticleState s;
  s.id = {7, 3, 11};
  s.position = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  s.velocity = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9};
  s.diameter = {50e-6, 60e-6, 70e-6};
  s.porosity = {0.9, 0.8, 0.7};
  return s;
}

std::unique_ptr<Participant> dem(const std::string& endpoint) {
  pcdd::coupling::CouplingSettings mine;
  mine.role = "dem";
  mine.dem_time_step = 2.5e-5;
  pcdd::coupling::SocketOptions o;
  o.connect_timeout = 10;
  o.read_timeout = 10;
  auto p = std::make_unique<Participant>(mine, pcdd::coupling::SocketTransport::connect(endpoint, o));
  p->handshake();
  return p;
}

pcdd::foam::GasAtParticles gas_for(const pcdd::foam::ParticleSet& set) {
  pcdd::foam::GasAtParticles g;
  for (std::size_t i = 0; i < set.size(); ++i) {
    g.beta.push_back(0.25 * (i + 1));  // exact in binary: the values must arrive bitwise
    g.gas_velocity.push_back({1.0 * i, 2.0 * i, 3.0 * i});
    g.grad_p.push_back({-1.0 * i, -2.0 * i, -12.5 * i});
  }
  return g;
}

TEST(SocketParticleSource, IdsRoundTripAndImpulsesAreMatchedById) {
  const std::string ep = socket_path("roundtrip");
  SocketParticleSource source(settings(ep));
  auto peer = std::async(std::launch::async, [&] {
    auto p = dem(ep);
    EXPECT_EQ(p->settings().cfd_time_step, 1e-4);  // learned at the handshake
    EXPECT_EQ(p->settings().drag_law, "WenYu");
    EXPECT_EQ(p->settings().porosity_source, "kernel");
    EXPECT_EQ(p->dem_steps_per_coupling(), 4);
    p->send(three_particles());
    const FluidAtParticles f = p->receive_fluid_at_particles();
    ExchangedMomentum m;  // shuffled, particle 3 missing (deleted on the DEM side)
    m.id = {11, 7};
    m.impulse = {1e-12, 2e-12, 3e-12, 4e-12, 5e-12, 6e-12};
    p->send(m);
    p->finalize();
    return f;
  });
  const auto& set = source.particles(1e-4, 1e-4);
  ASSERT_EQ(set.size(), 3u);
  EXPECT_EQ(set.position[1][2], 6.0);
  EXPECT_EQ(set.velocity[2][0], 0.7);
  EXPECT_EQ(set.diameter[1], 60e-6);
  EXPECT_EQ(set.kernel_porosity[2], 0.7);
  // Asking again within the step gives the same set (no new message).
  EXPECT_EQ(&source.particles(1e-4, 1e-4), &set);
  source.receive(gas_for(set));
  source.finish();
  const FluidAtParticles f = peer.get();
  EXPECT_EQ(f.id, (std::vector<std::int64_t>{7, 3, 11}));
  EXPECT_EQ(f.beta[2], 0.75);
  EXPECT_EQ(f.gas_velocity[3 * 2 + 1], 4.0);
  EXPECT_EQ(f.pressure_gradient[3 * 1 + 2], -12.5);
  const auto& I = *source.impulse_received();
  EXPECT_EQ(I[0], (pcdd::foam::Vec3{4e-12, 5e-12, 6e-12}));  // id 7
  EXPECT_EQ(I[1], (pcdd::foam::Vec3{0, 0, 0}));              // id 3: not in the reply
  EXPECT_EQ(I[2], (pcdd::foam::Vec3{1e-12, 2e-12, 3e-12}));  // id 11
  EXPECT_EQ(source.dem_steps_per_coupling(), 4);
}

// The concurrent scheme: send_gas() delivers the gas data to the DEM before the gas solves
// (here the "solve" waits until the DEM has them: with the sequential order this would
// deadlock), await_impulses() then gets that step's impulses; two steps, the scheme learned by
// the DEM at the handshake.
TEST(SocketParticleSource, ConcurrentSchemeDeliversTheGasDataBeforeTheSolve) {
  const std::string ep = socket_path("concurrent");
  SocketSourceSettings st = settings(ep);
  st.coupling_scheme = "concurrent";
  SocketParticleSource source(st);
  std::promise<void> dem_has_gas[2];
  auto peer = std::async(std::launch::async, [&] {
    auto p = dem(ep);
    EXPECT_EQ(p->settings().coupling_scheme, "concurrent");
    std::vector<double> beta;
    for (int step = 0; step < 2; ++step) {
      p->send(three_particles());
      const FluidAtParticles f = p->receive_fluid_at_particles();
      beta.push_back(f.beta[1]);
      dem_has_gas[step].set_value();  // the DEM integrates its interval now
      ExchangedMomentum m;
      m.id = {3};
      m.impulse = {0, 0, 1e-12 * (step + 1)};
      p->send(m);
    }
    p->finalize();
    return beta;
  });
  for (int step = 0; step < 2; ++step) {
    const auto& set = source.particles(1e-4 * (step + 1), 1e-4);
    pcdd::foam::GasAtParticles g = gas_for(set);
    g.beta[1] = 1.0 + step;
    source.send_gas(g);
    ASSERT_EQ(dem_has_gas[step].get_future().wait_for(std::chrono::seconds(10)),
              std::future_status::ready)
        << "the DEM did not get the gas data before the gas step was solved";
    source.await_impulses();
    EXPECT_EQ((*source.impulse_received())[1][2], 1e-12 * (step + 1));
    EXPECT_EQ((*source.impulse_received())[0][2], 0.0);
  }
  source.finish();
  EXPECT_EQ(peer.get(), (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(source.coupling_steps(), 2);
}

TEST(SocketParticleSource, UnknownIdInTheReplyIsAnError) {
  const std::string ep = socket_path("unknown");
  SocketParticleSource source(settings(ep));
  auto peer = std::async(std::launch::async, [&] {
    auto p = dem(ep);
    p->send(three_particles());
    p->receive_fluid_at_particles();
    ExchangedMomentum m;
    m.id = {42};
    m.impulse = {1, 2, 3};
    p->send(m);
    try {
      p->receive_particle_state();  // the gas side aborts: its error arrives here
    } catch (const CouplingError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  });
  const auto& set = source.particles(1e-4, 1e-4);
  try {
    source.receive(gas_for(set));
    FAIL() << "expected a CouplingError";
  } catch (const CouplingError& e) {
    EXPECT_NE(std::string(e.what()).find("particle id 42"), std::string::npos) << e.what();
  }
  EXPECT_NE(peer.get().find("particle id 42"), std::string::npos);
}

TEST(SocketParticleSource, AnIdTwiceInOneStateIsAnErrorOnBothSides) {
  const std::string ep = socket_path("twice");
  SocketParticleSource source(settings(ep));
  auto peer = std::async(std::launch::async, [&] {
    auto p = dem(ep);
    ParticleState s = three_particles();
    s.id = {7, 3, 7};
    p->send(s);
    try {
      p->receive_fluid_at_particles();  // the gas side aborts: its error arrives here
    } catch (const CouplingError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  });
  try {
    source.particles(1e-4, 1e-4);
    FAIL() << "expected a CouplingError";
  } catch (const CouplingError& e) {
    EXPECT_NE(std::string(e.what()).find("particle id 7 twice"), std::string::npos) << e.what();
  }
  EXPECT_NE(peer.get().find("particle id 7 twice"), std::string::npos);
}

TEST(SocketParticleSource, ChangedTimeStepIsAnError) {
  const std::string ep = socket_path("dt");
  SocketParticleSource source(settings(ep));
  try {
    source.particles(2e-4, 2e-4);
    FAIL() << "expected a CouplingError";
  } catch (const CouplingError& e) {
    EXPECT_NE(std::string(e.what()).find("fixed time step"), std::string::npos) << e.what();
  }
}

TEST(SocketParticleSource, WritesTheBoundEndpoint) {
  auto s = settings("tcp:127.0.0.1:0");
  s.endpoint_file = "/tmp/pcdd-sps-" + std::to_string(::getpid()) + ".endpoint";
  SocketParticleSource source(s);
  std::FILE* f = std::fopen(s.endpoint_file.c_str(), "r");
  ASSERT_NE(f, nullptr);
  char line[128] = {};
  ASSERT_NE(std::fgets(line, sizeof line, f), nullptr);
  std::fclose(f);
  std::remove(s.endpoint_file.c_str());
  EXPECT_EQ(std::string(line), source.endpoint() + "\n");
  EXPECT_EQ(source.endpoint().rfind("tcp:127.0.0.1:", 0), 0u);
  EXPECT_NE(source.endpoint(), "tcp:127.0.0.1:0");  // a real port
}

}  // namespace
