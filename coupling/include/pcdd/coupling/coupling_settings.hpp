#pragma once
// What the two sides must agree on before the first exchange (the handshake). The CFD side
// holds the model settings (its case dictionary: drag law, porosity source, CFD step); the
// DEM side holds its own step. A field left empty (or 0 for a step) is "not known here" and is
// learned from the peer; a field both sides set must be equal, else HandshakeMismatch names it.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace pcdd::coupling {

// The per-particle fields the DEM side sends each coupling step, in this order.
std::vector<std::string> default_particle_fields();

struct CouplingSettings {
  std::string role;                   // "dem" or "cfd"; the two sides must differ
  std::string units = "SI";           // both codes run in SI
  double dem_time_step = 0.0;         // [s]; 0 = learn from the peer
  double cfd_time_step = 0.0;         // [s]; 0 = learn from the peer
  std::vector<std::string> particle_fields = default_particle_fields();
  std::string drag_law;               // a pcdd::make_drag_law name; "" = learn
  std::string porosity_source;        // "kernel" or "cell"; "" = learn
  // How the two sides take their turns in a coupling interval (coupling_scheme.hpp):
  // "sequential" or "concurrent"; "" = learn (both open: sequential).
  std::string coupling_scheme;
  // [s] simulated time of this side at its first coupling step: DEM step number × Δt_DEM, the
  // gas solver's time. A resumed run whose two sides start from different times would couple
  // states that do not belong together, so both set must agree to within half a DEM step
  // (HandshakeMismatch 'start_time' naming both times). NaN = not known here (a test peer):
  // no check, the peer's value is kept.
  double start_time = std::numeric_limits<double>::quiet_NaN();
};

// The range a time step given in a hello must lie in (or be 0: learn it from the peer). Below a
// picosecond or above 1000 s a coupling step is an input or unit error, not a model: agree_settings
// refuses it on both sides with a CouplingError naming the field, the value and the side.
constexpr double kMinTimeStep = 1e-12;  // [s]
constexpr double kMaxTimeStep = 1e3;    // [s]
// |start_time| beyond this is refused the same way (differences of two start times must not
// overflow).
constexpr double kMaxStartTime = 1e15;  // [s]

std::vector<std::uint8_t> encode_settings(const CouplingSettings& s);
CouplingSettings decode_settings(const std::vector<std::uint8_t>& payload);

// Checks the peer's settings against ours and fills in what we did not know. Throws
// HandshakeMismatch naming the field; CouplingError if a needed field is known to neither side,
// or if either side's time step or start time is unusable (NaN, infinite, negative, outside
// [kMinTimeStep, kMaxTimeStep]; checked before any arithmetic, so nothing traps).
// Start times (both known) must satisfy |t_dem − t_cfd| < 0.5 Δt_DEM: the two sides' clocks
// are sums of different steps (n·k·Δt_DEM vs k accumulated Δt_CFD), equal to round-off at the
// same coupling step, while the nearest wrong start is a whole DEM step away.
CouplingSettings agree_settings(const CouplingSettings& mine, const CouplingSettings& theirs);

// n = Δt_CFD / Δt_DEM, which must be a positive integer (to 1e-9 relative) no larger than
// INT_MAX; otherwise a CouplingError naming both steps (non-finite steps and ratios beyond
// an int are refused before dividing: no floating-point exception, no wrapped int).
int dem_steps_per_coupling(double cfd_time_step, double dem_time_step);

}  // namespace pcdd::coupling
