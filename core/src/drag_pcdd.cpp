// PCDD drag as β; formula and derivation in drag/PCDD.hpp.
#include <cmath>

#include "pcdd/errors.hpp"
#include "pcdd/drag/PCDD.hpp"
#include "pcdd_beta_lanes.hpp"
#include "pcdd/drag_law_registration.hpp"

namespace pcdd::drag {

double PCDD::beta(const DragInput& in) const {
  validate(in);
  const double eps = in.porosity;
  const double re = particle_reynolds(in);
  // β = 3π μ d [ε^−1.7 + 0.15 Re^0.687 ε^−2.387] = 3π μ d ε^−1.7 [1 + 0.15 (Re/ε)^0.687]
  // (ε^−2.387 = ε^−1.7 ε^−0.687): two pow calls instead of three, the same β to rounding
  // (pow is most of the law's cost per particle and gas step: bench/openfoam, session 8).
  // (Re/ε)^0.687 → 0 at |w| = 0; ε > 0 is validated.
  return stokes_beta(in) * std::pow(eps, -1.7) * (1.0 + 0.15 * std::pow(re / eps, 0.687));
}

std::size_t PCDD::beta_many(const DragInputs& in, double* beta) const {
  std::size_t done = 0;
  const std::size_t bad = detail::pcdd_beta_lanes(in, beta, &done);
  if (bad < in.n) return bad;
  for (std::size_t i = done; i < in.n; ++i) {  // fewer than one vector's lanes
    try {
      beta[i] = this->beta(in.at(i));
    } catch (const InvalidArgument&) {
      return i;
    }
  }
  return in.n;
}

}  // namespace pcdd::drag

PCDD_REGISTER_DRAG_LAW(PCDD)
