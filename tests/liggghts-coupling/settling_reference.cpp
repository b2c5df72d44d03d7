// Independent reference for the settling-sphere test: the terminal velocity from the
// Schiller–Naumann correlation (pcdd::terminal_velocity_schiller_naumann, a Brent root) and
// the velocity history of  m dv/dt = β(|v|) (0 − v) − m g + V_p ρ_g g  (model A drag plus the
// pressure-gradient force of the hydrostatic gas, i.e. buoyancy) integrated with classical
// RK4 at a step far below the particle relaxation time — not with the analytic per-step
// scheme of fix coupling/pcdd.
//   settling_reference D RHO_P RHO_G MU G T_END DT_OUT [LAW EPS]
//     → "terminal U_T" then "t v" lines. Without LAW: Schiller–Naumann at ε = 1 and U_T from
//     the published-correlation root; with LAW EPS: that core drag law at porosity EPS and U_T
//     the root of β(EPS, u) u = (ρ_p − ρ_g) V_p g by bisection, bracketed from the Stokes
//     velocity up (a law may drag less than Stokes: Ergun's inertial term alone as ε → 1).
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "pcdd/correlations.hpp"
#include "pcdd/drag_law.hpp"

int main(int argc, char** argv) {
  if (argc != 8 && argc != 10) {
    std::fprintf(stderr, "usage: settling_reference D RHO_P RHO_G MU G T_END DT_OUT [LAW EPS]\n");
    return 2;
  }
  const double d = std::atof(argv[1]), rho_p = std::atof(argv[2]), rho_g = std::atof(argv[3]);
  const double mu = std::atof(argv[4]), g = std::atof(argv[5]), t_end = std::atof(argv[6]);
  const double dt_out = std::atof(argv[7]);
  const double pi = 3.14159265358979323846;
  const double vol = pi * d * d * d / 6.0, m = rho_p * vol;
  const bool given = argc == 10;
  const auto law = pcdd::make_drag_law(given ? argv[8] : "SchillerNaumann");
  const double eps = given ? std::atof(argv[9]) : 1.0;
  const auto accel = [&](double v) {
    const double beta = law->beta({eps, std::abs(v), d, rho_g, mu});
    return (-beta * v - m * g + vol * rho_g * g) / m;
  };
  double u_t = 0.0;
  if (!given) {
    u_t = pcdd::terminal_velocity_schiller_naumann({d, rho_p, rho_g, mu, g});
  } else {
    const double weight = (rho_p - rho_g) * vol * g;
    // Bracket the root from the Stokes velocity up: a law may drag less than Stokes (Ergun as
    // eps -> 1 keeps only its inertial term), so the upper end doubles until it drags more.
    double lo = 0.0, hi = weight / (3.0 * pi * mu * d);
    for (int k = 0; k < 60 && law->beta({eps, hi, d, rho_g, mu}) * hi < weight; ++k) hi *= 2.0;
    if (law->beta({eps, hi, d, rho_g, mu}) * hi < weight) {
      std::fprintf(stderr, "settling_reference: %s at eps = %g never carries the weight below %g m/s\n",
                   argv[8], eps, hi);
      return 1;
    }
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      (law->beta({eps, mid, d, rho_g, mu}) * mid < weight ? lo : hi) = mid;
    }
    u_t = 0.5 * (lo + hi);
  }
  std::printf("terminal %.17g\n", u_t);
  const double tau = rho_p * d * d / (18.0 * mu);
  const int sub = static_cast<int>(std::ceil(dt_out / (tau * 1e-3)));  // h <= τ/1000
  const double h = dt_out / sub;
  double v = 0.0, t = 0.0;
  std::printf("%.17g %.17g\n", t, v);
  while (t < t_end - 0.5 * dt_out) {
    for (int s = 0; s < sub; ++s) {
      const double k1 = accel(v), k2 = accel(v + 0.5 * h * k1);
      const double k3 = accel(v + 0.5 * h * k2), k4 = accel(v + h * k3);
      v += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    t += dt_out;
    std::printf("%.17g %.17g\n", t, v);
  }
  return 0;
}
