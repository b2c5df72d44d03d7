#include "fix_coupling_pcdd.h"

// Time integration scheme (why the fix works in post_force and end_of_step and sets f as it does)
// -------------------------------------------------------------------------------------------
// LIGGGHTS integrates with velocity Verlet: initial_integrate v += Δt/2 f/m, x += Δt v;
// forces (pair, then the post_force fixes in the order they were defined); final_integrate
// v += Δt/2 f/m; end_of_step. The fix keeps the velocity on the analytic solution of
//     m dv/dt = β (u − v) + F_o,   F_o = forces already in f + (−V_p ∇p)
// (pcdd::analytic_drag_step, stable whatever Δt/τ is: no explicit β (u − v) force, which
// diverges for Δt > 2τ). Each DEM step j is two analytic half steps around its time t_j, with
// F_o of step j (the forces at x_j) held over both, as Verlet holds f over its two half kicks:
//   post_force of step j: v_A (the velocity there, after the first half kick) → left half →
//     v_j, the analytic velocity at t_j → right half → v_R. v is set to v_j and f to 0, so
//     final_integrate (v += Δt/2 f/m) leaves v_j exactly; f_R = m (v_R − v_j)/(Δt/2) is kept
//     per atom (pcdd::DragHalfSteps::next_force);
//   end_of_step of step j: f = f_R, so the next initial_integrate gives v_A of step j+1 =
//     v_j + Δt/2 f_R/m (= v_R up to round-off) and x_{j+1} = x_j + Δt v_A.
// END_OF_STEP runs after every fix's final_integrate, so the order of the integrator fixes
// does not matter; fixes that add forces must come before this one (init() stops otherwise:
// their force would be overwritten).
// The state at the end of every step is therefore exactly (x_j, v_j), both fully determined
// by the previous state: the setup of a run computes the right half from v_j exactly as the
// uninterrupted run did at step j (same gas data; the same forces only if the contact forces
// do not depend on velocity, see "Resume" below), so a run stopped with write_restart and resumed
// with read_restart at a coupling-step boundary is bitwise the uninterrupted one. The setup of a run only gives the first half kick of its
// step 1 (it does the right half only), the last step of a run only its final_integrate (left
// half only): every impulse the fix credits is one the particles really receive.
// Resume (restart files): LIGGGHTS' setup computes forces and torques at (x_j, v_j, omega_j),
// the uninterrupted run computed those of step j at the half-step velocities; they differ for
// velocity-dependent contacts (damping). So the last step of every run stores F_o (post_force)
// and atom->torque with the state they belong to (end_of_step); the restart file holds them,
// and the setup of the first run after read_restart that starts at that step puts them back for
// the particles whose x, v, omega are unchanged (use_stored_forces), before its right half. The
// right half then gives the uninterrupted f_R and drag impulse, and nve/sphere's first half kick
// of omega the uninterrupted torque (the one computed at step j, which nothing recomputes
// before step j+1's initial_integrate). Doc: "Forces and torques of the first half kick".
// A coupling step ends at t_j: the impulse of the left half goes to the closing coupling step,
// the state at t_j (x_j, v_j) is sent, and the right half uses the new gas data.
// The drag impulse of every half step, m Δv − F_o Δt/2, is summed per particle and sent to
// the gas at the end of the coupling step, so the gas receives exactly minus what the
// particles received (momentum conserved to round-off).

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "keyword_parsing.hpp"
#include "memory.h"
#include "modify.h"
#include "pcdd/drag_half_steps.hpp"
#include "pcdd/coupling/coupling_error.hpp"
#include "pcdd/coupling/coupling_settings.hpp"
#include "pcdd/coupling/mpi_route.hpp"
#include "pcdd/coupling/reply_check.hpp"
#include "pcdd/number_text.hpp"
#include "pcdd_liggghts/in_process.hpp"
#include "socket_cfd.h"
#include "update.h"
#include "pcdd/constants.hpp"

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::FixConst;

