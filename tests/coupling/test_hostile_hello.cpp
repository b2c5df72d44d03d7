// Extreme or non-finite numbers in a peer's hello (issue 13): a DEM step of 1e-14, 1e-300, a
// subnormal, NaN, inf or a negative one, a CFD step that is not a whole multiple, a step
// ratio beyond int. Both sides run their handshake in threads with the floating-point traps
// the gas solver runs with (FE_INVALID, FE_DIVBYZERO, FE_OVERFLOW: OpenFOAM's FOAM_SIGFPE),
// and both must end in a CouplingError naming the field and the value: no SIGFPE, no wrapped
// int, no silently agreed nonsense.
#include <gtest/gtest.h>

#include <cfenv>
#include <climits>
#include <cmath>
#include <limits>
#include <sstream>
#include <thread>

#include "pcdd/coupling/coupling_error.hpp"
#include "pcdd/coupling/coupling_settings.hpp"
#include "pcdd/coupling/in_process_transport.hpp"
#include "pcdd/coupling/participant.hpp"
#include "reference_settings.hpp"

using namespace pcdd::coupling;

namespace {

using test_fixtures::cfd_settings;
using test_fixtures::dem_settings;

constexpr int kTraps = FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW;

// The text the library prints for a number (17 significant digits).
std::string show(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// Runs `f` with the gas solver's floating-point traps on in this thread; returns the
// CouplingError text, "" when nothing was thrown, "other: ..." for another exception.
template <class F>
std::string trapped_error(F f) {
  feclearexcept(FE_ALL_EXCEPT);
  feenableexcept(kTraps);
  std::string what;
  try {
    f();
  } catch (const CouplingError& e) {
    what = e.what();
    if (what.empty()) what = "(empty CouplingError)";
  } catch (const std::exception& e) {
    what = std::string("other: ") + e.what();
  }
  fedisableexcept(kTraps);
  return what;
}

struct BothSides {
  std::string dem, cfd;
};

// Both participants handshake in their own thread over the in-process transport.
BothSides handshake_both(const CouplingSettings& d, const CouplingSettings& c) {
  auto [a, b] = make_in_process_pair(5.0);
  Participant dem(d, std::move(a));
  Participant cfd(c, std::move(b));
  BothSides r;
  std::thread t([&] { r.dem = trapped_error([&] { dem.handshake(); }); });
  r.cfd = trapped_error([&] { cfd.handshake(); });
  t.join();
  return r;
}

void expect_names(const std::string& what, const std::string& field, const std::string& value,
                  const char* which) {
  EXPECT_FALSE(what.empty()) << which << " side accepted the hello";
  EXPECT_EQ(what.rfind("other: ", 0), std::string::npos) << which << ": " << what;
  EXPECT_NE(what.find(field), std::string::npos) << which << " side does not name " << field
                                                 << ": " << what;
  EXPECT_NE(what.find(value), std::string::npos) << which << " side does not name " << value
                                                 << ": " << what;
}

}  // namespace

TEST(HostileHello, UnusableDemStepEndsBothSidesNamingTheValue) {
  const double bad[] = {1e-14,
                        1e-300,
                        std::numeric_limits<double>::denorm_min(),
                        std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity(),
                        -2.5e-7,
                        1e300};
  for (const double v : bad) {
    SCOPED_TRACE("dem_time_step " + show(v));
    CouplingSettings d = dem_settings();
    d.dem_time_step = v;
    const BothSides r = handshake_both(d, cfd_settings());
    expect_names(r.dem, "dem_time_step", show(v), "DEM");
    expect_names(r.cfd, "dem_time_step", show(v), "CFD");
  }
}

TEST(HostileHello, UnusableCfdStepEndsBothSidesNamingTheValue) {
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::infinity(), -2e-6, 1e-300};
  for (const double v : bad) {
    SCOPED_TRACE("cfd_time_step " + show(v));
    CouplingSettings c = cfd_settings();
    c.cfd_time_step = v;
    const BothSides r = handshake_both(dem_settings(), c);
    expect_names(r.dem, "cfd_time_step", show(v), "DEM");
    expect_names(r.cfd, "cfd_time_step", show(v), "CFD");
  }
}

TEST(HostileHello, CfdStepNotAWholeMultipleEndsBothSides) {
  CouplingSettings d = dem_settings();
  d.dem_time_step = 3e-7;
  const BothSides r = handshake_both(d, cfd_settings());
  expect_names(r.dem, "not a positive integer", show(3e-7), "DEM");
  expect_names(r.cfd, "not a positive integer", show(3e-7), "CFD");
  EXPECT_NE(r.cfd.find(show(2e-6)), std::string::npos) << r.cfd;
}

TEST(HostileHello, StepRatioBeyondIntEndsBothSidesNotAWrappedInt) {
  // 1 s / 1e-10 s = 1e10 DEM steps per coupling step: an exact integer, but not an int.
  CouplingSettings d = dem_settings();
  d.dem_time_step = 1e-10;
  CouplingSettings c = cfd_settings();
  c.cfd_time_step = 1.0;
  const BothSides r = handshake_both(d, c);
  const std::string int_max = std::to_string(INT_MAX);
  expect_names(r.dem, int_max, show(1e-10), "DEM");
  expect_names(r.cfd, int_max, show(1e-10), "CFD");
}

TEST(HostileHello, NonFiniteOrHugeStartTimeEndsBothSides) {
  const double inf = std::numeric_limits<double>::infinity();
  for (const double v : {inf, -inf, 1e308, -1e308}) {
    SCOPED_TRACE("start_time " + show(v));
    CouplingSettings d = dem_settings();
    d.start_time = v;
    CouplingSettings c = cfd_settings();
    c.start_time = 0.0;  // a difference with +-1e308 is fine, but two of them would overflow
    const BothSides r = handshake_both(d, c);
    expect_names(r.dem, "start_time", show(v), "DEM");
    expect_names(r.cfd, "start_time", show(v), "CFD");
  }
}

// The step ratio itself, called directly (Participant::dem_steps_per_coupling, the DEM fix):
// quotients that overflow or do not fit an int are refused before dividing.
TEST(HostileHello, StepRatioRefusesOverflowAndIntWrapUnderTraps) {
  struct Case {
    double cfd, dem;
  };
  const Case bad[] = {{2e-6, 1e-300},
                      {2e-6, std::numeric_limits<double>::denorm_min()},
                      {1e300, 1e-300},
                      {2e-6, std::numeric_limits<double>::quiet_NaN()},
                      {std::numeric_limits<double>::infinity(), 2.5e-7},
                      {1.0, 1e-10},
                      {1e-300, 1e300}};
  for (const Case& k : bad) {
    SCOPED_TRACE(show(k.cfd) + " / " + show(k.dem));
    const std::string what = trapped_error([&] { dem_steps_per_coupling(k.cfd, k.dem); });
    expect_names(what, "dem_time_step", show(k.dem), "ratio");
  }
  // Good ratios still work with the traps on.
  int n = 0;
  EXPECT_EQ(trapped_error([&] { n = dem_steps_per_coupling(2e-6, 2.5e-7); }), "");
  EXPECT_EQ(n, 8);
  EXPECT_EQ(trapped_error([&] { n = dem_steps_per_coupling(1e-3, 1e-12); }), "");
  EXPECT_EQ(n, 1000000000);
}

TEST(HostileHello, ReferenceHandshakeStillAgreesUnderTraps) {
  const BothSides r = handshake_both(dem_settings(), cfd_settings());
  EXPECT_EQ(r.dem, "");
  EXPECT_EQ(r.cfd, "");
}
