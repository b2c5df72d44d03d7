// Kernel porosity (doc/design.md §1.1) on regular lattices, whose solid fraction is known exactly,
// in the bulk and next to walls where mirror particles must continue the lattice.
//
// Tolerance of the bulk checks: on an infinite lattice Σ_j W(r_j) · (cell area or volume)
// → 1 by Poisson summation, with an error made of the kernel's Fourier transform at the
// reciprocal lattice vectors; the quintic spline is C⁴, so the error decays ~ (h/a)^−6.
// Measured over h/a ∈ [2.5, 3) (steps of 0.01, square/hex/SC/FCC) the relative error is at
// most 5.8e-6, and over h/a ∈ [4.5, 5) at most 1.2e-7; the tests use h = 2.5 d with nearest
// spacing a = d and check 1e-5 relative, and check the convergence at h = 5 a to 2e-7.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>


#include "pcdd/porosity_estimator.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kD = 54e-6;  // reference particle diameter [m]

struct Set {
  std::vector<double> xyz;
  std::vector<double> d;
  void add(const ::pcdd::Vec3& p, double diameter = kD) {
    xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
    d.push_back(diameter);
  }
  std::size_t size() const { return d.size(); }
  ::pcdd::Vec3 at(std::size_t i) const { return {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]}; }
};

pcdd::PorosityOptions slab(double h, int normal_axis = 2) {
  pcdd::PorosityOptions o;
  o.dim = 2;
  o.slab_normal_axis = normal_axis;
  o.h = h;
  o.slab_thickness = kD;
  o.porosity_floor = 0.0;
  return o;
}

pcdd::PorosityOptions bed(double h) {
  pcdd::PorosityOptions o;
  o.dim = 3;
  o.h = h;
  o.porosity_floor = 0.0;
  return o;
}

std::vector<double> sums_of(const pcdd::PorosityOptions& o, const Set& s) {
  std::vector<double> sums;
  pcdd::KernelPorosityEstimator(o).solid_sums(s.xyz.data(), s.d.data(), s.size(), s.size(), sums);
  return sums;
}

// Checks every particle at least `margin` inside the lattice's extent (so its support is
// full) against the exact fraction; returns how many were checked.
std::size_t check_bulk(const Set& s, const std::vector<double>& sums, double exact,
                       double rel_tol, const ::pcdd::Vec3& lo, const ::pcdd::Vec3& hi,
                       double margin, int dims) {
  std::size_t checked = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const ::pcdd::Vec3 p = s.at(i);
    bool inside = true;
    for (int a = 0; a < dims; ++a) inside = inside && p[a] > lo[a] + margin && p[a] < hi[a] - margin;
    if (!inside) continue;
    EXPECT_NEAR(sums[i], exact, rel_tol * exact) << "particle " << i;
    ++checked;
  }
  return checked;
}

// Square lattice, spacing a, in the z = 0 plane: fraction (π d³/6)/(a² t).
Set square(double a, int half) {
  Set s;
  for (int i = -half; i <= half; ++i)
    for (int j = -half; j <= half; ++j) s.add({i * a, j * a, 0.0});
  return s;
}

TEST(PorosityLattice, SquareSlabBulkEqualsExactFraction) {
  const double a = kD, h = 2.5 * kD;
  const Set s = square(a, 12);
  const double exact = (kPi * kD * kD * kD / 6.0) / (a * a * kD);  // π/6
  const std::vector<double> sums = sums_of(slab(h), s);
  const double ext = 12 * a;
  EXPECT_GT(check_bulk(s, sums, exact, 1e-5, {-ext, -ext, 0}, {ext, ext, 0}, 3 * h, 2), 10u);
  // The porosity itself, with λ = 1.
  const pcdd::PorosityResult r = pcdd::KernelPorosityEstimator(slab(h)).compute(
      s.xyz.data(), s.d.data(), s.size(), 1.0);
  EXPECT_NEAR(r.porosity[s.size() / 2], 1.0 - kPi / 6.0, 1e-5 * kPi / 6.0);
}

