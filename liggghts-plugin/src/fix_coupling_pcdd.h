#pragma once
// fix ID group coupling/pcdd transport socket endpoint EP [connect_timeout T] [read_timeout T]
//     [porosity FIX_ID] [drag_law NAME] [porosity_source cell|kernel]
//     [check warn|error|off] [impact_velocity V] [progress N|off] [progress_wall T|off]
// fix ID group coupling/pcdd transport inprocess [porosity ...] [drag_law ...] ...
//
// The DEM participant of a pcdd CFD-DEM coupling. Every coupling step (n = Δt_CFD/Δt_DEM DEM
// steps, agreed at the handshake) it passes the state of the group's particles to the CFD side,
// gets β, u and ∇p at each particle, applies drag analytically in every DEM step
// (pcdd::analytic_drag_step, stable for any Δt/τ) plus −V_p ∇p, and returns each particle's
// drag impulse over the coupling step. The CFD side is a coupling::CfdInProcess (pcdd/coupling/cfd_in_process.hpp):
//   transport socket: SocketCfd (socket_cfd.h), rank 0 talks to a CFD program over a socket,
//     particle data gathered to it and the replies scattered back;
//   transport inprocess: the object the solver that created this LIGGGHTS instance attached
//     (pcdd::liggghts::attach_in_process_cfd); each rank passes its own particles, no gather.
// The velocity state is exact and restart-invariant (the scheme at the top of the .cpp); restart
// files also get, per particle, the forces and torque of the last step of the run that wrote
// them, which the first run after read_restart uses ("Resume" in the .cpp).
// Global vector: [1..3] total drag impulse applied to the particles [N s], [4] coupling
// steps exchanged (both kept in restart files). At start-up it checks the DEM step against the
// contact time and the vdW time scale at H0, and the coupling interval against the particle
// relaxation time (fix_coupling_pcdd_checks.cpp); long runs print progress lines.
// Doc: liggghts-plugin/doc/fix_coupling_pcdd.txt
#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "fix.h"
#include "pcdd/coupling/exchange_data.hpp"
#include "pcdd/drag_half_steps.hpp"
#include "fix_coupling_pcdd_options.hpp"

namespace pcdd::coupling {
class CfdInProcess;
}  // namespace pcdd::coupling

