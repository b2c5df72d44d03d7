// Correlations for post-processing; formulas and sources in pcdd/correlations.hpp.
#include "pcdd/constants.hpp"
#include "pcdd/correlations.hpp"

#include <cmath>
#include <limits>

#include "pcdd/drag/SchillerNaumann.hpp"
#include "pcdd/errors.hpp"

namespace pcdd {
namespace {

// Brent's method (R.P. Brent, "Algorithms for Minimization without Derivatives", 1973, ch. 4):
// inverse quadratic / secant steps, falling back to bisection whenever they would leave the
// bracket or converge too slowly, so it never does worse than bisection. f(a), f(b) must
// differ in sign.
template <class F>
double brent_root(F f, double a, double b, double rel_tol) {
  double fa = f(a), fb = f(b);
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  if ((fa > 0.0) == (fb > 0.0)) throw InvalidArgument("root bracket", "f(a) and f(b) have the same sign");
  double c = a, fc = fa, d = b - a, e = d;
  for (int it = 0; it < 300; ++it) {
    if ((fb > 0.0) == (fc > 0.0)) {  // keep the root between b and c
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::fabs(fc) < std::fabs(fb)) {  // b is the best estimate
      a = b; b = c; c = a;
      fa = fb; fb = fc; fc = fa;
    }
    const double tol = 2.0 * std::numeric_limits<double>::epsilon() * std::fabs(b) +
                       0.5 * rel_tol * std::fabs(b) + std::numeric_limits<double>::min();
    const double half = 0.5 * (c - b);
    if (std::fabs(half) <= tol || fb == 0.0) return b;
    if (std::fabs(e) >= tol && std::fabs(fa) > std::fabs(fb)) {
      double p, q;
      const double s = fb / fa;
      if (a == c) {  // secant
        p = 2.0 * half * s;
        q = 1.0 - s;
      } else {  // inverse quadratic interpolation
        const double qa = fa / fc, r = fb / fc;
        p = s * (2.0 * half * qa * (qa - r) - (b - a) * (r - 1.0));
        q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0) q = -q;
      p = std::fabs(p);
      if (2.0 * p < std::fmin(3.0 * half * q - std::fabs(tol * q), std::fabs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = half;
        e = d;
      }
    } else {
      d = half;
      e = d;
    }
    a = b;
    fa = fb;
    b += std::fabs(d) > tol ? d : (half > 0.0 ? tol : -tol);
    fb = f(b);
  }
  return b;  // 300 iterations of at worst bisection from [0, u_Stokes] is far below rel_tol
}

}  // namespace

void validate(const ParticleGas& pg) {
  require_positive("diameter", pg.diameter);
  require_positive("particle_density", pg.particle_density);
  require_positive("gas_density", pg.gas_density);
  require_positive("gas_viscosity", pg.gas_viscosity);
  require_positive("gravity", pg.gravity);
  if (!(pg.particle_density > pg.gas_density))
    throw InvalidArgument("particle_density", "must exceed gas_density (settling particles)");
}

double archimedes_number(const ParticleGas& pg) {
  validate(pg);
  const double d = pg.diameter;
  return pg.gas_density * (pg.particle_density - pg.gas_density) * pg.gravity * d * d * d /
         (pg.gas_viscosity * pg.gas_viscosity);
}

double froude_number(double velocity, const ParticleGas& pg) {
  validate(pg);
  require_non_negative("gas_velocity", velocity);
  return velocity / std::sqrt(pg.gravity * pg.diameter);
}

double bai_kato_saturation_carrying_capacity(double gas_velocity, const ParticleGas& pg) {
  const double fr = froude_number(gas_velocity, pg);
  const double ar = archimedes_number(pg);
  const double density_ratio = (pg.particle_density - pg.gas_density) / pg.gas_density;
  return 0.125 * std::pow(fr, 1.85) * std::pow(ar, 0.63) * std::pow(density_ratio, -0.44) *
         pg.gas_viscosity / pg.diameter;
}

double zhang_radial_porosity(double mean_porosity, double r_over_R) {
  require_unit_interval("mean_porosity", mean_porosity);
  require_finite("r_over_R", r_over_R);
  const double phi = std::fabs(r_over_R);
  if (phi > 1.0) throw InvalidArgument("r_over_R", "must lie in [-1, 1]");
  return std::pow(mean_porosity, 0.191 + std::pow(phi, 2.5) + 3.0 * std::pow(phi, 11.0));
}

double wen_yu_minimum_fluidisation_reynolds(double archimedes) {
  require_non_negative("archimedes", archimedes);
  const double x = 0.0408 * archimedes;
  return x / (std::sqrt(33.7 * 33.7 + x) + 33.7);
}

double wen_yu_minimum_fluidisation_velocity(const ParticleGas& pg) {
  const double re = wen_yu_minimum_fluidisation_reynolds(archimedes_number(pg));
  return re * pg.gas_viscosity / (pg.gas_density * pg.diameter);
}

double terminal_velocity_schiller_naumann(const ParticleGas& pg) {
  validate(pg);
  const double d = pg.diameter;
  const double weight = (pg.particle_density - pg.gas_density) * pg.gravity * pcdd::kPi * d * d * d / 6.0;
  const double u_stokes = (pg.particle_density - pg.gas_density) * pg.gravity * d * d / (18.0 * pg.gas_viscosity);
  const drag::SchillerNaumann law;
  auto excess_drag = [&](double u) {
    const DragInput in{1.0, u, d, pg.gas_density, pg.gas_viscosity};
    return law.beta(in) * u - weight;
  };
  return brent_root(excess_drag, 0.0, u_stokes, 1e-14);
}

double richardson_zaki_exponent(double re_t, double d_over_D) {
  require_non_negative("terminal_reynolds", re_t);
  require_non_negative("d_over_D", d_over_D);
  if (d_over_D >= 1.0) throw InvalidArgument("d_over_D", "must be < 1");
  if (re_t < 0.2) return 4.65 + 19.5 * d_over_D;
  if (re_t < 1.0) return (4.35 + 17.5 * d_over_D) * std::pow(re_t, -0.03);
  if (re_t < 200.0) return (4.45 + 18.0 * d_over_D) * std::pow(re_t, -0.1);
  if (re_t < 500.0) return 4.45 * std::pow(re_t, -0.1);
  return 2.39;
}

double khan_richardson_exponent(double archimedes, double d_over_D) {
  require_non_negative("archimedes", archimedes);
  require_non_negative("d_over_D", d_over_D);
  if (d_over_D >= 1.0) throw InvalidArgument("d_over_D", "must be < 1");
  const double k = 0.043 * std::pow(archimedes, 0.57) * (1.0 - 2.4 * std::pow(d_over_D, 0.27));
  // (4.8 − n) = k (n − 2.4)  →  n = (4.8 + 2.4 k) / (1 + k)
  return (4.8 + 2.4 * k) / (1.0 + k);
}

double ergun_pressure_gradient(double u, double eps, double d, double rho_g, double mu) {
  require_non_negative("superficial_velocity", u);
  require_unit_interval("porosity", eps);
  require_positive("diameter", d);
  require_positive("gas_density", rho_g);
  require_positive("gas_viscosity", mu);
  const double phi = 1.0 - eps;
  const double eps3 = eps * eps * eps;
  return 150.0 * mu * phi * phi * u / (eps3 * d * d) + 1.75 * rho_g * phi * u * u / (eps3 * d);
}

}  // namespace pcdd
