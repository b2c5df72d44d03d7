#pragma once
// Drag laws (doc/design.md §1.2), one interface: the drag force on ONE particle is F = β · (u − v),
// with β [kg/s] finite as |u − v| → 0 (never computed by dividing by |u − v|).
//
// Convention "model A" (used by every law here)
// ---------------------------------------------
// β is the drag alone; the pressure-gradient force −V_p ∇p is applied to the particle
// separately, and the gas momentum equation carries −ε ∇p − S_p with S_p = Σ β (u − v) / V_cell.
// Symbols: ε porosity (gas fraction), φ = 1 − ε solid fraction, w = u − v the INTERSTITIAL
// slip (the gas velocity seen by the particle), U = ε |w| the SUPERFICIAL slip,
// V_p = π d³/6, n = φ / V_p particles per unit mixture volume.
//
// Three published forms occur; each is converted once, here:
//  (a) Exchange coefficient K [kg/(m³ s)] per unit mixture volume (Gidaspow, Ergun, Wen–Yu,
//      MFiX): force per mixture volume = K w, i.e. K = n β, so
//          β = K V_p / φ = K V_p / (1 − ε).
//  (b) Normalised TOTAL fluid–particle force F_tot / (3π μ d U), which includes the share of
//      the mean pressure gradient (Hill, Koch & Ladd 2001). In a homogeneous suspension the
//      gas balance gives −∇p = n F_tot, so the pressure-gradient force on one particle is
//      V_p(−∇p) = φ F_tot and the drag proper is F_tot − φ F_tot = ε F_tot. Hence
//          β = ε · 3π μ d ε · F = 3π μ d ε² F        (MFiX: K = 18 μ ε² φ F / d²).
//  (c) Normalised DRAG F_d / (3π μ d U), pressure-gradient share already removed
//      (Beetstra, van der Hoef & Kuipers 2007):
//          β = 3π μ d ε · F                          (K = 18 μ ε φ F / d²).
//  Check of (b) vs (c): the Carman–Kozeny limit is F = 10 φ/ε³ in form (b) and 10 φ/ε² in
//  form (c); both give β = 30 π μ d φ/ε and −∇p = n β |w| / ε = 180 μ φ² U / (ε³ d²).
//  (d) A per-particle force written with a drag coefficient, F = (π d²/8) C_d ρ_g |w| w f(ε)
//      (Wen–Yu as a per-particle law, Di Felice, PCDD): β = (π d²/8) C_d ρ_g |w| f(ε), with
//      the 1/|w| inside C_d cancelled analytically.
//
// Reynolds numbers: particle_reynolds() below is the INTERSTITIAL Re = ρ_g |w| d / μ_g.
// Laws based on the superficial Re_s = ε Re (Wen–Yu, Di Felice, Beetstra; Koch–Hill uses
// ε Re / 2) say so in their header.
#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace pcdd {

struct DragInput {
  double porosity;   // ε in (0, 1]: kernel porosity ε_i or the cell porosity
  double slip;       // |u − v| >= 0 [m/s], interstitial
  double diameter;   // d_p > 0 [m]
  double gas_density;    // ρ_g > 0 [kg/m³]
  double gas_viscosity;  // μ_g > 0 [Pa s]
};

// A coefficient a law declares: the name a user writes (pcddFoam: an entry of <Law>Coeffs),
// the published value (the default, so that a law without given coefficients is the published
// law), and the range a given value must lie in: finite and lower < value <= upper.
// The inputs of n particles, one array of n values per field, for DragLaw::beta_many.
struct DragInputs {
  std::size_t n = 0;
  const double* porosity = nullptr;
  const double* slip = nullptr;
  const double* diameter = nullptr;
  const double* gas_density = nullptr;
  const double* gas_viscosity = nullptr;
  DragInput at(std::size_t i) const {
    return {porosity[i], slip[i], diameter[i], gas_density[i], gas_viscosity[i]};
  }
};

struct DragCoefficient {
  std::string name;
  double published;
  double lower, upper;
  std::string meaning;  // one line, for listings
};

// Coefficient values by name. Given to a law: only the ones to change. Held by a law: every
// declared one, published values filled in.
using DragCoefficients = std::map<std::string, double>;

class DragLaw {
 public:
  virtual ~DragLaw() = default;
  const char* name() const { return name_.c_str(); }
  // β [kg/s]; validates the input (InvalidArgument naming the field).
  virtual double beta(const DragInput& in) const = 0;
  // β of n particles into beta[0, n) (a solver's particles of one gas step): the values of
  // beta() per particle, to round-off for a law with a vectorised form of its own (PCDD).
  // Returns n, or the index of the first particle whose input is bad, beta then being
  // unspecified (beta() on that particle's input throws the error naming the field).
  virtual std::size_t beta_many(const DragInputs& in, double* beta) const;
  // The values in use of every coefficient the law declares.
  const DragCoefficients& coefficients() const { return coefficients_; }

  // What a law without coefficients declares (a law with some hides this with its own).
  static const std::vector<DragCoefficient>& declared_coefficients();

 protected:
  // `given` is checked against `declared` (resolve_drag_coefficients).
  DragLaw(std::string name, const std::vector<DragCoefficient>& declared,
          const DragCoefficients& given);

 private:
  std::string name_;
  DragCoefficients coefficients_;
};

// Every declared coefficient, the given value where there is one, else the published one.
// A given name the law does not declare → InvalidArgument naming the law and the name and
// listing the declared ones; a value that is not finite or outside (lower, upper] →
// InvalidArgument naming the law, the coefficient, the range and the value.
DragCoefficients resolve_drag_coefficients(const std::string& law,
                                           const std::vector<DragCoefficient>& declared,
                                           const DragCoefficients& given);

// Runtime selection by name. The names are those of the laws registered in core/src/drag_*.cpp
// (PCDD_REGISTER_DRAG_LAW, drag_law_registration.hpp), in alphabetical order; this registry is
// the one list of them (`pcdd_drag_beta --list` prints it). Unknown name →
// InvalidArgument("drag law", ...) whose message lists the known names; bad coefficients: see
// resolve_drag_coefficients.
std::unique_ptr<DragLaw> make_drag_law(const std::string& name,
                                       const DragCoefficients& coefficients = {});
std::vector<std::string> drag_law_names();
// The coefficients the law `name` declares (unknown name: as make_drag_law).
const std::vector<DragCoefficient>& drag_law_coefficients(const std::string& name);

// Particle Reynolds number ρ_g |w| d_p / μ_g (superficial forms are each law's business).
double particle_reynolds(const DragInput& in);

// Checks every field (InvalidArgument naming "porosity", "slip", "diameter", "gas_density"
// or "gas_viscosity"). Every DragLaw::beta() calls it first.
void validate(const DragInput& in);

// Stokes drag of a single sphere, 3π μ_g d_p [kg/s]: the scale in which each law's header
// writes its Stokes limit (β at |w| = 0).
double stokes_beta(const DragInput& in);

}  // namespace pcdd