TEST(PorosityLattice, HexagonalSlabBulkEqualsExactFraction) {
  // Nearest spacing a, area per particle (√3/2) a²: fraction π d³/6 / (√3/2 a² t).
  const double a = kD, h = 2.5 * kD;
  Set s;
  const int half = 14;
  for (int j = -half; j <= half; ++j)
    for (int i = -half; i <= half; ++i)
      s.add({(i + 0.5 * (j & 1)) * a, j * a * std::sqrt(3.0) / 2.0, 0.0});
  const double exact = (kPi * kD * kD * kD / 6.0) / (std::sqrt(3.0) / 2.0 * a * a * kD);
  const std::vector<double> sums = sums_of(slab(h), s);
  const double ex = half * a, ey = half * a * std::sqrt(3.0) / 2.0;
  EXPECT_GT(check_bulk(s, sums, exact, 1e-5, {-ex, -ey, 0}, {ex, ey, 0}, 3 * h, 2), 10u);
}

TEST(PorosityLattice, SimpleCubicBulkEqualsExactFraction) {
  const double a = kD, h = 2.5 * kD;
  Set s;
  const int half = 10;
  for (int i = -half; i <= half; ++i)
    for (int j = -half; j <= half; ++j)
      for (int k = -half; k <= half; ++k) s.add({i * a, j * a, k * a});
  const double exact = kPi / 6.0;  // π d³/6 / a³
  const std::vector<double> sums = sums_of(bed(h), s);
  const double e = half * a;
  EXPECT_GT(check_bulk(s, sums, exact, 1e-5, {-e, -e, -e}, {e, e, e}, 3 * h, 3), 100u);
}

TEST(PorosityLattice, FaceCentredCubicBulkEqualsExactFractionAndClampCounts) {
  // Cube side A = √2 a (nearest spacing a = d), 4 particles per cube: fraction π/(3√2).
  const double a = kD, h = 2.5 * kD, A = std::sqrt(2.0) * a;
  Set s;
  const int half = 7;
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  for (int i = -half; i < half; ++i)
    for (int j = -half; j < half; ++j)
      for (int k = -half; k < half; ++k)
        for (const auto& b : basis) s.add({(i + b[0]) * A, (j + b[1]) * A, (k + b[2]) * A});
  const double exact = kPi / (3.0 * std::sqrt(2.0));
  const std::vector<double> sums = sums_of(bed(h), s);
  const double e = half * A;
  EXPECT_GT(check_bulk(s, sums, exact, 1e-5, {-e, -e, -e}, {e, e, e}, 3 * h, 3), 100u);

  // FCC porosity 1 − 0.7405 lies below the random-close-packing floor 0.36: every particle
  // with 1 − S_i < 0.36 must be raised to the floor and counted.
  pcdd::PorosityOptions o = bed(h);
  o.porosity_floor = 0.36;
  const pcdd::PorosityResult r =
      pcdd::KernelPorosityEstimator(o).porosity_from_sums(sums, 1.0);
  std::size_t below = 0;
  for (std::size_t i = 0; i < sums.size(); ++i) {
    if (1.0 - sums[i] < 0.36) {
      ++below;
      EXPECT_EQ(r.porosity[i], 0.36);
    } else {
      EXPECT_DOUBLE_EQ(r.porosity[i], 1.0 - sums[i]);
    }
  }
  EXPECT_GT(below, 100u);
  EXPECT_EQ(r.clamped, below);
}

TEST(PorosityLattice, BulkErrorConvergesWithSmoothingLength) {
  // Same square lattice, h = 5 a: error below 2e-7 (measured envelope 1.2e-7, see top).
  const double a = kD, h = 5.0 * a;
  const Set s = square(a, 22);
  const std::vector<double> sums = sums_of(slab(h), s);
  const double ext = 22 * a;
  EXPECT_GT(check_bulk(s, sums, kPi / 6.0, 2e-7, {-ext, -ext, 0}, {ext, ext, 0}, 3 * h, 2), 10u);
}

