// Kernel porosity estimator (doc/design.md §1.1): the cell-list sum against brute-force O(N²) sums
// (with walls, with MPI-style ghosts), λ calibration, clamp counting, argument checks.
#include "pcdd/porosity_estimator.hpp"

#include <gtest/gtest.h>

#include <cfenv>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "pcdd/errors.hpp"
#include "pcdd/kernel.hpp"
#include "pcdd/constants.hpp"

namespace {

using pcdd::kPi;
constexpr double kD = 54e-6;

struct Particles {
  std::vector<double> xyz;
  std::vector<double> d;
  std::size_t size() const { return d.size(); }
};

// n particles uniform in the box [0, L]³ (z ∈ [0, Lz]), diameters uniform in [0.5, 1.5] d
// (unequal sizes exercise the per-particle volume V_j).
Particles random_box(std::size_t n, double lx, double ly, double lz, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Particles p;
  for (std::size_t i = 0; i < n; ++i) {
    p.xyz.insert(p.xyz.end(), {lx * u(rng), ly * u(rng), lz * u(rng)});
    p.d.push_back(kD * (0.5 + u(rng)));
  }
  return p;
}

void expect_relative_equal(const std::vector<double>& a, const std::vector<double>& b,
                           double rel) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    ASSERT_NEAR(a[i], b[i], rel * std::abs(b[i])) << "particle " << i;
}

pcdd::PorosityOptions options_2d() {
  pcdd::PorosityOptions o;
  o.dim = 2;
  o.slab_normal_axis = 2;
  o.h = 2.5 * kD;
  o.slab_thickness = kD;
  return o;
}

pcdd::PorosityOptions options_3d() {
  pcdd::PorosityOptions o;
  o.dim = 3;
  o.h = 2.5 * kD;
  return o;
}

// An independent O(N²) reference written here from doc/design.md §1.1: every pair, plus the image
// of every particle across at most one wall, with the image formulas written out again.
std::vector<double> reference_sums(const pcdd::PorosityOptions& o, const Particles& p) {
  const pcdd::SmoothingKernel k(o.kernel, o.dim, o.h);
  const double reach = k.support();
  const double t = o.dim == 2 ? o.slab_thickness : 1.0;
  auto project = [&](::pcdd::Vec3 x) {
    if (o.dim == 2) x[o.slab_normal_axis] = 0.0;
    return x;
  };
  std::vector<::pcdd::Vec3> pts;
  std::vector<double> vol;
  for (std::size_t j = 0; j < p.size(); ++j) {
    pts.push_back(project(::pcdd::Vec3(p.xyz[3 * j], p.xyz[3 * j + 1], p.xyz[3 * j + 2])));
    vol.push_back(kPi * std::pow(p.d[j], 3) / 6.0 / t);
  }
  const std::size_t n = pts.size();
  for (std::size_t j = 0; j < n; ++j) {
    for (const pcdd::PlaneWall& w : o.planes) {
      const ::pcdd::Vec3 nn = project(w.normal).normalized();
      const double delta = (pts[j] - project(w.point)).dot(nn);
      if (delta >= 0 && delta < reach) {
        pts.push_back(pts[j] - 2 * delta * nn);
        vol.push_back(vol[j]);
      }
    }
    for (const pcdd::CylinderWall& c : o.cylinders) {
      const ::pcdd::Vec3 ax = c.axis_direction.normalized();
      const ::pcdd::Vec3 rel = pts[j] - c.axis_point;
      const ::pcdd::Vec3 radial = rel - rel.dot(ax) * ax;
      const double rho = radial.norm();
      if (c.radius - rho >= 0 && c.radius - rho < reach) {
        pts.push_back(c.axis_point + rel.dot(ax) * ax + (2 * c.radius - rho) / rho * radial);
        vol.push_back(vol[j] * (2 * c.radius - rho) / rho);  // polar Jacobian of the image
      }
    }
  }
  std::vector<double> sums(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < pts.size(); ++j) sums[i] += k.value((pts[i] - pts[j]).norm()) * vol[j];
  return sums;
}

TEST(PorosityEstimator, CellListEqualsBruteForceIn2D) {
  const Particles p = random_box(3000, 80 * kD, 60 * kD, kD, 11);
  pcdd::PorosityOptions o = options_2d();
  const pcdd::KernelPorosityEstimator est(o);
  std::vector<double> fast, slow;
  est.solid_sums(p.xyz.data(), p.d.data(), p.size(), p.size(), fast);
  est.solid_sums_brute_force(p.xyz.data(), p.d.data(), p.size(), p.size(), slow);
  expect_relative_equal(fast, slow, 1e-12);
  expect_relative_equal(fast, reference_sums(o, p), 1e-12);
}