namespace pcdd::liggghts {
namespace {

constexpr const char* kStyle = "fix coupling/pcdd";
constexpr const char* kInProcessName = "the in-process CFD solver";

}  // namespace

FixCouplingPcdd::FixCouplingPcdd(LAMMPS* lmp, int narg, char** arg)
    : Fix(lmp, narg, arg), opt_(read_coupling_pcdd_options(error, narg, arg)) {
  if (!atom->radius_flag || !atom->rmass_flag)
    fatal(error, std::string(kStyle) + ": needs per-particle radius and mass (atom_style sphere or "
                                       "granular)");

  if (opt_.transport == Transport::socket) {
    socket_ = std::make_unique<SocketCfd>(world, opt_.endpoint, opt_.socket,
                                          comm->me == 0 ? screen : nullptr);
    cfd_ = socket_.get();
    peer_name_ = opt_.endpoint;
  } else {
    cfd_ = in_process_cfd(lmp);
    if (!cfd_)
      fatal(error, std::string(kStyle) +
                       ": transport inprocess needs a solver that creates the LIGGGHTS instance "
                       "and attaches its CFD side (e.g. pcddFoam with particleSource { type "
                       "inProcess; }); this LIGGGHTS instance has none (run by pcdd-liggghts or "
                       "stock LIGGGHTS, use transport socket)");
    peer_name_ = kInProcessName;
  }

  vector_flag = 1;
  size_vector = 4;
  global_freq = 1;
  extvector = 0;
  create_attribute = 1;  // particles created later get set_arrays(): no gas data yet
  restart_global = 1;    // coupling-step count and total impulse (write_restart / restart)
  restart_peratom = 1;   // forces and torque of the last step (pack_restart / unpack_restart)

  grow_arrays(atom->nmax);
  atom->add_callback(0);
  atom->add_callback(1);
  for (int i = 0; i < atom->nlocal; ++i) set_arrays(i);
}

FixCouplingPcdd::~FixCouplingPcdd() {
  // Orderly end of the coupled run: the open coupling step's momentum, then goodbye. A
  // destructor cannot stop with error->all: a failure aborts the MPI job after telling the
  // CFD side.
  if (coupled_) {
    if (have_interval_ && halves_done_ != 2 * steps_per_coupling_ && comm->me == 0)
      error->warning(FLERR, "fix coupling/pcdd: the run ended inside a coupling step; its "
                            "momentum so far is sent as the last coupling step");
    std::string why;
    if (have_interval_) {
      why = collective([this] { send_momentum(); });
    }
    if (why.empty()) why = collective([this] { cfd_->finalize(); });
    if (!why.empty()) {
      cfd_->abort(why);
      if (comm->me == 0) {
        if (screen) fprintf(screen, "ERROR: fix coupling/pcdd: %s\n", why.c_str());
        if (logfile) fprintf(logfile, "ERROR: fix coupling/pcdd: %s\n", why.c_str());
        fprintf(stderr, "ERROR: fix coupling/pcdd: %s\n", why.c_str());
      }
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
  }
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
  memory->destroy(data_);
}

int FixCouplingPcdd::setmask() { return POST_FORCE | END_OF_STEP; }

void FixCouplingPcdd::init() {
  if (!opt_.porosity_fix_id.empty()) {
    const int k = modify->find_fix(opt_.porosity_fix_id.c_str());
    if (k < 0) fatal(error, std::string(kStyle) + ": keyword 'porosity': no fix with ID '" +
                                opt_.porosity_fix_id + "'");
    Fix* f = modify->fix[k];
    if (!f->peratom_flag || f->size_peratom_cols != 0)
      fatal(error, std::string(kStyle) + ": keyword 'porosity': fix '" + opt_.porosity_fix_id +
                       "' has no per-atom vector (use a fix porosity/kernel)");
  }
  if (coupled_ && update->dt != dem_dt_)
    fatal(error, std::string(kStyle) + ": the timestep changed after the handshake (" +
                     number_text(dem_dt_) + " s agreed, now " + number_text(update->dt) +
                     " s)");
  // Forces added after this fix would not be in F_o and would be overwritten when end_of_step
  // sets the force of the next half kick: refuse them, naming the fix.
  int me_index = -1;
  for (int k = 0; k < modify->nfix; ++k)
    if (modify->fix[k] == this) me_index = k;
  for (int k = me_index + 1; k < modify->nfix; ++k)
    if (modify->fmask[k] & POST_FORCE)
      fatal(error, std::string(kStyle) + ": fix '" + modify->fix[k]->id + "' (style " +
                       modify->fix[k]->style +
                       ") changes forces (post_force) and is defined after fix coupling/pcdd '" +
                       id + "': define every fix that adds or sets forces before it, so that "
                       "its analytic drag step includes them");
}

std::string FixCouplingPcdd::collective(const std::function<void()>& call) {
  std::string why;
  try {
    call();
  } catch (const std::exception& e) {
    why = e.what();
    if (why.empty()) why = "the CFD side failed without a message";
    // The in-process CFD side words its errors from its own point of view ("this side").
    if (opt_.transport == Transport::inprocess) why = std::string(kInProcessName) + ": " + why;
  }
  // The lowest rank that failed tells the others (nprocs = none failed).
  const int nprocs = comm->nprocs;
  int mine = why.empty() ? nprocs : comm->me, first = nprocs;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, world);
  if (first == nprocs) return "";
  int len = static_cast<int>(why.size());
  MPI_Bcast(&len, 1, MPI_INT, first, world);
  why.resize(len);
  MPI_Bcast(&why[0], len, MPI_CHAR, first, world);
  return why;
}

void FixCouplingPcdd::fail(const std::string& message) {
  if (cfd_) cfd_->abort(message);
  coupled_ = false;
  fatal(error, std::string(kStyle) + ": " + message);
}

void FixCouplingPcdd::handshake() {
  coupling::CouplingSettings mine;
  mine.role = "dem";
  mine.dem_time_step = update->dt;
  // The DEM clock as step number x step: LIGGGHTS 3.8's own time (thermo `time`) starts again
  // at 0 after read_restart, the step number is kept by the restart file (doc/restart.md).
  mine.start_time = static_cast<double>(update->ntimestep) * update->dt;
  mine.drag_law = opt_.drag_law;
  mine.porosity_source = opt_.porosity_source;
  // The scheme changes only when the CFD side sends its gas data (coupling_scheme.hpp): this
  // side exchanges the same messages in the same order for both, it only checks the agreement.
  mine.coupling_scheme = opt_.coupling_scheme;
  coupling::CouplingSettings agreed;
  int n = 0;
  const std::string why = collective([&] {
    coupling::CouplingSettings theirs = cfd_->handshake(mine);
    // The returned settings are the CFD side's agreed ones; checked again here by the same
    // rules (its role field is ignored), which also gives n.
    theirs.role = "cfd";
    agreed = coupling::agree_settings(mine, theirs);
    n = coupling::dem_steps_per_coupling(agreed.cfd_time_step, agreed.dem_time_step);
  });
  if (!why.empty()) fail(why);
  if (comm->me == 0 && screen)
    fprintf(screen,
            "fix coupling/pcdd: coupled with %s: drag law %s, porosity source %s, "
            "coupling scheme %s, CFD step %g s = %d DEM steps\n",
            peer_name_.c_str(), agreed.drag_law.c_str(), agreed.porosity_source.c_str(),
            agreed.coupling_scheme.c_str(), agreed.cfd_time_step, n);
  use_kernel_porosity_ = agreed.porosity_source == "kernel";
  if (use_kernel_porosity_ && opt_.porosity_fix_id.empty())
    fail("the peer uses porosity_source kernel, which needs keyword 'porosity' (the ID of a "
         "fix porosity/kernel)");
  steps_per_coupling_ = n;
  dem_dt_ = update->dt;
  drag_.set_half_step(0.5 * update->dt);
  coupled_ = true;
}

void FixCouplingPcdd::setup(int /*vflag*/) {
  if (!coupled_) {
    handshake();
    check_dem_step();
  }
  run_wall_start_ = last_progress_wall_ = MPI_Wtime();
  // A run of 0 steps applies no force: there is no half kick to give (restored forces are
  // kept for the next run).
  if (update->laststep == update->firststep) return;
  use_stored_forces();
  drag_step(false, true);
}

void FixCouplingPcdd::post_force(int /*vflag*/) {
  const bool last = update->ntimestep == update->laststep;
  if (last) {
    // F_o of the last step of the run, for a restart file written after it (see "Resume").
    const int nlocal = atom->nlocal;
    const int* mask = atom->mask;
    double** f = atom->f;
    for (int i = 0; i < nlocal; ++i)
      if (mask[i] & groupbit)
        for (int k = 0; k < 3; ++k) data_[i][kOx + k] = f[i][k];
  }
  // The last step of a run only gets the final_integrate half kick of its force.
  drag_step(true, !last);
}

void FixCouplingPcdd::end_of_step() {
  // The analytic state of this step (see the top of the file): after every final_integrate.
  // v is v_j already (post_force set it and f = 0 for final_integrate): only the force of the
  // next first half kick is set, one copy per run of group particles.
  const int nlocal = atom->nlocal;
  double** v = atom->v;
  if (pending_force_) {
    double* f = flat_per_atom(atom->f);
    const double* next = drag_.next_force();
    for_group_ranges([&](int first, int last) {
      std::memcpy(f + 3 * first, next + 3 * first, sizeof(double) * 3 * (last - first));
    });
    pending_force_ = false;
  }
  if (update->ntimestep != update->laststep) return;
  // The last step of the run: the torque nve/sphere's next initial_integrate would use (it is
  // not recomputed before then) and the state (x_j, v_j, omega_j) the stored forces belong to.
  const int* mask = atom->mask;
  double** x = atom->x;
  double** omega = atom->omega_flag ? atom->omega : nullptr;
  double** torque = atom->torque_flag ? atom->torque : nullptr;
  for (int i = 0; i < nlocal; ++i) {
    double* row = data_[i];
    row[kStored] = (mask[i] & groupbit) ? kThisRun : kNone;
    if (row[kStored] == kNone) continue;
    for (int k = 0; k < 3; ++k) {
      row[kTx + k] = torque ? torque[i][k] : 0.0;
      row[kXx + k] = x[i][k];
      row[kSx + k] = v[i][k];
      row[kWx + k] = omega ? omega[i][k] : 0.0;
    }
  }
  stored_step_ = update->ntimestep;
}

double FixCouplingPcdd::particle_mass(int i) const { return atom->rmass[i]; }

const double* FixCouplingPcdd::porosity_values() const {
  if (opt_.porosity_fix_id.empty()) return nullptr;
  const int k = modify->find_fix(opt_.porosity_fix_id.c_str());
  return k < 0 ? nullptr : modify->fix[k]->vector_atom;
}

double* FixCouplingPcdd::flat_per_atom(double** array) const {
  // LIGGGHTS allocates x, v and f as one block of 3 nmax doubles (memory->grow) with row
  // pointers into it; the passes of pcdd::DragHalfSteps read the block. Checked, not assumed.
  const int nlocal = atom->nlocal;
  if (nlocal == 0) return nullptr;
  if (array[nlocal - 1] != array[0] + 3 * (nlocal - 1))
    error->one(FLERR, "fix coupling/pcdd: a per-atom array of LIGGGHTS is not one block of 3 "
                      "doubles per atom (this build of LIGGGHTS allocates it differently)");
  return array[0];
}

template <class Range>
void FixCouplingPcdd::for_group_ranges(Range range) const {
  // Runs of consecutive local atoms in the group: the whole of them for group all.
  const int nlocal = atom->nlocal;
  if (igroup == 0) {
    if (nlocal > 0) range(0, nlocal);
    return;
  }
  const int* mask = atom->mask;
  for (int i = 0; i < nlocal;) {
    if (!(mask[i] & groupbit)) {
      ++i;
      continue;
    }
    int last = i + 1;
    while (last < nlocal && (mask[last] & groupbit)) ++last;
    range(i, last);
    i = last;
  }
}

void FixCouplingPcdd::drag_step(bool left_half, bool right_half) {
  // In place on LIGGGHTS' v and f (pcdd::DragHalfSteps, core/include/pcdd/drag_half_steps.hpp).
  const double* mass = atom->rmass;
  double* v = flat_per_atom(atom->v);
  double* f = flat_per_atom(atom->f);
  // Most steps: both halves in the open coupling step, one pass (no momentum to send after
  // the left half, no gas data to fetch before the right one).
  if (left_half && right_half && have_interval_ && halves_done_ + 1 != 2 * steps_per_coupling_) {
    for_group_ranges([&](int first, int last) { drag_.both_halves(first, last, mass, v, f); });
    pending_force_ = true;
    halves_done_ += 2;
    return;
  }
  // The other steps: the step that closes a coupling step (left half, momentum to the CFD
  // side, its gas data, right half), the setup (right half only) and a run's last step (left
  // half only). The right half has the same arithmetic whether it follows a left half or the
  // setup, so a run split by a restart there repeats it bitwise.
  if (left_half) {
    for_group_ranges([&](int first, int last) { drag_.left_half(first, last, mass, v, f); });
    if (have_interval_) ++halves_done_;
    if (have_interval_ && halves_done_ == 2 * steps_per_coupling_) {
      const std::string why = collective([this] { send_momentum(); });
      if (!why.empty()) fail(why);
      maybe_print_progress();
    }
  }
  if (!right_half) return;
  if (!have_interval_) exchange_state();
  if (left_half) {
    for_group_ranges(
        [&](int first, int last) { drag_.right_half_after_left(first, last, mass, v); });
    pending_force_ = true;
  } else {
    for_group_ranges([&](int first, int last) { drag_.right_half(first, last, mass, v, f); });
  }
  ++halves_done_;
}

void FixCouplingPcdd::exchange_state() {
  const double* eps = use_kernel_porosity_ ? porosity_values() : nullptr;
  // Collective check (a rank without particles may have no per-atom vector at all).
  int missing = use_kernel_porosity_ && !eps && atom->nlocal > 0, any_missing = 0;
  MPI_Allreduce(&missing, &any_missing, 1, MPI_INT, MPI_MAX, world);
  if (any_missing) fail("keyword 'porosity': the fix has no per-atom values yet");
  // This rank's particles of the group, in local order (into the kept buffers, sized once and
  // filled in place: no per-value push_back).
  std::vector<int>& local = local_;
  coupling::ParticleState& s = state_;
  local.clear();
  for_group_ranges([&](int first, int last) {
    for (int i = first; i < last; ++i) local.push_back(i);
  });
  const std::size_t n = local.size();
  s.id.resize(n);
  s.position.resize(3 * n);
  s.velocity.resize(3 * n);
  s.diameter.resize(n);
  s.porosity.resize(n);
  double** x = atom->x;
  double** v = atom->v;
  const double* radius = atom->radius;
  for (std::size_t j = 0; j < n; ++j) {
    const int i = local[j];
    s.id[j] = atom->tag[i];
    for (int k = 0; k < 3; ++k) {
      s.position[3 * j + k] = x[i][k];
      s.velocity[3 * j + k] = v[i][k];  // v_j (after a left half too: it sets v)
    }
    s.diameter[j] = 2.0 * radius[i];
    s.porosity[j] = eps ? eps[i] : 1.0;
  }
  coupling::FluidAtParticles& fl = fluid_;
  const std::string why = collective([&] {
    cfd_->advance(s, fl);
    coupling::check_reply(s, fl);
  });
  if (!why.empty()) fail(why);
  const double me = comm->me;
  // f_gas = −V_p ∇p of every particle, then the gas data of all at once where the particles
  // are the local atoms 0..n-1 (group all: the usual case), else one by one.
  std::vector<double>& f_gas = f_gas_;
  f_gas.resize(3 * n);
  for (std::size_t j = 0; j < n; ++j) {
    const double d = 2.0 * radius[local[j]];
    const double vp = kPi * d * d * d / 6.0;
    for (int k = 0; k < 3; ++k) f_gas[3 * j + k] = -vp * fl.pressure_gradient[3 * j + k];
  }
  if (n > 0 && local[n - 1] == static_cast<int>(n - 1)) {
    drag_.set_gas(0, n, fl.beta.data(), fl.gas_velocity.data(), f_gas.data(), atom->rmass);
  } else {
    for (std::size_t j = 0; j < n; ++j)
      drag_.set_gas(local[j], fl.beta[j], &fl.gas_velocity[3 * j], &f_gas[3 * j],
                    atom->rmass[local[j]]);
  }
  for (std::size_t j = 0; j < n; ++j) gas_source_[local[j]] = me;
  have_interval_ = true;
  halves_done_ = 0;
  if (!relaxation_checked_) check_relaxation_time();
}

void FixCouplingPcdd::send_momentum() {
  // Every particle that got gas data this coupling step (local now, or removed during it).
  const int nlocal = atom->nlocal;
  const int* mask = atom->mask;
  coupling::ExchangedMomentum& m = momentum_;
  std::vector<int>& source = momentum_source_;
  std::size_t n = 0;
  const double* from = gas_source_.data();
  for (int i = 0; i < nlocal; ++i) n += (mask[i] & groupbit) && from[i] >= 0.0;
  m.id.resize(n);
  m.impulse.resize(3 * n);
  source.resize(n);
  std::size_t j = 0;
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit) || from[i] < 0.0) continue;
    m.id[j] = atom->tag[i];
    for (int k = 0; k < 3; ++k) m.impulse[3 * j + k] = drag_.impulse(i, k, halves_done_);
    source[j] = static_cast<int>(from[i]);
    ++j;
  }
  m.id.insert(m.id.end(), removed_tags_.begin(), removed_tags_.end());
  m.impulse.insert(m.impulse.end(), removed_impulse_.begin(), removed_impulse_.end());
  source.insert(source.end(), removed_source_.begin(), removed_source_.end());
  // The run's total (f_cpl[1..3]): this step's impulses, of the particles here and removed.
  for (std::size_t q = 0; q < m.impulse.size(); ++q) closed_impulse_[q % 3] += m.impulse[q];
  removed_tags_.clear();
  removed_impulse_.clear();
  removed_source_.clear();
  // No gas data until the next exchange, which follows at once (the right half of this step,
  // or the setup of the next run): no half step uses the entries of drag_ in between.
  std::fill(gas_source_.begin(), gas_source_.begin() + nlocal, kNoGasData);
  have_interval_ = false;
  halves_done_ = 0;
  ++coupling_steps_;
  if (opt_.transport == Transport::inprocess && comm->nprocs > 1) {
    // Back to the rank that passed the particle's state to the CFD side (particles move
    // between DEM ranks within a coupling step): each rank's exchanged() then holds exactly
    // the particles of its advance().
    m.id = coupling::route(m.id, 1, source, MPI_INT64_T, world, comm->nprocs);
    m.impulse = coupling::route(m.impulse, 3, source, MPI_DOUBLE, world, comm->nprocs);
  }
  cfd_->exchanged(m);
}

