#pragma once
// Gidaspow drag (D. Gidaspow, "Multiphase Flow and Fluidization", Academic Press 1994;
// J. Ding, D. Gidaspow, AIChE J. 36 (1990) 523): Ergun (drag/Ergun.hpp) below the switch
// porosity ε_s = 0.8, Wen–Yu (drag/WenYu.hpp) from ε_s up — a hard switch, no blending. (MFiX
// assigns the single point ε = 0.8 to Ergun; here ε >= ε_s is Wen–Yu. The choice is fixed and
// tested.) Both parts use their published constants.
// Coefficient: switchPorosity ε_s (0.8), in (0, 1].
// β conversions and Stokes limits: see the two laws.
#include "pcdd/drag/Ergun.hpp"
#include "pcdd/drag/WenYu.hpp"
#include "pcdd/drag_law.hpp"

namespace pcdd::drag {

class Gidaspow final : public DragLaw {
 public:
  static constexpr double published_switch_porosity = 0.8;
  explicit Gidaspow(const DragCoefficients& given = {});
  double beta(const DragInput& in) const override;
  static const std::vector<DragCoefficient>& declared_coefficients();

 private:
  double switch_porosity_;
  Ergun ergun_;
  WenYu wen_yu_;
};

}  // namespace pcdd::drag
