#pragma once
// Di Felice drag (R. Di Felice, Int. J. Multiphase Flow 20 (1994) 153), in the per-particle
// form used in CFD-DEM with the pressure-gradient force applied separately (e.g. Zhou,
// Kuang, Chu, Yu, J. Fluid Mech. 661 (2010) 482, model A; CFDEMcoupling DiFeliceDrag):
//     F = (π d²/8) C_d ρ_g ε² |w| w · ε^−χ
//     C_d = (0.63 + 4.8 / √Re_s)²                         (Dalla Valle)
//     χ   = 3.7 − 0.65 exp(−(1.5 − log10 Re_s)² / 2)
//     Re_s = ε ρ_g |w| d / μ_g   (superficial; w interstitial)
// Per-particle β (form (d)), expanding C_d so that no negative power of |w| remains:
//     β = (π d²/8) ρ_g ε^(2−χ) [ 0.3969 |w| + 6.048 √(|w| ν_s) + 23.04 ν_s ],
//     ν_s = μ_g / (ε ρ_g d)        (so that Re_s = |w| / ν_s)
// Stokes limit (Re_s → 0: χ → 3.7): β(|w| = 0) = 2.88 π μ d ε^−2.7 (2.88 = 23.04/8, the
// Dalla Valle constant, not exactly Stokes' 3).
#include "pcdd/drag_law.hpp"

namespace pcdd::drag {

class DiFelice final : public DragLaw {
 public:
  explicit DiFelice(const DragCoefficients& given = {})
      : DragLaw("DiFelice", declared_coefficients(), given) {}
  double beta(const DragInput& in) const override;
  // The exponent χ(Re_s); χ(0) = 3.7.
  static double chi(double re_superficial);
};

}  // namespace pcdd::drag
