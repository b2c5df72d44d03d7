#pragma once
// fix ID group porosity/kernel h H [kernel quintic|wendlandC2|wendlandC4] [every N] [dim 2|3]
//     [normal x|y|z] [thickness T]
//     [lambda calibrate|VALUE] [fill PHI] [floor EPS] [wall xplane|yplane|zplane P]
//     [wall zcylinder R CX CY]
//
// Per-particle kernel porosity ε_i of doc/design.md §1.1, computed by pcdd::core's
// KernelPorosityEstimator from the positions of the local particles and their ghosts, with
// the smoothing kernel named by 'kernel' (default quintic; pcdd/kernel_registry.hpp).
// Per-atom vector f_ID (dump custom, other fixes); global vector f_ID[1] = λ,
// f_ID[2] = clamps at the last evaluation, f_ID[3] = clamps in total.
// When: ε_i is evaluated with the current positions in pre_force of every step whose number is
// a multiple of `every` (update->ntimestep % every == 0: the same steps after a restart), so a
// fix that reads f_ID in post_force of that step (fix coupling/pcdd) gets this step's values;
// between evaluation steps f_ID holds the last evaluation's values. setup_pre_force evaluates
// too when the step of a run's setup is an evaluation step, or when no values exist yet.
// Restart: the global state (λ, clamp counts, the step of the last evaluation) and per atom
// ε_i are written by write_restart and restored when a fix of the same ID and style is defined
// after read_restart: a resumed run is neither recalibrated nor re-evaluated off the steps the
// uninterrupted run evaluates at, so it has bitwise the uninterrupted run's ε_i (serial).
// Checks (any run): h against the group's mean diameter and λ against [0.1, 10] once there
// are particles (WARNINGs), non-finite positions at each evaluation (ERROR naming the
// particle), particles lost by LIGGGHTS (particle_state_checks.hpp).
// Doc: liggghts-plugin/doc/fix_porosity_kernel.txt
#include <memory>
#include <string>
#include <vector>

#include "fix.h"
#include "particle_state_checks.hpp"
#include "pcdd/porosity_estimator.hpp"

namespace pcdd::liggghts {

class FixPorosityKernel : public LAMMPS_NS::Fix {
 public:
  FixPorosityKernel(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
  ~FixPorosityKernel() override;

  int setmask() override;
  void init() override;
  void setup_pre_force(int vflag) override;
  void pre_force(int vflag) override;
  void setup_pre_exchange() override;
  void pre_exchange() override;
  void setup_pre_neighbor() override;
  void pre_neighbor() override;
  void post_run() override;
  double compute_vector(int i) override;
  double extend_cut_ghost() override;
  void write_restart(FILE* fp) override;
  void restart(char* buf) override;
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

 private:
  struct PendingWall {
    char kind;  // 'x', 'y', 'z' plane, or 'c' (z-cylinder)
    double position, cx, cy;
  };
  void evaluate();
  void store_porosity(std::size_t n_eval, bool gathered);
  void check_ghost_cutoff() const;
  bool ghosts_needed() const;
  std::string support_text() const;  // "3h (quintic)"  // some direction has ghost atoms (MPI neighbours, periodicity)
  double filling_ratio_from_box() const;
  void warn_if_out_of_range();  // h vs the mean diameter, λ; once, at the first evaluation with particles
  PorosityOptions options_;
  std::vector<PendingWall> walls_;
  std::unique_ptr<KernelPorosityEstimator> estimator_;

  bool calibrate_ = true;
  double lambda_ = 0.0;
  bool lambda_known_ = false;
  double fill_ = -1.0;  // < 0: from the box (total solid volume / bed volume)

  double* porosity_ = nullptr;  // per atom, travels with the atoms
  long clamped_last_ = 0;
  long clamped_total_ = 0;
  long evaluations_ = 0;
  // The per-atom values are those of the last evaluation step (or 1 for atoms created since),
  // as in an uninterrupted run: false only before the first evaluation and after a restart
  // whose file holds no per-atom values of this fix.
  bool values_current_ = false;
  long last_eval_step_ = -1;  // update->ntimestep of the last evaluation, -1: none
  bool warned_clamp_ = false;
  bool ranges_checked_ = false;
  LostParticleCounter lost_;

  std::vector<double> xyz_, diameters_, sums_;  // xyz_, diameters_: a group other than all
  std::vector<int> local_index_;
  PorosityResult result_;  // reused between evaluations
};

}  // namespace pcdd::liggghts
