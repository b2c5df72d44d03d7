#pragma once
// The DEM side's drag over one coupling step, for all the particles of one DEM process: the gas
// data each holds for the step, kept as arrays indexed like the DEM's own per-atom arrays, and
// the analytic half steps every DEM step makes with them (doc/design.md §3.2). Free of
// LIGGGHTS: fix coupling/pcdd keeps one DragHalfSteps, moves its entries with the atoms, and
// calls the passes below on LIGGGHTS' v and f in place.
//
// A DEM step j is two analytic half steps of h = Δt/2 around t_j, with the other forces of
// step j held over both, as velocity Verlet holds f over its two half kicks: F_raw (contact,
// cohesion, gravity, walls: LIGGGHTS' f) and f_gas = −V_p ∇p. Each half step solves
// m dv/dt = β (u − v) + F_raw + f_gas exactly (pcdd::analytic_drag_step): with the factor
// φ = analytic_drag_factor(β, m, h) folded into gain = φ h / m,
//     Δv = gain (β (u − v) + F_raw + f_gas) = c − a v + gain F_raw,
//     c = gain (β u + f_gas),  a = gain β,
// and the drag impulse the particle received is m Δv − (F_raw + f_gas) h.
//
// Why this form: the per-step pass is bound by memory traffic, not arithmetic (bench/coupled,
// session 12: 8230 particles are ≈ 2 MB of per-step data, beyond the core's cache). So what it
// reads per particle is what changes it: c (3 values), a, gain, the mass, the accumulated
// impulse, LIGGGHTS' v and f; β, u and f_gas themselves are read once per coupling step. The
// impulse is accumulated without its constant part −f_gas h per half step, which impulse() adds
// when it is read; and a pass leaves v at the velocity it computed and f = 0, so LIGGGHTS'
// final half kick (v += Δt/2 f/m) keeps v exactly and only the force of the next half kick has
// to be set after it (next_force(), see fix_coupling_pcdd.cpp).
//
// Index ranges [first, last) are particle indices; v and f are 3-per-particle arrays in the
// same order (LIGGGHTS' atom->v[0], atom->f[0]); mass holds each particle's mass.
#include <cstddef>
#include <vector>

namespace pcdd {

class DragHalfSteps {
 public:
  // Per-particle values an entry holds (pack/unpack, and the fix's exchange buffers).
  static constexpr int kValuesPerParticle = 19;

  // Storage for n particles. Entries added have no gas data.
  void resize(std::size_t n);
  // The half step h = Δt_DEM/2 the gains are for (set before the first pass; setting another
  // value recomputes nothing: the fix refuses a changed time step).
  void set_half_step(double h) { h_ = h; }
  double half_step() const { return h_; }

  // Gas data of particle i for the coupling step (β ≥ 0 [kg/s], u [m/s], f_gas = −V_p ∇p [N])
  // and its mass m [kg]; its impulse starts again at 0.
  void set_gas(std::size_t i, double beta, const double* u, const double* f_gas, double m);
  // The same for the `count` particles first, first + 1, ...: beta, u and f_gas hold their
  // values from index 0 (u and f_gas 3 per particle), mass is indexed by particle. One
  // vectorised pass (the DEM's coupling step; per particle the values of set_gas).
  void set_gas(std::size_t first, std::size_t count, const double* beta, const double* u,
               const double* f_gas, const double* mass);
  // No gas data (a particle created inside a coupling step): free motion under F_raw, no
  // impulse, until the next set_gas. The gain is computed at the next pass (mass unknown here).
  void clear(std::size_t i);
  // Recomputes the gain, a and c of the particles in [first, last) whose mass is no longer the
  // one their gain was computed for (a new particle, or one another fix changed). Cheap when
  // none did: one compare per particle. Every pass below calls it first.
  void refresh_gains(std::size_t first, std::size_t last, const double* mass);

  // Both half steps of one DEM step inside a coupling step, from v = v_A (after the first
  // Verlet half kick) and f = F_raw: v becomes v_j (the velocity at t_j), f becomes 0 and
  // next_force() the force m (v_R − v_j)/h of the next first half kick.
  void both_halves(std::size_t first, std::size_t last, const double* mass, double* v, double* f);
  // The left half only, from v = v_A and f = F_raw: v becomes v_j, f becomes 0, and
  // next_force() keeps F_raw for a right half of the same step (right_half_after_left).
  void left_half(std::size_t first, std::size_t last, const double* mass, double* v, double* f);
  // The right half of the step whose left half was left_half (possibly with new gas data set
  // in between): from v = v_j and F_raw in next_force(), which becomes the next half kick's force.
  void right_half_after_left(std::size_t first, std::size_t last, const double* mass,
                             const double* v);
  // The right half from a state (the setup of a run: v = v_j, f = F_raw): f becomes the force
  // of the next first half kick.
  void right_half(std::size_t first, std::size_t last, const double* mass, const double* v,
                  double* f);
  // Per particle, 3 values: the force the next first half kick uses, set by the passes above.
  const double* next_force() const { return next_force_.data(); }

  // The drag impulse particle i received over the coupling step so far, component k, after
  // `halves` half steps of it [N s].
  double impulse(std::size_t i, int k, long halves) const {
    return impulse_part_[3 * i + k] - static_cast<double>(halves) * h_ * f_gas_[3 * i + k];
  }
  double beta(std::size_t i) const { return beta_[i]; }

  // Moving entries with their particles.
  void copy(std::size_t from, std::size_t to);
  void pack(std::size_t i, double* buf) const;    // kValuesPerParticle values
  void unpack(std::size_t i, const double* buf);

 private:
  void compute_gain(std::size_t i, double m);
  double h_ = 0.0;
  // Read every step.
  std::vector<double> c_;             // gain (β u + f_gas), 3 per particle
  std::vector<double> a_;             // gain β
  std::vector<double> gain_;          // φ h / m
  std::vector<double> impulse_part_;  // Σ m Δv − F_raw h over the half steps, 3 per particle
  std::vector<double> next_force_;    // F_raw between a left and a right half; then f_R
  // Read once per coupling step, or when a mass changes.
  std::vector<double> gain_mass_;  // the m gain was computed for (0: not yet)
  std::vector<double> beta_;       // β [kg/s] (0: no gas data)
  std::vector<double> u_;          // gas velocity, 3 per particle [m/s]
  std::vector<double> f_gas_;      // −V_p ∇p, 3 per particle [N]
};

}  // namespace pcdd
