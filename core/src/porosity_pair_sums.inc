// Body of the porosity pair sum, included by porosity_pair_sums.cpp once per instruction set
// inside a `#pragma GCC target` region, with `V` the vector operations of that set (lanes
// V::L). Not a header: it has no include guard on purpose.
//
// The evaluated (active) points and the contributing-only (passive) ones — MPI ghosts, wall
// images — are in two separate cell-ordered sets on one grid. Sums are wanted for active
// points only, so:
//   * each active–active pair is visited once (from the point that comes first in cell order)
//     and added to both ends;
//   * passive points are visited from each active point over its whole support and added to
//     that point only; passive–passive pairs are never visited.
// For an active point i in cell (cx, cy, cz) the active candidates are
//   * its own row of cells (cy, cz): the points after i, up to the cell holding x_i + w_own;
//   * each forward row (dy, dz): the cells holding [x_i − w, x_i + w], w the half-width of the
//     support that can reach that row (ForwardRow::half_width);
// and the passive candidates of every row of the full support (full_rows) whose cells near
// x_i hold passive points (near_passive). The points of a row's cell range
// are contiguous in cell order (x runs fastest), so a run of candidates is read as whole
// vectors: squared distances first, then the kernel on every lane, zeroed where the candidate
// is outside the support or past the end of the run.
template <int D>
void pair_sums_impl(const PairSumInput& in) {
  const CellList& cells = *in.cells;
  const double* X = in.x;
  const double* Y = in.y;
  const double* Z = in.z;
  const double* Wt = in.weight;
  double* A = in.acc;
  const double* PX = in.passive_x;
  const double* PY = in.passive_y;
  const double* PZ = in.passive_z;
  const double* PWt = in.passive_weight;
  const auto& n = cells.cells_per_axis();
  const std::uint32_t* start = in.start;
  const std::uint32_t* pstart = in.passive_start;
  const std::uint8_t* near_passive = in.near_passive;
  const bool any_passive = pstart[cells.cell_count()] > 0;
  const long nx = static_cast<long>(n[0]), ny = static_cast<long>(n[1]);
  const long nz = D == 3 ? static_cast<long>(n[2]) : 1;
  const double h = in.h;
  const double support = 3.0 * h;
  const typename V::vec s2 = V::set1(support * support);
  const typename V::vec inv_h = V::set1(1.0 / h);
  const typename V::vec one = V::set1(1.0), two = V::set1(2.0), three = V::set1(3.0);
  const typename V::vec zero = V::set1(0.0), minus6 = V::set1(-6.0), fifteen = V::set1(15.0);
  const double self = 66.0;  // w(0) = 3^5 − 6·2^5 + 15·1^5
  const ForwardRow* rows = in.rows;
  const std::size_t nrows = in.row_count;
  const ForwardRow* full_rows = in.full_rows;
  const std::size_t nfull = in.full_row_count;

  // Quintic kernel shape w(q) on every lane, q = r / h (DESIGN §1.1).
  auto kernel = [&](typename V::vec r2) {
    const typename V::vec q = V::mul(V::sqrt(r2), inv_h);
    const typename V::vec a = V::sub(three, q);
    const typename V::vec bb = V::max(V::sub(two, q), zero);
    const typename V::vec cc = V::max(V::sub(one, q), zero);
    const typename V::vec a2 = V::mul(a, a), b2 = V::mul(bb, bb), c2 = V::mul(cc, cc);
    const typename V::vec a5 = V::mul(V::mul(a2, a2), a);
    const typename V::vec b5 = V::mul(V::mul(b2, b2), bb);
    const typename V::vec c5 = V::mul(V::mul(c2, c2), cc);
    return V::fmadd(fifteen, c5, V::fmadd(minus6, b5, a5));
  };

  for (long cz = 0; cz < nz; ++cz) {
    for (long cy = 0; cy < ny; ++cy) {
      for (long cx = 0; cx < nx; ++cx) {
        const std::size_t c = cells.index(cx, cy, cz);
        const std::size_t first = start[c], last = start[c + 1];
        for (std::size_t i = first; i < last; ++i) {
          const double xi = X[i], yi = Y[i], zi = D == 3 ? Z[i] : 0.0, wi = Wt[i];
          const typename V::vec vx = V::set1(xi), vy = V::set1(yi), vwi = V::set1(wi);
          const typename V::vec vz = V::set1(zi);
          typename V::vec part = zero;
          auto squared_distance = [&](const double* x, const double* y, const double* z,
                                      std::size_t j) {
            const typename V::vec dx = V::sub(vx, V::load(x + j));
            const typename V::vec dy = V::sub(vy, V::load(y + j));
            typename V::vec r2 = V::mul(dx, dx);
            r2 = V::fmadd(dy, dy, r2);
            if (D == 3) {
              const typename V::vec dz = V::sub(vz, V::load(z + j));
              r2 = V::fmadd(dz, dz, r2);
            }
            return r2;
          };
          // Steps start at multiples of V::L (the arrays are aligned to whole vectors), lanes
          // before b masked: then every load of A meets a store of the same address and size,
          // which the CPU forwards. Unaligned steps that overlap the last particle's stores
          // stall until those reach the cache (measured: bench/core/README.md).
          auto run = [&](std::size_t b, std::size_t e) {
            for (std::size_t j = b / V::L * V::L; j < e; j += V::L) {
              const typename V::vec r2 = squared_distance(X, Y, Z, j);
              const typename V::mask inside = V::mask_and(V::less(r2, s2), V::lanes(j, b, e));
              // One lane: skip the square root and the kernel outside the support (vectors:
              // never; the lanes are zeroed below).
              if (V::none(inside)) continue;
              const typename V::vec k = V::select(inside, kernel(r2));
              part = V::fmadd(k, V::load(Wt + j), part);
              V::store(A + j, V::fmadd(k, vwi, V::load(A + j)));
            }
          };
          // Passive candidates add to i only: nothing is stored.
          auto passive_run = [&](std::size_t b, std::size_t e) {
            for (std::size_t j = b / V::L * V::L; j < e; j += V::L) {
              const typename V::vec r2 = squared_distance(PX, PY, PZ, j);
              const typename V::mask inside = V::mask_and(V::less(r2, s2), V::lanes(j, b, e));
              if (V::none(inside)) continue;
              part = V::fmadd(V::select(inside, kernel(r2)), V::load(PWt + j), part);
            }
          };
          // Own row: the points after i, up to the cell of x_i + w_own.
          const std::size_t own_end =
              start[cells.index(cells.cell_coordinate(0, xi + in.own_half_width), cy, cz) + 1];
          run(i + 1, own_end);
          for (std::size_t r = 0; r < nrows; ++r) {
            const long y = cy + rows[r].dy, z = cz + rows[r].dz;
            if (y < 0 || y >= ny || z >= nz) continue;
            const double w = rows[r].half_width;
            const std::size_t b = start[cells.index(cells.cell_coordinate(0, xi - w), y, z)];
            const std::size_t e = start[cells.index(cells.cell_coordinate(0, xi + w), y, z) + 1];
            run(b, e);
          }
          if (any_passive) {
            for (std::size_t r = 0; r < nfull; ++r) {
              const long y = cy + full_rows[r].dy, z = cz + full_rows[r].dz;
              if (y < 0 || y >= ny || z < 0 || z >= nz) continue;
              if (!near_passive[cells.index(cx, y, z)]) continue;
              const double w = full_rows[r].half_width;
              const std::size_t b = pstart[cells.index(cells.cell_coordinate(0, xi - w), y, z)];
              const std::size_t e =
                  pstart[cells.index(cells.cell_coordinate(0, xi + w), y, z) + 1];
              passive_run(b, e);
            }
          }
          A[i] += V::sum(part) + self * wi;
        }
      }
    }
  }
}