TEST(PorosityEstimator, CellListEqualsBruteForceIn3D) {
  const Particles p = random_box(3000, 30 * kD, 25 * kD, 35 * kD, 12);
  const pcdd::PorosityOptions o = options_3d();
  const pcdd::KernelPorosityEstimator est(o);
  std::vector<double> fast;
  est.solid_sums(p.xyz.data(), p.d.data(), p.size(), p.size(), fast);
  expect_relative_equal(fast, reference_sums(o, p), 1e-12);
}

// Every instruction set of the kernel sum this CPU has (scalar always; AVX2 and AVX-512 where
// present) against the independent O(N²) reference: 2D and 3D, with walls, unequal sizes, a
// dense cluster (runs of candidates much longer than a vector) and a lattice whose points sit
// exactly on cell boundaries.
// A named set of particles with the estimator's options, for the tests over several scenes.
struct Scene {
  const char* name;
  pcdd::PorosityOptions options;
  Particles particles;
};

// Calls f(simd) for every instruction set of the kernel sum this CPU has; returns how many.
template <class F>
int for_each_available_instruction_set(F&& f) {
  int tried = 0;
  for (pcdd::PorositySimd simd : {pcdd::PorositySimd::scalar, pcdd::PorositySimd::avx2,
                                  pcdd::PorositySimd::avx512}) {
    if (!pcdd::KernelPorosityEstimator::instruction_set_available(simd)) {
      std::printf("instruction set %s: not on this CPU, skipped\n", pcdd::porosity_simd_name(simd));
      continue;
    }
    ++tried;
    f(simd);
  }
  return tried;
}

TEST(PorosityEstimator, EveryInstructionSetEqualsIndependentReference) {
  std::vector<Scene> scenes;
  {
    pcdd::PorosityOptions o = options_2d();
    // One slanted wall (the reference mirrors across at most one wall: no corners).
    o.planes.push_back({::pcdd::Vec3(0, 0, 0), ::pcdd::Vec3(1, 0.2, 0)});
    scenes.push_back({"2D random, one wall", o, random_box(2500, 60 * kD, 40 * kD, kD, 21)});
  }
  {
    pcdd::PorosityOptions o = options_3d();
    o.planes.push_back({::pcdd::Vec3(0, 0, 0), ::pcdd::Vec3(0, 0, 1)});
    scenes.push_back({"3D random, one wall", o, random_box(2500, 25 * kD, 20 * kD, 30 * kD, 22)});
  }
  // 600 particles within 4 d: every candidate run holds hundreds of points.
  scenes.push_back({"2D dense cluster", options_2d(), random_box(600, 4 * kD, 4 * kD, kD, 23)});
  scenes.push_back({"3D dense cluster", options_3d(), random_box(600, 4 * kD, 4 * kD, 4 * kD, 24)});
  {
    // Square lattice of spacing h/4: with cells of support/3 = h, points lie on cell edges.
    Particles p;
    for (int i = 0; i < 40; ++i)
      for (int j = 0; j < 30; ++j) {
        p.xyz.insert(p.xyz.end(), {i * 0.625 * kD, j * 0.625 * kD, 0.0});
        p.d.push_back(kD);
      }
    scenes.push_back({"2D lattice on cell edges", options_2d(), p});
  }
  const int tried = for_each_available_instruction_set([&](pcdd::PorositySimd simd) {
    for (const Scene& sc : scenes) {
      SCOPED_TRACE(std::string(pcdd::porosity_simd_name(simd)) + ", " + sc.name);
      pcdd::KernelPorosityEstimator est(sc.options);
      est.set_instruction_set(simd);
      EXPECT_EQ(est.instruction_set(), simd);
      std::vector<double> fast;
      // No floating-point exception on the way, not even in discarded vector lanes: OpenFOAM
      // (pcddFoam's kernel porosity) runs with overflow, invalid and divide-by-zero trapped.
      std::feclearexcept(FE_ALL_EXCEPT);
      est.solid_sums(sc.particles.xyz.data(), sc.particles.d.data(), sc.particles.size(),
                     sc.particles.size(), fast);
      EXPECT_FALSE(std::fetestexcept(FE_OVERFLOW | FE_INVALID | FE_DIVBYZERO))
          << "overflow " << bool(std::fetestexcept(FE_OVERFLOW)) << ", invalid "
          << bool(std::fetestexcept(FE_INVALID)) << ", divide by zero "
          << bool(std::fetestexcept(FE_DIVBYZERO));
      expect_relative_equal(fast, reference_sums(sc.options, sc.particles), 1e-12);
    }
  });
  EXPECT_GE(tried, 1);
  // The automatic choice is one of the available sets; it reports "automatic" itself only on
  // a CPU whose best target has no name here (NEON, SSE4 without AVX2), never where AVX2 is.
  const pcdd::KernelPorosityEstimator est(options_2d());
  EXPECT_TRUE(pcdd::KernelPorosityEstimator::instruction_set_available(est.instruction_set()));
  if (est.instruction_set() == pcdd::PorositySimd::automatic) {
    EXPECT_FALSE(pcdd::KernelPorosityEstimator::instruction_set_available(pcdd::PorositySimd::avx2));
  } else if (pcdd::KernelPorosityEstimator::instruction_set_available(pcdd::PorositySimd::avx512)) {
    EXPECT_EQ(est.instruction_set(), pcdd::PorositySimd::avx512);
  }
}

