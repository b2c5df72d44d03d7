#include "pcdd/foam/in_process_particle_source.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

#include "pcdd/coupling/coupling_error.hpp"
#include "pcdd/number_text.hpp"

namespace pcdd {
namespace foam {

namespace {

// Fields of one particle on its way to the copies: x y z vx vy vz d eps (as the socket source).
constexpr int kStateFields = 8;
// Back to the DEM: beta ux uy uz gpx gpy gpz.
constexpr int kFluidFields = 7;

}  // namespace

InProcessParticleSource::InProcessParticleSource(InProcessSettings settings, MPI_Comm comm,
                                                 const RankBox& local_cells, int dims)
    : settings_(std::move(settings)), dist_(comm, local_cells, dims) {}

std::string InProcessParticleSource::describe() const {
  return "coupled DEM (fix coupling/pcdd transport inprocess) in this process, " +
         std::to_string(dist_.size()) + (dist_.size() == 1 ? " rank" : " ranks");
}

const ParticleSet& InProcessParticleSource::particles(double, double dt) {
  if (!(std::abs(dt - settings_.cfd_time_step) <= 1e-12 * settings_.cfd_time_step))
    throw coupling::CouplingError("the gas time step changed from " +
                                  number_text(settings_.cfd_time_step) + " s to " +
                                  number_text(dt) + " s; a coupled run needs a fixed time step");
  if (!in_step_)
    throw coupling::CouplingError("the gas solver asked for particles outside a coupling step");
  return set_;
}

void InProcessParticleSource::receive(const GasAtParticles& gas) {
  const std::size_t n = set_.size();
  if (gas.beta.size() != n || gas.gas_velocity.size() != n || gas.grad_p.size() != n)
    throw coupling::CouplingError("gas data for " + std::to_string(gas.beta.size()) +
                                  " particles, this rank holds " + std::to_string(n));
  gas_ = gas;
  have_gas_ = true;
}

void InProcessParticleSource::abort(const std::string& why) noexcept {
  aborted_ = true;
  abort_reason_ = why;
  if (dist_.rank() == 0) {
    std::fprintf(stderr, "pcddFoam: the DEM side stops with an error: %s\n", why.c_str());
    std::fflush(stderr);
  }
}

coupling::CouplingSettings InProcessParticleSource::handshake(
    const coupling::CouplingSettings& dem) {
  if (handshaken_) throw coupling::ProtocolError("a second handshake from the DEM side");
  coupling::CouplingSettings mine;
  mine.role = "cfd";
  mine.cfd_time_step = settings_.cfd_time_step;
  mine.start_time = settings_.start_time;
  mine.drag_law = settings_.drag_law;
  mine.porosity_source = settings_.porosity_source;
  // The DEM runs in the gas solver's thread: the two cannot overlap, so this side takes turns;
  // a DEM asking for the concurrent scheme gets the mismatch naming it, and why.
  mine.coupling_scheme = "sequential";
  if (dem.coupling_scheme == "concurrent")
    throw coupling::HandshakeMismatch(
        "coupling_scheme", "'sequential'",
        "'concurrent' (with transport inprocess the DEM runs in the gas solver's own thread and "
        "cannot run while the gas solves: the concurrent scheme needs transport socket)");
  // The same settings on every rank: a mismatch throws on every rank.
  const coupling::CouplingSettings agreed = coupling::agree_settings(mine, dem);
  steps_per_coupling_ =
      coupling::dem_steps_per_coupling(agreed.cfd_time_step, agreed.dem_time_step);
  handshaken_ = true;
  if (dist_.rank() == 0) {
    std::printf("pcddFoam: coupled with the DEM side (in-process, %d ranks): DEM step %g s, "
                "%d DEM steps per gas step, drag law %s, porosity %s\n",
                dist_.size(), agreed.dem_time_step, steps_per_coupling_,
                agreed.drag_law.c_str(), agreed.porosity_source.c_str());
    std::fflush(stdout);
  }
  return agreed;
}

void InProcessParticleSource::advance(const coupling::ParticleState& local,
                                      coupling::FluidAtParticles& out) {
  if (!handshaken_) throw coupling::ProtocolError("coupling step before the handshake");
  if (in_step_)
    throw coupling::ProtocolError("a coupling step started before the last one's impulses came");
  const std::size_t n = local.size();
  const bool bad = local.position.size() != 3 * n || local.velocity.size() != 3 * n ||
                   local.diameter.size() != n || local.porosity.size() != n;
  if (dist_.any(bad))
    throw coupling::ProtocolError("particle state with arrays of inconsistent lengths on " +
                                  std::string(bad ? "this rank" : "another rank"));
  if (!steps_.more_steps())
    throw coupling::CouplingError(
        "the DEM side starts coupling step " + std::to_string(steps_done_ + 1) +
        " but the gas solver's run ends after " + std::to_string(steps_done_) + " steps (" +
        steps_.run_end() + "): make the DEM run (n DEM steps per gas step) and the gas "
        "endTime cover the same time");

  // The particles to the ranks whose cells they overlap (the buffers are members: their
  // storage is reused from step to step).
  radius_.resize(n);
  packed_.resize(kStateFields * n);
  for (std::size_t i = 0; i < n; ++i) {
    radius_[i] = 0.5 * local.diameter[i];
    double* p = &packed_[kStateFields * i];
    for (int k = 0; k < 3; ++k) {
      p[k] = local.position[3 * i + k];
      p[3 + k] = local.velocity[3 * i + k];
    }
    p[6] = local.diameter[i];
    p[7] = local.porosity[i];
  }
  dist_.plan(local.position, radius_, local.id);
  local_ids_ = local.id;
  dist_.forward(packed_, kStateFields, per_copy_);
  const std::size_t m = dist_.copies();
  set_.position.resize(m);
  set_.velocity.resize(m);
  set_.diameter.resize(m);
  set_.kernel_porosity.resize(m);
  for (std::size_t c = 0; c < m; ++c) {
    const double* p = &per_copy_[kStateFields * c];
    set_.position[c] = {p[0], p[1], p[2]};
    set_.velocity[c] = {p[3], p[4], p[5]};
    set_.diameter[c] = p[6];
    set_.kernel_porosity[c] = p[7];
  }
  ++set_.revision;  // the particles moved
  ++set_.membership;  // not compared here: taken as possibly other particles every step
  impulse_.assign(m, Vec3{0.0, 0.0, 0.0});
  have_gas_ = false;
  in_step_ = true;

  if (steps_done_ == 0 && steps_.first_particles) steps_.first_particles();
  steps_.gas_step();
  if (dist_.any(!have_gas_))
    throw coupling::CouplingError("the gas step gave no gas data at the particles");

  // β, u, ∇p back to each particle's DEM rank, from its primary copy.
  per_copy_.resize(kFluidFields * m);
  for (std::size_t c = 0; c < m; ++c) {
    double* f = &per_copy_[kFluidFields * c];
    f[0] = gas_.beta[c];
    for (int k = 0; k < 3; ++k) {
      f[1 + k] = gas_.gas_velocity[c][k];
      f[4 + k] = gas_.grad_p[c][k];
    }
  }
  dist_.from_primary(per_copy_, kFluidFields, per_origin_);
  out.id = local.id;
  out.beta.resize(n);
  out.gas_velocity.resize(3 * n);
  out.pressure_gradient.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const double* f = &per_origin_[kFluidFields * i];
    out.beta[i] = f[0];
    for (int k = 0; k < 3; ++k) {
      out.gas_velocity[3 * i + k] = f[1 + k];
      out.pressure_gradient[3 * i + k] = f[4 + k];
    }
  }
}

void InProcessParticleSource::exchanged(const coupling::ExchangedMomentum& local) {
  const bool bad = local.impulse.size() != 3 * local.size();
  if (dist_.any(bad))
    throw coupling::ProtocolError("exchanged momentum with " +
                                  std::to_string(local.impulse.size()) + " numbers for " +
                                  std::to_string(local.size()) + " ids");
  if (dist_.any(!in_step_))
    throw coupling::ProtocolError("exchanged momentum without a coupling step");
  // By id to each particle's DEM rank of advance() (particles may have moved or gone), then to
  // its copies. A particle deleted during the step and not reported received nothing.
  dist_.route_by_id(local.id, local.impulse, 3, per_origin_);
  dist_.forward(per_origin_, 3, per_copy_);
  for (std::size_t c = 0; c < impulse_.size(); ++c)
    impulse_[c] = {per_copy_[3 * c], per_copy_[3 * c + 1], per_copy_[3 * c + 2]};
  steps_.finish_step();
  in_step_ = false;
  ++steps_done_;
}

}  // namespace foam
}  // namespace pcdd
