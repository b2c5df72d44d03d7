#pragma once
// Ergun drag for dense beds (S. Ergun, Chem. Eng. Prog. 48 (1952) 89), as exchange
// coefficient in Gidaspow's book (1994) and MFiX's GIDASPOW (ε <= 0.8 branch):
//     K = A φ² μ_g / (ε d²) + B φ ρ_g |w| / d            (w interstitial)
// with Ergun's constants A = 150, B = 1.75. Per-particle β (form (a): β = K V_p/φ,
// V_p = π d³/6):
//     β = (A/6) π μ d φ / ε  +  (B π / 6) ρ_g d² |w|      (A/6 = 25 with Ergun's A)
// Consistency: with −∇p = n β |w| / ε (model-A balance of a fixed bed, n = φ/V_p,
// U = ε |w|) this is exactly Ergun's pressure drop A μ φ² U/(ε³ d²) + B ρ φ U²/(ε³ d)
// (see correlations.hpp, ergun_pressure_gradient).
// Coefficients: viscousConstant A (150), inertialConstant B (1.75), both > 0; e.g. Macdonald,
// El-Sayed, Mow & Dullien (Ind. Eng. Chem. Fundam. 18 (1979) 199) fit 180 and 1.8 for smooth
// particles.
// Stokes limit: β(|w| = 0) = (A/6) π μ d φ / ε (→ 0 at ε = 1: Ergun is a packed-bed law).
#include "pcdd/drag_law.hpp"

namespace pcdd::drag {

class Ergun final : public DragLaw {
 public:
  explicit Ergun(const DragCoefficients& given = {});
  double beta(const DragInput& in) const override;
  static const std::vector<DragCoefficient>& declared_coefficients();

 private:
  double viscous_, inertial_;  // A, B
};

}  // namespace pcdd::drag
