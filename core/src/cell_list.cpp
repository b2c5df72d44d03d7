#include "pcdd/cell_list.hpp"

#include <algorithm>
#include <cmath>

#include "pcdd/errors.hpp"

namespace pcdd {

void CellList::build(const double* coords, std::size_t m, int dim, double min_cell_size,
                     std::size_t stride) {
  if (dim != 2 && dim != 3) throw InvalidArgument("dim", "cell list needs 2 or 3 dimensions");
  require_positive("min_cell_size", min_cell_size);
  // 32-bit indices halve the memory traffic of the sorted order; the grid holds at most 4 m
  // cells, so m < 2^30 keeps cell indices in 32 bits too (1e9 points is far beyond use).
  if (m >= (std::size_t{1} << 30))
    throw InvalidArgument("m", "too many points for the cell list (limit 2^30)");
  dim_ = dim;
  if (stride == 0) stride = static_cast<std::size_t>(dim);
  if (stride < static_cast<std::size_t>(dim)) throw InvalidArgument("stride", "must be >= dim");

  std::array<double, 3> hi{{0.0, 0.0, 0.0}};
  lo_ = {{0.0, 0.0, 0.0}};
  if (m > 0) {
    for (int a = 0; a < dim; ++a) lo_[a] = hi[a] = coords[a];
    for (std::size_t k = 1; k < m; ++k) {
      const double* p = coords + k * stride;
      for (int a = 0; a < dim; ++a) {
        lo_[a] = std::min(lo_[a], p[a]);
        hi[a] = std::max(hi[a], p[a]);
      }
    }
  }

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
  const std::size_t ncell = cell_count();
  cell_of_point_.resize(m);
  start_.assign(ncell + 1, 0);
  for (std::size_t k = 0; k < m; ++k) {
    const double* p = coords + k * stride;
    std::size_t c[3] = {0, 0, 0};
    // cell_coordinate clamps the top edge against rounding in (x − lo)/edge.
    for (int a = 0; a < dim; ++a) c[a] = cell_coordinate(a, p[a]);
    const std::size_t cell = index(c[0], c[1], c[2]);
    cell_of_point_[k] = static_cast<std::uint32_t>(cell);
    ++start_[cell + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) start_[c + 1] += start_[c];

  // Counting sort, stable: points of one cell keep their input order.
  order_.resize(m);
  for (std::size_t k = 0; k < m; ++k) order_[start_[cell_of_point_[k]]++] = static_cast<std::uint32_t>(k);
  // The fill advanced each start_[c] to the start of cell c+1; shift back.
  for (std::size_t c = ncell; c > 0; --c) start_[c] = start_[c - 1];
  start_[0] = 0;
}

}  // namespace pcdd
