// DiscOverlap (one disc against several rectangles, shared terms computed once) must give, for
// every rectangle, the very number disc_rectangle_overlap_area gives (tested against the
// closed forms in test_overlap.cpp): pcddFoam's weights, and so every coupled result, stay
// bitwise the same. Random tilings with discs on faces and corners, small (one face or corner
// crossed, as the riser's particles) and large (many cells); and the same input errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "pcdd/errors.hpp"
#include "pcdd/overlap.hpp"

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(DiscOverlap, EveryRectangleBitwiseAsTheSingleCall) {
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  long compared = 0, cut = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<double> xs{0.0}, ys{0.0};
    while (xs.back() < 1.0) xs.push_back(std::min(1.0, xs.back() + 0.02 + 0.2 * u(rng)));
    while (ys.back() < 1.0) ys.push_back(std::min(1.0, ys.back() + 0.02 + 0.2 * u(rng)));
    double cx = 0.05 + 0.9 * u(rng), cy = 0.05 + 0.9 * u(rng);
    if (trial % 5 == 1) cx = xs[1 + trial % (xs.size() - 2)];                 // on a vertical edge
    if (trial % 5 == 2) { cx = xs[1]; cy = ys[ys.size() - 2]; }               // on a corner
    if (trial % 5 == 3) cy = ys[1 + trial % (ys.size() - 2)] + 1e-17;         // a hair off an edge
    const double room = std::min({cx, 1 - cx, cy, 1 - cy});
    // Mostly small discs (within a tile or across one face or corner), some spanning many.
    const double r = room * (trial % 3 ? 0.02 + 0.2 * u(rng) : 0.02 + 0.98 * u(rng));
    pcdd::DiscOverlap disc(cx, cy, r);
    double total = 0.0;
    for (size_t i = 0; i + 1 < xs.size(); ++i)
      for (size_t j = 0; j + 1 < ys.size(); ++j) {
        const double single = pcdd::disc_rectangle_overlap_area(cx, cy, r, xs[i], xs[i + 1], ys[j], ys[j + 1]);
        const double batch = disc.area(xs[i], xs[i + 1], ys[j], ys[j + 1]);
        ASSERT_TRUE(same_bits(single, batch)) << "trial " << trial << " cell " << i << "," << j << ": "
                                              << single << " vs " << batch;
        ++compared;
        if (single > 0 && single != M_PI * r * r) ++cut;  // the disc cut by the rectangle
        total += batch;
      }
    EXPECT_NEAR(total, M_PI * r * r, 1e-13) << "trial " << trial;
  }
  std::printf("%ld rectangles compared, %ld of them cutting the disc\n", compared, cut);
  EXPECT_GT(cut, 5000);  // the cut cases were exercised, not only empty tiles and whole discs
}

TEST(DiscOverlap, AskedTwiceOrInAnyOrderTheSame) {
  // The remembered terms do not depend on the order the rectangles come in.
  const double cx = 0.5, cy = 0.25, r = 0.1;
  const double xs[] = {0.0, 0.45, 0.55, 1.0}, ys[] = {0.0, 0.2, 0.3, 1.0};
  pcdd::DiscOverlap forward(cx, cy, r), backward(cx, cy, r);
  std::vector<double> a, b;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a.push_back(forward.area(xs[i], xs[i + 1], ys[j], ys[j + 1]));
  for (int i = 2; i >= 0; --i)
    for (int j = 2; j >= 0; --j) b.push_back(backward.area(xs[i], xs[i + 1], ys[j], ys[j + 1]));
  std::reverse(b.begin(), b.end());
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_TRUE(same_bits(a[k], b[k])) << k;
    EXPECT_TRUE(same_bits(a[k], forward.area(xs[k / 3], xs[k / 3 + 1], ys[k % 3], ys[k % 3 + 1]))) << k;
  }
}

