// Gidaspow drag (Ergun below the switch porosity, Wen–Yu from it); see drag/Gidaspow.hpp.
#include "pcdd/drag/Gidaspow.hpp"
#include "pcdd/drag_law_registration.hpp"

namespace pcdd::drag {

const std::vector<DragCoefficient>& Gidaspow::declared_coefficients() {
  static const std::vector<DragCoefficient> declared = {
      {"switchPorosity", published_switch_porosity, 0.0, 1.0,
       "Ergun below this porosity, Wen-Yu from it"},
  };
  return declared;
}

Gidaspow::Gidaspow(const DragCoefficients& given)
    : DragLaw("Gidaspow", declared_coefficients(), given),
      switch_porosity_(coefficients().at("switchPorosity")) {}

double Gidaspow::beta(const DragInput& in) const {
  validate(in);
  if (in.porosity < switch_porosity_) return ergun_.beta(in);
  return wen_yu_.beta(in);
}

}  // namespace pcdd::drag

PCDD_REGISTER_DRAG_LAW(Gidaspow)