// The cell edge follows the set's density (about 16 points per cell, clamped to
// [support/3, support]): sets spread so that the edge sits at either clamp and in between,
// in 2D and 3D, with walls (images are contributing-only points) — every instruction set
// equals the independent reference.
TEST(PorosityEstimator, EveryCellEdgeRegimeEqualsIndependentReference) {
  std::vector<Scene> scenes;
  auto with_wall = [](pcdd::PorosityOptions o) {
    o.planes.push_back({::pcdd::Vec3(0, 0, 0), ::pcdd::Vec3(1, 0, 0)});
    return o;
  };
  // 2D, 400 particles in L × L: edge sqrt(16 L² / 400) = 40 d, 6 d, 2 d against the support
  // 7.5 d and its third 2.5 d.
  scenes.push_back({"2D dilute (edge = support)", with_wall(options_2d()),
                    random_box(400, 200 * kD, 200 * kD, kD, 31)});
  scenes.push_back({"2D between the clamps", with_wall(options_2d()),
                    random_box(400, 30 * kD, 30 * kD, kD, 32)});
  scenes.push_back({"2D dense (edge = support / 3)", with_wall(options_2d()),
                    random_box(400, 10 * kD, 10 * kD, kD, 33)});
  // 3D, 600 particles in L³ (each side counted as at least one support): edge 17.9 d, 6.0 d,
  // 2.2 d.
  scenes.push_back({"3D dilute (edge = support)", with_wall(options_3d()),
                    random_box(600, 60 * kD, 60 * kD, 60 * kD, 34)});
  scenes.push_back({"3D between the clamps", with_wall(options_3d()),
                    random_box(600, 20 * kD, 20 * kD, 20 * kD, 35)});
  scenes.push_back({"3D dense (edge = support / 3)", with_wall(options_3d()),
                    random_box(600, 6 * kD, 6 * kD, 6 * kD, 36)});
  // A strip one support wide and 100 long, like the riser's slab on its side.
  scenes.push_back({"2D strip", with_wall(options_2d()),
                    random_box(1500, 7 * kD, 700 * kD, kD, 37)});
  const int tried = for_each_available_instruction_set([&](pcdd::PorositySimd simd) {
    for (const Scene& sc : scenes) {
      SCOPED_TRACE(std::string(pcdd::porosity_simd_name(simd)) + ", " + sc.name);
      pcdd::KernelPorosityEstimator est(sc.options);
      est.set_instruction_set(simd);
      std::vector<double> fast;
      est.solid_sums(sc.particles.xyz.data(), sc.particles.d.data(), sc.particles.size(),
                     sc.particles.size(), fast);
      expect_relative_equal(fast, reference_sums(sc.options, sc.particles), 1e-12);
    }
  });
  EXPECT_GE(tried, 1);
}

TEST(PorosityEstimator, OnePlaneWallEqualsIndependentReference) {
  const Particles p = random_box(2000, 40 * kD, 50 * kD, kD, 13);
  pcdd::PorosityOptions o = options_2d();
  // A slanted line wall x·(1, 0.3) = 0 (the z component is ignored in 2D).
  o.planes.push_back({::pcdd::Vec3(-kD, 0, 0), ::pcdd::Vec3(1, 0.3, 0.7)});
  std::vector<double> fast;
  pcdd::KernelPorosityEstimator(o).solid_sums(p.xyz.data(), p.d.data(), p.size(), p.size(), fast);
  expect_relative_equal(fast, reference_sums(o, p), 1e-12);
}

TEST(PorosityEstimator, CylinderWallEqualsIndependentReference) {
  // Pipe of radius 16 d along y through (16 d, ·, 16 d) (>= 2 supports); particles inside it.
  const double R = 16 * kD;
  Particles box = random_box(10000, 2 * R, 30 * kD, 2 * R, 14), p;
  for (std::size_t i = 0; i < box.size(); ++i) {
    const double x = box.xyz[3 * i] - R, z = box.xyz[3 * i + 2] - R;
    if (x * x + z * z >= R * R) continue;
    p.xyz.insert(p.xyz.end(), box.xyz.begin() + 3 * i, box.xyz.begin() + 3 * i + 3);
    p.d.push_back(box.d[i]);
  }
  ASSERT_GT(p.size(), 3000u);
  pcdd::PorosityOptions o = options_3d();
  o.cylinders.push_back({::pcdd::Vec3(R, 0, R), ::pcdd::Vec3(0, 2, 0), R});
  std::vector<double> fast;
  pcdd::KernelPorosityEstimator(o).solid_sums(p.xyz.data(), p.d.data(), p.size(), p.size(), fast);
  expect_relative_equal(fast, reference_sums(o, p), 1e-12);
}

