// Schiller–Naumann single-sphere drag as β; formula and derivation in drag/SchillerNaumann.hpp.
#include <cmath>

#include "pcdd/drag/SchillerNaumann.hpp"
#include "pcdd/drag_law_registration.hpp"
#include "pcdd/constants.hpp"

namespace pcdd::drag {

double SchillerNaumann::sphere_beta(double re, const DragInput& in) {
  if (re < 1000.0) return stokes_beta(in) * (1.0 + 0.15 * std::pow(re, 0.687));
  // C_d = 0.44: β = (π d²/8) C_d ρ |w|, written with Re so that callers at ε Re can use it:
  // ρ |w| d = Re μ  →  β = (π d / 8) 0.44 Re μ.
  return kPi * in.diameter / 8.0 * 0.44 * re * in.gas_viscosity;
}

double SchillerNaumann::beta(const DragInput& in) const {
  validate(in);
  return sphere_beta(particle_reynolds(in), in);
}

}  // namespace pcdd::drag

PCDD_REGISTER_DRAG_LAW(SchillerNaumann)
