// The DEM side's half steps over a coupling step (pcdd/drag_half_steps.hpp) against the closed
// form of m dv/dt = β (u − v) + F_o with F_o held: v(t) = v_∞ + (v_0 − v_∞) e^(−t/τ),
// v_∞ = u + F_o/β, τ = m/β; the impulse they credit is the drag impulse ∫ β (u − v) dt of that
// solution. The passes are driven as LIGGGHTS' velocity Verlet drives fix coupling/pcdd:
// initial_integrate v += h f/m, the forces, the pass, final_integrate v += h f/m, end_of_step
// f = next_force().
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pcdd/drag_half_steps.hpp"

namespace {

using pcdd::DragHalfSteps;

// A riser particle (d = 54 µm, ρ = 930 kg/m³) in gas at 1.7 m/s upwards: β of the order of
// PCDD's at ε ≈ 0.9, gravity and a pressure-gradient force as F_o.
constexpr double kMass = 930.0 * 3.14159265358979323846 / 6.0 * 54e-6 * 54e-6 * 54e-6;
constexpr double kBeta = 2.6e-8;
constexpr double kDt = 2.5e-7, kH = kDt / 2;
const double kU[3] = {0.02, 1.7, 0.0};
const double kFGas[3] = {0.0, 3e-11, 0.0};  // −V_p ∇p
const double kFRaw[3] = {2e-12, -kMass * 9.81, 1e-12};

DragHalfSteps riser_particles(int n, double beta = kBeta) {
  DragHalfSteps d;
  d.set_half_step(kH);
  d.resize(n);
  for (int i = 0; i < n; ++i) d.set_gas(i, beta * (1.0 + 0.1 * i), kU, kFGas, kMass);
  return d;
}

// Closed form of one component after time t from v0.
double closed_velocity(double v0, int k, double beta, double t) {
  const double vinf = kU[k] + (kFRaw[k] + kFGas[k]) / beta;
  return vinf + (v0 - vinf) * std::exp(-t * beta / kMass);
}
double closed_drag_impulse(double v0, int k, double beta, double t) {
  // ∫ β (u − v) dt of the closed form = −F_o t + m (v_∞ − v_0)(1 − e^(−t/τ))
  const double f_o = kFRaw[k] + kFGas[k];
  const double vinf = kU[k] + f_o / beta;
  return -f_o * t + kMass * (vinf - v0) * -std::expm1(-t * beta / kMass);
}

TEST(DragHalfSteps, OneHalfStepIsTheAnalyticStep) {
  DragHalfSteps d = riser_particles(1);
  const double mass[1] = {kMass};
  double v[3] = {0.1, 0.0, -0.05}, f[3] = {kFRaw[0], kFRaw[1], kFRaw[2]};
  const double v0[3] = {v[0], v[1], v[2]};
  d.right_half(0, 1, mass, v, f);
  for (int k = 0; k < 3; ++k) {
    // Δv = (v_∞ − v_0)(1 − e^(−h/τ)), with expm1 (1 − e^(−x) itself would lose 5 digits here).
    const double vinf = kU[k] + (kFRaw[k] + kFGas[k]) / kBeta;
    const double exact = (vinf - v0[k]) * -std::expm1(-kH * kBeta / kMass);
    EXPECT_NEAR(f[k] * kH / kMass, exact, 1e-14 * std::abs(exact) + 1e-20) << "component " << k;
    EXPECT_NEAR(d.impulse(0, k, 1), closed_drag_impulse(v0[k], k, kBeta, kH),
                1e-12 * std::abs(closed_drag_impulse(v0[k], k, kBeta, kH)) + 1e-26);
  }
}

TEST(DragHalfSteps, ManyStepsFollowTheClosedForm) {
  // Two particles with different β; a run of 50 coupling steps of the riser's default interval
  // inside one set of gas data: setup (right half), Verlet steps, the last one a left half only.
  constexpr int n = 2;
  DragHalfSteps d = riser_particles(n);
  const double mass[n] = {kMass, kMass};
  std::vector<double> v = {0.1, 0.0, -0.05, -0.2, 0.5, 0.01}, f(3 * n);
  const std::vector<double> v0 = v;
  auto forces = [&] {
    for (int j = 0; j < 3 * n; ++j) f[j] = kFRaw[j % 3];
  };
  forces();
  d.right_half(0, n, mass, v.data(), f.data());
  const int steps = 80 * 50;
  for (int s = 1; s <= steps; ++s) {
    for (int j = 0; j < 3 * n; ++j) v[j] += kH * f[j] / kMass;  // initial_integrate
    forces();
    if (s < steps) d.both_halves(0, n, mass, v.data(), f.data());
    else d.left_half(0, n, mass, v.data(), f.data());
    for (int j = 0; j < 3 * n; ++j) {
      EXPECT_EQ(f[j], 0.0);
      v[j] += kH * f[j] / kMass;  // final_integrate: v stays exactly v_j
    }
    if (s < steps)
      for (int j = 0; j < 3 * n; ++j) f[j] = d.next_force()[j];  // end_of_step
  }
  const double t = steps * kDt;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      const double beta = kBeta * (1.0 + 0.1 * i), a = v0[3 * i + k];
      const double vinf = kU[k] + (kFRaw[k] + kFGas[k]) / beta;
      EXPECT_NEAR(v[3 * i + k], closed_velocity(a, k, beta, t),
                  1e-12 * (std::abs(vinf) + std::abs(a)))
          << "particle " << i << " component " << k;
      EXPECT_NEAR(d.impulse(i, k, 2 * steps), closed_drag_impulse(a, k, beta, t),
                  1e-10 * kMass * (std::abs(vinf) + std::abs(a)))
          << "particle " << i << " component " << k;
    }
}

