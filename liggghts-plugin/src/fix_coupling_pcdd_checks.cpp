// fix coupling/pcdd: the start-up checks (DEM step vs contact time and vdW time scale at H0,
// coupling interval vs relaxation time) and the progress lines. Thresholds: doc page
// "Start-up checks" (liggghts-plugin/doc/fix_coupling_pcdd.txt).
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "atom.h"
#include "comm.h"
#include "coupling_startup_checks.h"
#include "error.h"
#include "fix_coupling_pcdd.h"
#include "pcdd/stability.hpp"
#include "pcdd/number_text.hpp"
#include "update.h"
#include "pcdd/constants.hpp"

using namespace LAMMPS_NS;

namespace pcdd::liggghts {
namespace {
constexpr const char* kStyle = "fix coupling/pcdd";
}  // namespace

// ---- Start-up checks and progress output -------------------------------------------------
// Thresholds, as steps per time scale (time scale / DEM step); doc page "Start-up checks".
namespace {
// Contact: core's rule of 20 steps per contact time (pcdd/stability.hpp) is the advised limit.
// Below 5 steps per contact (ω Δt > π/5 for the undamped spring) the contact force is sampled
// too coarsely to give the set restitution and the step is only ~3x below velocity
// Verlet's stability bound ω Δt = 2 (Δt = t_c/1.57): the stop limit.
constexpr double kContactAdvisedSteps = kDefaultStepsPerTimeScale;
constexpr double kContactStopSteps = 5.0;
// vdW at H0: the stiffness is an attraction's (it pulls the gap shut, there is no oscillation
// to resolve); what matters is the growth time 1/ω, ω = π / t_vdW. Advised ω Δt <= 1
// (t_vdW/π per step), stop at ω Δt > 2 (t_vdW/(π/2)), the velocity-Verlet bound of a spring
// of that stiffness.
constexpr double kVdwAdvisedSteps = kPi;
constexpr double kVdwStopSteps = kPi / 2.0;

}  // namespace

void FixCouplingPcdd::info(const std::string& line) const {
  if (comm->me != 0) return;
  if (screen) fprintf(screen, "%s\n", line.c_str());
  if (logfile) fprintf(logfile, "%s\n", line.c_str());
}

void FixCouplingPcdd::check_limit(const std::string& limit, const std::string& symbol,
                                  double time_scale, const std::string& how,
                                  double advised_steps, double stop_steps,
                                  const std::string& why_stop) {
  const double dt = update->dt;
  const double steps = time_scale / dt;
  info(std::string(kStyle) + ": check " + limit + ": " + symbol + " = " + number_text(time_scale, 10) +
       " s (" + how + "); DEM step " + number_text(dt) + " s = " + symbol + "/" + number_text(steps) +
       " (advised <= " + symbol + "/" + number_text(advised_steps) + ", stop limit " + symbol + "/" +
       number_text(stop_steps) + ")");
  if (steps < stop_steps && opt_.check == CheckMode::error)
    fail("check error: the DEM step " + number_text(dt) +
                     " s exceeds the stop limit of the " + limit + ", " + symbol + "/" +
                     number_text(stop_steps) + " = " + number_text(time_scale / stop_steps) +
                     " s, the largest DEM step it allows (" + symbol +
                     " = " + number_text(time_scale) + " s, " + why_stop +
                     "); reduce the timestep, or use 'check warn' to run anyway");
  if (steps < advised_steps && comm->me == 0) {
    std::string text = std::string(kStyle) + ": the DEM step " + number_text(dt) +
                       " s exceeds the advised limit of the " + limit + ", " + symbol + "/" +
                       number_text(advised_steps) + " = " + number_text(time_scale / advised_steps) + " s (" +
                       symbol + " = " + number_text(time_scale) + " s is resolved by " + number_text(steps) +
                       " steps)";
    if (steps < stop_steps)
      text += ", and its stop limit " + symbol + "/" + number_text(stop_steps) + " (" + why_stop + ")";
    error->warning(FLERR, text.c_str());
  }
}

void FixCouplingPcdd::check_dem_step() {
  if (opt_.check == CheckMode::off) return;
  bool found = false;
  const double v_impact = opt_.impact_velocity > 0.0
                              ? opt_.impact_velocity
                              : characteristic_velocity(lmp, 1.0, found);
  const TimeScale contact = contact_time_scale(lmp, v_impact);
  if (contact.available)
    check_limit("contact time", "t_c", contact.value, contact.what, kContactAdvisedSteps,
                kContactStopSteps,
                "fewer than 5 steps per contact: the contact force is sampled too coarsely "
                "and explicit integration nears its stability bound t_c/1.57");
  else
    info(std::string(kStyle) + ": check contact time: " + contact.note);
  const TimeScale vdw = vdw_time_scale_at_h0(lmp);
  if (vdw.available)
    check_limit("van der Waals time scale at H0", "t_vdW", vdw.value, vdw.what,
                kVdwAdvisedSteps, kVdwStopSteps,
                "omega dt > 2 with omega = pi/t_vdW: the snap-in under the attraction at H0 "
                "is not resolved");
  else
    info(std::string(kStyle) + ": check van der Waals time scale at H0: " + vdw.note);
}

void FixCouplingPcdd::check_relaxation_time() {
  relaxation_checked_ = true;
  if (opt_.check == CheckMode::off) return;
  // τ = m/β of every particle that has gas data; the shortest, and how many had β = 0.
  double tau = std::numeric_limits<double>::infinity();
  int no_drag = 0;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(atom->mask[i] & groupbit) || gas_source_[i] < 0.0) continue;
    if (drag_.beta(i) > 0.0)
      tau = std::min(tau, relaxation_time_from_beta(particle_mass(i), drag_.beta(i)));
    else
      ++no_drag;
  }
  double tau_all = tau;
  int no_drag_all = 0;
  MPI_Allreduce(&tau, &tau_all, 1, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(&no_drag, &no_drag_all, 1, MPI_INT, MPI_SUM, world);
  if (!std::isfinite(tau_all)) {
    info(std::string(kStyle) + ": check relaxation time: no particle has drag (beta = 0) in "
                               "the first reply: not checked");
    return;
  }
  const double dt_cfd = steps_per_coupling_ * update->dt;
  info(std::string(kStyle) + ": check relaxation time: tau_min = " + number_text(tau_all, 10) +
       " s (shortest m/beta, beta of the first reply" +
       (no_drag_all ? ", " + std::to_string(no_drag_all) + " particles without drag" : "") +
       "); coupling interval " + number_text(dt_cfd) + " s = " + number_text(dt_cfd / tau_all) +
       " tau_min, DEM step " + number_text(update->dt) + " s = " + number_text(update->dt / tau_all) +
       " tau_min (informative: the analytic drag step is stable for any step)");
  if (dt_cfd > tau_all && comm->me == 0)
    error->warning(FLERR, (std::string(kStyle) + ": the coupling interval " + number_text(dt_cfd) +
                           " s exceeds the shortest particle relaxation time tau_min = " +
                           number_text(tau_all) + " s: beta and u are held over the interval, so such "
                           "particles reach their slip equilibrium within one interval and the "
                           "gas learns of their response one interval late (the DEM side stays "
                           "stable; the coupling is first order in the interval)").c_str());
}

void FixCouplingPcdd::maybe_print_progress() {
  if (comm->me != 0 || (opt_.progress_every == 0 && opt_.progress_wall <= 0.0)) return;
  const double now = MPI_Wtime();
  const bool by_steps = opt_.progress_every > 0 && coupling_steps_ % opt_.progress_every == 0;
  const bool by_wall = opt_.progress_wall > 0.0 && now - last_progress_wall_ >= opt_.progress_wall;
  if (!by_steps && !by_wall) return;
  last_progress_wall_ = now;
  const double wall = now - run_wall_start_;
  const double done = static_cast<double>(update->ntimestep - update->firststep);
  const double left = static_cast<double>(update->laststep - update->ntimestep);
  const double eta = done > 0.0 ? wall * left / done : 0.0;
  char line[512];
  std::snprintf(line, sizeof line,
                "%s: progress: coupling step %ld, DEM step " BIGINT_FORMAT " of " BIGINT_FORMAT
                ", simulated time %.9g s, wall time %.6g s, ETA %.6g s",
                kStyle, coupling_steps_, update->ntimestep, update->laststep,
                update->get_cur_time(), wall, eta);
  info(line);
}

}  // namespace pcdd::liggghts
