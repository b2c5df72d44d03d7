#include "pcdd/coupling/coupling_settings.hpp"

#include <cfloat>
#include <climits>
#include <cmath>
#include <sstream>

#include "pcdd/coupling/coupling_error.hpp"
#include "pcdd/coupling/coupling_scheme.hpp"
#include "pcdd/coupling/wire.hpp"

namespace pcdd::coupling {
namespace {

std::string show(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

std::string join(const std::vector<std::string>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? " " : "") + v[i];
  return s + "]";
}

std::string agree_text(const char* field, const std::string& a, const std::string& b) {
  if (a.empty()) return b;
  if (b.empty() || a == b) return a;
  throw HandshakeMismatch(field, "'" + a + "'", "'" + b + "'");
}

double agree_step(const char* field, double a, double b) {
  if (a == 0.0) return b;
  if (b == 0.0) return a;
  // Both sides read the step from text; allow round-off of a decimal conversion, not more.
  if (std::abs(a - b) > 1e-12 * std::max(std::abs(a), std::abs(b)))
    throw HandshakeMismatch(field, show(a) + " s", show(b) + " s");
  return a;
}

// The side's name in a message, from its role.
std::string side(const std::string& role) {
  return role == "dem" ? "the DEM side" : role == "cfd" ? "the gas (CFD) side" : "'" + role + "'";
}

// A time for a person to read: 12 significant digits resolve half a DEM step (~1e-7 s) up to
// t ~ 1e4 s, and hide the round-off of the gas side's accumulated clock (1e-17 s at 1 ms).
std::string show_time(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

// One side's time step as its hello gave it: 0 (learn from the peer), or a finite number in
// [kMinTimeStep, kMaxTimeStep]. Anything else is an input or unit error of that side, named
// here before any arithmetic touches it: classification (isfinite) and == only, so a NaN or
// an infinity raises no floating-point exception (the gas solver runs with FE_INVALID,
// FE_DIVBYZERO and FE_OVERFLOW trapped).
void check_step(const char* field, double v, const CouplingSettings& owner, bool mine) {
  if (std::isfinite(v) && v == 0.0) return;
  if (std::isfinite(v) && v >= kMinTimeStep && v <= kMaxTimeStep) return;
  throw CouplingError("coupling settings: " + std::string(field) + " " + show(v) + " s of " +
                      side(owner.role) + (mine ? " (this side)" : " (the peer)") +
                      " is not a usable time step: it must be a finite number in [" +
                      show(kMinTimeStep) + ", " + show(kMaxTimeStep) +
                      "] s (0 = learn it from the peer)");
}

// A start time must be NaN (not known) or finite and small enough that differences of two
// cannot overflow.
void check_start_time(const CouplingSettings& owner, bool mine) {
  const double t = owner.start_time;
  if (std::isnan(t) || (std::isfinite(t) && std::abs(t) <= kMaxStartTime)) return;
  throw CouplingError("coupling settings: start_time " + show(t) + " s of " + side(owner.role) +
                      (mine ? " (this side)" : " (the peer)") +
                      " is not a usable time: it must be finite, |t| <= " + show(kMaxStartTime) +
                      " s");
}

// Both start times known: they must be the same coupling-step boundary. The message names both
// times and says how to resume both from one of them (doc/restart.md).
double agree_start_time(const CouplingSettings& mine, const CouplingSettings& theirs,
                        double dem_time_step) {
  const double a = mine.start_time, b = theirs.start_time;
  if (std::isnan(a)) return b;
  if (std::isnan(b)) return a;
  if (!std::isfinite(a) || !std::isfinite(b))
    throw CouplingError("coupling settings: the start time must be finite (this side " + show(a) +
                        " s, the peer " + show(b) + " s)");
  if (std::abs(a - b) < 0.5 * dem_time_step) return a;
  const bool dem_mine = mine.role == "dem";
  const double t_dem = dem_mine ? a : b, t_cfd = dem_mine ? b : a;
  const std::string why =
      "; the two sides start from different times (they differ by " + show_time(std::abs(a - b)) +
      " s, half a DEM step is " + show_time(0.5 * dem_time_step) +
      " s), which would couple states that do not belong together. Resume both from the same "
      "coupling step: start the gas side from time " + show_time(t_dem) +
      " s (the DEM side's: startFrom startTime; startTime " + show_time(t_dem) +
      "; in controlDict, a time written by the run that wrote the DEM restart file), or start "
      "the DEM side from a restart file written at t = " + show_time(t_cfd) +
      " s (the DEM time is step number x DEM step; reset_timestep sets the step of a DEM run "
      "that does not start at step 0)";
  throw HandshakeMismatch("start_time",
                          "start time " + show_time(a) + " s (" + side(mine.role) + ")",
                          "start time " + show_time(b) + " s (" + side(theirs.role) + ")" + why);
}

}  // namespace

std::vector<std::string> default_particle_fields() {
  return {"id", "position", "velocity", "diameter", "porosity"};
}

std::vector<std::uint8_t> encode_settings(const CouplingSettings& s) {
  WireWriter w;
  w.str(s.role);
  w.str(s.units);
  w.f64(s.dem_time_step);
  w.f64(s.cfd_time_step);
  w.u64(s.particle_fields.size());
  for (const auto& f : s.particle_fields) w.str(f);
  w.str(s.drag_law);
  w.str(s.porosity_source);
  w.f64(s.start_time);  // protocol version 2
  w.str(s.coupling_scheme);  // protocol version 3
  return w.take();
}

CouplingSettings decode_settings(const std::vector<std::uint8_t>& payload) {
  WireReader r(payload.data(), payload.size(), "hello message");
  CouplingSettings s;
  s.role = r.str();
  s.units = r.str();
  s.dem_time_step = r.f64();
  s.cfd_time_step = r.f64();
  const std::uint64_t n = r.u64();
  if (n > payload.size()) throw ProtocolError("hello message: bad particle field count");
  s.particle_fields.clear();
  for (std::uint64_t i = 0; i < n; ++i) s.particle_fields.push_back(r.str());
  s.drag_law = r.str();
  s.porosity_source = r.str();
  s.start_time = r.f64();
  s.coupling_scheme = r.str();
  r.expect_end();
  return s;
}

CouplingSettings agree_settings(const CouplingSettings& mine, const CouplingSettings& theirs) {
  if (mine.role != "dem" && mine.role != "cfd")
    throw CouplingError("coupling settings: role must be 'dem' or 'cfd', got '" + mine.role + "'");
  if (mine.role == theirs.role)
    throw HandshakeMismatch("role", "'" + mine.role + "'",
                            "'" + theirs.role + "' (both sides claim the same role)");
  // Numbers first, before any arithmetic on them (a NaN, an infinity or a subnormal step from
  // a broken peer must end in this message on both sides, not in a trap or a wrapped int).
  check_step("dem_time_step", mine.dem_time_step, mine, true);
  check_step("cfd_time_step", mine.cfd_time_step, mine, true);
  check_step("dem_time_step", theirs.dem_time_step, theirs, false);
  check_step("cfd_time_step", theirs.cfd_time_step, theirs, false);
  check_start_time(mine, true);
  check_start_time(theirs, false);
  CouplingSettings a = mine;
  if (mine.units != theirs.units)
    throw HandshakeMismatch("units", "'" + mine.units + "'", "'" + theirs.units + "'");
  if (mine.particle_fields != theirs.particle_fields)
    throw HandshakeMismatch("particle_fields", join(mine.particle_fields),
                            join(theirs.particle_fields));
  a.dem_time_step = agree_step("dem_time_step", mine.dem_time_step, theirs.dem_time_step);
  a.cfd_time_step = agree_step("cfd_time_step", mine.cfd_time_step, theirs.cfd_time_step);
  a.drag_law = agree_text("drag_law", mine.drag_law, theirs.drag_law);
  a.porosity_source = agree_text("porosity_source", mine.porosity_source, theirs.porosity_source);
  a.coupling_scheme = agree_text("coupling_scheme", mine.coupling_scheme, theirs.coupling_scheme);
  if (a.coupling_scheme.empty()) a.coupling_scheme = to_string(CouplingScheme::sequential);
  parse_coupling_scheme(a.coupling_scheme);  // throws CouplingError naming the valid ones
  if (a.dem_time_step <= 0.0) throw CouplingError("coupling settings: dem_time_step set by neither side");
  if (a.cfd_time_step <= 0.0) throw CouplingError("coupling settings: cfd_time_step set by neither side");
  if (a.drag_law.empty()) throw CouplingError("coupling settings: drag_law set by neither side");
  if (a.porosity_source != "kernel" && a.porosity_source != "cell")
    throw CouplingError("coupling settings: porosity_source must be 'kernel' or 'cell', got '" +
                        a.porosity_source + "'");
  dem_steps_per_coupling(a.cfd_time_step, a.dem_time_step);  // throws if not an integer ratio
  // Last: the tolerance needs the agreed DEM step, and a wrong step is the clearer message.
  a.start_time = agree_start_time(mine, theirs, a.dem_time_step);
  return a;
}

int dem_steps_per_coupling(double cfd_time_step, double dem_time_step) {
  // isfinite before any ordered comparison: a NaN compared with < or > raises FE_INVALID.
  if (!std::isfinite(cfd_time_step) || !std::isfinite(dem_time_step) ||
      !(cfd_time_step > 0.0) || !(dem_time_step > 0.0))
    throw CouplingError("coupling time steps must be finite and > 0 (cfd_time_step " +
                        show(cfd_time_step) + " s, dem_time_step " + show(dem_time_step) + " s)");
  // The ratio's binary exponent before dividing: Δt_CFD/Δt_DEM lies in (2^(d-1), 2^(d+1)) for
  // d = ilogb(Δt_CFD) - ilogb(Δt_DEM), so a quotient that would overflow (FE_OVERFLOW) or not
  // fit an int is refused without being computed.
  const int d = std::ilogb(cfd_time_step) - std::ilogb(dem_time_step);
  const std::string ratio_text = "cfd_time_step / dem_time_step = " + show(cfd_time_step) +
                                 " / " + show(dem_time_step);
  if (d > 31)
    throw CouplingError(ratio_text + " is beyond " + std::to_string(INT_MAX) +
                        " DEM steps per coupling step (the largest int): a DEM step of " +
                        show(dem_time_step) + " s is far too small for a CFD step of " +
                        show(cfd_time_step) + " s");
  if (d < -2)
    throw CouplingError(ratio_text + " < 1 is not a positive integer: the DEM step must not "
                        "be longer than the CFD step");
  const double ratio = cfd_time_step / dem_time_step;
  const double n = std::round(ratio);
  if (n < 1.0 || std::abs(ratio - n) > 1e-9 * n)
    throw CouplingError(ratio_text + " = " + show(ratio) +
                        " is not a positive integer: the DEM must take a whole number of "
                        "steps per coupling step");
  if (n > static_cast<double>(INT_MAX))
    throw CouplingError(ratio_text + " = " + show(ratio) + " is beyond " +
                        std::to_string(INT_MAX) +
                        " DEM steps per coupling step (the largest int)");
  return static_cast<int>(n);
}

}  // namespace pcdd::coupling
