// The analytic drag step against the closed-form solution of m dv/dt = β(u − v) + F_o,
// its limits (β → 0: explicit; Δt ≫ τ: terminal velocity, no overshoot), and momentum:
// the returned drag impulse equals m Δv − F_o Δt exactly over many steps.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <cstring>

#include "pcdd/analytic_drag_step.hpp"

using pcdd::analytic_drag_step;

TEST(AnalyticDragStep, MatchesClosedFormSolution) {
  const double m = 7.7e-11, beta = 8.6e-9, u = 1.7, fo = -m * 9.81, v0 = 0.0;
  const double tau = m / beta, vinf = u + fo / beta;
  double v = v0, t = 0.0;
  const double dt = 2.5e-7;
  for (int n = 0; n < 20000; ++n) {
    v = analytic_drag_step(v, u, beta, fo, m, dt).velocity;
    t += dt;
  }
  const double exact = vinf + (v0 - vinf) * std::exp(-t / tau);
  EXPECT_NEAR(v, exact, 1e-12 * std::abs(exact));
}

TEST(AnalyticDragStep, StableFarBeyondTheRelaxationTime) {
  // Δt = 1000 τ: an explicit Euler step would overshoot by a factor 1000.
  const double m = 1e-12, beta = 1e-6, dt = 1000 * m / beta;
  const auto s = analytic_drag_step(0.0, 2.0, beta, 0.0, m, dt);
  EXPECT_NEAR(s.velocity, 2.0, 1e-12);
  EXPECT_NEAR(s.drag_impulse, m * 2.0, 1e-24);
}

TEST(AnalyticDragStep, ZeroDragIsTheExplicitUpdate) {
  const auto s = analytic_drag_step(0.3, 5.0, 0.0, 2e-9, 1e-10, 1e-6);
  EXPECT_DOUBLE_EQ(s.velocity, 0.3 + 2e-9 * 1e-6 / 1e-10);
  EXPECT_EQ(s.drag_impulse, 0.0);
  // and tiny drag is continuous with it (no 0/0 from the exponential)
  const auto t = analytic_drag_step(0.3, 5.0, 1e-300, 2e-9, 1e-10, 1e-6);
  EXPECT_DOUBLE_EQ(t.velocity, s.velocity);
}

TEST(AnalyticDragStep, ImpulseBalancesMomentumChange) {
  const double m = 1.3e-10, beta = 3e-8, fo = 4e-10, dt = 2.5e-7;
  double v = -0.4, p_gas = 0.0;
  const double p0 = m * v;
  double fo_total = 0.0;
  for (int n = 0; n < 5000; ++n) {
    const auto s = analytic_drag_step(v, 1.0, beta, fo, m, dt);
    v = s.velocity;
    p_gas -= s.drag_impulse;
    fo_total += fo * dt;
  }
  // particle momentum change = drag impulse received + other forces; gas gets −drag.
  EXPECT_NEAR(m * v - p0, -p_gas + fo_total, 1e-12 * std::abs(m * v - p0));
}

// The factor cached once per coupling step (fix coupling/pcdd) must not change a bit of the
// step: bitwise restarts and socket-vs-in-process equality rely on it. Over 13 decades of
// Δt/τ, including the β → 0 branch, and both signs of slip and other force.
TEST(AnalyticDragStep, CachedFactorGivesBitwiseTheSameStep) {
  const double m = 7.6e-11, dt = 2.5e-7;
  for (double beta : {0.0, 1e-300, 1e-15, 3.1e-12, 8.7e-9, 2.2e-7, 5e-6, 1e-3}) {
    const double phi = pcdd::analytic_drag_factor(beta, m, dt);
    for (double v : {-0.3, 0.0, 1.7})
      for (double fo : {-7.4e-10, 0.0, 2.1e-9}) {
        const pcdd::DragStep a = pcdd::analytic_drag_step(v, 1.2, beta, fo, m, dt);
        const pcdd::DragStep b = pcdd::analytic_drag_step(v, 1.2, beta, fo, m, dt, phi);
        EXPECT_EQ(std::memcmp(&a.velocity, &b.velocity, sizeof(double)), 0) << beta << " " << v;
        EXPECT_EQ(std::memcmp(&a.drag_impulse, &b.drag_impulse, sizeof(double)), 0);
      }
  }
}

// The factor φ = (1 − e^(−x))/x, x = βΔt/m, against long double expm1 over 16 decades of x,
// on both sides of the switch to its series at x = 1e-3: within 2 ulps everywhere.
TEST(AnalyticDragStep, FactorIsTheExactExpressionToRoundOff) {
  const double m = 7.6e-11, dt = 1.25e-7;
  for (double x : {0.0, 1e-14, 3e-9, 4.3e-5, 2e-4, 9.99e-4, 1e-3, 1.001e-3, 0.03, 0.7, 5.0, 80.0}) {
    const double beta = x * m / dt;
    const double xr = beta * dt / m;  // the x the factor sees
    const long double exact =
        xr > 0 ? -std::expm1(-static_cast<long double>(xr)) / static_cast<long double>(xr) : 1.0L;
    const double phi = pcdd::analytic_drag_factor(beta, m, dt);
    EXPECT_NEAR(phi, static_cast<double>(exact), 2.0 * std::numeric_limits<double>::epsilon())
        << "x = " << x;
  }
}
