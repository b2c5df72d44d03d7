#include "uniform_gas.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

#include "pcdd/coupling/coupling_error.hpp"
#include "pcdd/drag_law.hpp"

namespace pcdd::peers {

UniformGas::UniformGas(UniformGasOptions options)
    : o_(std::move(options)), law_(make_drag_law(o_.drag_law, o_.drag_coefficients)) {}

UniformGas::~UniformGas() = default;

coupling::CouplingSettings UniformGas::settings() const {
  coupling::CouplingSettings s;
  s.role = "cfd";
  s.cfd_time_step = o_.dt_cfd;
  s.drag_law = o_.drag_law;
  s.porosity_source = o_.porosity_source;
  // coupling_scheme left open (learned): a uniform gas that does not change in time gives the
  // DEM the same data whether it is sent before or after a gas step, so both schemes are this.
  return s;
}

void UniformGas::use_agreed(const coupling::CouplingSettings& agreed) {
  kernel_ = agreed.porosity_source == "kernel";
}

coupling::FluidAtParticles UniformGas::gas_at(const coupling::ParticleState& s) {
  coupling::FluidAtParticles f;
  gas_at(s, f);
  return f;
}

void UniformGas::gas_at(const coupling::ParticleState& s, coupling::FluidAtParticles& f) {
  f.id = s.id;
  f.beta.resize(s.size());
  f.gas_velocity.resize(3 * s.size());
  f.pressure_gradient.resize(3 * s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    double w2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double w = o_.u[k] - s.velocity[3 * i + k];
      w2 += w * w;
      f.gas_velocity[3 * i + k] = o_.u[k];
      f.pressure_gradient[3 * i + k] = o_.grad_p[k];
    }
    const double eps = kernel_ ? s.porosity[i] : o_.cell_porosity;
    f.beta[i] = law_->beta({eps, std::sqrt(w2), s.diameter[i], o_.density, o_.viscosity});
  }
  sent_.clear();
  sent_.insert(s.id.begin(), s.id.end());
  particles_last_ = static_cast<long>(s.size());
}

void UniformGas::add_momentum(const coupling::ExchangedMomentum& m) {
  for (auto id : m.id)
    if (!sent_.count(id))
      throw coupling::ProtocolError("momentum for particle id " + std::to_string(id) +
                                    ", which was not in the coupling step's state");
  for (std::size_t i = 0; i < m.size(); ++i)
    for (int k = 0; k < 3; ++k) impulse_[k] += m.impulse[3 * i + k];
  ++steps_;
}

std::string uniform_gas_report(const std::array<double, 3>& p, long coupling_steps,
                               long particles) {
  char line[512];
  std::snprintf(line, sizeof line,
                "particle_drag_impulse %.17g %.17g %.17g\ngas_momentum_received %.17g %.17g %.17g\n"
                "coupling_steps %ld\nparticles %ld\n",
                p[0], p[1], p[2], -p[0], -p[1], -p[2], coupling_steps, particles);
  return line;
}

}  // namespace pcdd::peers
