// Koch–Hill drag (Hill, Koch & Ladd 2001; Benyahia et al. 2006 / MFiX) as β; formulas in
// drag/KochHill.hpp.
#include <cmath>

#include "pcdd/drag/KochHill.hpp"
#include "pcdd/drag_law_registration.hpp"

namespace pcdd::drag {

double KochHill::normalised_force(double phi, double re) {
  const double eps = 1.0 - phi;
  const double eps3 = eps * eps * eps;
  // w → 0 and φ ln φ → 0 as φ → 0; evaluate the limits explicitly there.
  const double w = phi > 0.0 ? std::exp(-10.0 * (0.4 - phi) / phi) : 0.0;
  const double phi_ln_phi = phi > 0.0 ? phi * std::log(phi) : 0.0;
  const double dense = phi > 0.0 ? 10.0 * phi / eps3 : 0.0;  // Carman–Kozeny, total force
  const double root = std::sqrt(0.5 * phi);

  double f0 = 0.0, f1 = 0.0;  // only used for φ > 0.01
  if (phi > 0.01 && phi < 0.4)
    f0 = (1.0 - w) * (1.0 + 3.0 * root + 135.0 / 64.0 * phi_ln_phi + 17.14 * phi) /
             (1.0 + 0.681 * phi - 8.48 * phi * phi + 8.16 * phi * phi * phi) +
         w * dense;
  else if (phi >= 0.4)
    f0 = dense;
  if (phi > 0.01 && phi <= 0.1)
    f1 = std::sqrt(2.0 / phi) / 40.0;
  else if (phi > 0.1)
    f1 = 0.11 + 5.1e-4 * std::exp(11.6 * phi);

  const double f2 = phi < 0.4 ? (1.0 - w) *
                                        (1.0 + 3.0 * root + 135.0 / 64.0 * phi_ln_phi + 17.89 * phi) /
                                        (1.0 + 0.681 * phi - 11.03 * phi * phi + 15.41 * phi * phi * phi) +
                                    w * dense
                              : dense;
  const double f3 = phi < 0.0953 ? 0.9351 * phi + 0.03667
                                 : 0.0673 + 0.212 * phi + 0.0232 / (eps3 * eps * eps);

  if (phi <= 0.01) {
    const double re_1 = (f2 - 1.0) / (3.0 / 8.0 - f3);
    return re <= re_1 ? 1.0 + 3.0 / 8.0 * re : f2 + f3 * re;
  }
  const double re_2 = (f3 + std::sqrt(f3 * f3 - 4.0 * f1 * (f0 - f2))) / (2.0 * f1);
  return re <= re_2 ? f0 + f1 * re * re : f2 + f3 * re;
}

double KochHill::beta(const DragInput& in) const {
  validate(in);
  const double eps = in.porosity;
  const double re = 0.5 * eps * particle_reynolds(in);
  return stokes_beta(in) * eps * eps * normalised_force(1.0 - eps, re);
}

}  // namespace pcdd::drag

PCDD_REGISTER_DRAG_LAW(KochHill)