// The same errors, naming the same input, as disc_rectangle_overlap_area (test_errors.cpp).
template <class F>
void expect_names(F f, const std::string& name) {
  try {
    f();
    ADD_FAILURE() << "no error for " << name;
  } catch (const pcdd::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

TEST(DiscOverlap, BadInputNamed) {
  expect_names([] { pcdd::DiscOverlap(0, 0, -1); }, "r");
  expect_names([] { pcdd::DiscOverlap(NAN, 0, 1); }, "cx");
  expect_names([] { pcdd::DiscOverlap(0, INFINITY, 1); }, "cy");
  expect_names([] { pcdd::DiscOverlap(0, 0, 1).area(1, 0, 0, 1); }, "xmax");
  expect_names([] { pcdd::DiscOverlap(0, 0, 1).area(0, 1, 1, 0); }, "ymax");
  expect_names([] { pcdd::DiscOverlap(0, 0, 1).area(NAN, 1, 0, 1); }, "xmin");
  expect_names([] { pcdd::DiscOverlap(0, 0, 1).area(0, 1, 0, INFINITY); }, "ymax");
}

// disc_half_plane_areas (many discs at once, on vector lanes) against the circular segment's
// closed form in long double, π r² − r² acos(a/r) + a √(r² − a²), and against DiscOverlap::half
// (glibc's asin): within a few ulps of π r²; exactly 0 and π r² off the disc; and the area of
// an entry does not depend on the batch it is in (the tail goes through the same lanes).
TEST(DiscHalfPlaneAreas, TheSegmentAreaForManyDiscsAtOnce) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1.2, 1.2), ur(1e-6, 1e-3);
  const std::size_t n = 1003;  // not a multiple of any vector width
  std::vector<double> a(n), r(n), area(n);
  for (std::size_t k = 0; k < n; ++k) {
    r[k] = ur(rng);
    a[k] = u(rng) * r[k];
  }
  a[0] = -r[0];
  a[1] = r[1];
  a[2] = 0.0;
  a[3] = std::nextafter(-r[3], 0.0);  // a sliver
  pcdd::disc_half_plane_areas(n, a.data(), r.data(), area.data());
  for (std::size_t k = 0; k < n; ++k) {
    const long double rl = r[k], al = a[k], full = 3.14159265358979323846264338327950288L * rl * rl;
    long double exact;
    if (al <= -rl) exact = 0.0L;
    else if (al >= rl) exact = full;
    else exact = full - rl * rl * std::acos(al / rl) + al * std::sqrt(rl * rl - al * al);
    // A few ulps of π r², plus what one rounding of a/r makes of the area where the line
    // nears the disc's edge (d area / d(a/r) = 2 r² √(1 − (a/r)²), asin's slope ∝ 1/√(1 − (a/r)²)).
    const double eps = 2.220446049250313e-16, q = std::min(std::abs(a[k] / r[k]), 1.0);
    const double tol = 4 * eps * M_PI * r[k] * r[k] +
                       2 * eps * r[k] * r[k] / std::sqrt(std::max(1 - q * q, eps));
    EXPECT_NEAR(area[k], static_cast<double>(exact), tol) << k;
    pcdd::DiscOverlap disc(0.0, 0.0, r[k]);
    EXPECT_NEAR(area[k], disc.half(a[k]), tol) << k;
    if (a[k] <= -r[k]) {
      EXPECT_EQ(area[k], 0.0) << k;
    }
    if (a[k] >= r[k]) {
      EXPECT_EQ(area[k], M_PI * r[k] * r[k]) << k;
    }
  }
  for (std::size_t m = 0; m < 20; ++m) {  // batches of every length up to 19, from entry 100
    std::vector<double> part(m);
    pcdd::disc_half_plane_areas(m, a.data() + 100, r.data() + 100, part.data());
    for (std::size_t k = 0; k < m; ++k) EXPECT_TRUE(same_bits(part[k], area[100 + k])) << m << " " << k;
  }
}

}  // namespace
