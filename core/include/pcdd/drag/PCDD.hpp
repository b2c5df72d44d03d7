#pragma once
// PCDD — particle-circumstance-dependent drag (doc/design.md §1.2), fed with the particle's own
// kernel porosity ε_i (or, for comparison, the cell porosity).
//
//     F = (π d²/8) C_d ρ_g |w| w ε²
//     C_d = 24 μ ε^−3.7 / (ρ_g |w| d) + 3.6 μ^0.313 ε^−4.387 / (ρ_g |w| d)^0.313
// i.e. C_d = 24/Re ε^−3.7 + 3.6 Re^−0.313 ε^−4.387 with the interstitial Re = ρ_g |w| d / μ.
// Per-particle β (form (d) of drag_law.hpp), the 1/|w| of C_d cancelled analytically:
//     β = (π d²/8) ρ_g |w| ε² C_d
//       = 3π μ d ε^−1.7  +  0.45 π μ^0.313 ρ_g^0.687 d^1.687 |w|^0.687 ε^−2.387
//       = 3π μ d [ ε^−1.7 + 0.15 Re^0.687 ε^−2.387 ].
// No Re cap: the law is used as published (Re < 1000 in any fine-powder riser).
// At ε = 1 it is Schiller–Naumann (Re < 1000). Stokes limit: β(|w| = 0) = 3π μ d ε^−1.7.
#include "pcdd/drag_law.hpp"

namespace pcdd::drag {

class PCDD final : public DragLaw {
 public:
  explicit PCDD(const DragCoefficients& given = {})
      : DragLaw("PCDD", declared_coefficients(), given) {}
  double beta(const DragInput& in) const override;
  // On Google Highway's widest vectors (core/src/pcdd_beta_lanes.cpp): the two powers as
  // exp(y ln x) of Highway's Exp and Log (1 ulp each), so β agrees with beta() to a few ulps.
  std::size_t beta_many(const DragInputs& in, double* beta) const override;
};

}  // namespace pcdd::drag