TEST(PorosityEstimator, CircularWallIn2DEqualsIndependentReference) {
  const double R = 20 * kD;
  Particles box = random_box(3000, 2 * R, 2 * R, kD, 15), p;
  for (std::size_t i = 0; i < box.size(); ++i) {
    const double x = box.xyz[3 * i] - R, y = box.xyz[3 * i + 1] - R;
    if (x * x + y * y >= R * R) continue;
    p.xyz.insert(p.xyz.end(), box.xyz.begin() + 3 * i, box.xyz.begin() + 3 * i + 3);
    p.d.push_back(box.d[i]);
  }
  pcdd::PorosityOptions o = options_2d();
  o.cylinders.push_back({::pcdd::Vec3(R, R, 0), ::pcdd::Vec3(0, 0, -1), R});
  std::vector<double> fast;
  pcdd::KernelPorosityEstimator(o).solid_sums(p.xyz.data(), p.d.data(), p.size(), p.size(), fast);
  expect_relative_equal(fast, reference_sums(o, p), 1e-12);
}

TEST(PorosityEstimator, BoxOfSixWallsEqualsBruteForce) {
  // Several walls (images of images at edges and corners): cell list vs the O(N²) sum over
  // the same points.
  const double L = 20 * kD;
  const Particles p = random_box(3000, L, L, L, 16);
  pcdd::PorosityOptions o = options_3d();
  for (int a = 0; a < 3; ++a) {
    ::pcdd::Vec3 n = ::pcdd::Vec3::Zero();
    n[a] = 1.0;
    o.planes.push_back({::pcdd::Vec3::Zero(), n});
    o.planes.push_back({L * n, -n});
  }
  const pcdd::KernelPorosityEstimator est(o);
  std::vector<double> fast, slow;
  est.solid_sums(p.xyz.data(), p.d.data(), p.size(), p.size(), fast);
  est.solid_sums_brute_force(p.xyz.data(), p.d.data(), p.size(), p.size(), slow);
  expect_relative_equal(fast, slow, 1e-12);
}

TEST(PorosityEstimator, GhostsContributeButAreNotEvaluated) {
  const Particles p = random_box(4000, 40 * kD, 40 * kD, 40 * kD, 17);
  pcdd::PorosityOptions o = options_3d();
  o.planes.push_back({::pcdd::Vec3::Zero(), ::pcdd::Vec3(0, 0, 1)});
  const pcdd::KernelPorosityEstimator est(o);
  std::vector<double> all, part, brute;
  est.solid_sums(p.xyz.data(), p.d.data(), p.size(), p.size(), all);
  est.solid_sums(p.xyz.data(), p.d.data(), 1500, p.size(), part);
  est.solid_sums_brute_force(p.xyz.data(), p.d.data(), 1500, p.size(), brute);
  ASSERT_EQ(part.size(), 1500u);
  expect_relative_equal(part, std::vector<double>(all.begin(), all.begin() + 1500), 1e-12);
  expect_relative_equal(part, brute, 1e-12);
}

// Radii read in place (a DEM code's per-atom array) give the sums of diameters 2 r, bit for
// bit: the diameter is formed the same way before the volume.
TEST(PorosityEstimator, RadiiGiveTheSumsOfTheirDiameters) {
  Particles p = random_box(3000, 40 * kD, 40 * kD, 40 * kD, 29);
  std::vector<double> radii(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    radii[i] = (0.3 + 0.4 * static_cast<double>(i % 7) / 7.0) * kD;
    p.d[i] = 2.0 * radii[i];
  }
  pcdd::PorosityOptions o = options_3d();
  o.planes.push_back({::pcdd::Vec3::Zero(), ::pcdd::Vec3(0, 0, 1)});
  const pcdd::KernelPorosityEstimator est(o);
  std::vector<double> from_d, from_r;
  est.solid_sums(p.xyz.data(), p.d.data(), 2000, p.size(), from_d);
  est.solid_sums_from_radii(p.xyz.data(), radii.data(), 2000, p.size(), from_r);
  ASSERT_EQ(from_r.size(), 2000u);
  for (std::size_t i = 0; i < from_d.size(); ++i) ASSERT_EQ(from_d[i], from_r[i]) << i;
}

