#pragma once
// Wen–Yu drag, in the form of Gidaspow's book (D. Gidaspow, "Multiphase Flow and
// Fluidization", Academic Press 1994; C.Y. Wen, Y.H. Yu, Chem. Eng. Prog. Symp. Ser. 62 (1966)
// 100), identical to MFiX's WEN_YU:
//     K = (3/4) C_d ε φ ρ_g |w| / d · ε^−2.65
//     C_d = 24/Re_s (1 + 0.15 Re_s^0.687)  (Re_s < 1000),  0.44 (Re_s >= 1000)
//     Re_s = ε ρ_g |w| d / μ_g  (superficial; w interstitial)
// Per-particle β (form (a): β = K V_p/φ, V_p = π d³/6):
//     β = (π d²/8) C_d ρ_g |w| ε^−1.65
//       = 3π μ d ε^−2.65 (1 + 0.15 Re_s^0.687)   Re_s < 1000
//       = (π d²/8) 0.44 ρ_g |w| ε^−1.65           Re_s >= 1000
// i.e. the single-sphere Schiller–Naumann β at Re_s times ε^−1.65.
// Stokes limit: β(|w| = 0) = 3π μ d ε^−2.65.
#include "pcdd/drag_law.hpp"

namespace pcdd::drag {

class WenYu final : public DragLaw {
 public:
  explicit WenYu(const DragCoefficients& given = {})
      : DragLaw("WenYu", declared_coefficients(), given) {}
  double beta(const DragInput& in) const override;
};

}  // namespace pcdd::drag
