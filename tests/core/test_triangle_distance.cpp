// Nearest point on a triangle: analytic cases for every Voronoi region, and random points
// against a brute-force minimum over a fine barycentric sampling of the triangle.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pcdd/triangle_distance.hpp"

namespace {
using pcdd::Point3;

double dist(const Point3& u, const Point3& v) {
  return std::sqrt((u[0] - v[0]) * (u[0] - v[0]) + (u[1] - v[1]) * (u[1] - v[1]) +
                   (u[2] - v[2]) * (u[2] - v[2]));
}

void expect_point(const Point3& got, const Point3& want) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 1e-15) << "component " << k;
}

const Point3 A{0, 0, 0}, B{1, 0, 0}, C{0, 1, 0};

TEST(TriangleDistance, FaceRegionProjectsOntoThePlane) {
  expect_point(pcdd::closest_point_on_triangle({0.25, 0.25, 0.7}, A, B, C), {0.25, 0.25, 0});
  expect_point(pcdd::closest_point_on_triangle({0.1, 0.2, -3.0}, A, B, C), {0.1, 0.2, 0});
}

TEST(TriangleDistance, VertexRegions) {
  expect_point(pcdd::closest_point_on_triangle({-1, -2, 0.5}, A, B, C), A);
  expect_point(pcdd::closest_point_on_triangle({2, -0.5, 1}, A, B, C), B);
  expect_point(pcdd::closest_point_on_triangle({-0.5, 3, -1}, A, B, C), C);
}

TEST(TriangleDistance, EdgeRegions) {
  expect_point(pcdd::closest_point_on_triangle({0.3, -1, 2}, A, B, C), {0.3, 0, 0});    // AB
  expect_point(pcdd::closest_point_on_triangle({-1, 0.6, 0}, A, B, C), {0, 0.6, 0});    // AC
  // BC: the line x + y = 1; the point (1, 1, 0) projects to (0.5, 0.5, 0).
  expect_point(pcdd::closest_point_on_triangle({1, 1, 0.25}, A, B, C), {0.5, 0.5, 0});
}

TEST(TriangleDistance, DegenerateTriangleIsItsLongestEdge) {
  const Point3 a{0, 0, 0}, b{1, 0, 0}, c{2, 0, 0};
  expect_point(pcdd::closest_point_on_triangle({1.5, 1, 0}, a, b, c), {1.5, 0, 0});
  expect_point(pcdd::closest_point_on_triangle({3, 0, 1}, a, a, c), {2, 0, 0});
}

TEST(TriangleDistance, RandomPointsMatchBruteForceSampling) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  const int n = 400;  // barycentric grid: nearest sample is within h·|edge| of the true point
  for (int trial = 0; trial < 200; ++trial) {
    const Point3 a{u(rng), u(rng), u(rng)}, b{u(rng), u(rng), u(rng)}, c{u(rng), u(rng), u(rng)};
    const Point3 p{u(rng), u(rng), u(rng)};
    const Point3 q = pcdd::closest_point_on_triangle(p, a, b, c);
    double best = 1e300;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const double v = double(i) / n, w = double(j) / n;
        const Point3 s{a[0] + v * (b[0] - a[0]) + w * (c[0] - a[0]),
                       a[1] + v * (b[1] - a[1]) + w * (c[1] - a[1]),
                       a[2] + v * (b[2] - a[2]) + w * (c[2] - a[2])};
        best = std::fmin(best, dist(p, s));
      }
    const double d = dist(p, q);
    EXPECT_LE(d, best + 1e-12) << "trial " << trial;  // never farther than any sample
    EXPECT_GE(d, best - 4.0 * 4.0 / n) << "trial " << trial;  // sampling resolution (edges ≤ 7)
  }
}

}  // namespace