TEST(DragHalfSteps, BothHalvesAreTheLeftAndRightHalfInOnePass) {
  DragHalfSteps a = riser_particles(3), b = riser_particles(3);
  const double mass[3] = {kMass, kMass, kMass};
  double va[9], fa[9], vb[9], fb[9];
  for (int j = 0; j < 9; ++j) {
    va[j] = vb[j] = 0.3 - 0.1 * j;
    fa[j] = fb[j] = kFRaw[j % 3] * (1.0 + j);
  }
  a.both_halves(0, 3, mass, va, fa);
  b.left_half(0, 3, mass, vb, fb);
  b.right_half_after_left(0, 3, mass, vb);
  for (int j = 0; j < 9; ++j) {
    EXPECT_EQ(va[j], vb[j]);  // v_j: the same arithmetic
    EXPECT_EQ(fa[j], 0.0);
    EXPECT_EQ(fb[j], 0.0);
    EXPECT_EQ(a.next_force()[j], b.next_force()[j]);
    // The impulse of both halves is summed before it is added: equal to round-off.
    EXPECT_NEAR(a.impulse(j / 3, j % 3, 2), b.impulse(j / 3, j % 3, 2),
                1e-15 * kMass * 2.0);
  }
}

TEST(DragHalfSteps, NoGasDataIsFreeMotion) {
  DragHalfSteps d;
  d.set_half_step(kH);
  d.resize(1);  // a new entry: no gas data
  const double mass[1] = {kMass};
  double v[3] = {0.0, 0.0, 0.0}, f[3] = {kFRaw[0], kFRaw[1], kFRaw[2]};
  d.both_halves(0, 1, mass, v, f);
  for (int k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(v[k], kFRaw[k] * kH / kMass);                        // v_j = v_A + h F/m
    EXPECT_DOUBLE_EQ(d.next_force()[k], kFRaw[k]);                        // f_R = F
    EXPECT_NEAR(d.impulse(0, k, 2), 0.0, 1e-15 * std::abs(kFRaw[k]) * kDt);
  }
}

TEST(DragHalfSteps, AChangedMassGetsItsOwnGain) {
  // Gains computed for m, then the particle's mass is 2m (another fix changed it): the pass
  // gives what gas data set for 2m give.
  DragHalfSteps a = riser_particles(1), b;
  b.set_half_step(kH);
  b.resize(1);
  b.set_gas(0, kBeta, kU, kFGas, 2.0 * kMass);
  const double mass[1] = {2.0 * kMass};
  double va[3] = {0.1, 0.2, 0.3}, fa[3] = {kFRaw[0], kFRaw[1], kFRaw[2]};
  double vb[3] = {0.1, 0.2, 0.3}, fb[3] = {kFRaw[0], kFRaw[1], kFRaw[2]};
  a.both_halves(0, 1, mass, va, fa);
  b.both_halves(0, 1, mass, vb, fb);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(va[k], vb[k]);
    EXPECT_EQ(a.next_force()[k], b.next_force()[k]);
  }
}

