#pragma once
// The physics of a CFD side for a gas that is uniform in space and time (at rest or in uniform
// motion, optional uniform pressure gradient), with no mesh: shared by the socket peer
// (uniform_gas_peer) and in-process CFD sides in tests, so both compute exactly the same.
//
// Each coupling step: β per particle from pcdd::make_drag_law(NAME, COEFFICIENTS) at the particle's slip
// |u − v| and porosity (its kernel ε_i with porosity_source kernel; the uniform cell porosity,
// default 1, with cell), the gas velocity and the pressure gradient; then the drag impulse each
// particle got is added up (the gas receives its negative).
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_set>

#include "pcdd/coupling/coupling_settings.hpp"
#include "pcdd/coupling/exchange_data.hpp"
#include "pcdd/drag_law.hpp"

namespace pcdd::peers {

struct UniformGasOptions {
  double dt_cfd = 0.0;                        // [s]
  std::array<double, 3> u = {0.0, 0.0, 0.0};  // gas velocity [m/s]
  std::array<double, 3> grad_p = {0.0, 0.0, 0.0};  // [Pa/m]
  double density = 1.28;                      // [kg/m^3]
  double viscosity = 1.7e-5;                  // [Pa s]
  std::string drag_law = "SchillerNaumann";
  DragCoefficients drag_coefficients;         // the law's coefficients to change (pcddFoam: <law>Coeffs)
  std::string porosity_source = "cell";
  double cell_porosity = 1.0;
};

class UniformGas {
 public:
  // Throws pcdd::InvalidArgument for an unknown drag law or a bad coefficient.
  explicit UniformGas(UniformGasOptions options);
  ~UniformGas();

  // This side's handshake settings (role "cfd").
  coupling::CouplingSettings settings() const;
  // After the handshake: which porosity the drag law gets.
  void use_agreed(const coupling::CouplingSettings& agreed);

  // β, u and ∇p for the particles of `s`, same order; remembers their ids for add_momentum().
  // The first form writes into `out`, whose vectors' storage the caller keeps across steps.
  void gas_at(const coupling::ParticleState& s, coupling::FluidAtParticles& out);
  coupling::FluidAtParticles gas_at(const coupling::ParticleState& s);
  // Adds the impulses of the step; ProtocolError for an id that was not in the step's state.
  void add_momentum(const coupling::ExchangedMomentum& m);

  // Drag impulse the particles received, summed over all steps so far [N s].
  const std::array<double, 3>& particle_impulse() const { return impulse_; }
  long steps() const { return steps_; }
  long particles_last() const { return particles_last_; }

 private:
  UniformGasOptions o_;
  std::unique_ptr<DragLaw> law_;
  bool kernel_ = false;
  std::unordered_set<std::int64_t> sent_;
  std::array<double, 3> impulse_ = {0.0, 0.0, 0.0};
  long steps_ = 0;
  long particles_last_ = 0;
};

// The report both CFD sides print and write: `key value...` lines.
std::string uniform_gas_report(const std::array<double, 3>& particle_impulse, long coupling_steps,
                               long particles);

}  // namespace pcdd::peers
