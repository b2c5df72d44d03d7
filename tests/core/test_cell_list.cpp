// Cell list of the porosity estimator: a permutation of the points, grouped by cell, each
// point in the cell that contains it, with a grid bounded by the number of points.
#include "pcdd/cell_list.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "pcdd/errors.hpp"

namespace {

void check_binning(const std::vector<double>& coords, int dim, double min_cell) {
  const std::size_t m = coords.size() / dim;
  pcdd::CellList cl;
  cl.build(coords.data(), m, dim, min_cell);
  ASSERT_GE(cl.cell_size(), min_cell);
  ASSERT_LE(cl.cell_count(), std::max<std::size_t>(4 * m, 64));
  const auto& order = cl.order();
  const auto& start = cl.cell_start();
  ASSERT_EQ(order.size(), m);
  ASSERT_EQ(start.size(), cl.cell_count() + 1);
  ASSERT_EQ(start.back(), m);
  std::vector<int> seen(m, 0);
  for (std::uint32_t j : order) ++seen[j];
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; }));

  // Lower corner of the grid = the bounding box minimum.
  double lo[3] = {0, 0, 0};
  for (int a = 0; a < dim; ++a) {
    lo[a] = coords[a];
    for (std::size_t k = 0; k < m; ++k) lo[a] = std::min(lo[a], coords[k * dim + a]);
  }
  const auto& n = cl.cells_per_axis();
  for (std::size_t c = 0; c < cl.cell_count(); ++c) {
    ASSERT_LE(start[c], start[c + 1]);
    const std::size_t cell[3] = {c % n[0], (c / n[0]) % n[1], c / (n[0] * n[1])};
    for (std::size_t k = start[c]; k < start[c + 1]; ++k) {
      for (int a = 0; a < dim; ++a) {
        const double x = coords[order[k] * dim + a] - lo[a];
        // Inside [cell·edge, (cell+1)·edge] up to rounding in the division.
        EXPECT_GE(x, cell[a] * cl.cell_size() * (1 - 1e-12)) << "point " << order[k];
        EXPECT_LE(x, (cell[a] + 1) * cl.cell_size() * (1 + 1e-12)) << "point " << order[k];
      }
    }
  }
}

TEST(CellList, RandomPointsAreBinnedIntoTheirCells) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 2.0);
  for (int dim : {2, 3}) {
    std::vector<double> c(3000 * dim);
    for (double& x : c) x = u(rng);
    check_binning(c, dim, 0.1);
  }
}

TEST(CellList, SpreadOutSetKeepsTheGridSmall) {
  // Points 1e6 cell lengths apart: the edge grows instead of the grid.
  std::vector<double> c = {0, 0, 0, 1e6, 1e6, 1e6, 5, 5, 5};
  check_binning(c, 3, 1.0);
}

TEST(CellList, EmptyAndSinglePoint) {
  pcdd::CellList cl;
  cl.build(nullptr, 0, 3, 1.0);
  EXPECT_TRUE(cl.order().empty());
  check_binning({0.5, 0.25}, 2, 1.0);
}

// cell_coordinate is the binning the estimator trims its search ranges with: inside the grid
// it is floor((x − lo) / edge), outside it clamps to the first and last cell.
TEST(CellList, CellCoordinateMatchesTheBinsAndClamps) {
  const std::vector<double> c = {0.0, 0.0, 1.0, 0.5, 2.5, 1.5, 0.3, 0.9};  // 2D, x in [0, 2.5]
  pcdd::CellList cl;
  cl.build(c.data(), c.size() / 2, 2, 0.5);
  const std::size_t nx = cl.cells_per_axis()[0];
  ASSERT_EQ(nx, 6u);  // floor(2.5 / 0.5) + 1
  EXPECT_DOUBLE_EQ(cl.lower_corner()[0], 0.0);
  EXPECT_EQ(cl.cell_coordinate(0, 0.0), 0u);
  EXPECT_EQ(cl.cell_coordinate(0, 0.74), 1u);
  EXPECT_EQ(cl.cell_coordinate(0, 1.26), 2u);
  EXPECT_EQ(cl.cell_coordinate(0, 2.5), 5u);
  EXPECT_EQ(cl.cell_coordinate(0, -3.0), 0u);        // below the grid
  EXPECT_EQ(cl.cell_coordinate(0, 1e300), nx - 1);   // above it
  EXPECT_EQ(cl.cell_coordinate(0, std::nan("")), 0u);
  // Every point's bin along x is its cell_coordinate.
  const auto& order = cl.order();
  const auto& start = cl.cell_start();
  for (std::size_t cell = 0; cell < cl.cell_count(); ++cell)
    for (std::size_t k = start[cell]; k < start[cell + 1]; ++k)
      EXPECT_EQ(cell % nx, cl.cell_coordinate(0, c[2 * order[k]]));
}

TEST(CellList, RejectsBadArguments) {
  pcdd::CellList cl;
  const double p[3] = {0, 0, 0};
  EXPECT_THROW(cl.build(p, 1, 4, 1.0), pcdd::InvalidArgument);
  EXPECT_THROW(cl.build(p, 1, 3, 0.0), pcdd::InvalidArgument);
}

}  // namespace
