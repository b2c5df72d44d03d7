// The porosity of regular lattices far from walls, whose solid fraction is known exactly, for
// every registered kernel (pcdd/kernel_registry.hpp), h = 2.5 d at nearest spacing d.
//
// On an infinite lattice Σ_j W(r_j) · (cell area or volume) → 1 by Poisson summation; the
// error is the kernel's Fourier transform at the reciprocal lattice vectors, which decays more
// slowly for the less smooth Wendland C2 (C² at its support) than for the quintic (C⁴) and
// Wendland C4. The bounds below come from an independent NumPy lattice sum of the analytic
// kernels (square, hexagonal, simple cubic, FCC; h/a in [2.5, 3) in steps of 0.01): at most
// 5.8e-6 (quintic), 1.06e-4 (wendlandC2), 4.9e-6 (wendlandC4) relative. λ calibration absorbs
// such a uniform bias in a run.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "pcdd/vec3.hpp"

#include "pcdd/constants.hpp"
#include "pcdd/kernel.hpp"
#include "pcdd/porosity_estimator.hpp"

namespace {

using pcdd::kPi;
constexpr double kD = 54e-6;

double bound(const std::string& kernel) {
  if (kernel == "quintic") return 1e-5;
  if (kernel == "wendlandC2") return 2e-4;
  if (kernel == "wendlandC4") return 1e-5;
  ADD_FAILURE() << "no lattice bound measured for kernel " << kernel;
  return 0.0;
}

struct Lattice {
  const char* name;
  int dim;
  std::vector<::pcdd::Vec3> basis;  // in units of the cell's sides
  ::pcdd::Vec3 sides;               // the cell's sides in nearest spacings
  double fraction;                     // exact solid fraction, d = nearest spacing
  int half;                            // cells each way from the origin
};

void check(const Lattice& L, const std::string& kernel) {
  SCOPED_TRACE(std::string(L.name) + ", " + kernel);
  const ::pcdd::Vec3 A = L.sides * kD;
  std::vector<double> xyz, d;
  const int kz = L.dim == 3 ? L.half : 0;
  for (int i = -L.half; i < L.half; ++i)
    for (int j = -L.half; j < L.half; ++j)
      for (int k = -kz; k < (L.dim == 3 ? kz : 1); ++k)
        for (const ::pcdd::Vec3& b : L.basis) {
          xyz.insert(xyz.end(), {(i + b.x()) * A.x(), (j + b.y()) * A.y(), (k + b.z()) * A.z()});
          d.push_back(kD);
        }
  pcdd::PorosityOptions o;
  o.kernel = kernel;
  o.dim = L.dim;
  o.h = 2.5 * kD;
  o.slab_thickness = kD;
  o.porosity_floor = 0.0;
  const pcdd::KernelPorosityEstimator est(o);
  const std::size_t n = d.size();
  const pcdd::PorosityResult r = est.compute(xyz.data(), d.data(), n, 1.0);
  std::size_t checked = 0;
  for (std::size_t p = 0; p < n; ++p) {
    bool inside = true;  // the whole support within the lattice
    for (int c = 0; c < L.dim; ++c)
      inside = inside && xyz[3 * p + c] > -L.half * A[c] + est.support() &&
               xyz[3 * p + c] < (L.half - 1) * A[c] - est.support();
    if (!inside) continue;
    ++checked;
    ASSERT_NEAR(1.0 - r.porosity[p], L.fraction, bound(kernel) * L.fraction) << "particle " << p;
  }
  EXPECT_GT(checked, 10u);
}

TEST(KernelLattice, EveryKernelGivesTheSolidFractionOfFourLattices) {
  const double s3 = std::sqrt(3.0), s2 = std::sqrt(2.0);
  // 2D fractions: (π d³/6) / (area per particle · t), t = d.
  const std::vector<Lattice> lattices = {
      {"square", 2, {{0, 0, 0}}, {1, 1, 1}, kPi / 6.0, 12},
      // Rectangular cell 1 × √3 with two particles: area per particle √3/2.
      {"hexagonal", 2, {{0, 0, 0}, {0.5, 0.5, 0}}, {1, s3, 1}, kPi / 6.0 / (s3 / 2.0), 14},
      {"simple cubic", 3, {{0, 0, 0}}, {1, 1, 1}, kPi / 6.0, 10},
      {"FCC", 3, {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}}, {s2, s2, s2},
       kPi / (3.0 * s2), 7},
  };
  for (std::size_t k = 0; k < pcdd::Kernels::size; ++k)
    for (const Lattice& L : lattices) check(L, pcdd::kernel_name(k));
}

}  // namespace
