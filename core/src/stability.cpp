// Time scales for DEM/CFD step checks; formulas and sources in pcdd/stability.hpp.
#include "pcdd/constants.hpp"
#include "pcdd/stability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pcdd/errors.hpp"

namespace pcdd {

double effective_mass(double mass_i, double mass_j) {
  require_positive("mass_i", mass_i);
  require_positive("mass_j", mass_j);
  return mass_i * mass_j / (mass_i + mass_j);
}

double linear_damping_coefficient(double k, double e, double m) {
  require_positive("stiffness", k);
  require_unit_interval("restitution", e);
  require_positive("effective_mass", m);
  const double ln_e = std::log(e);
  return 2.0 * std::sqrt(m * k) * std::fabs(ln_e) / std::sqrt(pcdd::kPi * pcdd::kPi + ln_e * ln_e);
}

double linear_contact_time(double k, double e, double m) {
  require_positive("stiffness", k);
  require_unit_interval("restitution", e);
  require_positive("effective_mass", m);
  const double ln_e = std::log(e);
  return std::sqrt(m / k) * std::sqrt(pcdd::kPi * pcdd::kPi + ln_e * ln_e);
}

double linear_contact_time_from_damping(double k, double gamma, double m) {
  require_positive("stiffness", k);
  require_non_negative("damping", gamma);
  require_positive("effective_mass", m);
  const double omega2 = k / m - gamma * gamma / (4.0 * m * m);
  if (!(omega2 > 0.0))
    throw InvalidArgument("damping", "must be below critical damping 2 sqrt(m_eff k)");
  return pcdd::kPi / std::sqrt(omega2);
}

double rayleigh_time(double radius, double density, double youngs_modulus, double nu) {
  require_positive("radius", radius);
  require_positive("density", density);
  require_positive("youngs_modulus", youngs_modulus);
  require_finite("poisson_ratio", nu);
  if (!(nu > -1.0 && nu < 0.5)) throw InvalidArgument("poisson_ratio", "must lie in (-1, 0.5)");
  const double shear_modulus = youngs_modulus / (2.0 * (1.0 + nu));
  return pcdd::kPi * radius * std::sqrt(density / shear_modulus) / (0.1631 * nu + 0.8766);
}

double effective_youngs_modulus(double e_i, double nu_i, double e_j, double nu_j) {
  require_positive("youngs_modulus_i", e_i);
  require_positive("youngs_modulus_j", e_j);
  require_finite("poisson_ratio_i", nu_i);
  require_finite("poisson_ratio_j", nu_j);
  if (!(nu_i > -1.0 && nu_i < 0.5)) throw InvalidArgument("poisson_ratio_i", "must lie in (-1, 0.5)");
  if (!(nu_j > -1.0 && nu_j < 0.5)) throw InvalidArgument("poisson_ratio_j", "must lie in (-1, 0.5)");
  return 1.0 / ((1.0 - nu_i * nu_i) / e_i + (1.0 - nu_j * nu_j) / e_j);
}

double hertz_contact_time(double m, double r, double e_star, double v) {
  require_positive("effective_mass", m);
  require_positive("effective_radius", r);
  require_positive("effective_youngs_modulus", e_star);
  require_positive("impact_velocity", v);
  // I = ∫0^1 (1 − x^n)^(−1/2) dx = Γ(1/n) Γ(1/2) / (n Γ(1/n + 1/2)), n = 5/2.
  const double n = 2.5;
  const double integral = std::tgamma(1.0 / n) * std::sqrt(pcdd::kPi) / (n * std::tgamma(1.0 / n + 0.5));
  const double delta_max = std::pow(15.0 * m * v * v / (16.0 * e_star * std::sqrt(r)), 0.4);
  return 2.0 * integral * delta_max / v;
}

double particle_relaxation_time(double rho_p, double d, double mu) {
  require_positive("particle_density", rho_p);
  require_positive("diameter", d);
  require_positive("gas_viscosity", mu);
  return rho_p * d * d / (18.0 * mu);
}

double relaxation_time_from_beta(double mass, double beta) {
  require_positive("mass", mass);
  require_positive("beta", beta);
  return mass / beta;
}

double vdw_stiffness_at_h0(double radius_i, double radius_j, const HamakerParameters& p) {
  validate(p);
  require_positive("radius_i", radius_i);
  require_positive("radius_j", radius_j);
  const double r_eff = radius_i * radius_j / (radius_i + radius_j);
  return 2.0 * p.hamaker_constant * r_eff / (6.0 * p.h0 * p.h0 * p.h0);
}

double vdw_wall_stiffness_at_h0(double radius, const HamakerParameters& p) {
  validate(p);
  require_positive("radius", radius);
  return 2.0 * p.hamaker_constant * radius / (6.0 * p.h0 * p.h0 * p.h0);
}

double vdw_time_scale(double m, double k) {
  require_positive("effective_mass", m);
  require_non_negative("vdw_stiffness", k);
  if (k == 0.0) return std::numeric_limits<double>::infinity();
  return pcdd::kPi * std::sqrt(m / k);
}

double dem_time_step_limit(double a, double b, double steps) {
  if (std::isnan(a) || !(a > 0.0)) throw InvalidArgument("time_scale_a", "must be > 0 (or +inf)");
  if (std::isnan(b) || !(b > 0.0)) throw InvalidArgument("time_scale_b", "must be > 0 (or +inf)");
  require_positive("steps_per_time_scale", steps);
  const double t = std::min(a, b);
  if (std::isinf(t)) throw InvalidArgument("time_scale_a", "at least one time scale must be finite");
  return t / steps;
}

}  // namespace pcdd
