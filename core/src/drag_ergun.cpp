// Ergun drag as β; formula and derivation in drag/Ergun.hpp.
#include "pcdd/constants.hpp"
#include <cmath>
#include <limits>

#include "pcdd/drag/Ergun.hpp"
#include "pcdd/drag_law_registration.hpp"

namespace pcdd::drag {

const std::vector<DragCoefficient>& Ergun::declared_coefficients() {
  constexpr double inf = std::numeric_limits<double>::infinity();
  static const std::vector<DragCoefficient> declared = {
      {"viscousConstant", 150.0, 0.0, inf, "A of K = A phi^2 mu/(eps d^2) + B phi rho |w|/d"},
      {"inertialConstant", 1.75, 0.0, inf, "B of K = A phi^2 mu/(eps d^2) + B phi rho |w|/d"},
  };
  return declared;
}

Ergun::Ergun(const DragCoefficients& given)
    : DragLaw("Ergun", declared_coefficients(), given),
      viscous_(coefficients().at("viscousConstant")),
      inertial_(coefficients().at("inertialConstant")) {}

double Ergun::beta(const DragInput& in) const {
  validate(in);
  const double eps = in.porosity;
  const double phi = 1.0 - eps;
  const double d = in.diameter;
  // A/6 is exactly 25 for A = 150: the published law's β to the last bit.
  return viscous_ / 6.0 * pcdd::kPi * in.gas_viscosity * d * phi / eps +
         inertial_ * pcdd::kPi / 6.0 * in.gas_density * d * d * in.slip;
}

}  // namespace pcdd::drag

PCDD_REGISTER_DRAG_LAW(Ergun)