// Evaluated particles and contributing-only ones (ghosts, wall images) take separate paths in
// the sum (evaluated pairs once, the others from each evaluated particle): with both kinds
// mixed in space and walls making images of both, every instruction set equals the O(N²) sum.
TEST(PorosityEstimator, MixedGhostsAndWallsEqualBruteForceOnEveryInstructionSet) {
  struct Scene {
    const char* name;
    pcdd::PorosityOptions options;
    Particles particles;
    std::size_t n_eval;
  };
  std::vector<Scene> scenes;
  {
    pcdd::PorosityOptions o = options_2d();
    o.planes.push_back({::pcdd::Vec3(0, 0, 0), ::pcdd::Vec3(1, 0, 0)});
    o.planes.push_back({::pcdd::Vec3(0, 0, 0), ::pcdd::Vec3(0, 1, 0)});
    scenes.push_back({"2D, two walls", o, random_box(3000, 50 * kD, 40 * kD, kD, 31), 1700});
  }
  {
    pcdd::PorosityOptions o = options_3d();
    o.planes.push_back({::pcdd::Vec3(0, 0, 0), ::pcdd::Vec3(0, 0, 1)});
    scenes.push_back({"3D, one wall", o, random_box(3000, 25 * kD, 20 * kD, 30 * kD, 32), 900});
  }
  scenes.push_back({"2D dense cluster", options_2d(), random_box(600, 4 * kD, 4 * kD, kD, 33), 250});
  const int tried = for_each_available_instruction_set([&](pcdd::PorositySimd simd) {
    for (const Scene& sc : scenes) {
      SCOPED_TRACE(std::string(pcdd::porosity_simd_name(simd)) + ", " + sc.name);
      pcdd::KernelPorosityEstimator est(sc.options);
      est.set_instruction_set(simd);
      std::vector<double> fast, brute;
      // random_box's points are in random order: the first n_eval are spread over the box.
      est.solid_sums(sc.particles.xyz.data(), sc.particles.d.data(), sc.n_eval,
                     sc.particles.size(), fast);
      est.solid_sums_brute_force(sc.particles.xyz.data(), sc.particles.d.data(), sc.n_eval,
                                 sc.particles.size(), brute);
      ASSERT_EQ(fast.size(), sc.n_eval);
      expect_relative_equal(fast, brute, 1e-12);
    }
  });
  EXPECT_GE(tried, 1);
}

// Two MPI-like sub-domains split at x = L/2, each passing its own particles followed by the
// other side's particles within the support (its ghosts), reproduce the serial result — also
// for particles near the wall, whose ghost neighbours must be mirrored too.
TEST(PorosityEstimator, DomainSplitWithGhostsReproducesSerialResult) {
  const double L = 60 * kD;
  const Particles p = random_box(5000, L, 30 * kD, kD, 18);
  pcdd::PorosityOptions o = options_2d();
  o.planes.push_back({::pcdd::Vec3(0, 0, 0), ::pcdd::Vec3(0, 1, 0)});  // wall y = 0
  const pcdd::KernelPorosityEstimator est(o);
  std::vector<double> serial;
  est.solid_sums(p.xyz.data(), p.d.data(), p.size(), p.size(), serial);
  const double cut = L / 2, reach = est.support();
  for (int side = 0; side < 2; ++side) {
    Particles local;
    std::vector<std::size_t> ids;
    auto mine = [&](std::size_t i) { return (p.xyz[3 * i] < cut) == (side == 0); };
    for (std::size_t i = 0; i < p.size(); ++i)
      if (mine(i)) {
        local.xyz.insert(local.xyz.end(), p.xyz.begin() + 3 * i, p.xyz.begin() + 3 * i + 3);
        local.d.push_back(p.d[i]);
        ids.push_back(i);
      }
    const std::size_t n_local = local.size();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!mine(i) && std::abs(p.xyz[3 * i] - cut) < reach) {
        local.xyz.insert(local.xyz.end(), p.xyz.begin() + 3 * i, p.xyz.begin() + 3 * i + 3);
        local.d.push_back(p.d[i]);
      }
    ASSERT_GT(local.size(), n_local);
    std::vector<double> sums;
    est.solid_sums(local.xyz.data(), local.d.data(), n_local, local.size(), sums);
    for (std::size_t k = 0; k < n_local; ++k)
      ASSERT_NEAR(sums[k], serial[ids[k]], 1e-12 * serial[ids[k]]) << "side " << side;
  }
}

TEST(PorosityEstimator, SelfTermIsCounted) {
  // A lone particle sees only itself: S = W(0) V / t.
  const double xyz[3] = {1.0, 2.0, 3.0}, d[1] = {kD};
  std::vector<double> s2, s3;
  pcdd::KernelPorosityEstimator(options_2d()).solid_sums(xyz, d, 1, 1, s2);
  pcdd::KernelPorosityEstimator(options_3d()).solid_sums(xyz, d, 1, 1, s3);
  const double v = kPi * kD * kD * kD / 6.0;
  EXPECT_NEAR(s2[0], pcdd::QuinticKernel(2, 2.5 * kD).value(0.0) * v / kD, 1e-14 * s2[0]);
  EXPECT_NEAR(s3[0], pcdd::QuinticKernel(3, 2.5 * kD).value(0.0) * v, 1e-14 * s3[0]);
}

