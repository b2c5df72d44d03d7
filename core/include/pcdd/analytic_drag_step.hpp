#pragma once
// Advance a particle's velocity over one DEM step under drag, exactly. With the other forces
// F_o (contact, cohesion, gravity, pressure gradient) held constant over the step,
//     m dv/dt = β (u − v) + F_o
// has the solution  v(t+Δt) = v_∞ + (v − v_∞) e^(−Δt/τ),  v_∞ = u + F_o/β,  τ = m/β.
// It is stable for any Δt/τ (a stiff drag, τ below the step, needs no smaller step), and the drag
// impulse it returns is exactly what the particle received, so the gas can be given its
// negative and momentum is conserved to round-off. Computed with expm1 so that β → 0
// recovers the explicit update v + F_o Δt/m without cancellation.
namespace pcdd {

struct DragStep {
  double velocity;       // v(t + Δt), one component
  double drag_impulse;   // ∫ β (u − v) dt over the step [N s]
};

// One component. mass > 0, beta >= 0, dt > 0 (not checked here: this is the per-particle,
// per-step hot path; adapters validate their inputs once).
inline DragStep analytic_drag_step(double v, double u, double beta, double other_force,
                                   double mass, double dt);

// The same step in two parts, for a caller that makes many steps with the same β, mass and Δt
// (a DEM particle over one coupling step): the factor φ = (1 − e^(−βΔt/m)) / (βΔt/m) depends
// on those three only (one expm1 and a division), the rest is a few products. The split is
// the same arithmetic on the same inputs, so
//     analytic_drag_step(v, u, β, F_o, m, Δt, analytic_drag_factor(β, m, Δt))
// is bitwise analytic_drag_step(v, u, β, F_o, m, Δt).
inline double analytic_drag_factor(double beta, double mass, double dt);
inline DragStep analytic_drag_step(double v, double u, double beta, double other_force,
                                   double mass, double dt, double factor);

}  // namespace pcdd

#include <cmath>

namespace pcdd {

// (1 − e^(−x))/x for small x by its series: the first omitted term x^5/720 is below 1.4e-18
// for x < kDragFactorSeriesLimit, under half an ulp, so it is expm1's value to round-off
// without expm1's call (a DEM half step against a riser particle's relaxation time: x ≈ 4e-5;
// the call was ≈ 2 % of the DEM at a 2e-6 s coupling interval, once per particle and step).
// Branch-free, for loops that take it for every particle and redo the few larger x.
constexpr double kDragFactorSeriesLimit = 1e-3;
inline double analytic_drag_factor_series(double x) {
  return 1.0 - x * (1.0 / 2 - x * (1.0 / 6 - x * (1.0 / 24 - x * (1.0 / 120))));
}

inline double analytic_drag_factor(double beta, double mass, double dt) {
  const double x = beta * dt / mass;  // Δt / τ
  // (1 − e^(−x))/x, exact as x → 0.
  if (x < kDragFactorSeriesLimit) return analytic_drag_factor_series(x);
  return -std::expm1(-x) / x;
}

inline DragStep analytic_drag_step(double v, double u, double beta, double other_force,
                                   double mass, double dt, double phi) {
  // v_new − v = (v_∞ − v)(1 − e^−x) = [β(u − v) + F_o] Δt/m · φ
  const double dv = (beta * (u - v) + other_force) * dt / mass * phi;
  const double v_new = v + dv;
  return {v_new, mass * dv - other_force * dt};
}

inline DragStep analytic_drag_step(double v, double u, double beta, double other_force,
                                   double mass, double dt) {
  return analytic_drag_step(v, u, beta, other_force, mass, dt,
                            analytic_drag_factor(beta, mass, dt));
}

}  // namespace pcdd
