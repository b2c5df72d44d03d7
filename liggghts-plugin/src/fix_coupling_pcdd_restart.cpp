// fix coupling/pcdd: restart files. The global record (completed coupling steps, the run's drag
// impulse, whether it was written inside a coupling step) and the per-atom record of the forces
// and torque of the last step of the run that wrote the file, with the state they belong to,
// which the setup of the first run after read_restart puts back (use_stored_forces; "Resume"
// at the top of fix_coupling_pcdd.cpp, doc/restart.md).
#include <mpi.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_coupling_pcdd.h"
#include "keyword_parsing.hpp"
#include "pcdd/number_text.hpp"
#include "restart_record.hpp"
#include "update.h"

using namespace LAMMPS_NS;

namespace pcdd::liggghts {
namespace {
constexpr const char* kStyle = "fix coupling/pcdd";
}  // namespace

void FixCouplingPcdd::use_stored_forces() {
  if (restored_step_ < 0) return;
  const long step = restored_step_;
  restored_step_ = -1;  // for this run only: later runs start from their own setup's forces
  const bool same_step = update->ntimestep == step;
  const int nlocal = atom->nlocal;
  const int* mask = atom->mask;
  double** x = atom->x;
  double** v = atom->v;
  double** f = atom->f;
  double** omega = atom->omega_flag ? atom->omega : nullptr;
  double** torque = atom->torque_flag ? atom->torque : nullptr;
  long counts[2] = {0, 0};  // [0] particles of the group, [1] of them with the stored forces
  for (int i = 0; i < nlocal; ++i) {
    double* row = data_[i];
    const bool stored = row[kStored] == kFromFile;
    row[kStored] = kNone;
    if (!(mask[i] & groupbit)) continue;
    ++counts[0];
    if (!stored || !same_step) continue;
    // The stored values belong to the state the file holds: a particle moved or given another
    // velocity since (set, velocity, displace_atoms...) keeps the forces of the setup.
    bool unchanged = true;
    for (int k = 0; k < 3; ++k)
      unchanged = unchanged && x[i][k] == row[kXx + k] && v[i][k] == row[kSx + k] &&
                  (!omega || omega[i][k] == row[kWx + k]);
    if (!unchanged) continue;
    for (int k = 0; k < 3; ++k) {
      f[i][k] = row[kOx + k];
      if (torque) torque[i][k] = row[kTx + k];
    }
    ++counts[1];
  }
  long all[2] = {0, 0};
  MPI_Allreduce(counts, all, 2, MPI_LONG, MPI_SUM, world);
  if (!same_step) {
    info("fix coupling/pcdd: the restart file holds the forces of step " + std::to_string(step) +
         ", this run starts at step " + std::to_string(update->ntimestep) +
         ": the first half kick uses the forces computed at the setup");
    return;
  }
  info("fix coupling/pcdd: the first half kick of step " + std::to_string(update->ntimestep + 1) +
       " uses the forces and torques stored in the restart file for " + std::to_string(all[1]) +
       " of " + std::to_string(all[0]) + " particles" +
       (all[1] == all[0] ? std::string()
                         : " (the others were created, moved or given another velocity since: "
                           "forces computed at the setup)"));
}

// Global restart state: the completed coupling steps and the total drag impulse (f_cpl[1..4]
// continue across a restart), and whether the file was written inside a coupling step. The
// per-atom data of an open coupling step are not written: a coupled restart is meaningful only
// at a coupling-step boundary, where there are none (the CFD side restarts at its own step).
namespace {
// Version of the list below. Layout 3 is layout 2's list in a checked record (restart_record:
// size and checksum); layouts 1 (no stored step, no per-atom forces) and 2 are still read.
constexpr double kRestartLayout = 3.0;
constexpr int kRestartValues = 8;
// Per-atom record: {length, stored (0/1), F_o[3], torque[3], x[3], v[3], omega[3], check}: the
// check (per_atom_check of the tag and the 16 values before it) since layout 3; 17 values before.
constexpr int kPeratomValues = 18;
constexpr int kPeratomValuesLayout2 = 17;
}  // namespace

void FixCouplingPcdd::write_restart(FILE* fp) {
  double mine[3], impulse[3] = {0.0, 0.0, 0.0};
  run_impulse(mine);
  MPI_Reduce(mine, impulse, 3, MPI_DOUBLE, MPI_SUM, 0, world);
  if (have_interval_ && comm->me == 0)
    error->warning(FLERR, (std::string(kStyle) + ": restart file written inside a coupling step (" +
                           std::to_string(halves_done_ / 2) + " of " +
                           std::to_string(steps_per_coupling_) +
                           " DEM steps done): its gas data are not in the file, so a run resumed "
                           "from it starts a new coupling step there and is not the uninterrupted "
                           "run; write restart files after a whole number of coupling steps").c_str());
  if (comm->me != 0) return;
  // The stored per-atom forces are those of the current step only if it ended a run here.
  const double stored = stored_step_ == update->ntimestep ? static_cast<double>(stored_step_) : -1.0;
  const double list[kRestartValues] = {kRestartLayout, static_cast<double>(coupling_steps_),
                                       impulse[0], impulse[1], impulse[2],
                                       have_interval_ ? 1.0 : 0.0,
                                       static_cast<double>(halves_done_), stored};
  write_restart_record(fp, static_cast<std::uint32_t>(kRestartLayout), list, sizeof list);
}

void FixCouplingPcdd::restart(char* buf) {
  const double* list = reinterpret_cast<const double*>(buf);
  if (has_restart_record_header(buf)) {
    try {
      list = reinterpret_cast<const double*>(open_restart_record(
          buf, static_cast<std::uint32_t>(kRestartLayout), kRestartValues * sizeof(double)));
    } catch (const RestartRecordError& e) {
      fatal(error, std::string(kStyle) + " (ID " + id + "): its restart data are damaged or of "
                                         "another version: " + e.what());
    }
    if (list[0] != kRestartLayout)
      fatal(error, std::string(kStyle) + " (ID " + id + "): its checked restart record holds layout " +
                       number_text(list[0]) + ", expected " + number_text(kRestartLayout));
  } else if (list[0] != 2.0 && list[0] != 1.0) {
    fatal(error, std::string(kStyle) + ": the restart file holds the state of another version "
                                       "of this fix (layout " + std::to_string(list[0]) +
                     ", expected 1, 2 or " + std::to_string(kRestartLayout) + ")");
  }
  restored_step_ = list[0] != 1.0 ? static_cast<long>(list[7]) : -1;
  coupling_steps_ = static_cast<long>(list[1]);
  // The totals so far belong to rank 0's share (f_cpl sums the shares of all ranks).
  for (int k = 0; k < 3; ++k) closed_impulse_[k] = comm->me == 0 ? list[2 + k] : 0.0;
  if (list[5] != 0.0 && comm->me == 0)
    error->warning(FLERR, (std::string(kStyle) + ": the restart file was written inside a "
                           "coupling step: this run starts a new coupling step at its first "
                           "step, so it is not the continuation of the uninterrupted run").c_str());
}

int FixCouplingPcdd::pack_restart(int i, double* buf) {
  const double* row = data_[i];
  buf[0] = kPeratomValues;
  buf[1] = row[kStored] == kThisRun && stored_step_ == update->ntimestep ? 1.0 : 0.0;
  for (int k = 0; k < 3; ++k) {
    buf[2 + k] = row[kOx + k];
    buf[5 + k] = row[kTx + k];
    buf[8 + k] = row[kXx + k];
    buf[11 + k] = row[kSx + k];
    buf[14 + k] = row[kWx + k];
  }
  buf[17] = per_atom_check(static_cast<std::int64_t>(atom->tag[i]), buf + 1, kPeratomValues - 2);
  return kPeratomValues;
}

void FixCouplingPcdd::unpack_restart(int nlocal, int nth) {
  const double* extra = atom->extra[nlocal];
  int m = 0;
  for (int k = 0; k < nth; ++k) m += static_cast<int>(extra[m]);
  const int length = static_cast<int>(extra[m]);
  if (length != kPeratomValues && length != kPeratomValuesLayout2)
    fatal(error, std::string(kStyle) + ": the restart file holds per-atom records of " +
                     std::to_string(length) + " values for this fix, expected " +
                     std::to_string(kPeratomValues) + " (or " + std::to_string(kPeratomValuesLayout2) +
                     " of an older build): another version of the fix, or a damaged file");
  if (length == kPeratomValues &&
      per_atom_check(static_cast<std::int64_t>(atom->tag[nlocal]), extra + m + 1, kPeratomValues - 2) !=
          extra[m + kPeratomValues - 1])
    fatal(error, std::string(kStyle) + " (ID " + id + "): the restart record of particle ID " +
                     std::to_string(static_cast<long long>(atom->tag[nlocal])) +
                     " fails its check: the restart file is damaged");
  double* row = data_[nlocal];
  row[kStored] = extra[m + 1] == 1.0 ? kFromFile : kNone;
  for (int k = 0; k < 3; ++k) {
    row[kOx + k] = extra[m + 2 + k];
    row[kTx + k] = extra[m + 5 + k];
    row[kXx + k] = extra[m + 8 + k];
    row[kSx + k] = extra[m + 11 + k];
    row[kWx + k] = extra[m + 14 + k];
  }
}

int FixCouplingPcdd::size_restart(int /*i*/) { return kPeratomValues; }

int FixCouplingPcdd::maxsize_restart() { return kPeratomValues; }

}  // namespace pcdd::liggghts