// Every registered kernel (pcdd/kernel_registry.hpp) through the same sums: on every
// instruction set, with walls (plane, cylinder) and ghosts, equal to the independent reference
// and the O(N²) sum; the scalar pair sum equals the vectorised ones to rounding; no
// floating-point exception; the self term is the kernel's W(0).
TEST(PorosityEstimator, EveryKernelOnEveryInstructionSetEqualsIndependentReference) {
  for (std::size_t kernel = 0; kernel < pcdd::Kernels::size; ++kernel) {
    const std::string name = pcdd::kernel_name(kernel);
    std::vector<Scene> scenes;
    {
      pcdd::PorosityOptions o = options_2d();
      o.planes.push_back({::pcdd::Vec3(0, 0, 0), ::pcdd::Vec3(1, 0.2, 0)});
      scenes.push_back({"2D random, one wall", o, random_box(2500, 60 * kD, 40 * kD, kD, 21)});
    }
    {
      pcdd::PorosityOptions o = options_3d();
      o.planes.push_back({::pcdd::Vec3(0, 0, 0), ::pcdd::Vec3(0, 0, 1)});
      scenes.push_back({"3D random, one wall", o, random_box(2500, 25 * kD, 20 * kD, 30 * kD, 22)});
    }
    {
      // Pipe of radius 16 d along z through (16 d, 16 d): >= 2 supports for every kernel.
      pcdd::PorosityOptions o = options_3d();
      o.cylinders.push_back({::pcdd::Vec3(16 * kD, 16 * kD, 0), ::pcdd::Vec3(0, 0, 1), 16 * kD});
      Particles in;
      const Particles all = random_box(4000, 32 * kD, 32 * kD, 20 * kD, 25);
      for (std::size_t i = 0; i < all.size(); ++i)
        if (std::hypot(all.xyz[3 * i] - 16 * kD, all.xyz[3 * i + 1] - 16 * kD) < 16 * kD) {
          in.xyz.insert(in.xyz.end(), all.xyz.begin() + 3 * i, all.xyz.begin() + 3 * i + 3);
          in.d.push_back(all.d[i]);
        }
      scenes.push_back({"3D pipe", o, in});
    }
    scenes.push_back({"2D dense cluster", options_2d(), random_box(600, 4 * kD, 4 * kD, kD, 23)});
    scenes.push_back({"3D dense cluster", options_3d(), random_box(600, 4 * kD, 4 * kD, 4 * kD, 24)});
    for (Scene& sc : scenes) sc.options.kernel = name;
    std::vector<std::vector<double>> scalar(scenes.size());
    const int tried = for_each_available_instruction_set([&](pcdd::PorositySimd simd) {
      for (std::size_t k = 0; k < scenes.size(); ++k) {
        const Scene& sc = scenes[k];
        SCOPED_TRACE(name + ", " + pcdd::porosity_simd_name(simd) + ", " + sc.name);
        pcdd::KernelPorosityEstimator est(sc.options);
        EXPECT_EQ(std::string(est.kernel_name()), name);
        est.set_instruction_set(simd);
        std::vector<double> fast, ghosts, brute;
        std::feclearexcept(FE_ALL_EXCEPT);
        est.solid_sums(sc.particles.xyz.data(), sc.particles.d.data(), sc.particles.size(),
                       sc.particles.size(), fast);
        EXPECT_FALSE(std::fetestexcept(FE_OVERFLOW | FE_INVALID | FE_DIVBYZERO));
        expect_relative_equal(fast, reference_sums(sc.options, sc.particles), 1e-12);
        if (simd == pcdd::PorositySimd::scalar) scalar[k] = fast;
        else expect_relative_equal(fast, scalar[k], 1e-12);
        // The last 40 % only contribute (ghosts).
        const std::size_t n_eval = sc.particles.size() * 6 / 10;
        est.solid_sums(sc.particles.xyz.data(), sc.particles.d.data(), n_eval, sc.particles.size(),
                       ghosts);
        est.solid_sums_brute_force(sc.particles.xyz.data(), sc.particles.d.data(), n_eval,
                                   sc.particles.size(), brute);
        expect_relative_equal(ghosts, brute, 1e-12);
      }
    });
    EXPECT_GE(tried, 1);
    // A lone particle: S = W(0) V / t, W(0) = σ w(0) of the kernel.
    const double xyz[3] = {1.0, 2.0, 3.0}, d[1] = {kD};
    for (int dim : {2, 3}) {
      pcdd::PorosityOptions o = dim == 2 ? options_2d() : options_3d();
      o.kernel = name;
      std::vector<double> s;
      pcdd::KernelPorosityEstimator(o).solid_sums(xyz, d, 1, 1, s);
      const double v = kPi * kD * kD * kD / 6.0 / (dim == 2 ? kD : 1.0);
      EXPECT_NEAR(s[0], pcdd::SmoothingKernel(name, dim, o.h).value(0.0) * v, 1e-14 * s[0]) << name;
      EXPECT_DOUBLE_EQ(pcdd::KernelPorosityEstimator(o).support(),
                       pcdd::SmoothingKernel(name, dim, o.h).support());
    }
  }
}