void FixCouplingPcdd::particle_removed(int i) {
  if (gas_source_[i] < 0.0) return;
  removed_tags_.push_back(atom->tag[i]);
  for (int k = 0; k < 3; ++k) removed_impulse_.push_back(drag_.impulse(i, k, halves_done_));
  removed_source_.push_back(static_cast<int>(gas_source_[i]));
}

void FixCouplingPcdd::run_impulse(double total[3]) const {
  // The closed coupling steps, and the open one so far: its particles here and those removed.
  for (int k = 0; k < 3; ++k) total[k] = closed_impulse_[k];
  if (!have_interval_) return;
  const int* mask = atom->mask;
  for (int i = 0; i < atom->nlocal; ++i)
    if ((mask[i] & groupbit) && gas_source_[i] >= 0.0)
      for (int k = 0; k < 3; ++k) total[k] += drag_.impulse(i, k, halves_done_);
  for (std::size_t j = 0; j < removed_impulse_.size(); ++j) total[j % 3] += removed_impulse_[j];
}

double FixCouplingPcdd::compute_vector(int i) {
  if (i < 3) {
    double mine[3], all[3];
    run_impulse(mine);
    MPI_Allreduce(mine, all, 3, MPI_DOUBLE, MPI_SUM, world);
    return all[i];
  }
  return static_cast<double>(coupling_steps_);
}

