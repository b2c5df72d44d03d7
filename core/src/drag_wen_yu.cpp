// Wen–Yu drag as β; formula and derivation in drag/WenYu.hpp.
#include <cmath>

#include "pcdd/drag/SchillerNaumann.hpp"
#include "pcdd/drag/WenYu.hpp"
#include "pcdd/drag_law_registration.hpp"

namespace pcdd::drag {

double WenYu::beta(const DragInput& in) const {
  validate(in);
  const double eps = in.porosity;
  const double re_s = eps * particle_reynolds(in);
  // Single-sphere β at the superficial Re_s, i.e. (π d²/8) C_d(Re_s) ρ U with U = ε |w|;
  // times ε^−2.65 gives (π d²/8) C_d ρ |w| ε^−1.65.
  return SchillerNaumann::sphere_beta(re_s, in) * std::pow(eps, -2.65);
}

}  // namespace pcdd::drag

PCDD_REGISTER_DRAG_LAW(WenYu)
