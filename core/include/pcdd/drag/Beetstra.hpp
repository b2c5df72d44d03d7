#pragma once
// Beetstra drag (R. Beetstra, M.A. van der Hoef, J.A.M. Kuipers, AIChE J. 53 (2007) 489),
// monodisperse form (as in OpenFOAM's Beetstra dragModel). φ = 1 − ε,
// Re = ε ρ_g |w| d / μ_g (superficial, diameter based):
//     F = 10 φ/ε² + ε² (1 + 1.5 √φ)
//       + 0.413 Re / (24 ε²) · [1/ε + 3 ε φ + 8.4 Re^−0.343] / [1 + 10^(3φ) Re^−(1+4φ)/2]
// F is the normalised DRAG F_d/(3π μ d U), pressure-gradient share removed (form (c) of
// drag_law.hpp; its Carman–Kozeny term 10 φ/ε² shows it). Per particle:
//     β = 3π μ d ε F.
// The inertial term is evaluated as
//     0.413/(24 ε²) · [Re (1/ε + 3εφ) + 8.4 Re^0.657] · Re^a / (Re^a + 10^(3φ)),  a = (1+4φ)/2,
// which is the same expression multiplied through by Re^a, finite (→ 0) at Re = 0.
// Stokes limit: β(|w| = 0) = 3π μ d ε [10 φ/ε² + ε² (1 + 1.5 √φ)]  (= 3π μ d at ε = 1).
#include "pcdd/drag_law.hpp"

namespace pcdd::drag {

class Beetstra final : public DragLaw {
 public:
  explicit Beetstra(const DragCoefficients& given = {})
      : DragLaw("Beetstra", declared_coefficients(), given) {}
  double beta(const DragInput& in) const override;
  // The dimensionless F(φ, Re) above (Re superficial); φ in [0, 1).
  static double normalised_drag(double phi, double re_superficial);
};

}  // namespace pcdd::drag
