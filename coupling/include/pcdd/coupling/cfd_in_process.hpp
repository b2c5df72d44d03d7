#pragma once
// The CFD side as the DEM's fix coupling/pcdd sees it, for the in-process coupling (and the
// socket's DEM end, which implements the same interface). Only coupling types: the solver
// implements it without LIGGGHTS; liggghts-plugin/include/pcdd_liggghts/in_process.hpp
// attaches an object to a LIGGGHTS instance.
//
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
#include <string>

#include "pcdd/coupling/coupling_settings.hpp"
#include "pcdd/coupling/exchange_data.hpp"

namespace pcdd::coupling {

class CfdInProcess {
 public:
  virtual ~CfdInProcess() = default;
  // Handshake: the DEM's settings (role "dem") in, the agreed settings out (the rules of
  // pcdd::agree_settings). Called once, before the first advance(). The fix checks the
  // result against its own settings by the same rules (the role field is ignored). The DEM's
  // start_time is step number x Δt_DEM; a CFD side that sets its own gets the start-time check.
  virtual CouplingSettings handshake(const CouplingSettings& dem) = 0;
  // One coupling step: this rank's particles at the start of the step (ids, x, v, d, ε_i).
  // The gas advances by Δt_CFD; `out` gets β, u and ∇p (and the ids) for the SAME particles in
  // the SAME order, every field overwritten. The caller keeps `out` from step to step, so that
  // its storage is reused (a coupling step allocates nothing once the sizes have been seen);
  // after a throw its contents are unspecified.
  virtual void advance(const ParticleState& local, FluidAtParticles& out) = 0;
  // After the step's n DEM steps: the drag impulse each of this rank's particles received,
  // including particles deleted during the step (ids in any order).
  virtual void exchanged(const ExchangedMomentum& local) = 0;
  // Orderly end of the DEM side (the fix is destroyed after its last coupling step).
  virtual void finalize() = 0;
  // The DEM side stops because of an error; the CFD side must not wait for more steps.
  virtual void abort(const std::string& why) noexcept = 0;
};

}  // namespace pcdd::coupling
