// Beetstra drag (Beetstra, van der Hoef & Kuipers 2007) as β; formula in drag/Beetstra.hpp.
#include <cmath>

#include "pcdd/drag/Beetstra.hpp"
#include "pcdd/drag_law_registration.hpp"

namespace pcdd::drag {

double Beetstra::normalised_drag(double phi, double re) {
  const double eps = 1.0 - phi;
  const double eps2 = eps * eps;
  const double stokes = 10.0 * phi / eps2 + eps2 * (1.0 + 1.5 * std::sqrt(phi));
  // Inertial term multiplied through by Re^a, a = (1+4φ)/2, so Re = 0 needs no special case.
  const double a = 0.5 * (1.0 + 4.0 * phi);
  const double re_a = std::pow(re, a);
  const double inertial = 0.413 / (24.0 * eps2) *
                          (re * (1.0 / eps + 3.0 * eps * phi) + 8.4 * std::pow(re, 0.657)) * re_a /
                          (re_a + std::pow(10.0, 3.0 * phi));
  return stokes + inertial;
}

double Beetstra::beta(const DragInput& in) const {
  validate(in);
  const double eps = in.porosity;
  const double re_s = eps * particle_reynolds(in);
  return stokes_beta(in) * eps * normalised_drag(1.0 - eps, re_s);
}

}  // namespace pcdd::drag

PCDD_REGISTER_DRAG_LAW(Beetstra)
