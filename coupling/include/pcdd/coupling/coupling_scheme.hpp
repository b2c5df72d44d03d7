#pragma once
// How the DEM and the gas share a coupling interval k (t_k -> t_k+1). Both sides must use the
// same one; the CFD side's case holds it and the DEM side learns it at the handshake
// (CouplingSettings::coupling_scheme, mismatch 'coupling_scheme').
//
//   sequential  the gas solves step k on the particle state at t_k, then the DEM integrates
//               interval k on that solution (β_i, u_i^k+1, ∇p^k+1 at the particles): the two
//               programs take turns, one waits while the other works.
//   concurrent  on the particle state at t_k the gas sends at once β_i, u_i^k and ∇p^k (its
//               fields at t_k, interpolated at the particles' positions of the last step), then
//               solves step k while the DEM integrates interval k on them: both work at the
//               same time, the DEM one interval behind the gas (a staggered partitioned scheme,
//               first order in Δt_CFD like the sequential one).
//
// The messages are the same, in the same order (particles, fluid, momentum per interval); only
// the moment the gas sends its fluid message and what it holds differ. So the DEM side needs
// nothing but the agreement, and the momentum bookkeeping (the gas returns the deficit between
// its implicit drag and the particles' impulse of step k in step k+1) is the same for both.
#include <string>

namespace pcdd::coupling {

enum class CouplingScheme { sequential, concurrent };

// "sequential" or "concurrent".
const char* to_string(CouplingScheme s);
// The scheme of a name; CouplingError naming the valid names otherwise.
CouplingScheme parse_coupling_scheme(const std::string& name);

}  // namespace pcdd::coupling
