#pragma once
// Where the gas solver's particles come from (issue 4): a fixed bed read from a file now, the
// LIGGGHTS coupling later. Plain C++17 with no OpenFOAM types, so that the coupling layer can
// implement it without OpenFOAM's headers.
//
// Parallel convention: every process sees the SAME list of particles (replicated). Each process
// deposits onto, and interpolates from, its own cells only; per-particle results are summed over
// processes by the solver, so the result does not depend on the decomposition.
#include <array>
#include <cstddef>
#include <string>
#include <cstdint>
#include <vector>

namespace pcdd {
namespace foam {

using Vec3 = std::array<double, 3>;

// The particles the gas sees at one instant.
struct ParticleSet {
  std::vector<Vec3> position;   // centre [m]
  std::vector<Vec3> velocity;   // v_i [m/s]
  std::vector<double> diameter; // d_i [m]
  // Kernel porosity ε_i (doc/design.md §1.1) when the source computes it (e.g. LIGGGHTS); empty
  // otherwise. Used when a drag law is fed "porosity kernel".
  std::vector<double> kernel_porosity;
  // The source's particle ids (the DEM's atom ids) when it has them; empty otherwise.
  std::vector<std::int64_t> id;
  // Bumped by the source whenever positions or diameters change, so that the gas side
  // recomputes overlaps only then (a fixed bed keeps 0).
  std::size_t revision = 0;
  // Bumped by the source whenever the particles themselves may differ from the last set (one
  // added or removed, the order changed): the same value means the same particles in the same
  // order, with new positions. A fixed bed keeps 0. (The concurrent coupling scheme reuses the
  // gas at the last step's particles only then: pcddFoam/updateParticles.H.)
  std::size_t membership = 0;

  std::size_t size() const { return diameter.size(); }
};

// What the gas gives back per particle (same order as the ParticleSet).
struct GasAtParticles {
  std::vector<Vec3> gas_velocity;  // u_i, overlap-weighted cell average [m/s]
  std::vector<Vec3> grad_p;        // ∇p at the particle [Pa/m] (force −V_i ∇p is the DEM's job)
  std::vector<double> porosity;    // ε at the particle as fed to the drag law
  std::vector<double> beta;        // β_i [kg/s]
};

class ParticleSource {
 public:
  virtual ~ParticleSource() = default;
  virtual std::string describe() const = 0;
  // Advance to the gas solver's time `time` (end of the coming gas step of length dt) and
  // return the particles to use for it. A fixed bed returns the same set every time.
  virtual const ParticleSet& particles(double time, double dt) = 0;
  // The gas solution at the particles after the step (the coupling sends it to the DEM).
  virtual void receive(const GasAtParticles& gas) = 0;
  // The concurrent coupling scheme (pcdd/coupling/coupling_scheme.hpp) splits receive() in
  // two: send_gas() before the gas solve, with the gas at the particles at the START of the
  // step (beta, gas_velocity, grad_p), so that the DEM integrates the interval while the gas
  // solves it; await_impulses() after the solve, which waits for the DEM's impulses of the
  // step (impulse_received()). Only a source whose DEM runs in another program can overlap
  // with the gas (the socket source); the others throw std::logic_error from both calls.
  virtual void send_gas(const GasAtParticles& gas);
  virtual void await_impulses();
  // The drag impulse each particle of the last particles() set actually received over the
  // step just ended [N s] (same order), or nullptr when the source does not move its
  // particles (a fixed bed). The gas solver returns the difference to what its implicit drag
  // removed in the next step (deferred correction: momentum conserved over a run).
  virtual const std::vector<Vec3>* impulse_received() const { return nullptr; }
  // End of the run (orderly goodbye to a coupling peer); throws on a fault.
  virtual void finish() {}
};

}  // namespace foam
}  // namespace pcdd
