#pragma once
// Particles from a LIGGGHTS instance the gas solver created on its own ranks (issue 5,
// in-process transport): the CFD side of pcdd::coupling::CfdInProcess, and a ParticleSource
// for the solver's particle <-> mesh code.
//
// Control is inverted: the DEM's fix coupling/pcdd (transport inprocess) calls
//   advance(local)    -> the particles go to the ranks whose cells they overlap
//                        (ParticleDistribution); Steps::gas_step runs ONE gas step, during which
//                        the solver reads particles() (the copies on this rank) and hands back
//                        the gas at them through receive(); β, u, ∇p return to each particle's
//                        DEM rank, in the order the DEM gave them;
//   exchanged(local)  -> the impulses go, by id, to every copy (impulse_received());
//                        Steps::finish_step completes the gas step (deferred correction,
//                        records, writing).
// Plain C++ and MPI (no OpenFOAM, no LIGGGHTS library): the solver injects its steps.
#include <mpi.h>

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "pcdd/foam/particle_distribution.hpp"
#include "pcdd/foam/particle_source.hpp"
#include "pcdd/coupling/cfd_in_process.hpp"

namespace pcdd {
namespace foam {

struct InProcessSettings {
  double cfd_time_step = 0.0;   // [s] the gas solver's fixed Δt
  std::string drag_law;         // pcdd::make_drag_law name the gas uses
  std::string porosity_source;  // "cell" or "kernel"
  // [s] the gas time at the start (runTime.value()), checked against the DEM's at the
  // handshake (CouplingSettings::start_time); NaN = not checked.
  // (Last, so that brace initialisers of the fields above still fit.)
  double start_time = std::numeric_limits<double>::quiet_NaN();
};

// What the solver does at the DEM's calls. All run collectively on every rank.
struct InProcessSteps {
  std::function<bool()> more_steps;      // the gas may take another step (runTime.run())
  std::function<std::string()> run_end;  // the gas run's end, for messages ("endTime 0.01 s")
  std::function<void()> first_particles; // before the first gas step: initial porosity
  std::function<void()> gas_step;        // one gas step, up to receive()
  std::function<void()> finish_step;     // the rest of the gas step, after the impulses
};

class InProcessParticleSource final : public ParticleSource, public coupling::CfdInProcess {
 public:
  // comm: the solver's ranks (= the DEM instance's); local_cells: this rank's cells' box;
  // dims 2 (quasi-2D slab: x-y) or 3.
  InProcessParticleSource(InProcessSettings settings, MPI_Comm comm, const RankBox& local_cells,
                          int dims);
  void set_steps(InProcessSteps steps) { steps_ = std::move(steps); }
  const DistributedParticles& distribution() const { return dist_; }

  // ParticleSource (this rank's copies)
  std::string describe() const override;
  const ParticleSet& particles(double time, double dt) override;
  void receive(const GasAtParticles& gas) override;
  const std::vector<Vec3>* impulse_received() const override { return &impulse_; }

  // coupling::CfdInProcess (called by the DEM)
  coupling::CouplingSettings handshake(const coupling::CouplingSettings& dem) override;
  void advance(const coupling::ParticleState& local, coupling::FluidAtParticles& out) override;
  void exchanged(const coupling::ExchangedMomentum& local) override;
  void finalize() override { finalized_ = true; }
  void abort(const std::string& why) noexcept override;

  // After the DEM input has run.
  long coupling_steps() const { return steps_done_; }   // completed (exchanged) steps
  bool mid_step() const { return in_step_; }           // advance() without exchanged()
  bool handshaken() const { return handshaken_; }
  bool finalized() const { return finalized_; }
  bool aborted() const { return aborted_; }
  const std::string& abort_reason() const { return abort_reason_; }
  int dem_steps_per_coupling() const { return steps_per_coupling_; }

 private:
  InProcessSettings settings_;
  InProcessSteps steps_;
  ParticleDistribution dist_;
  bool handshaken_ = false, in_step_ = false, finalized_ = false, aborted_ = false;
  bool have_gas_ = false;
  std::string abort_reason_;
  int steps_per_coupling_ = 0;
  long steps_done_ = 0;
  std::vector<std::int64_t> local_ids_;  // the DEM's particles of this step (origin order)
  ParticleSet set_;                      // copies on this rank
  GasAtParticles gas_;                   // per copy, from receive()
  std::vector<Vec3> impulse_;            // per copy
  // Per-step buffers, members so that each coupling step reuses their storage.
  std::vector<double> radius_;      // per origin: d / 2
  std::vector<double> packed_;      // per origin: kStateFields numbers (x, v, d, ε)
  std::vector<double> per_copy_;    // the state, then β u ∇p, then the impulses, per copy
  std::vector<double> per_origin_;  // β u ∇p, then the impulses, per origin
};

}  // namespace foam
}  // namespace pcdd
