// pcdd-demo: the reference micro riser's initial fill (doc/design.md §2) through pcdd::core.
// Places 8230 particles of 54 µm at random (random sequential addition, no overlaps) in the
// 2.5 mm × 40 mm slab, calibrates λ, prints the kernel porosity distribution, the riser's
// reference velocities and carrying capacity, and the drag every law gives at the terminal
// slip velocity, as a ratio to the particle's net weight.
#include "pcdd/constants.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <vector>

#include "pcdd/correlations.hpp"
#include "pcdd/drag_law.hpp"
#include "pcdd/porosity_estimator.hpp"
#include "pcdd/random_fill.hpp"

namespace {

struct RiserCase {
  double width = 2.5e-3, height = 40e-3, d = 54e-6, rho_p = 930.0;
  double rho_g = 1.28, mu_g = 1.7e-5, u_in = 1.7;
  std::size_t n = 8230;
};

}  // namespace

int main() try {
  const RiserCase c;
  const pcdd::Fill fill =
      pcdd::random_sequential_addition_2d(c.n, c.d, c.width, c.height, 20261214u, 0.5 * c.d);
  const std::vector<double>& xyz = fill.xyz;
  const std::vector<double>& diam = fill.d;

  pcdd::PorosityOptions opt;
  opt.dim = 2;
  opt.slab_normal_axis = 2;
  opt.h = 2.5 * c.d;
  opt.slab_thickness = c.d;
  opt.planes = {{{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}}, {{c.width, 0.0, 0.0}, {-1.0, 0.0, 0.0}}};
  const pcdd::KernelPorosityEstimator estimator(opt);

  std::vector<double> sums;
  estimator.solid_sums(xyz.data(), diam.data(), c.n, c.n, sums);
  double total = 0.0;
  for (double s : sums) total += s;
  const double v_p = pcdd::kPi * c.d * c.d * c.d / 6.0;
  const double filling = c.n * v_p / (c.width * c.height * c.d);
  const double lambda = pcdd::calibrate_lambda(total, c.n, filling);
  const pcdd::PorosityResult res = estimator.porosity_from_sums(sums, lambda);

  std::vector<double> eps = res.porosity;
  std::sort(eps.begin(), eps.end());
  double mean = 0.0;
  for (double e : eps) mean += e;
  mean /= static_cast<double>(eps.size());
  auto pct = [&](double p) { return eps[static_cast<std::size_t>(p * (eps.size() - 1))]; };

  std::printf("pcdd demo: micro riser initial fill (doc/design.md §2)\n");
  std::printf("  particles %zu, d_p = %.0f um, bed %.1f mm x %.1f mm x d_p\n", c.n, c.d * 1e6,
              c.width * 1e3, c.height * 1e3);
  std::printf("  filling ratio eps_ts = %.5f (bed porosity %.5f)\n", filling, 1.0 - filling);
  std::printf("  kernel h = 2.5 d_p, quasi-2D, mirrors at x = 0 and x = W\n");
  std::printf("  calibrated lambda = %.6f\n", lambda);
  std::printf("  kernel porosity: mean %.5f, min %.4f, 5%% %.4f, median %.4f, 95%% %.4f, max %.4f\n",
              mean, eps.front(), pct(0.05), pct(0.5), pct(0.95), eps.back());
  std::printf("  clamped to floor %.2f: %zu of %zu\n", opt.porosity_floor, res.clamped, c.n);

  const pcdd::ParticleGas pg{c.d, c.rho_p, c.rho_g, c.mu_g};
  const double u_t = pcdd::terminal_velocity_schiller_naumann(pg);
  std::printf("\n  single-particle terminal velocity (Schiller-Naumann) u_t = %.5f m/s\n", u_t);
  std::printf("  minimum fluidisation velocity (Wen-Yu) U_mf = %.4e m/s\n",
              pcdd::wen_yu_minimum_fluidisation_velocity(pg));
  std::printf("  saturation carrying capacity (Bai-Kato) at %.2f m/s: G_s* = %.2f kg/m2s\n", c.u_in,
              pcdd::bai_kato_saturation_carrying_capacity(c.u_in, pg));
  // The groups CFB correlations (Bai-Kato's among them) are written in, to say where this case
  // lies against their data bases; the riser width in particle diameters besides.
  std::printf("  dimensionless groups: Ar = %.4f, Fr = u/sqrt(g d) = %.3f, u/u_t = %.2f, "
              "(rho_p - rho_g)/rho_g = %.2f, W/d_p = %.1f\n",
              pcdd::archimedes_number(pg), pcdd::froude_number(c.u_in, pg), c.u_in / u_t,
              (c.rho_p - c.rho_g) / c.rho_g, c.width / c.d);

  // Drag over net weight at slip u_t: 1 for a single sphere by construction of u_t; the
  // other values show how much each law's voidage function raises it at the bed porosity.
  const double net_weight = (c.rho_p - c.rho_g) * v_p * 9.81;
  std::printf("\n  drag / net weight at slip u_t, at eps = 1 and at the mean kernel porosity %.4f:\n", mean);
  std::printf("  %-16s %12s %12s %16s\n", "law", "eps = 1", "eps = mean", "beta(mean) [kg/s]");
  for (const std::string& name : pcdd::drag_law_names()) {
    const auto law = pcdd::make_drag_law(name);
    const double b1 = law->beta({1.0, u_t, c.d, c.rho_g, c.mu_g});
    const double bm = law->beta({mean, u_t, c.d, c.rho_g, c.mu_g});
    std::printf("  %-16s %12.4f %12.4f %16.6e\n", name.c_str(), b1 * u_t / net_weight,
                bm * u_t / net_weight, bm);
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "pcdd-demo: error: %s\n", e.what());
  return 1;
}
