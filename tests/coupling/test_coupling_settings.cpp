// Handshake agreement: what one side leaves open is learned, what both set must be equal,
// and a mismatch names the field; the DEM/CFD step ratio must be a whole number.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "pcdd/coupling/coupling_error.hpp"
#include "pcdd/coupling/coupling_settings.hpp"
#include "reference_settings.hpp"

using namespace pcdd::coupling;

namespace {
CouplingSettings dem() { return test_fixtures::dem_settings(); }
CouplingSettings cfd() { return test_fixtures::cfd_settings(); }
std::string mismatch_field(const CouplingSettings& a, const CouplingSettings& b) {
  try {
    agree_settings(a, b);
  } catch (const HandshakeMismatch& e) {
    return e.field();
  }
  return "";
}
}  // namespace

TEST(CouplingSettings, EncodeDecodeRoundTrip) {
  const CouplingSettings s = cfd();
  const CouplingSettings d = decode_settings(encode_settings(s));
  EXPECT_EQ(d.role, s.role);
  EXPECT_EQ(d.cfd_time_step, s.cfd_time_step);
  EXPECT_EQ(d.particle_fields, s.particle_fields);
  EXPECT_EQ(d.drag_law, s.drag_law);
  EXPECT_TRUE(std::isnan(d.start_time));  // "not known" survives the wire
  CouplingSettings t = cfd();
  t.start_time = 1e-3;
  EXPECT_EQ(decode_settings(encode_settings(t)).start_time, 1e-3);
}

TEST(CouplingSettings, EachSideLearnsWhatItLeftOpen) {
  const CouplingSettings a = agree_settings(dem(), cfd());
  const CouplingSettings b = agree_settings(cfd(), dem());
  EXPECT_EQ(a.drag_law, "PCDD");
  EXPECT_EQ(a.cfd_time_step, 2e-6);
  EXPECT_EQ(b.dem_time_step, 2.5e-7);
  EXPECT_EQ(a.porosity_source, b.porosity_source);
}

TEST(CouplingSettings, MismatchNamesTheField) {
  CouplingSettings d = dem();
  d.drag_law = "WenYu";
  EXPECT_EQ(mismatch_field(d, cfd()), "drag_law");
  d = dem();
  d.units = "cgs";
  EXPECT_EQ(mismatch_field(d, cfd()), "units");
  d = dem();
  d.cfd_time_step = 1e-6;
  EXPECT_EQ(mismatch_field(d, cfd()), "cfd_time_step");
  d = dem();
  d.particle_fields.pop_back();
  EXPECT_EQ(mismatch_field(d, cfd()), "particle_fields");
  EXPECT_EQ(mismatch_field(dem(), dem()), "role");
}

TEST(CouplingSettings, StepRatioMustBeAnInteger) {
  EXPECT_EQ(dem_steps_per_coupling(2e-6, 2.5e-7), 8);  // the reference riser
  EXPECT_EQ(dem_steps_per_coupling(1e-5, 1e-5), 1);
  EXPECT_THROW(dem_steps_per_coupling(2e-6, 3e-7), CouplingError);
  EXPECT_THROW(dem_steps_per_coupling(1e-7, 2.5e-7), CouplingError);
  EXPECT_THROW(dem_steps_per_coupling(0.0, 2.5e-7), CouplingError);
  CouplingSettings d = dem();
  d.dem_time_step = 3e-7;
  try {
    agree_settings(d, cfd());
    FAIL() << "non-integer ratio accepted";
  } catch (const CouplingError& e) {
    EXPECT_NE(std::string(e.what()).find("not a positive integer"), std::string::npos);
  }
}

TEST(CouplingSettings, RequiredFieldKnownToNeitherSideIsAnError) {
  CouplingSettings c = cfd();
  c.drag_law.clear();
  EXPECT_THROW(agree_settings(dem(), c), CouplingError);
  c = cfd();
  c.porosity_source = "voronoi";
  EXPECT_THROW(agree_settings(dem(), c), CouplingError);
}

// Start times. The reference riser resumed at t1 = 1 ms: the DEM clock is step x step
// (4000 x 2.5e-7 s), the gas clock is OpenFOAM's sum of 500 steps of 2e-6 s (runTime += Δt):
// equal to round-off, not bitwise, and must pass.
namespace {
double gas_clock(int steps, double dt) {
  double t = 0.0;
  for (int i = 0; i < steps; ++i) t += dt;
  return t;
}
std::string start_time_message(double t_dem, double t_cfd, bool from_dem) {
  CouplingSettings d = dem(), c = cfd();
  d.start_time = t_dem;
  c.start_time = t_cfd;
  try {
    if (from_dem) agree_settings(d, c);
    else agree_settings(c, d);
  } catch (const HandshakeMismatch& e) {
    EXPECT_EQ(e.field(), "start_time");
    return e.what();
  }
  return "";
}
}  // namespace

