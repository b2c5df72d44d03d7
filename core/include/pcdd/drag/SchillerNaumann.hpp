#pragma once
// Schiller–Naumann drag on a single sphere, no voidage function (porosity is validated but
// otherwise ignored).
//
// Source: L. Schiller, A. Naumann, Z. Ver. Dtsch. Ing. 77 (1933) 318; the form used in CFD
// (e.g. Gidaspow, "Multiphase Flow and Fluidization", 1994, for the Wen–Yu C_d):
//     C_d = 24/Re (1 + 0.15 Re^0.687)   for Re < 1000,     C_d = 0.44   for Re >= 1000,
//     F = (π d²/8) C_d ρ_g |w| w,        Re = ρ_g |w| d / μ_g (interstitial = the sphere's slip).
// Per-particle β (form (d) of drag_law.hpp), 1/Re cancelled analytically:
//     β = 3π μ d (1 + 0.15 Re^0.687)            Re < 1000
//     β = (π d²/8) 0.44 ρ_g |w|                 Re >= 1000
// Stokes limit: β(|w| = 0) = 3π μ d.
#include "pcdd/drag_law.hpp"

namespace pcdd::drag {

class SchillerNaumann final : public DragLaw {
 public:
  explicit SchillerNaumann(const DragCoefficients& given = {})
      : DragLaw("SchillerNaumann", declared_coefficients(), given) {}
  double beta(const DragInput& in) const override;

  // The single-sphere β at Reynolds number `re` (used by Wen–Yu at ε Re). No validation.
  static double sphere_beta(double re, const DragInput& in);
};

}  // namespace pcdd::drag