// Square lattice in the half plane x > 0 with the wall at x = 0 halfway between the wall
// row (x = a/2) and its image (x = −a/2): the images continue the lattice exactly, so every
// particle's sum equals that of the same site in the full lattice, to round-off.
TEST(PorosityLattice, PlaneWallMirrorsRestoreTheBulkSumExactly) {
  const double a = kD, h = 2.5 * kD;
  const int rows = 14, half = 14;
  Set wall_side, full;
  for (int i = -rows; i < rows; ++i)
    for (int j = -half; j <= half; ++j) {
      const ::pcdd::Vec3 p((i + 0.5) * a, j * a, 0.0);
      full.add(p);
      if (i >= 0) wall_side.add(p);
    }
  pcdd::PorosityOptions o = slab(h);
  o.planes.push_back({::pcdd::Vec3(0, 0, 0), ::pcdd::Vec3(1, 0, 0)});
  const std::vector<double> with_wall = sums_of(o, wall_side);
  const std::vector<double> reference = sums_of(slab(h), full);
  // Full-lattice index of wall-side particle (i, j): (i + rows)(2 half + 1) + j + half.
  std::size_t checked = 0;
  for (int i = 0; i < rows; ++i)
    for (int j = -half; j <= half; ++j) {
      if (std::abs(j) * a > half * a - 3 * h) continue;  // y edge of the finite lattice
      if (i * a > rows * a - 3 * h - a) continue;      // x edge away from the wall
      const std::size_t k = static_cast<std::size_t>(i * (2 * half + 1) + j + half);
      const std::size_t kf = static_cast<std::size_t>((i + rows) * (2 * half + 1) + j + half);
      EXPECT_NEAR(with_wall[k], reference[kf], 1e-12 * reference[kf]) << i << "," << j;
      ++checked;
    }
  EXPECT_GT(checked, 10u);
  // The row at the wall also equals the exact lattice fraction, like the bulk.
  EXPECT_NEAR(with_wall[static_cast<std::size_t>(half)], kPi / 6.0, 1e-5 * kPi / 6.0);
  // Without mirrors the same particle misses about half its neighbourhood.
  const std::vector<double> no_mirror = sums_of(slab(h), wall_side);
  EXPECT_LT(no_mirror[static_cast<std::size_t>(half)], 0.7 * kPi / 6.0);
}

// Quadrant lattice with walls x = 0 and y = 0: the corner needs the image of an image.
TEST(PorosityLattice, CornerOfTwoWallsEqualsBulk) {
  const double a = kD, h = 2.5 * kD;
  const int n = 12;
  Set s;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) s.add({(i + 0.5) * a, (j + 0.5) * a, 0.0});
  pcdd::PorosityOptions o = slab(h);
  o.planes.push_back({::pcdd::Vec3(0, 0, 0), ::pcdd::Vec3(1, 0, 0)});
  o.planes.push_back({::pcdd::Vec3(0, 0, 0), ::pcdd::Vec3(0, 2, 0)});  // not unit: allowed
  const std::vector<double> sums = sums_of(o, s);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(sums[static_cast<std::size_t>(i * n + j)], kPi / 6.0, 1e-5 * kPi / 6.0)
          << i << "," << j;
}

// A rotation matrix: axis_angle(θ, u) turns by θ about the unit vector u (Rodrigues' formula).
struct Rotation {
  double m[3][3];
  ::pcdd::Vec3 operator*(const ::pcdd::Vec3& x) const {
    return {m[0][0] * x[0] + m[0][1] * x[1] + m[0][2] * x[2],
            m[1][0] * x[0] + m[1][1] * x[1] + m[1][2] * x[2],
            m[2][0] * x[0] + m[2][1] * x[1] + m[2][2] * x[2]};
  }
  Rotation operator*(const Rotation& o) const {
    Rotation r{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) r.m[i][j] += m[i][k] * o.m[k][j];
    return r;
  }
};

Rotation axis_angle(double angle, const ::pcdd::Vec3& u) {
  const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
  const double x = u[0], y = u[1], z = u[2];
  return {{{t * x * x + c, t * x * y - s * z, t * x * z + s * y},
           {t * x * y + s * z, t * y * y + c, t * y * z - s * x},
           {t * x * z - s * y, t * y * z + s * x, t * z * z + c}}};
}

