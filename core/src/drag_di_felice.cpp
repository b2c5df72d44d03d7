// Di Felice drag as β; formula and derivation in drag/DiFelice.hpp.
#include "pcdd/constants.hpp"
#include <cmath>

#include "pcdd/drag/DiFelice.hpp"
#include "pcdd/drag_law_registration.hpp"

namespace pcdd::drag {

double DiFelice::chi(double re_superficial) {
  // log10(Re) → −∞ as Re → 0, the exponential vanishes: χ(0) = 3.7 exactly.
  if (!(re_superficial > 0.0)) return 3.7;
  const double t = 1.5 - std::log10(re_superficial);
  return 3.7 - 0.65 * std::exp(-0.5 * t * t);
}

double DiFelice::beta(const DragInput& in) const {
  validate(in);
  const double eps = in.porosity;
  const double w = in.slip;
  const double nu_s = in.gas_viscosity / (eps * in.gas_density * in.diameter);
  const double re_s = w / nu_s;
  // (0.63 + 4.8/√Re_s)² |w| = 0.3969 |w| + 6.048 √(|w| ν_s) + 23.04 ν_s
  const double cd_w = 0.3969 * w + 6.048 * std::sqrt(w * nu_s) + 23.04 * nu_s;
  return pcdd::kPi * in.diameter * in.diameter / 8.0 * in.gas_density * std::pow(eps, 2.0 - chi(re_s)) *
         cd_w;
}

}  // namespace pcdd::drag

PCDD_REGISTER_DRAG_LAW(DiFelice)