TEST(PorosityEstimator, UnknownKernelIsRefusedNamingTheKnownOnes) {
  pcdd::PorosityOptions o = options_3d();
  o.kernel = "cubic";
  try {
    pcdd::KernelPorosityEstimator est(o);
    ADD_FAILURE() << "no exception";
  } catch (const pcdd::InvalidArgument& e) {
    EXPECT_EQ(e.argument(), "kernel");
    EXPECT_NE(std::string(e.what()).find("'cubic' (known: quintic, wendlandC2"), std::string::npos)
        << e.what();
  }
}

TEST(PorosityEstimator, EmptySetAndOnlyGhosts) {
  const pcdd::KernelPorosityEstimator est(options_3d());
  std::vector<double> sums(5, 1.0);
  est.solid_sums(nullptr, nullptr, 0, 0, sums);
  EXPECT_TRUE(sums.empty());
  const double xyz[3] = {0, 0, 0}, d[1] = {kD};
  est.solid_sums(xyz, d, 0, 1, sums);  // a ghost alone: nothing to evaluate
  EXPECT_TRUE(sums.empty());
}

TEST(PorosityEstimator, WidelySpreadSetUsesBoundedGridAndStaysExact) {
  // Two clusters 1 m apart (2e4 supports): the grid must not grow with the gap.
  Particles a = random_box(500, 20 * kD, 20 * kD, 20 * kD, 19);
  const Particles b = random_box(500, 20 * kD, 20 * kD, 20 * kD, 20);
  for (std::size_t i = 0; i < b.size(); ++i) {
    a.xyz.insert(a.xyz.end(), {b.xyz[3 * i] + 1.0, b.xyz[3 * i + 1] - 1.0, b.xyz[3 * i + 2] + 1.0});
    a.d.push_back(b.d[i]);
  }
  const pcdd::KernelPorosityEstimator est(options_3d());
  std::vector<double> fast, slow;
  est.solid_sums(a.xyz.data(), a.d.data(), a.size(), a.size(), fast);
  est.solid_sums_brute_force(a.xyz.data(), a.d.data(), a.size(), a.size(), slow);
  expect_relative_equal(fast, slow, 1e-12);
}

TEST(PorosityEstimator, LambdaMakesMeanSolidFractionEqualFillingRatio) {
  // A random fill of a 2D slab between two walls; ε_ts = N (π d³/6) / (W H t) from the
  // geometry alone, independent of the kernel.
  const std::size_t n = 4000;
  const double w = 60 * kD, hgt = 150 * kD;
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> xyz, d(n, kD);
  for (std::size_t i = 0; i < n; ++i)
    xyz.insert(xyz.end(), {kD / 2 + (w - kD) * u(rng), hgt * u(rng), 0.0});
  const double filling = n * (kPi * kD * kD * kD / 6.0) / (w * hgt * kD);
  pcdd::PorosityOptions o = options_2d();
  o.planes.push_back({::pcdd::Vec3(0, 0, 0), ::pcdd::Vec3(1, 0, 0)});
  o.planes.push_back({::pcdd::Vec3(w, 0, 0), ::pcdd::Vec3(-1, 0, 0)});
  o.porosity_floor = 0.0;
  const pcdd::KernelPorosityEstimator est(o);
  std::vector<double> sums;
  est.solid_sums(xyz.data(), d.data(), n, n, sums);
  double total = 0.0;
  for (double s : sums) total += s;
  const double lambda = pcdd::calibrate_lambda(total, n, filling);
  const pcdd::PorosityResult r = est.porosity_from_sums(sums, lambda);
  double mean_solid = 0.0;
  for (double e : r.porosity) mean_solid += (1.0 - e) / n;
  EXPECT_NEAR(mean_solid, filling, 1e-12 * filling);
  EXPECT_EQ(r.clamped, 0u);
  // An explicit λ is used as given: ε = 1 − λ S.
  const pcdd::PorosityResult r2 = est.porosity_from_sums(sums, 0.8);
  EXPECT_DOUBLE_EQ(r2.porosity[7], 1.0 - 0.8 * sums[7]);
}

