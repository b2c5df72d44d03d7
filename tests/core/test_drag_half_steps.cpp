// The DEM side's half steps over a coupling step (pcdd/drag_half_steps.hpp) against the closed
// form of m dv/dt = β (u − v) + F_o with F_o held: v(t) = v_∞ + (v_0 − v_∞) e^(−t/τ),
// v_∞ = u + F_o/β, τ = m/β; the impulse they credit is the drag impulse ∫ β (u − v) dt of that
// solution; both halves in one call are the two half steps one after the other.
#include <gtest/gtest.h>

#include <cmath>

#include "pcdd/drag_half_steps.hpp"

namespace {

using pcdd::ParticleGasData;

// A riser particle (d = 54 µm, ρ = 930 kg/m³) in gas at 1.7 m/s upwards: β of the order of
// PCDD's at ε ≈ 0.9, gravity and a pressure-gradient force as F_o.
constexpr double kMass = 930.0 * 3.14159265358979323846 / 6.0 * 54e-6 * 54e-6 * 54e-6;
constexpr double kBeta = 2.6e-8;
constexpr double kDt = 2.5e-7, kH = kDt / 2;

ParticleGasData riser_particle() {
  ParticleGasData s{};
  s.beta = kBeta;
  s.u[0] = 0.02;
  s.u[1] = 1.7;
  s.u[2] = 0.0;
  s.f_gas[0] = 0.0;
  s.f_gas[1] = 3e-11;  // −V_p ∇p
  s.f_gas[2] = 0.0;
  pcdd::set_half_step_gain(s, kMass, kH);
  return s;
}

TEST(DragHalfSteps, GainIsTheAnalyticFactorOverTheHalfStep) {
  const ParticleGasData s = riser_particle();
  // φ = (1 − e^(−x))/x by its series (x ≈ 4e-5 here: 1 − e^(−x) itself would lose 5 digits).
  const double x = kBeta * kH / kMass;
  const double phi = 1.0 - x / 2.0 + x * x / 6.0 - x * x * x / 24.0 + x * x * x * x / 120.0;
  EXPECT_NEAR(s.gain, phi * kH / kMass, 1e-15 * s.gain);
  EXPECT_EQ(s.mass, kMass);
}

TEST(DragHalfSteps, ManyStepsFollowTheClosedForm) {
  ParticleGasData s = riser_particle();
  const double f_raw[3] = {0.0, -kMass * 9.81, 1e-12};
  double v[3] = {0.1, 0.0, -0.05}, total[3] = {0, 0, 0};
  const double v0[3] = {v[0], v[1], v[2]};
  const int steps = 80 * 50;  // 50 coupling steps of the riser's default interval
  for (int n = 0; n < steps; ++n)
    for (int k = 0; k < 3; ++k)
      for (int half = 0; half < 2; ++half)
        v[k] += pcdd::drag_half_step(s, k, v[k], f_raw[k], kMass, kH, total);
  const double t = steps * kDt, tau = kMass / kBeta;
  for (int k = 0; k < 3; ++k) {
    const double f_o = f_raw[k] + s.f_gas[k];
    const double vinf = s.u[k] + f_o / kBeta;
    const double exact = vinf + (v0[k] - vinf) * std::exp(-t / tau);
    EXPECT_NEAR(v[k], exact, 1e-12 * (std::abs(vinf) + std::abs(v0[k]))) << "component " << k;
    // ∫ β (u − v) dt of the closed form = −F_o t + m (v_∞ − v_0)(1 − e^(−t/τ))
    const double drag = -f_o * t + kMass * (vinf - v0[k]) * -std::expm1(-t / tau);
    EXPECT_NEAR(s.impulse[k], drag, 1e-10 * kMass * (std::abs(vinf) + std::abs(v0[k])))
        << "component " << k;
    EXPECT_EQ(total[k], s.impulse[k]);
  }
}

TEST(DragHalfSteps, BothHalvesAreTheTwoHalfStepsInOneCall) {
  ParticleGasData a = riser_particle(), b = riser_particle();
  const double v_a[3] = {0.3, 1.1, -0.01};
  double f[3] = {2e-12, -kMass * 9.81, 0.0};
  const double f_raw[3] = {f[0], f[1], f[2]};
  double v_j[3], f_right[3], total_a[3] = {0, 0, 0}, total_b[3] = {0, 0, 0};
  pcdd::drag_both_halves(a, kMass, kH, v_a, f, v_j, f_right, total_a);
  for (int k = 0; k < 3; ++k) {
    const double dv_left = pcdd::drag_half_step(b, k, v_a[k], f_raw[k], kMass, kH, total_b);
    const double vj = v_a[k] + dv_left;
    const double dv_right = pcdd::drag_half_step(b, k, vj, f_raw[k], kMass, kH, total_b);
    EXPECT_EQ(v_j[k], vj);
    EXPECT_EQ(f[k], kMass * (1.0 / kH) * dv_left);
    EXPECT_EQ(f_right[k], kMass * (1.0 / kH) * dv_right);
    // The impulse of both halves is summed before it is added: equal to round-off.
    EXPECT_NEAR(a.impulse[k], b.impulse[k], 1e-15 * kMass * 2.0);
    EXPECT_EQ(total_a[k], a.impulse[k]);
  }
}

TEST(DragHalfSteps, NoGasDataIsFreeMotion) {
  ParticleGasData s{};
  pcdd::set_half_step_gain(s, kMass, kH);
  double total[3] = {0, 0, 0};
  const double f_raw = -kMass * 9.81;
  const double dv = pcdd::drag_half_step(s, 1, 0.4, f_raw, kMass, kH, total);
  EXPECT_DOUBLE_EQ(dv, f_raw * kH / kMass);
  EXPECT_NEAR(s.impulse[1], 0.0, 1e-30);
}

}  // namespace
