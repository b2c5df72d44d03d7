// The DEM side's check of a CFD reply (pcdd::coupling::check_reply): a reply for the particles
// sent, in their order, with finite β >= 0, passes; each way of being wrong is a ProtocolError
// that names it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "pcdd/coupling/coupling_error.hpp"
#include "pcdd/coupling/reply_check.hpp"

namespace {

using pcdd::coupling::check_reply;
using pcdd::coupling::FluidAtParticles;
using pcdd::coupling::ParticleState;
using pcdd::coupling::ProtocolError;

ParticleState sent_two() {
  ParticleState s;
  s.id = {7, 3};
  s.position = {0, 0, 0, 1e-3, 2e-3, 0};
  s.velocity = {0, 0, 0, 0, 0, 0};
  s.diameter = {54e-6, 54e-6};
  s.porosity = {0.9, 0.95};
  return s;
}

FluidAtParticles reply_two() {
  FluidAtParticles f;
  f.id = {7, 3};
  f.beta = {1e-7, 0.0};
  f.gas_velocity = {0, 1.7, 0, 0, 1.7, 0};
  f.pressure_gradient = {0, -100, 0, 0, -100, 0};
  return f;
}

std::string message_of(const ParticleState& s, const FluidAtParticles& f) {
  try {
    check_reply(s, f);
  } catch (const ProtocolError& e) {
    return e.what();
  }
  return "";
}

TEST(ReplyCheck, AMatchingReplyPasses) {
  EXPECT_NO_THROW(check_reply(sent_two(), reply_two()));
  EXPECT_NO_THROW(check_reply(ParticleState{}, FluidAtParticles{}));
}

TEST(ReplyCheck, AReplyForAnotherCountIsRefused) {
  FluidAtParticles f = reply_two();
  f.id.pop_back();
  f.beta.pop_back();
  const std::string m = message_of(sent_two(), f);
  EXPECT_NE(m.find("gas data for 1 particles"), std::string::npos) << m;
  EXPECT_NE(m.find("for 2 sent"), std::string::npos) << m;
}

TEST(ReplyCheck, AShortVectorArrayIsRefused) {
  FluidAtParticles f = reply_two();
  f.pressure_gradient.resize(5);
  const std::string m = message_of(sent_two(), f);
  EXPECT_NE(m.find("grad p 5/3"), std::string::npos) << m;
}

TEST(ReplyCheck, AnotherOrderIsRefusedNamingBothIds) {
  FluidAtParticles f = reply_two();
  f.id = {3, 7};
  const std::string m = message_of(sent_two(), f);
  EXPECT_NE(m.find("particle id 3 where particle id 7 was sent"), std::string::npos) << m;
}

TEST(ReplyCheck, ANegativeOrNonFiniteBetaIsRefusedNamingTheParticle) {
  for (double bad : {-1e-9, std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    FluidAtParticles f = reply_two();
    f.beta[1] = bad;
    const std::string m = message_of(sent_two(), f);
    EXPECT_NE(m.find("for particle id 3"), std::string::npos) << m;
    EXPECT_NE(m.find("must be finite and >= 0"), std::string::npos) << m;
  }
}

}  // namespace