namespace pcdd::liggghts {

using coupling::CfdInProcess;

class FixCouplingPcdd : public LAMMPS_NS::Fix {
 public:
  FixCouplingPcdd(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
  ~FixCouplingPcdd() override;

  int setmask() override;
  void init() override;
  void setup(int vflag) override;
  void post_force(int vflag) override;
  void end_of_step() override;
  double compute_vector(int i) override;
  void write_restart(FILE* fp) override;
  void restart(char* buf) override;
  // Per-atom restart record: the forces and torque of the last step of the run that wrote the
  // file, and the state they belong to (see "Resume" at the top of the .cpp).
  int pack_restart(int i, double* buf) override;
  void unpack_restart(int nlocal, int nth) override;
  int size_restart(int i) override;
  int maxsize_restart() override;

  void grow_arrays(int nmax) override;
  void copy_arrays(int i, int j, int delflag) override;
  void set_arrays(int i) override;
  int pack_exchange(int i, double* buf) override;
  int unpack_exchange(int nlocal, double* buf) override;
  double memory_usage() override;

  // Local particle i is about to be deleted (fix riser/feed): its drag impulse of the open
  // coupling step is kept and sent with the step's momentum, so the gas still receives it.
  void particle_removed(int i);

 private:
  // Per-atom state, in two parts that travel with the atoms between ranks (grow_arrays ...
  // unpack_exchange). What every DEM step reads and writes is pcdd::DragHalfSteps
  // (core/include/pcdd/drag_half_steps.hpp): the gas data of the open coupling step as arrays
  // in LIGGGHTS' atom order, the impulse accumulated over it and the force of the next half
  // kick; each step is one pass over them and LIGGGHTS' v and f, and end_of_step one copy.
  // data_ holds what is read once per coupling step or run.
  // Columns of data_ (read once per run): at the last step of a run the forces F_o of its
  // post_force (kO*), and at its end_of_step the torque (kT*), position (kX*), velocity v_j
  // (kS*) and angular velocity (kW*), kStored = 1: the state the forces belong to. These go to
  // restart files; kStored = 2 marks values read from one.
  enum Column {
    kOx, kOy, kOz, kTx, kTy, kTz, kXx, kXy, kXz, kSx, kSy, kSz, kWx, kWy, kWz, kStored, kColumns
  };
  // Per-atom values pack_exchange moves: data_'s columns, drag_'s, gas_source_.
  static constexpr int kExchangeValues = kColumns + DragHalfSteps::kValuesPerParticle + 1;
  static constexpr double kNoGasData = -1.0;
  enum Stored { kNone = 0, kThisRun = 1, kFromFile = 2 };
  void handshake();
  // Setup of a run resumed from a restart file at the step it was written: the stored F_o and
  // torque replace the ones LIGGGHTS' setup computed, for the particles whose state is unchanged.
  void use_stored_forces();
  void drag_step(bool left_half, bool right_half);
  // LIGGGHTS' per-atom x, v or f as the one block of 3 doubles per atom it is (checked).
  double* flat_per_atom(double** array) const;
  // range(first, last) for each run of consecutive local atoms of the group.
  template <class Range>
  void for_group_ranges(Range range) const;
  // The state sent to the CFD side: positions and v_j (v, after a left half too).
  void exchange_state();
  void send_momentum();
  // This rank's drag impulse of the run so far: closed coupling steps and the open one.
  void run_impulse(double total[3]) const;
  // Runs `call` (a CFD call) on every rank; "" if it succeeded on all ranks, else the message
  // of the lowest rank where it threw (the same on every rank).
  std::string collective(const std::function<void()>& call);
  // Start-up checks (after the handshake): DEM step vs contact time and vdW time scale.
  void check_dem_step();
  // After the first reply: coupling interval vs the shortest relaxation time m/β.
  void check_relaxation_time();
  // One time-scale check: info line, and a warning or (check error) an ERROR when violated.
  void check_limit(const std::string& limit, const std::string& symbol, double time_scale,
                   const std::string& how, double advised_steps, double stop_steps,
                   const std::string& why_stop);
  void info(const std::string& line) const;  // rank 0: screen and log file
  void maybe_print_progress();
  double particle_mass(int i) const;
  const double* porosity_values() const;
  // Every rank: tells the CFD side why this side stops, then ERROR.
  [[noreturn]] void fail(const std::string& message);

  using Transport = CouplingPcddOptions::Transport;
  using CheckMode = CouplingPcddOptions::CheckMode;
  const CouplingPcddOptions opt_;  // the keywords
  std::unique_ptr<CfdInProcess> socket_;  // transport socket: owned here
  CfdInProcess* cfd_ = nullptr;           // the CFD side (socket_, or the solver's object)
  std::string peer_name_;                 // for messages: the endpoint or "the in-process CFD solver"
  bool relaxation_checked_ = false;
  double run_wall_start_ = 0.0;   // MPI_Wtime at the setup of the current run
  double last_progress_wall_ = 0.0;

  bool coupled_ = false;
  double dem_dt_ = 0.0;
  int steps_per_coupling_ = 0;
  bool use_kernel_porosity_ = false;

  bool have_interval_ = false;  // gas data of an open coupling step are in data_
  int halves_done_ = 0;         // DEM half steps done in the open coupling step (2 per step)
  long coupling_steps_ = 0;
  long stored_step_ = -1;    // step of the kStored values of this process (-1: none)
  long restored_step_ = -1;  // step of the values read from a restart file (-1: none or used)
  // This rank's share of the drag impulse of the closed coupling steps (the run's total:
  // run_impulse).
  double closed_impulse_[3] = {0.0, 0.0, 0.0};

  double** data_ = nullptr;
  pcdd::DragHalfSteps drag_;     // per atom (nmax)
  // Per atom (nmax): the rank that passed the particle's state to the CFD side in the open
  // coupling step, kNoGasData if it got no gas data in it (created since, or no step open).
  std::vector<double> gas_source_;
  bool pending_force_ = false;  // end_of_step sets f to drag_.next_force()
  // Per-step buffers, members so that their storage is reused from step to step.
  std::vector<int> local_;                         // exchange_state: local index per particle
  coupling::ParticleState state_;                  // the state sent to the CFD side
  coupling::FluidAtParticles fluid_;               // its reply
  std::vector<double> f_gas_;                      // −V_p ∇p of each particle of the reply
  coupling::ExchangedMomentum momentum_;           // send_momentum: the step's impulses
  std::vector<int> momentum_source_;               // and the rank that sent each state
  std::vector<std::int64_t> removed_tags_;  // particles deleted during the open coupling step,
  std::vector<double> removed_impulse_;     // their drag impulses (3 per particle)
  std::vector<int> removed_source_;         // and the ranks that sent their state
};

}  // namespace pcdd::liggghts
