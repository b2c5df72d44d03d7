// Body of the porosity pair sum, included by porosity_pair_sums.cpp once per Highway target
// (inside that target's namespace and attribute region), templated on `V`, the vector
// operations of one descriptor (porosity_pair_sums.cpp: Lanes; L lanes), and instantiated for
// each kernel K of kernel_registry.hpp: the support and w(0) are K's, the polynomial is
// K::shape_lanes<V> (kernel_traits.hpp). Not a header: it has no include guard on purpose.
//
// The evaluated (active) points and the contributing-only (passive) ones — MPI ghosts, wall
// images — are in two separate cell-ordered sets on one grid. Sums are wanted for active
// points only, so:
//   * each active–active pair is visited once (from the point that comes first in cell order)
//     and added to both ends;
//   * passive points are visited from each active point over its whole support and added to
//     that point only; passive–passive pairs are never visited.
// The work goes cell by cell. For a cell (cx, cy, cz) the active candidates are its own
// points, then the rest of its row of cells (cy, cz) up to the cell holding the box's right
// edge + the support, then each forward row (dy, dz) over the cells holding
// [x0 − w, x1 + w] ([x0, x1] the cell's x range, w the half-width of the support that can
// reach that row, ForwardRow::half_width); the passive candidates come from every row of the
// full support (full_rows) whose cells near the cell hold passive points (near_passive). The
// points of a row's cell range are contiguous in cell order (x runs fastest), so they are
// read as whole vectors; those within the support of the cell's box are packed into one
// buffer, end to end:
//   * the row ranges, the packing and the loop trip counts are paid once per cell instead of
//     once per point, and partial vectors occur once per cell and set instead of at both
//     ends of every row's run;
//   * the buffer starts with the cell's own points: point p of the cell reads from p + 1 on
//     (pairs once); the partners' sums go into the buffer and are added back after the cell.
// Each point then computes the squared distance to every candidate, and the kernel on every
// lane, zeroed where the candidate is outside the support.
template <class V, class K, int D>
void pair_sums_impl(const PairSumInput& in) {
  const std::size_t L = V::lane_count();  // a constant except on scalable targets (SVE)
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
  constexpr double support = K::support;  // coordinates are in units of the kernel's s
  const double edge = cells.cell_size();
  const auto& lo = cells.lower_corner();
  const double tol = in.own_half_width - support;  // the rounding margin
  // A candidate is kept when its distance to the cell's box (grown by the margin) is below
  // the support (grown by the margin): every pair inside the support passes.
  const typename V::vec vkeep2 = V::set1((support + tol) * (support + tol));
  const typename V::vec s2 = V::set1(support * support);
  const typename V::vec zero = V::set1(0.0);
  constexpr double self = K::w0;
  const ForwardRow* rows = in.rows;
  const std::size_t nrows = in.row_count;
  const ForwardRow* full_rows = in.full_rows;
  const std::size_t nfull = in.full_row_count;
  const double far = in.far;

  // w(x) without σ, any x >= 0 (masked by the caller).
  auto poly = [&](typename V::vec x) PCDD_INLINE_LAMBDA { return K::template shape_lanes<V>(x); };
  auto kernel = [&](typename V::vec r2) PCDD_INLINE_LAMBDA { return poly(V::sqrt(r2)); };

  std::vector<double>& buf = *in.scratch;
  std::vector<std::uint32_t>& index_store = *in.scratch_index;
  std::uint32_t* bidx = nullptr;
  std::size_t cap = 0;
  double *bx = nullptr, *by = nullptr, *bz = nullptr, *bw = nullptr, *ba = nullptr;
  // Room for `need` candidates in each of the five blocks (contents not kept).
  auto reserve = [&](std::size_t need) {
    if (need <= cap) return;
    cap = (need + 7) / 8 * 8;
    buf.resize(5 * cap + 8);
    index_store.resize(cap);
    bidx = index_store.data();
    const std::size_t mis = (reinterpret_cast<std::uintptr_t>(buf.data()) / sizeof(double)) % 8;
    double* base = buf.data() + (mis == 0 ? 0 : 8 - mis);
    bx = base;
    by = base + cap;
    bz = base + 2 * cap;
    bw = base + 3 * cap;
    ba = base + 4 * cap;
  };
  std::vector<std::pair<std::size_t, std::size_t>> run_store(1 + nrows + nfull);
  std::pair<std::size_t, std::size_t>* runs = run_store.data();

  for (long cz = 0; cz < nz; ++cz) {
    for (long cy = 0; cy < ny; ++cy) {
      for (long cx = 0; cx < nx; ++cx) {
        const std::size_t c = cells.index(cx, cy, cz);
        const std::size_t first = start[c], last = start[c + 1];
        if (first == last) continue;
        // The cell's box, grown by the margin.
        const double bx0 = lo[0] + static_cast<double>(cx) * edge - tol;
        const double bx1 = bx0 + edge + 2.0 * tol;
        const double by0 = lo[1] + static_cast<double>(cy) * edge - tol;
        const double by1 = by0 + edge + 2.0 * tol;
        const double bz0 = D == 3 ? lo[2] + static_cast<double>(cz) * edge - tol : 0.0;
        const double bz1 = bz0 + edge + 2.0 * tol;
        // The runs of candidates: the rest of the own row, the forward rows (evaluated
        // points), then every row of the support (contributing-only points).
        std::size_t nrun = 0, total = last - first;
        const std::size_t own_end =
            start[cells.index(cells.cell_coordinate(0, bx1 + in.own_half_width), cy, cz) + 1];
        runs[nrun++] = {last, own_end};
        total += own_end - last;
        for (std::size_t r = 0; r < nrows; ++r) {
          const long y = cy + rows[r].dy, z = cz + rows[r].dz;
          if (y < 0 || y >= ny || z >= nz) continue;
          const double w = rows[r].half_width;
          const std::size_t b = start[cells.index(cells.cell_coordinate(0, bx0 - w), y, z)];
          const std::size_t e = start[cells.index(cells.cell_coordinate(0, bx1 + w), y, z) + 1];
          runs[nrun++] = {b, e};
          total += e - b;
        }
        const std::size_t nrun_active = nrun;
        if (any_passive) {
          for (std::size_t r = 0; r < nfull; ++r) {
            const long y = cy + full_rows[r].dy, z = cz + full_rows[r].dz;
            if (y < 0 || y >= ny || z < 0 || z >= nz) continue;
            if (!near_passive[cells.index(cx, y, z)]) continue;
            const double w = full_rows[r].half_width;
            const std::size_t b = pstart[cells.index(cells.cell_coordinate(0, bx0 - w), y, z)];
            const std::size_t e =
                pstart[cells.index(cells.cell_coordinate(0, bx1 + w), y, z) + 1];
            runs[nrun++] = {b, e};
            total += e - b;
          }
        }
        reserve(total + 2 * L);

        std::size_t m = 0;  // candidates gathered
        // Appends the points [b, e) of one set that can reach the box; for evaluated points
        // (`active`) their index, for the sums to be written back.
        const typename V::vec vbx0 = V::set1(bx0), vbx1 = V::set1(bx1);
        const typename V::vec vby0 = V::set1(by0), vby1 = V::set1(by1);
        const typename V::vec vbz0 = V::set1(bz0), vbz1 = V::set1(bz1);
        auto gap = [&](typename V::vec v, typename V::vec b0, typename V::vec b1)
                       PCDD_INLINE_LAMBDA {
          return V::max(V::max(V::sub(b0, v), V::sub(v, b1)), zero);
        };
        // Whole vectors are read from b on (the sets are padded) and packed; lanes at or past
        // e are dropped.
        auto gather = [&](const double* x, const double* y, const double* z, const double* w,
                          std::size_t b, std::size_t e, bool active) PCDD_INLINE_LAMBDA {
          for (std::size_t j = b; j < e; j += L) {
            const typename V::vec xv = V::load(x + j), yv = V::load(y + j);
            const typename V::vec gx = gap(xv, vbx0, vbx1), gy = gap(yv, vby0, vby1);
            typename V::vec d2 = V::fmadd(gy, gy, V::mul(gx, gx));
            typename V::vec zv = zero;
            if (D == 3) {
              zv = V::load(z + j);
              const typename V::vec gz = gap(zv, vbz0, vbz1);
              d2 = V::fmadd(gz, gz, d2);
            }
            const auto keep = V::packing(V::mask_and(V::less(d2, vkeep2), V::lanes(j, j, e)));
            V::compress_store(bx + m, keep, xv);
            V::compress_store(by + m, keep, yv);
            if (D == 3) V::compress_store(bz + m, keep, zv);
            V::compress_store(bw + m, keep, V::load(w + j));
            if (active) V::compress_index(bidx + m, keep, static_cast<std::uint32_t>(j));
            m += V::count(keep);
          }
        };
        // To a whole vector, with points outside every support.
        auto pad = [&]() PCDD_INLINE_LAMBDA {
          while (m % L != 0) {
            bx[m] = far;
            by[m] = far;
            if (D == 3) bz[m] = far;
            bw[m] = 0.0;
            bidx[m] = 0;
            ++m;
          }
        };
        // The own cell first, whole and unfiltered.
        for (std::size_t j = first; j < last; ++j) {
          bx[m] = X[j];
          by[m] = Y[j];
          if (D == 3) bz[m] = Z[j];
          bw[m] = Wt[j];
          bidx[m++] = static_cast<std::uint32_t>(j);
        }
        for (std::size_t r = 0; r < nrun_active; ++r)
          gather(X, Y, Z, Wt, runs[r].first, runs[r].second, true);
        const std::size_t n_act = m;
        pad();
        const std::size_t act_end = m;
        for (std::size_t r = nrun_active; r < nrun; ++r)
          gather(PX, PY, PZ, PWt, runs[r].first, runs[r].second, false);
        pad();
        std::fill(ba, ba + act_end, 0.0);
        const std::size_t pas_end = m;

        const std::size_t n_own = last - first;
        std::size_t p = 0;
        if constexpr (V::kMaxLanes > 1) {
          // Two points at a time: each candidate vector is loaded once for both, and the
          // partners' sums take both contributions in one load and store. The sums are the
          // same, in the same order, as one point after the other.
          for (; p + 1 < n_own; p += 2) {
            const double wa = bw[p], wb = bw[p + 1];
            const typename V::vec xa = V::set1(bx[p]), ya = V::set1(by[p]);
            const typename V::vec xb = V::set1(bx[p + 1]), yb = V::set1(by[p + 1]);
            const typename V::vec za = V::set1(D == 3 ? bz[p] : 0.0);
            const typename V::vec zb = V::set1(D == 3 ? bz[p + 1] : 0.0);
            const typename V::vec vwa = V::set1(wa), vwb = V::set1(wb);
            typename V::vec parta = zero, partb = zero;
            auto squared_distances = [&](std::size_t j, typename V::vec& r2a,
                                         typename V::vec& r2b) PCDD_INLINE_LAMBDA {
              const typename V::vec X = V::load(bx + j), Y = V::load(by + j);
              const typename V::vec dxa = V::sub(xa, X), dya = V::sub(ya, Y);
              const typename V::vec dxb = V::sub(xb, X), dyb = V::sub(yb, Y);
              r2a = V::fmadd(dya, dya, V::mul(dxa, dxa));
              r2b = V::fmadd(dyb, dyb, V::mul(dxb, dxb));
              if (D == 3) {
                const typename V::vec Zv = V::load(bz + j);
                const typename V::vec dza = V::sub(za, Zv), dzb = V::sub(zb, Zv);
                r2a = V::fmadd(dza, dza, r2a);
                r2b = V::fmadd(dzb, dzb, r2b);
              }
            };
            // `ma`, `mb`: the lanes each point may take (on the first step, those after it).
            auto active_step = [&](std::size_t j, typename V::mask ma,
                                   typename V::mask mb) PCDD_INLINE_LAMBDA {
              typename V::vec r2a, r2b;
              squared_distances(j, r2a, r2b);
              const typename V::mask ina = V::mask_and(V::less(r2a, s2), ma);
              const typename V::mask inb = V::mask_and(V::less(r2b, s2), mb);
              const typename V::vec ka = V::select(ina, kernel(r2a));
              const typename V::vec kb = V::select(inb, kernel(r2b));
              const typename V::vec w = V::load(bw + j);
              parta = V::fmadd(ka, w, parta);
              partb = V::fmadd(kb, w, partb);
              V::store(ba + j, V::fmadd(kb, vwb, V::fmadd(ka, vwa, V::load(ba + j))));
            };
            std::size_t j = (p + 1) / L * L;
            if (j < act_end) {
              active_step(j, V::lanes(j, p + 1, act_end), V::lanes(j, p + 2, act_end));
              j += L;
            }
            // Software-pipelined loop over [j, end): each step computes the next step's
            // distances and square roots before its own polynomial, so that the square root's
            // latency (the longest link of the kernel) runs under independent work instead of
            // holding the polynomial's operations in the scheduler (measured,
            // bench/core/README.md). `step` gets both points' r² and q of one step.
            auto pipelined = [&](std::size_t j, std::size_t end, auto&& step) PCDD_INLINE_LAMBDA {
              if (j >= end) return;
              typename V::vec r2a, r2b;
              squared_distances(j, r2a, r2b);
              typename V::vec qa = V::sqrt(r2a), qb = V::sqrt(r2b);
              for (; j < end; j += L) {
                typename V::vec r2a_next = r2a, r2b_next = r2b, qa_next = qa, qb_next = qb;
                if (j + L < end) {
                  squared_distances(j + L, r2a_next, r2b_next);
                  qa_next = V::sqrt(r2a_next);
                  qb_next = V::sqrt(r2b_next);
                }
                step(j, r2a, r2b, qa, qb);
                r2a = r2a_next;
                r2b = r2b_next;
                qa = qa_next;
                qb = qb_next;
              }
            };
            using vec = typename V::vec;
            pipelined(j, act_end, [&](std::size_t j, vec r2a, vec r2b, vec qa, vec qb)
                                      PCDD_INLINE_LAMBDA {
              const vec ka = V::select(V::less(r2a, s2), poly(qa));
              const vec kb = V::select(V::less(r2b, s2), poly(qb));
              const vec w = V::load(bw + j);
              parta = V::fmadd(ka, w, parta);
              partb = V::fmadd(kb, w, partb);
              V::store(ba + j, V::fmadd(kb, vwb, V::fmadd(ka, vwa, V::load(ba + j))));
            });
            pipelined(act_end, pas_end, [&](std::size_t j, vec r2a, vec r2b, vec qa, vec qb)
                                            PCDD_INLINE_LAMBDA {
              const vec w = V::load(bw + j);
              parta = V::fmadd(V::select(V::less(r2a, s2), poly(qa)), w, parta);
              partb = V::fmadd(V::select(V::less(r2b, s2), poly(qb)), w, partb);
            });
            A[first + p] += V::sum(parta) + self * wa;
            A[first + p + 1] += V::sum(partb) + self * wb;
          }
        }
        for (; p < n_own; ++p) {
          const double wi = bw[p];
          const typename V::vec vx = V::set1(bx[p]), vy = V::set1(by[p]), vwi = V::set1(wi);
          const typename V::vec vz = V::set1(D == 3 ? bz[p] : 0.0);
          typename V::vec part = zero;
          auto squared_distance = [&](std::size_t j) PCDD_INLINE_LAMBDA {
            const typename V::vec dx = V::sub(vx, V::load(bx + j));
            const typename V::vec dy = V::sub(vy, V::load(by + j));
            typename V::vec r2 = V::mul(dx, dx);
            r2 = V::fmadd(dy, dy, r2);
            if (D == 3) {
              const typename V::vec dz = V::sub(vz, V::load(bz + j));
              r2 = V::fmadd(dz, dz, r2);
            }
            return r2;
          };
          std::size_t j = (p + 1) / L * L;
          if (j < act_end) {  // the first step: lanes up to p masked
            const typename V::vec r2 = squared_distance(j);
            const typename V::mask inside =
                V::mask_and(V::less(r2, s2), V::lanes(j, p + 1, act_end));
            const typename V::vec k = V::select(inside, kernel(r2));
            part = V::fmadd(k, V::load(bw + j), part);
            V::store(ba + j, V::fmadd(k, vwi, V::load(ba + j)));
            j += L;
          }
          for (; j < act_end; j += L) {
            const typename V::vec r2 = squared_distance(j);
            const typename V::mask inside = V::less(r2, s2);
            if (V::none(inside)) continue;
            const typename V::vec k = V::select(inside, kernel(r2));
            part = V::fmadd(k, V::load(bw + j), part);
            V::store(ba + j, V::fmadd(k, vwi, V::load(ba + j)));
          }
          for (j = act_end; j < pas_end; j += L) {
            const typename V::vec r2 = squared_distance(j);
            const typename V::mask inside = V::less(r2, s2);
            if (V::none(inside)) continue;
            part = V::fmadd(V::select(inside, kernel(r2)), V::load(bw + j), part);
          }
          A[first + p] += V::sum(part) + self * wi;
        }
        for (std::size_t k = 0; k < n_act; ++k) A[bidx[k]] += ba[k];
      }
    }
  }
}

// The kernel `kernel` of Kernels (kernel_registry.hpp) in `dim` dimensions.
template <class V, class... Ks>
void pair_sums_of(KernelTypeList<Ks...>, std::size_t kernel, int dim, const PairSumInput& in) {
  std::size_t k = 0;
  ((k++ == kernel ? (dim == 2 ? pair_sums_impl<V, Ks, 2>(in) : pair_sums_impl<V, Ks, 3>(in))
                  : void()),
   ...);
}