TEST(CouplingSettings, EqualStartTimesAgree) {
  CouplingSettings d = dem(), c = cfd();
  d.start_time = 4000 * 2.5e-7;
  c.start_time = gas_clock(500, 2e-6);
  EXPECT_EQ(agree_settings(d, c).start_time, d.start_time);
  EXPECT_EQ(agree_settings(c, d).start_time, c.start_time);
  d.start_time = c.start_time = 0.0;  // a fresh start on both sides
  EXPECT_EQ(agree_settings(d, c).start_time, 0.0);
  // Within half a DEM step (0.4 Δt_DEM apart) still the same coupling step.
  d.start_time = 1e-3;
  c.start_time = 1e-3 + 0.4 * 2.5e-7;
  EXPECT_NO_THROW(agree_settings(d, c));
  EXPECT_NO_THROW(agree_settings(c, d));
}

TEST(CouplingSettings, StartTimeKnownToOneSideIsLearned) {
  CouplingSettings d = dem(), c = cfd();
  d.start_time = 1e-3;  // c leaves it NaN (a test peer)
  EXPECT_EQ(agree_settings(c, d).start_time, 1e-3);
  EXPECT_EQ(agree_settings(d, c).start_time, 1e-3);
  EXPECT_TRUE(std::isnan(agree_settings(dem(), cfd()).start_time));
}

TEST(CouplingSettings, DifferentStartTimesNameBothTimes) {
  // DEM restart at 1 ms, gas from its 0/ (the case of doc/restart.md's "Not covered").
  for (bool from_dem : {true, false}) {
    const std::string m = start_time_message(1e-3, 0.0, from_dem);
    ASSERT_NE(m, "") << "a resume from 1 ms (DEM) and 0 s (gas) was accepted";
    EXPECT_NE(m.find("start time"), std::string::npos) << m;
    EXPECT_NE(m.find("0.001 s (the DEM side)"), std::string::npos) << m;
    EXPECT_NE(m.find("0 s (the gas (CFD) side)"), std::string::npos) << m;
    // Which side to restart from where: the gas from the DEM's time, or the DEM from the gas's.
    EXPECT_NE(m.find("start the gas side from time 0.001 s"), std::string::npos) << m;
    EXPECT_NE(m.find("restart file written at t = 0 s"), std::string::npos) << m;
  }
  // Another written time of the gas (0.5 ms), and the smallest wrong start: one DEM step off.
  EXPECT_NE(start_time_message(1e-3, 5e-4, true).find("start time 0.0005 s (the gas (CFD) side)"),
            std::string::npos);
  EXPECT_NE(start_time_message(1e-3, 1e-3 + 2.5e-7, false), "");
  EXPECT_NE(start_time_message(1e-3, 1e-3 - 0.6 * 2.5e-7, true), "");  // just past the bound
}

TEST(CouplingSettings, NonFiniteStartTimeIsAnError) {
  CouplingSettings d = dem(), c = cfd();
  d.start_time = 0.0;
  c.start_time = INFINITY;
  EXPECT_THROW(agree_settings(d, c), CouplingError);
}

// The coupling scheme: the CFD side's case holds it, the DEM side learns it; both open is the
// sequential scheme; a DEM side that asks for another one than the gas uses is a mismatch.
TEST(CouplingSettings, CouplingSchemeIsLearnedDefaultsToSequentialAndMustAgree) {
  EXPECT_EQ(agree_settings(dem(), cfd()).coupling_scheme, "sequential");
  CouplingSettings c = cfd();
  c.coupling_scheme = "concurrent";
  EXPECT_EQ(agree_settings(dem(), c).coupling_scheme, "concurrent");
  EXPECT_EQ(agree_settings(c, dem()).coupling_scheme, "concurrent");
  EXPECT_EQ(decode_settings(encode_settings(c)).coupling_scheme, "concurrent");
  CouplingSettings d = dem();
  d.coupling_scheme = "sequential";
  EXPECT_EQ(mismatch_field(d, c), "coupling_scheme");
  d.coupling_scheme = "staggered";
  try {
    agree_settings(d, cfd());
    FAIL() << "unknown scheme accepted";
  } catch (const CouplingError& e) {
    EXPECT_NE(std::string(e.what()).find("'staggered' is not one of: sequential concurrent"),
              std::string::npos);
  }
}