// Simple-cubic lattice against a wall, the whole arrangement turned by an arbitrary
// rotation: the general plane normal must give the bulk value at the wall.
TEST(PorosityLattice, RotatedSimpleCubicAgainstPlaneWallEqualsBulk) {
  const double a = kD, h = 2.5 * kD;
  const Rotation rot = axis_angle(0.7, ::pcdd::Vec3(1, 2, 3).normalized()) *
                       axis_angle(-1.1, ::pcdd::Vec3(0.3, -1, 0.2).normalized());
  const ::pcdd::Vec3 origin(1e-3, -2e-3, 0.5e-3);
  Set s;
  const int half = 9, depth = 10;
  std::size_t probe = 0;
  for (int i = 0; i < depth; ++i)
    for (int j = -half; j <= half; ++j)
      for (int k = -half; k <= half; ++k) {
        if (i == 0 && j == 0 && k == 0) probe = s.size();
        s.add(origin + rot * ::pcdd::Vec3((i + 0.5) * a, j * a, k * a));
      }
  pcdd::PorosityOptions o = bed(h);
  o.planes.push_back({origin, rot * ::pcdd::Vec3(3, 0, 0)});
  const std::vector<double> sums = sums_of(o, s);
  EXPECT_NEAR(sums[probe], kPi / 6.0, 1e-5 * kPi / 6.0);
  // A second-row particle also sees the lattice continued.
  EXPECT_NEAR(sums[probe + static_cast<std::size_t>((2 * half + 1) * (2 * half + 1))], kPi / 6.0,
              1e-5 * kPi / 6.0);
}

// 2D slab lying in the y–z plane (slab normal = x), wall a line in that plane at 30°.
TEST(PorosityLattice, SlabNormalAlongXWithTiltedWallEqualsBulk) {
  const double a = kD, h = 2.5 * kD, c = std::cos(kPi / 6), sn = std::sin(kPi / 6);
  Set s;
  const int half = 14, depth = 14;
  std::size_t probe = 0;
  for (int i = 0; i < depth; ++i)
    for (int j = -half; j <= half; ++j) {
      if (i == 0 && j == 0) probe = s.size();
      const double u = (i + 0.5) * a, v = j * a;  // u across the wall, v along it
      // x (across the slab) is arbitrary: the estimator must ignore it in 2D.
      s.add({0.3 * kD * ((i + j) % 3), c * u - sn * v, sn * u + c * v});
    }
  pcdd::PorosityOptions o = slab(h, 0);
  o.planes.push_back({::pcdd::Vec3(5.0, 0, 0), ::pcdd::Vec3(0.4, c, sn)});
  const std::vector<double> sums = sums_of(o, s);
  EXPECT_NEAR(sums[probe], kPi / 6.0, 1e-5 * kPi / 6.0);
}

// Cylinder wall in a slab (a circular wall): a uniform fill discretised as a fine polar grid
// (rings Δρ apart, Δθ apart on each ring, each point weighted by its area ρ Δρ Δθ times the
// solid fraction φ) is the midpoint quadrature of ∫ W φ dA = φ (the kernel integrates to 1).
// The images across the wall, Jacobian-weighted, continue that grid outwards, so a point on
// the outermost ring must see the same sum as a point deep inside the annulus — both φ to
// quadrature accuracy. Without the Jacobian the wall point would lose ≈ 0.87 d/R = 2.2 %.
TEST(PorosityLattice, CircularWallMirrorsKeepAUniformFillUniform) {
  const double h = 2.5 * kD, R = 40 * kD, t = kD, phi = 0.3;
  const double drho = 0.25 * kD, dth = drho / R;
  const int rings = 120, per_ring = static_cast<int>(std::round(2.0 * kPi / dth));
  const double dtheta = 2.0 * kPi / per_ring;
  Set fill;
  std::size_t wall_probe = 0, bulk_probe = 0;
  for (int k = 0; k < rings; ++k) {
    const double rho = R - (k + 0.5) * drho;
    const double weight = phi * rho * drho * dtheta;           // solid volume / t of the point
    const double d = std::cbrt(6.0 * t * weight / kPi);        // weight = π d³ / (6 t)
    for (int m = 0; m < per_ring; ++m) {
      if (k == 0 && m == 0) wall_probe = fill.size();
      if (k == 80 && m == 0) bulk_probe = fill.size();          // 20 d inside: no wall in reach
      fill.add({rho * std::cos(m * dtheta), rho * std::sin(m * dtheta), 0.0}, d);
    }
  }
  pcdd::PorosityOptions o = slab(h);
  o.slab_thickness = t;
  o.cylinders.push_back({::pcdd::Vec3::Zero(), ::pcdd::Vec3(0, 0, 1), R});
  const std::vector<double> s = sums_of(o, fill);
  EXPECT_NEAR(s[bulk_probe], phi, 2e-4 * phi);  // the quadrature of ∫ W φ dA
  EXPECT_NEAR(s[wall_probe], s[bulk_probe], 2e-4 * phi);
}

}  // namespace
