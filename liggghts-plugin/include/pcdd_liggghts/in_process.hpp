#pragma once
// The in-process transport of the pcdd coupling (issue 5): the CFD solver creates the LIGGGHTS
// instance on its own MPI ranks, attaches a CfdInProcess object to it, and runs the DEM input;
// `fix coupling/pcdd transport inprocess` calls that object instead of talking to a socket.
//
// Control flow (one program, one mpirun):
//   solver:  lmp = new LAMMPS(argc, argv, dem_comm); register_styles(lmp);
//            attach_in_process_cfd(lmp, &cfd); lmp->input->file("in.dem"); delete lmp;
//   DEM run: fix coupling/pcdd at the start of each coupling step calls cfd.advance() with
//            THIS RANK's particles, which runs one gas step and fills in the gas data at those
//            particles; after n DEM steps it calls cfd.exchanged() with the impulses; at the
//            end of the fix, cfd.finalize().
//
// Every call is COLLECTIVE over the DEM instance's ranks (all ranks call it in step, each with
// its own particles, possibly none). The CFD side moves each particle's data to the ranks that
// own the cells it overlaps and back — no rank gathers every particle. In serial the data
// pass through in order, so results are bitwise those of the socket transport.
//
// Errors: every method may throw pcdd::coupling::CouplingError (HandshakeMismatch for settings).
// A throw on one rank must be a throw on all ranks (the CFD side agrees on the outcome
// collectively), so that the fix can stop with an ERROR without hanging. (The fix also agrees on
// the outcome of each call over its ranks, so a throw on some ranks only still stops every rank,
// provided no rank is left waiting inside a collective operation of the CFD side.) After a throw
// the fix calls abort(why) on every rank and stops with LIGGGHTS' error->all (every rank exits
// with status 1); from its destructor (finalize failing) it calls abort(why) and MPI_Abort.
//
// When the calls happen (fix_coupling_pcdd.cpp has the time scheme):
//   handshake  once, in the setup of the first run that has the fix;
//   advance    at the start of each coupling step: in the setup of a run when no coupling step is
//              open, else in post_force of the DEM step that closes the previous one, right after
//              its exchanged(); the state is the one at that time (x_j, v_j);
//   exchanged  after the coupling step's n DEM steps; the impulses of the particles THIS RANK
//              passed to the step's advance() (the fix returns each impulse to that rank, though
//              particles move between DEM ranks within a step), any order, including particles
//              deleted during the step; particles created during it get no gas data and are not
//              in it. A run that ends inside a coupling step: exchanged() with the impulses so far
//              (with a warning) just before finalize();
//   finalize   in the fix's destructor (the instance deleted, `clear` or `unfix`), if the
//              handshake succeeded.
#include "pcdd/coupling/cfd_in_process.hpp"

namespace LAMMPS_NS {
class LAMMPS;
}

namespace pcdd::liggghts {

// The CFD object of an instance (nullptr = none attached). The solver keeps ownership; it must
// outlive the instance's fix coupling/pcdd (delete the LAMMPS instance first). The interface
// itself is coupling::CfdInProcess (coupling/include/pcdd/coupling/cfd_in_process.hpp).
void attach_in_process_cfd(LAMMPS_NS::LAMMPS* lmp, coupling::CfdInProcess* cfd);
coupling::CfdInProcess* in_process_cfd(LAMMPS_NS::LAMMPS* lmp);

}  // namespace pcdd::liggghts
