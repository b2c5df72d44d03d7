#include "pcdd/cell_list.hpp"

#include <algorithm>
#include <cmath>

#include "pcdd/errors.hpp"

namespace pcdd {

void CellList::bounding_box(const double* coords, std::size_t m, int dim, std::size_t stride,
                            std::array<double, 3>& lo, std::array<double, 3>& hi) {
  if (stride == 0) stride = static_cast<std::size_t>(dim);
  lo = {{0.0, 0.0, 0.0}};
  hi = lo;
  if (m == 0) return;
  // Locals, not the arrays: stores through them would be a dependency chain per point.
  double lx = coords[0], ly = coords[1], lz = dim == 3 ? coords[2] : 0.0;
  double hx = lx, hy = ly, hz = lz;
  const double* p = coords;
  for (std::size_t k = 0; k < m; ++k, p += stride) {
    lx = std::min(lx, p[0]);
    hx = std::max(hx, p[0]);
    ly = std::min(ly, p[1]);
    hy = std::max(hy, p[1]);
    if (dim == 3) {
      lz = std::min(lz, p[2]);
      hz = std::max(hz, p[2]);
    }
  }
  lo = {{lx, ly, lz}};
  hi = {{hx, hy, hz}};
}

void CellList::build(const double* coords, std::size_t m, int dim, double min_cell_size,
                     std::size_t stride) {
  if (dim != 2 && dim != 3) throw InvalidArgument("dim", "cell list needs 2 or 3 dimensions");
  if (stride == 0) stride = static_cast<std::size_t>(dim);
  if (stride < static_cast<std::size_t>(dim)) throw InvalidArgument("stride", "must be >= dim");
  std::array<double, 3> lo, hi;
  bounding_box(coords, m, dim, stride, lo, hi);
  build_in_box(coords, m, dim, min_cell_size, stride, lo, hi);
}

void CellList::set_grid(std::size_t m, int dim, double min_cell_size,
                        const std::array<double, 3>& lo, const std::array<double, 3>& hi) {
  if (dim != 2 && dim != 3) throw InvalidArgument("dim", "cell list needs 2 or 3 dimensions");
  require_positive("min_cell_size", min_cell_size);
  // 32-bit indices halve the memory traffic of the sorted order; the grid holds at most 4 m
  // cells, so m < 2^30 keeps cell indices in 32 bits too (1e9 points is far beyond use).
  if (m >= (std::size_t{1} << 30))
    throw InvalidArgument("m", "too many points for the cell list (limit 2^30)");
  dim_ = dim;
  lo_ = lo;

  // Cell edge: the search radius, enlarged if the grid would be much larger than the set.
  const double cap = std::max(4.0 * static_cast<double>(m), 64.0);
  edge_ = min_cell_size;
  for (;;) {
    double total = 1.0;
    for (int a = 0; a < dim; ++a) total *= std::floor((hi[a] - lo_[a]) / edge_) + 1.0;
    if (total <= cap) break;
    edge_ *= std::max(std::pow(total / cap, 1.0 / dim), 1.01);
  }
  n_ = {{1, 1, 1}};
  for (int a = 0; a < dim; ++a)
    n_[a] = static_cast<std::size_t>(std::floor((hi[a] - lo_[a]) / edge_)) + 1;
  inv_edge_ = 1.0 / edge_;
}

void CellList::build_in_box(const double* coords, std::size_t m, int dim, double min_cell_size,
                            std::size_t stride, const std::array<double, 3>& lo,
                            const std::array<double, 3>& hi) {
  if (stride == 0) stride = static_cast<std::size_t>(dim);
  if (stride < static_cast<std::size_t>(dim)) throw InvalidArgument("stride", "must be >= dim");
  set_grid(m, dim, min_cell_size, lo, hi);
  const std::size_t ncell = cell_count();
  cell_of_point_.resize(m);
  start_.assign(ncell + 1, 0);
  // cell_coordinate clamps the top edge against rounding in (x − lo)/edge. Cells first, the
  // counts after: the counts' increments would otherwise stall the cell arithmetic.
  const double* p = coords;
  if (dim == 2) {
    for (std::size_t k = 0; k < m; ++k, p += stride)
      cell_of_point_[k] =
          static_cast<std::uint32_t>(index(cell_coordinate(0, p[0]), cell_coordinate(1, p[1]), 0));
  } else {
    for (std::size_t k = 0; k < m; ++k, p += stride)
      cell_of_point_[k] = static_cast<std::uint32_t>(
          index(cell_coordinate(0, p[0]), cell_coordinate(1, p[1]), cell_coordinate(2, p[2])));
  }
  for (std::size_t k = 0; k < m; ++k) ++start_[cell_of_point_[k] + 1];
  for (std::size_t c = 0; c < ncell; ++c) start_[c + 1] += start_[c];

  // Counting sort, stable: points of one cell keep their input order.
  order_.resize(m);
  for (std::size_t k = 0; k < m; ++k) order_[start_[cell_of_point_[k]]++] = static_cast<std::uint32_t>(k);
  // The fill advanced each start_[c] to the start of cell c+1; shift back.
  for (std::size_t c = ncell; c > 0; --c) start_[c] = start_[c - 1];
  start_[0] = 0;
}

}  // namespace pcdd
