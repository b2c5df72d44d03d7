#pragma once
// The DEM side's drag over one coupling step, per particle: the gas data it holds for the step
// and the analytic half steps every DEM step makes with them (doc/design.md §3.2). Free of
// LIGGGHTS: fix coupling/pcdd keeps one ParticleGasData per atom and calls these in its loops.
//
// A DEM step j is two analytic half steps of h = Δt/2 around t_j, with the other forces F_o of
// step j (contact, cohesion, gravity, walls, and −V_p ∇p) held over both, as velocity Verlet
// holds f over its two half kicks. Each half step solves m dv/dt = β (u − v) + F_o exactly
// (pcdd::analytic_drag_step): with the factor φ = analytic_drag_factor(β, m, h) folded into
//     gain = φ h / m,   Δv = gain · (β (u − v) + F_o),
// and the drag impulse the particle received is m Δv − F_o h. β, u and ∇p are constant over
// the coupling step, so gain (one expm1 and a division) is computed once per particle and step.
#include "pcdd/analytic_drag_step.hpp"

namespace pcdd {

struct ParticleGasData {
  double beta;        // β [kg/s] (0: no gas data: free motion under F_o)
  double gain;        // φ h / m [s/kg]
  double mass;        // the m gain was computed for [kg] (0: not computed yet)
  double u[3];        // gas velocity at the particle [m/s]
  double f_gas[3];    // −V_p ∇p, the pressure-gradient force on the particle [N]
  double impulse[3];  // drag impulse accumulated over the coupling step [N s]
};

// The gain of a half step h for the particle's β and mass m (records m).
inline void set_half_step_gain(ParticleGasData& s, double m, double h) {
  s.gain = analytic_drag_factor(s.beta, m, h) * h / m;
  s.mass = m;
}

// One analytic half step of component k at `velocity` under F_o = f_raw + f_gas[k]: returns
// Δv and adds the drag impulse to the particle's and to `total` (the run's sum).
inline double drag_half_step(ParticleGasData& s, int k, double velocity, double f_raw, double m,
                             double h, double total[3]) {
  const double f_other = f_raw + s.f_gas[k];
  const double dv = s.gain * (s.beta * (s.u[k] - velocity) + f_other);
  const double impulse = m * dv - f_other * h;
  s.impulse[k] += impulse;
  total[k] += impulse;
  return dv;
}

// Both half steps of one DEM step with the same F_o (no exchange between them), from the
// velocity v_A after the first Verlet half kick. In: v_a, f (the forces F_o without f_gas).
// Out: f = the force that makes Verlet's final half kick give v_j, m (v_j − v_A)/h; v_j, the
// velocity at t_j; f_right = m (v_R − v_j)/h, the force of the next first half kick. The impulse
// of both halves is added to the particle's and to `total`. The arithmetic is that of two
// drag_half_step calls except that the impulse of both halves is summed before it is added
// (m (Δv_L + Δv_R) − 2h F_o).
inline void drag_both_halves(ParticleGasData& s, double m, double h, const double* v_a, double* f,
                             double v_j[3], double f_right[3], double total[3]) {
  const double gain = s.gain, beta = s.beta, m_over_h = m * (1.0 / h);
  for (int k = 0; k < 3; ++k) {
    const double u = s.u[k];
    const double f_other = f[k] + s.f_gas[k];
    const double dv_left = gain * (beta * (u - v_a[k]) + f_other);
    const double vj = v_a[k] + dv_left;
    const double dv_right = gain * (beta * (u - vj) + f_other);
    const double impulse = m * (dv_left + dv_right) - 2.0 * h * f_other;
    s.impulse[k] += impulse;
    total[k] += impulse;
    f[k] = m_over_h * dv_left;
    v_j[k] = vj;
    f_right[k] = m_over_h * dv_right;
  }
}

}  // namespace pcdd
