// The registry of drag laws (make_drag_law, drag_law_names) and the helpers shared by all laws.
// Adding a law: write drag/<Law>.hpp and drag_<law>.cpp, the latter ending with
// PCDD_REGISTER_DRAG_LAW(<Law>). There is no list to edit here: core/CMakeLists.txt collects
// the registration lines into drag_law_list.inc (see drag_law_registration.hpp for why a
// generated list and not self-registering static objects).
#include "pcdd/drag_law.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "pcdd/constants.hpp"
#include "pcdd/drag_law_registration.hpp"
#include "pcdd/errors.hpp"

// One declaration per registered law ...
#define PCDD_DRAG_LAW(Law) const DragLawEntry& registered_##Law();
namespace pcdd::drag {
#include "drag_law_list.inc"
}  // namespace pcdd::drag
#undef PCDD_DRAG_LAW

namespace pcdd {
namespace {

// ... and the table of them, in the list's (alphabetical) order.
#define PCDD_DRAG_LAW(Law) &drag::registered_##Law,
const drag::DragLawEntry& (*const kLaws[])() = {
#include "drag_law_list.inc"
};
#undef PCDD_DRAG_LAW

std::string show(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

const drag::DragLawEntry& entry(const std::string& name) {
  for (auto law : kLaws)
    if (name == law().name) return law();
  std::string known;
  for (auto law : kLaws) known += (known.empty() ? "" : ", ") + std::string(law().name);
  throw InvalidArgument("drag law", "unknown name '" + name + "'; known: " + known);
}

}  // namespace

std::vector<std::string> drag_law_names() {
  std::vector<std::string> names;
  for (auto law : kLaws) names.emplace_back(law().name);
  return names;
}

std::unique_ptr<DragLaw> make_drag_law(const std::string& name,
                                       const DragCoefficients& coefficients) {
  return entry(name).make(coefficients);
}

const std::vector<DragCoefficient>& drag_law_coefficients(const std::string& name) {
  return entry(name).declared();
}

const std::vector<DragCoefficient>& DragLaw::declared_coefficients() {
  static const std::vector<DragCoefficient> none;
  return none;
}

DragLaw::DragLaw(std::string name, const std::vector<DragCoefficient>& declared,
                 const DragCoefficients& given)
    : name_(std::move(name)), coefficients_(resolve_drag_coefficients(name_, declared, given)) {}

DragCoefficients resolve_drag_coefficients(const std::string& law,
                                           const std::vector<DragCoefficient>& declared,
                                           const DragCoefficients& given) {
  for (const auto& [key, value] : given) {
    const auto c = std::find_if(declared.begin(), declared.end(),
                                [&](const DragCoefficient& d) { return d.name == key; });
    if (c == declared.end()) {
      std::string known;
      for (const DragCoefficient& d : declared) known += (known.empty() ? "" : ", ") + d.name;
      throw InvalidArgument("drag law " + law + " coefficient '" + key + "'",
                            known.empty() ? "unknown; the law has no coefficients"
                                          : "unknown; known: " + known);
    }
    if (!(std::isfinite(value) && value > c->lower && value <= c->upper)) {
      const std::string range = std::isfinite(c->upper)
                                    ? "(" + show(c->lower) + ", " + show(c->upper) + "]"
                                    : "> " + show(c->lower) + " and finite";
      throw InvalidArgument("drag law " + law + " coefficient '" + key + "'",
                            "must be " + range + ", got " + show(value));
    }
  }
  DragCoefficients values;
  for (const DragCoefficient& d : declared) {
    const auto g = given.find(d.name);
    values[d.name] = g == given.end() ? d.published : g->second;
  }
  return values;
}

void validate(const DragInput& in) {
  // Good input (every particle and gas step of a run) passes five inline comparisons; the
  // checks below, which name the bad field, run only when one fails. The comparisons are
  // theirs (each also false for NaN; ±inf fails the bound or the isfinite of the slip).
  if (in.porosity > 0.0 && in.porosity <= 1.0 && in.slip >= 0.0 && std::isfinite(in.slip) &&
      in.diameter > 0.0 && std::isfinite(in.diameter) && in.gas_density > 0.0 &&
      std::isfinite(in.gas_density) && in.gas_viscosity > 0.0 && std::isfinite(in.gas_viscosity))
    return;
  require_unit_interval("porosity", in.porosity);
  require_non_negative("slip", in.slip);
  require_positive("diameter", in.diameter);
  require_positive("gas_density", in.gas_density);
  require_positive("gas_viscosity", in.gas_viscosity);
}

std::size_t DragLaw::beta_many(const DragInputs& in, double* beta) const {
  for (std::size_t i = 0; i < in.n; ++i) {
    try {
      beta[i] = this->beta(in.at(i));
    } catch (const InvalidArgument&) {
      return i;
    }
  }
  return in.n;
}

double particle_reynolds(const DragInput& in) {
  return in.gas_density * in.slip * in.diameter / in.gas_viscosity;
}

double stokes_beta(const DragInput& in) {
  return 3.0 * kPi * in.gas_viscosity * in.diameter;
}

}  // namespace pcdd