void FixCouplingPcdd::grow_arrays(int nmax) {
  memory->grow(data_, nmax, kColumns, "coupling/pcdd:data");
  drag_.resize(nmax);
  gas_source_.resize(nmax, kNoGasData);
}

void FixCouplingPcdd::copy_arrays(int i, int j, int /*delflag*/) {
  std::memcpy(data_[j], data_[i], sizeof(double) * kColumns);
  drag_.copy(i, j);
  gas_source_[j] = gas_source_[i];
}

void FixCouplingPcdd::set_arrays(int i) {
  // A particle created during a coupling step has no gas data until the next step: no drag.
  for (int k = 0; k < kColumns; ++k) data_[i][k] = 0.0;
  drag_.clear(i);
  gas_source_[i] = kNoGasData;
}

int FixCouplingPcdd::pack_exchange(int i, double* buf) {
  for (int k = 0; k < kColumns; ++k) buf[k] = data_[i][k];
  drag_.pack(i, buf + kColumns);
  buf[kColumns + DragHalfSteps::kValuesPerParticle] = gas_source_[i];
  return kExchangeValues;
}

int FixCouplingPcdd::unpack_exchange(int nlocal, double* buf) {
  for (int k = 0; k < kColumns; ++k) data_[nlocal][k] = buf[k];
  drag_.unpack(nlocal, buf + kColumns);
  gas_source_[nlocal] = buf[kColumns + DragHalfSteps::kValuesPerParticle];
  return kExchangeValues;
}

double FixCouplingPcdd::memory_usage() {
  return double(atom->nmax) * kExchangeValues * sizeof(double);
}

}  // namespace pcdd::liggghts
