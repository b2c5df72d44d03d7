#pragma once
// Koch–Hill drag: the lattice-Boltzmann fits of R.J. Hill, D.L. Koch, A.J.C. Ladd, J. Fluid
// Mech. 448 (2001) 213 and 243, extended to all Re and φ by S. Benyahia, M. Syamlal,
// T.J. O'Brien, Powder Technol. 162 (2006) 166 — as implemented in MFiX (DRAG_TYPE KOCH_HILL).
// φ = 1 − ε, Re = ε ρ_g |w| d / (2 μ_g)  (superficial and based on the RADIUS),
// w = exp(−10 (0.4 − φ)/φ):
//   F0 = (1−w) [1 + 3√(φ/2) + (135/64) φ ln φ + 17.14 φ] / [1 + 0.681 φ − 8.48 φ² + 8.16 φ³]
//        + w · 10 φ/ε³                                                0.01 < φ < 0.4
//      = 10 φ/ε³                                                      φ >= 0.4
//   F1 = √(2/φ) / 40                                                  0.01 < φ <= 0.1
//      = 0.11 + 5.1e−4 exp(11.6 φ)                                    φ > 0.1
//   F2 = (1−w) [1 + 3√(φ/2) + (135/64) φ ln φ + 17.89 φ] / [1 + 0.681 φ − 11.03 φ² + 15.41 φ³]
//        + w · 10 φ/ε³                                                φ < 0.4
//      = 10 φ/ε³                                                      φ >= 0.4
//   F3 = 0.9351 φ + 0.03667                                           φ < 0.0953
//      = 0.0673 + 0.212 φ + 0.0232/ε⁵                                 φ >= 0.0953
//   Re_1 = (F2 − 1)/(3/8 − F3),  Re_2 = [F3 + √(F3² − 4 F1 (F0 − F2))] / (2 F1)
//   F = 1 + (3/8) Re       φ <= 0.01 and Re <= Re_1
//     = F0 + F1 Re²        φ >  0.01 and Re <= Re_2
//     = F2 + F3 Re         otherwise
// F is the normalised TOTAL force F_tot/(3π μ d U) (form (b) of drag_law.hpp; HKL's
// Carman–Kozeny limit 10 φ/ε³ shows it), MFiX: K = 18 μ ε² φ F / d². Per particle:
//     β = 3π μ d ε² F.
// φ ln φ is taken as 0 at φ = 0 (ε = 1), where w = 0, F2 = 1, Re_1 = 0: a single sphere
// gets F = 1 at Re = 0 and F = 1 + 0.03667 Re beyond.
// Stokes limit: β(|w| = 0) = 3π μ d ε² F0(φ) (φ > 0.01), 3π μ d ε² (φ <= 0.01).
#include "pcdd/drag_law.hpp"

namespace pcdd::drag {

class KochHill final : public DragLaw {
 public:
  explicit KochHill(const DragCoefficients& given = {})
      : DragLaw("KochHill", declared_coefficients(), given) {}
  double beta(const DragInput& in) const override;
  // The dimensionless F(φ, Re) above (Re = ε ρ |w| d / (2 μ)); φ in [0, 1).
  static double normalised_force(double phi, double re_half_superficial);
};

}  // namespace pcdd::drag
