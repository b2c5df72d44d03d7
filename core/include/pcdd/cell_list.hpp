#pragma once
// Uniform-grid cell list (linked-cell neighbour search) for the porosity estimator: points in
// 2 or 3 dimensions are binned into cells of edge >= the search radius, so every neighbour of
// a point lies in its own cell or one of the 3^dim − 1 cells around it. Building is O(m)
// (a counting sort by cell); the buffers are kept between builds so that a caller that
// rebuilds every few DEM steps does not reallocate.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pcdd {

class CellList {
 public:
  // Bins m points, `dim` (2 or 3) coordinates each at the start of records of `stride` >= dim
  // doubles (stride 0 means dim: packed x0,y0[,z0],x1,...), into cubic cells
  // of edge >= min_cell_size over the points' bounding box. The edge is enlarged when the grid
  // would hold more than max(4 m, 64) cells (a sparse or widely spread set), which keeps memory
  // O(m); an edge larger than the search radius leaves the search exact. Coordinates must be
  // finite and min_cell_size > 0 (the caller checks).
  void build(const double* coords, std::size_t m, int dim, double min_cell_size,
             std::size_t stride = 0);
  // The same with the points' bounding box already known (from bounding_box(), which build()
  // calls): every point must lie in [lo, hi].
  void build_in_box(const double* coords, std::size_t m, int dim, double min_cell_size,
                    std::size_t stride, const std::array<double, 3>& lo,
                    const std::array<double, 3>& hi);
  // The grid of build_in_box() for m points in [lo, hi], without binning any: for a caller
  // that bins several sets on one grid itself (cell_of gives a point's cell); order() and
  // cell_start() are then not filled.
  void set_grid(std::size_t m, int dim, double min_cell_size, const std::array<double, 3>& lo,
                const std::array<double, 3>& hi);
  // Bounding box of m points laid out as for build() (unused axes: 0). m = 0 gives 0 to 0.
  static void bounding_box(const double* coords, std::size_t m, int dim, std::size_t stride,
                           std::array<double, 3>& lo, std::array<double, 3>& hi);

  int dim() const { return dim_; }
  double cell_size() const { return edge_; }
  const std::array<std::size_t, 3>& cells_per_axis() const { return n_; }  // unused axes: 1
  std::size_t cell_count() const { return n_[0] * n_[1] * n_[2]; }
  // Linear index of cell (ix, iy, iz); x runs fastest, so cells (ix−1..ix+1, iy, iz) are
  // contiguous and so are their points in order().
  std::size_t index(std::size_t ix, std::size_t iy, std::size_t iz) const {
    return ix + n_[0] * (iy + n_[1] * iz);
  }
  // The cell holding the point with coordinates p[0 .. dim) (clamped to the grid).
  std::size_t cell_of(const double* p) const {
    return index(cell_coordinate(0, p[0]), cell_coordinate(1, p[1]),
                 dim_ == 3 ? cell_coordinate(2, p[2]) : 0);
  }
  // Points in cell order: order()[k] is the input index of the k-th point; the points of cell c
  // are order()[cell_start()[c]] ... order()[cell_start()[c+1] − 1].
  const std::vector<std::uint32_t>& order() const { return order_; }
  const std::vector<std::uint32_t>& cell_start() const { return start_; }
  // Lower corner of the grid (the bounding box minimum of the last build).
  const std::array<double, 3>& lower_corner() const { return lo_; }
  // Cell coordinate along `axis` of a position x, clamped to the grid: the binning of build()
  // uses exactly this, so a caller that trims a search range with it agrees with the bins.
  std::size_t cell_coordinate(int axis, double x) const {
    double t = (x - lo_[axis]) * inv_edge_;
    t = t > 0.0 ? t : 0.0;  // below the grid (or NaN): first cell
    const double top = static_cast<double>(n_[axis] - 1);
    t = t < top ? t : top;  // selects, not branches: binning is a hot loop
    // Through a signed integer: t >= 0 here, and x86 converts to signed in one instruction
    // but to unsigned 64-bit only with a branch around it.
    return static_cast<std::size_t>(static_cast<std::int64_t>(t));
  }

 private:
  int dim_ = 3;
  double edge_ = 0.0;
  double inv_edge_ = 0.0;
  std::array<double, 3> lo_{{0.0, 0.0, 0.0}};
  std::array<std::size_t, 3> n_{{1, 1, 1}};
  std::vector<std::uint32_t> cell_of_point_;
  std::vector<std::uint32_t> start_;
  std::vector<std::uint32_t> order_;
};

}  // namespace pcdd