TEST(DragHalfSteps, GasDataOfManyParticlesAtOnceAreThoseSetOneByOne) {
  // Five particles from entry 2 on, one of them stiff (Δt/(2τ) = 0.02: the exact branch of the
  // analytic factor), the others as the riser's; the entries before are left alone.
  constexpr int n = 7, first = 2, count = 5;
  const double mass[n] = {kMass, kMass, kMass, 2 * kMass, kMass, 0.5 * kMass, kMass};
  const double beta[count] = {kBeta, 0.0, 0.02 * kMass / kH, 3 * kBeta, 0.5 * kBeta};
  double u[3 * count], f_gas[3 * count];
  for (int j = 0; j < 3 * count; ++j) {
    u[j] = kU[j % 3] * (1.0 + 0.1 * j);
    f_gas[j] = kFGas[j % 3] + 1e-12 * j;
  }
  DragHalfSteps many = riser_particles(n), one = riser_particles(n);
  many.set_gas(first, count, beta, u, f_gas, mass);
  for (int j = 0; j < count; ++j)
    one.set_gas(first + j, beta[j], &u[3 * j], &f_gas[3 * j], mass[first + j]);
  double vm[3 * n], fm[3 * n], vo[3 * n], fo[3 * n];
  for (int j = 0; j < 3 * n; ++j) {
    vm[j] = vo[j] = 0.2 - 0.03 * j;
    fm[j] = fo[j] = kFRaw[j % 3];
  }
  many.both_halves(0, n, mass, vm, fm);
  one.both_halves(0, n, mass, vo, fo);
  for (int j = 0; j < 3 * n; ++j) {
    EXPECT_EQ(vm[j], vo[j]) << j;
    EXPECT_EQ(many.next_force()[j], one.next_force()[j]) << j;
    EXPECT_EQ(many.impulse(j / 3, j % 3, 2), one.impulse(j / 3, j % 3, 2)) << j;
  }
  EXPECT_EQ(many.beta(first + 2), beta[2]);
}

TEST(DragHalfSteps, EntriesMoveWithTheirParticlesAndRangesLeaveTheOthers) {
  DragHalfSteps a = riser_particles(3), b = riser_particles(3);
  // Entry 2 of b holds entry 0 of a (copy), entry 1 goes through pack/unpack into b's 0.
  double buf[DragHalfSteps::kValuesPerParticle];
  b.copy(0, 2);
  a.pack(1, buf);
  b.unpack(0, buf);
  const double mass[3] = {kMass, kMass, kMass};
  double va[9], fa[9], vb[9], fb[9];
  for (int j = 0; j < 9; ++j) {
    va[j] = 0.1 * j;
    fa[j] = kFRaw[j % 3];
  }
  // b in the order (a's 1, untouched, a's 0)
  for (int k = 0; k < 3; ++k) {
    vb[k] = va[3 + k];
    fb[k] = fa[3 + k];
    vb[6 + k] = va[k];
    fb[6 + k] = fa[k];
    vb[3 + k] = -7.0;
    fb[3 + k] = -8.0;
  }
  a.both_halves(0, 2, mass, va, fa);
  b.both_halves(0, 1, mass, vb, fb);
  b.both_halves(2, 3, mass, vb, fb);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(vb[k], va[3 + k]);
    EXPECT_EQ(vb[6 + k], va[k]);
    EXPECT_EQ(b.next_force()[k], a.next_force()[3 + k]);
    EXPECT_EQ(b.impulse(2, k, 2), a.impulse(0, k, 2));
    EXPECT_EQ(vb[3 + k], -7.0);  // outside the ranges: not touched
    EXPECT_EQ(fb[3 + k], -8.0);
  }
}

}  // namespace