TEST(PorosityEstimator, ClampRaisesToFloorAndCounts) {
  pcdd::PorosityOptions o = options_3d();
  o.porosity_floor = 0.4;
  const pcdd::KernelPorosityEstimator est(o);
  const std::vector<double> sums = {0.1, 0.59, 0.61, 0.9, 0.6};
  const pcdd::PorosityResult r = est.porosity_from_sums(sums, 1.0);
  EXPECT_EQ(r.clamped, 2u);  // 0.61 and 0.9 give ε < 0.4; 0.6 gives exactly 0.4 (not below)
  EXPECT_DOUBLE_EQ(r.porosity[0], 0.9);
  EXPECT_EQ(r.porosity[2], 0.4);
  EXPECT_EQ(r.porosity[3], 0.4);
}

template <class F>
void expect_invalid(F f, const std::string& name) {
  try {
    f();
    ADD_FAILURE() << "no exception, expected one naming " << name;
  } catch (const pcdd::InvalidArgument& e) {
    EXPECT_EQ(e.argument(), name) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(name + ":", 0), 0u) << e.what();
  }
}

TEST(PorosityEstimator, RejectsBadOptions) {
  auto with = [](auto change) {
    return [change]() {
      pcdd::PorosityOptions o = options_2d();
      change(o);
      pcdd::KernelPorosityEstimator est(o);
    };
  };
  expect_invalid(with([](pcdd::PorosityOptions& o) { o.h = 0.0; }), "h");
  expect_invalid(with([](pcdd::PorosityOptions& o) { o.h = -1e-4; }), "h");
  expect_invalid(with([](pcdd::PorosityOptions& o) { o.dim = 1; }), "dim");
  expect_invalid(with([](pcdd::PorosityOptions& o) { o.dim = 4; }), "dim");
  expect_invalid(with([](pcdd::PorosityOptions& o) { o.slab_thickness = 0.0; }), "slab_thickness");
  expect_invalid(with([](pcdd::PorosityOptions& o) { o.slab_thickness = -kD; }), "slab_thickness");
  expect_invalid(with([](pcdd::PorosityOptions& o) { o.slab_normal_axis = 3; }), "slab_normal_axis");
  expect_invalid(with([](pcdd::PorosityOptions& o) { o.porosity_floor = 1.0; }), "porosity_floor");
  expect_invalid(with([](pcdd::PorosityOptions& o) { o.porosity_floor = -0.1; }), "porosity_floor");
  expect_invalid(with([](pcdd::PorosityOptions& o) {
                   o.planes.push_back({::pcdd::Vec3::Zero(), ::pcdd::Vec3(0, 0, 1)});
                 }),
                 "planes[0].normal");  // along the slab normal: no line in the slab plane
  expect_invalid(with([](pcdd::PorosityOptions& o) {
                   o.cylinders.push_back({::pcdd::Vec3::Zero(), ::pcdd::Vec3(0, 0, 1), -1.0});
                 }),
                 "cylinders[0].radius");
  expect_invalid(with([](pcdd::PorosityOptions& o) {
                   o.cylinders.push_back({::pcdd::Vec3::Zero(), ::pcdd::Vec3(1, 0, 0), 1.0});
                 }),
                 "cylinders[0].axis_direction");
  // In 3D the slab thickness is not used and may stay 0.
  pcdd::PorosityOptions o3 = options_3d();
  EXPECT_NO_THROW(pcdd::KernelPorosityEstimator{o3});
}

TEST(PorosityEstimator, RejectsBadData) {
  const pcdd::KernelPorosityEstimator est(options_3d());
  const double xyz[6] = {0, 0, 0, kD, 0, 0};
  std::vector<double> sums;
  const double bad_d[2] = {kD, -kD};
  expect_invalid([&] { est.solid_sums(xyz, bad_d, 2, 2, sums); }, "diameters");
  const double bad_r[2] = {0.5 * kD, std::nan("")};
  expect_invalid([&] { est.solid_sums_from_radii(xyz, bad_r, 2, 2, sums); }, "radii");
  expect_invalid([&] { est.solid_sums_from_radii(xyz, nullptr, 2, 2, sums); }, "radii");
  const double nan_xyz[6] = {0, 0, 0, std::nan(""), 0, 0};
  const double d[2] = {kD, kD};
  expect_invalid([&] { est.solid_sums(nan_xyz, d, 2, 2, sums); }, "xyz");
  expect_invalid([&] { est.solid_sums(xyz, d, 3, 2, sums); }, "n_eval");
  expect_invalid([&] { est.compute(xyz, d, 2, 0.0); }, "lambda");
  expect_invalid([&] { est.porosity_from_sums({0.1}, -1.0); }, "lambda");
  expect_invalid([] { pcdd::calibrate_lambda(1.0, 10, 0.0); }, "filling_ratio");
  expect_invalid([] { pcdd::calibrate_lambda(1.0, 10, 1.5); }, "filling_ratio");
  expect_invalid([] { pcdd::calibrate_lambda(0.0, 10, 0.5); }, "sum_of_sums");
  expect_invalid([] { pcdd::calibrate_lambda(1.0, 0, 0.5); }, "count");
}

}  // namespace
