#pragma once
// Checks of the particle state that fix porosity/kernel and fix cohesion/hamaker make in any
// run, coupled or not (issue 13): non-finite positions, and particles LIGGGHTS loses.
#include <string>

#include "lmptype.h"

namespace LAMMPS_NS {
class Fix;
class LAMMPS;
}  // namespace LAMMPS_NS

namespace pcdd::liggghts {

// Stops with an ERROR naming the fix and the particle ID (the smallest such ID) if a local
// atom of the fix's group has a non-finite coordinate on any process. Collective (one
// MPI_Allreduce): error->all ends the run cleanly with exit status 1 where error->one's
// MPI_Abort would lose buffered output. `when` says where it was found.
void require_finite_positions(LAMMPS_NS::LAMMPS* lmp, const LAMMPS_NS::Fix& fix,
                              const std::string& when);

// Counts the particles LIGGGHTS loses: atoms outside the box along a fixed ('f') boundary,
// which Comm::exchange drops at the next neighbour-list build. LIGGGHTS 3.8 recounts
// atom->natoms in every exchange, and its 'thermo_modify lost' check (default 'ignore')
// compares the total with the one of the last thermo output, so neither natoms nor that
// check can tell a loss from a removal by a fix. The count is taken around the exchange:
//   before (pre_exchange): the atoms outside the box along a fixed boundary, and the total;
//   after (pre_neighbor): the total again.
// Lost = the atoms that were outside, at most the fall of the total across the exchange:
// a fix that runs after this one in pre_exchange and takes such a particle away to put it
// back (fix riser/feed re-feeds it at once) leaves the total unchanged and no loss counted.
// (One that keeps it waiting, or an insertion in the same step, can make the count too
// large or too small by those particles.) Shrink-wrapped boundaries lose nothing: the box
// grows before the exchange. Only the first of pcdd's counting fixes in the script counts
// (one report per run). Every call is collective.
class LostParticleCounter {
 public:
  // In Fix::init(): decides whether this fix is the one that counts.
  void init(LAMMPS_NS::LAMMPS* lmp, const LAMMPS_NS::Fix& fix);
  // In setup_pre_exchange: starts a run's count, then as before_exchange.
  void start_run(LAMMPS_NS::LAMMPS* lmp);
  void before_exchange(LAMMPS_NS::LAMMPS* lmp);                          // pre_exchange
  void after_exchange(LAMMPS_NS::LAMMPS* lmp, const LAMMPS_NS::Fix& fix);  // pre_neighbor
  // In post_run: a WARNING with the run's loss, if any.
  void end_run(LAMMPS_NS::LAMMPS* lmp, const LAMMPS_NS::Fix& fix);

 private:
  bool active_ = false;
  bool armed_ = false;                      // before_exchange seen, after_exchange not yet
  LAMMPS_NS::bigint outside_ = 0;           // outside the box before the exchange
  LAMMPS_NS::bigint total_before_ = 0;      // atoms before the exchange
  LAMMPS_NS::bigint count_at_start_ = -1;   // atoms at the start of the run
  LAMMPS_NS::bigint first_loss_step_ = -1;  // of this run
  long lost_run_ = 0;
};

}  // namespace pcdd::liggghts
