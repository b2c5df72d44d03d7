#include "pcdd/porosity_estimator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "pcdd/errors.hpp"
#include "pcdd/kernel.hpp"
#include "pcdd/number_text.hpp"
#include "porosity_pair_sums.hpp"
#include "pcdd/constants.hpp"

namespace pcdd {
namespace {

// The points are kept in units of the kernel's length unit s (coordinates and walls scaled
// once on loading; s = h for the quintic), so that the pair sum takes x = r / s as the
// distance itself and the support is the traits' `support` (kernel_traits.hpp).

std::string indexed(const char* name, std::size_t i, const char* field) {
  return std::string(name) + "[" + std::to_string(i) + "]." + field;
}

void require_finite_vector(const std::string& name, const ::pcdd::Vec3& v) {
  if (!v.allFinite()) throw InvalidArgument(name, "must be finite");
}

// Cell edge. The pair sum gathers the candidates of a whole cell once (those within the
// support of the cell's box) and runs every point of the cell over them
// (porosity_pair_sums.inc): large cells gather more candidates per point, small ones pay the
// gathering for fewer points. The edge is chosen for about kPointsPerCell points per cell at
// the set's mean density, within [support / 3, support]. Measured (bench/core/README.md).
constexpr double kPointsPerCell = 16.0;

double cell_edge(const std::array<double, 3>& lo, const std::array<double, 3>& hi,
                 std::size_t m, int dim, double support) {
  if (m == 0) return support;
  double volume = 1.0;  // of the bounding box, each side at least one support
  for (int a = 0; a < dim; ++a) volume *= std::max(hi[a] - lo[a], support);
  const double edge = std::pow(kPointsPerCell * volume / static_cast<double>(m), 1.0 / dim);
  return std::clamp(edge, support / 3.0, support);
}

// The public names of the pair sums' code paths (porosity_pair_sums.hpp: Highway targets).
// `automatic` is resolved to the best target the CPU has; where that has no name here (x86
// without AVX2, Arm NEON or SVE), the estimator reports `automatic` and runs Highway's choice.
std::int64_t to_detail(PorositySimd s) {
  switch (s) {
    case PorositySimd::scalar:
      return detail::kPairSumOneLane;
    case PorositySimd::avx2:
      return HWY_AVX2;
    case PorositySimd::avx512:
      return HWY_AVX3;
    case PorositySimd::automatic:
      break;
  }
  return detail::best_pair_sum_target();
}

PorositySimd from_detail(std::int64_t target) {
  if (target == detail::kPairSumOneLane || target == HWY_SCALAR) return PorositySimd::scalar;
  if (target == HWY_AVX2) return PorositySimd::avx2;
  if (target == HWY_AVX3) return PorositySimd::avx512;
  return PorositySimd::automatic;
}

// Rows of cells around a point's own row and their trimmed half-widths: the forward rows of
// the half (pair-once) search among evaluated points, and every row of the support (its own
// included) for the contributing-only points. `tol` is a rounding margin on distances: a row
// or x range is kept whenever a pair inside the support could, after rounding in the
// binning, fall in it.
void support_rows(int dim, long reach, double edge, double support, double tol,
                  std::vector<detail::ForwardRow>& forward, std::vector<detail::ForwardRow>& full) {
  forward.clear();
  full.clear();
  const double s2 = support * support;
  auto gap = [&](long d) { return std::max(static_cast<double>(std::labs(d) - 1) * edge - tol, 0.0); };
  auto add = [&](std::vector<detail::ForwardRow>& rows, long dy, long dz) {
    const double g2 = gap(dy) * gap(dy) + gap(dz) * gap(dz);
    if (g2 >= s2) return;  // no point of that row can be within the support
    rows.push_back({dy, dz, std::sqrt(s2 - g2) + tol});
  };
  for (long dy = 1; dy <= reach; ++dy) add(forward, dy, 0);
  if (dim == 3)
    for (long dz = 1; dz <= reach; ++dz)
      for (long dy = -reach; dy <= reach; ++dy) add(forward, dy, dz);
  const long zreach = dim == 3 ? reach : 0;
  for (long dz = -zreach; dz <= zreach; ++dz)
    for (long dy = -reach; dy <= reach; ++dy) add(full, dy, dz);
}

// near[c] = 1 where a cell of the same row (the same cell coordinates but along x) within
// `reach` cells of c holds a contributing-only point: the sum skips a row of the support on
// one load where this is 0, and computes the run's exact x range only where it is not.
// A sliding window along each row of cells, O(cells).
void mark_near_passive(const CellList& cells, const std::vector<std::uint32_t>& pstart,
                       long reach, std::vector<std::uint8_t>& near,
                       std::vector<std::uint32_t>& scratch) {
  const std::size_t ncell = cells.cell_count();
  const std::size_t len = cells.cells_per_axis()[0];
  const std::size_t r = static_cast<std::size_t>(reach);
  near.resize(ncell);
  scratch.resize(len + 1);
  for (std::size_t c0 = 0; c0 < ncell; c0 += len) {  // x runs fastest: rows are contiguous
    scratch[0] = 0;  // prefix counts of occupied cells along the row
    for (std::size_t k = 0; k < len; ++k)
      scratch[k + 1] = scratch[k] + (pstart[c0 + k + 1] > pstart[c0 + k] ? 1 : 0);
    for (std::size_t k = 0; k < len; ++k) {
      const std::size_t lo = k > r ? k - r : 0, hi = std::min(len, k + r + 1);
      near[c0 + k] = scratch[hi] > scratch[lo] ? 1 : 0;
    }
  }
}

// The evaluated particles are a prefix of all particles (the rest are MPI ghosts).
void require_eval_within_total(std::size_t n_eval, std::size_t n_total) {
  if (n_eval > n_total)
    throw InvalidArgument("n_eval", "must be <= n_total (" + std::to_string(n_eval) + " > " +
                                        std::to_string(n_total) + ")");
}

}  // namespace

KernelPorosityEstimator::KernelPorosityEstimator(PorosityOptions options)
    : options_(std::move(options)), simd_(from_detail(detail::best_pair_sum_target())) {
  const PorosityOptions& o = options_;
  kernel_ = kernel_index(o.kernel);
  if (o.dim != 2 && o.dim != 3)
    throw InvalidArgument("dim", "must be 2 (quasi-2D slab) or 3, got " + std::to_string(o.dim));
  require_positive("h", o.h);
  with_kernel(kernel_, [&](auto tag) {
    using K = typename decltype(tag)::type;
    scale_ = K::length_unit(o.dim) * o.h;
    support_units_ = K::support;
  });
  if (!(o.porosity_floor >= 0.0 && o.porosity_floor < 1.0))
    throw InvalidArgument("porosity_floor",
                          "must lie in [0, 1), got " + number_text(o.porosity_floor));
  if (o.dim == 2) {
    if (o.slab_normal_axis < 0 || o.slab_normal_axis > 2)
      throw InvalidArgument("slab_normal_axis",
                            "must be 0, 1 or 2, got " + std::to_string(o.slab_normal_axis));
    require_positive("slab_thickness", o.slab_thickness);
    int k = 0;
    for (int a = 0; a < 3; ++a)
      if (a != o.slab_normal_axis) axes_[k++] = a;
    axes_[2] = o.slab_normal_axis;
  }
  const int dim = o.dim;
  const double inv_s = 1.0 / scale_;

  for (std::size_t i = 0; i < o.planes.size(); ++i) {
    const PlaneWall& p = o.planes[i];
    require_finite_vector(indexed("planes", i, "point"), p.point);
    require_finite_vector(indexed("planes", i, "normal"), p.normal);
    // In 2D a wall is a line in the slab plane: only the in-plane part of the normal counts.
    double len2 = 0.0;
    for (int a = 0; a < dim; ++a) len2 += p.normal[axes_[a]] * p.normal[axes_[a]];
    const double full2 = p.normal.squaredNorm();
    if (!(full2 > 0.0) || !(len2 > 1e-24 * full2))
      throw InvalidArgument(indexed("planes", i, "normal"),
                            dim == 2 ? "has no component in the slab plane" : "is zero");
    MirrorPlane m{};
    const double inv = 1.0 / std::sqrt(len2);
    for (int a = 0; a < dim; ++a) {
      m.point[a] = p.point[axes_[a]] * inv_s;  // in units of s, as the points
      m.unit_normal[a] = p.normal[axes_[a]] * inv;
    }
    mirror_planes_.push_back(m);
  }

  for (std::size_t i = 0; i < o.cylinders.size(); ++i) {
    const CylinderWall& c = o.cylinders[i];
    require_finite_vector(indexed("cylinders", i, "axis_point"), c.axis_point);
    require_finite_vector(indexed("cylinders", i, "axis_direction"), c.axis_direction);
    require_positive(indexed("cylinders", i, "radius").c_str(), c.radius);
    // Mirrors across a curved wall need the wall to be flat on the scale of the support: the
    // images' Jacobian weight (2R − ρ)/ρ stays <= 3 only for R >= 2 · support.
    if (c.radius < 2.0 * support())
      throw InvalidArgument(indexed("cylinders", i, "radius"),
                            "must be >= 2 x the " + std::string(kernel_name()) + " kernel's support " +
                                number_text(support() / o.h) + "h = " +
                                std::to_string(2.0 * support()) + " (got " + std::to_string(c.radius) +
                                "): reduce h or drop the wall");
    const double len = c.axis_direction.norm();
    if (!(len > 0.0))
      throw InvalidArgument(indexed("cylinders", i, "axis_direction"), "is zero");
    MirrorCylinder m{};
    m.radius = c.radius * inv_s;
    if (dim == 2) {
      // A cylinder in a slab is a circle in the slab plane: its axis must cross the slab.
      const double across = std::abs(c.axis_direction[o.slab_normal_axis]);
      if (across < len * (1.0 - 1e-12))
        throw InvalidArgument(indexed("cylinders", i, "axis_direction"),
                              "must be along slab_normal_axis in 2D (a circular wall)");
    }
    for (int a = 0; a < dim; ++a) {
      m.axis_point[a] = c.axis_point[axes_[a]] * inv_s;
      m.unit_axis[a] = c.axis_direction[axes_[a]] / len;
    }
    mirror_cylinders_.push_back(m);
  }
}

void KernelPorosityEstimator::load_points(const double* xyz, const double* sizes,
                                          double size_to_diameter, const char* size_name,
                                          std::size_t n_total) const {
  if (n_total > 0 && xyz == nullptr) throw InvalidArgument("xyz", "is null");
  if (n_total > 0 && sizes == nullptr) throw InvalidArgument(size_name, "is null");
  const int dim = options_.dim;
  // V_j / t: sphere volume over the slab thickness in 2D, the sphere volume in 3D.
  const double factor = dim == 2 ? kPi / 6.0 / options_.slab_thickness : kPi / 6.0;
  const double inv_s = 1.0 / scale_;
  const int stride = dim + 1;
  RecordBuffer& points = work_.points;
  points.resize(n_total * stride);
  // No branch per value: whether every value is usable is gathered on the way (|v| <= max
  // is false for NaN and ±inf) and the culprit looked for only if one is not.
  constexpr double kMax = std::numeric_limits<double>::max();
  bool ok = true;
  double* rec = points.data();
  const int a0 = axes_[0], a1 = axes_[1], a2 = axes_[2];
  for (std::size_t j = 0; j < n_total; ++j, rec += stride) {
    const double d = size_to_diameter * sizes[j];
    const double x = xyz[3 * j + a0] * inv_s, y = xyz[3 * j + a1] * inv_s;
    ok &= (d >= 0.0) & (d <= kMax) & (std::abs(x) <= kMax) & (std::abs(y) <= kMax);
    rec[0] = x;
    rec[1] = y;
    if (dim == 3) {
      const double z = xyz[3 * j + a2] * inv_s;
      ok &= std::abs(z) <= kMax;
      rec[2] = z;
    }
    rec[dim] = factor * d * d * d;
  }
  if (!ok) {
    for (std::size_t j = 0; j < n_total; ++j) {
      const double d = size_to_diameter * sizes[j];
      if (!(d >= 0.0) || !std::isfinite(d))
        throw InvalidArgument(size_name, "entry " + std::to_string(j) +
                                             " must be finite and >= 0, got " +
                                             std::to_string(sizes[j]));
      for (int a = 0; a < dim; ++a) {
        const double x = xyz[3 * j + axes_[a]];
        if (!std::isfinite(x))
          throw InvalidArgument("xyz", "coordinate of particle " + std::to_string(j) +
                                           " is not finite");
        if (!std::isfinite(x * inv_s))
          throw InvalidArgument("xyz", "coordinate of particle " + std::to_string(j) +
                                           " is too large for h = " + std::to_string(options_.h));
      }
    }
  }
  append_wall_mirrors(dim, stride, mirror_planes_, mirror_cylinders_, support_units_, points);
}

const char* KernelPorosityEstimator::kernel_name() const { return pcdd::kernel_name(kernel_); }

bool KernelPorosityEstimator::instruction_set_available(PorositySimd simd) {
  return simd == PorositySimd::automatic || detail::pair_sum_target_available(to_detail(simd));
}

void KernelPorosityEstimator::set_instruction_set(PorositySimd simd) {
  if (!instruction_set_available(simd))
    throw InvalidArgument("instruction_set", std::string("this CPU lacks ") +
                                                 porosity_simd_name(simd));
  simd_ = from_detail(to_detail(simd));
}

const char* porosity_simd_name(PorositySimd simd) {
  switch (simd) {
    case PorositySimd::automatic:
      return "automatic";
    case PorositySimd::scalar:
      return "scalar";
    case PorositySimd::avx2:
      return "AVX2+FMA";
    case PorositySimd::avx512:
      return "AVX-512 (F, VL, DQ, BW)";
  }
  return "?";
}

void KernelPorosityEstimator::solid_sums(const double* xyz, const double* diameters,
                                         std::size_t n_eval, std::size_t n_total,
                                         std::vector<double>& sums) const {
  sums_of_sizes(xyz, diameters, 1.0, "diameters", n_eval, n_total, sums);
}

void KernelPorosityEstimator::solid_sums_from_radii(const double* xyz, const double* radii,
                                                    std::size_t n_eval, std::size_t n_total,
                                                    std::vector<double>& sums) const {
  sums_of_sizes(xyz, radii, 2.0, "radii", n_eval, n_total, sums);
}

void KernelPorosityEstimator::sums_of_sizes(const double* xyz, const double* sizes,
                                            double size_to_diameter, const char* size_name,
                                            std::size_t n_eval, std::size_t n_total,
                                            std::vector<double>& sums) const {
  require_eval_within_total(n_eval, n_total);
  load_points(xyz, sizes, size_to_diameter, size_name, n_total);
  const int dim = options_.dim;
  const std::size_t stride = static_cast<std::size_t>(dim) + 1;
  const std::size_t m = work_.points.size() / stride;
  // The 1e-9 margin keeps every pair closer than the support within `reach` cells of each
  // other despite rounding in the binning.
  const double s = support_units_;
  CellList& cells = work_.cells;
  std::array<double, 3> lo, hi;
  const double* pts = work_.points.data();
  CellList::bounding_box(pts, m, dim, stride, lo, hi);
  cells.set_grid(m, dim, cell_edge(lo, hi, m, dim, s) * (1.0 + 1e-9), lo, hi);
  const double edge = cells.cell_size();
  const long reach = static_cast<long>(std::ceil(s / edge));
  // Rounding margin for the trimmed ranges: far above the rounding of (x − lo)/edge for any
  // coordinate magnitude the grid can resolve, far below a cell.
  double extent = 0.0;
  for (int a = 0; a < dim; ++a) {
    const double lo = cells.lower_corner()[a];
    extent = std::max({extent, std::abs(lo),
                       std::abs(lo + edge * static_cast<double>(cells.cells_per_axis()[a]))});
  }
  const double tol = 1e-6 * edge + 1e-12 * extent;

  // Split the points into the evaluated ones (input index < n_eval) and the contributing-only
  // ones (ghosts and wall images), each put into cell order, one array per coordinate and
  // for the weight: the neighbours of a row are then contiguous and read as whole vectors.
  // Padding past the end (outside every support, weight 0) lets a vector step overrun the
  // last run; its lanes are masked. The padding is no farther than the points are from each
  // other, so its kernel (computed, then discarded) cannot overflow: OpenFOAM traps
  // floating-point overflow. Every block starts on a 64-byte boundary, so steps at multiples
  // of 8 points are aligned.
  const std::size_t ncell = cells.cell_count();
  const std::size_t n_active = n_eval, n_passive = m - n_eval;
  constexpr std::size_t kVector = 8;  // doubles per 64 bytes
  auto padded = [&](std::size_t count) {
    return (count + detail::kPairSumPadding + kVector - 1) / kVector * kVector;
  };
  const std::size_t block = padded(n_active), pblock = padded(n_passive);
  std::vector<double>& buf = work_.sorted;
  buf.resize(5 * block + 4 * pblock + kVector);
  const std::size_t misalign =
      (reinterpret_cast<std::uintptr_t>(buf.data()) / sizeof(double)) % kVector;
  double* base = buf.data() + (misalign == 0 ? 0 : kVector - misalign);
  double* const sx = base;
  double* const sy = base + block;
  double* const sz = base + 2 * block;
  double* const sw = base + 3 * block;
  double* const acc = base + 4 * block;
  double* const px = base + 5 * block;
  double* const py = px + pblock;
  double* const pz = px + 2 * pblock;
  double* const pw = px + 3 * pblock;
  std::vector<std::uint32_t>& astart = work_.active_start;
  std::vector<std::uint32_t>& pstart = work_.passive_start;
  std::vector<std::uint32_t>& active_index = work_.active_index;
  std::vector<std::uint32_t>& cell_of = work_.cell_of;
  astart.assign(ncell + 1, 0);
  pstart.assign(ncell + 1, 0);
  active_index.resize(n_active);
  cell_of.resize(m);
  // A counting sort of each set straight into its arrays: the cells first (their arithmetic
  // would otherwise wait on the counts' increments), the counts, then each point written to
  // its place. Stable: the points of a cell keep their input order.
  if (dim == 2) {
    for (std::size_t k = 0; k < m; ++k)
      cell_of[k] = static_cast<std::uint32_t>(
          cells.index(cells.cell_coordinate(0, pts[3 * k]), cells.cell_coordinate(1, pts[3 * k + 1]), 0));
  } else {
    for (std::size_t k = 0; k < m; ++k) cell_of[k] = static_cast<std::uint32_t>(cells.cell_of(pts + 4 * k));
  }
  for (std::size_t k = 0; k < n_eval; ++k) ++astart[cell_of[k] + 1];
  for (std::size_t k = n_eval; k < m; ++k) ++pstart[cell_of[k] + 1];
  for (std::size_t c = 0; c < ncell; ++c) {
    astart[c + 1] += astart[c];
    pstart[c + 1] += pstart[c];
  }
  // Points [k0, k1) to their places in one set's arrays (and their input index, if wanted).
  auto place = [&](std::size_t k0, std::size_t k1, std::vector<std::uint32_t>& start, double* x,
                   double* y, double* z, double* w, std::uint32_t* index) {
    for (std::size_t k = k0; k < k1; ++k) {
      const std::uint32_t at = start[cell_of[k]]++;
      const double* rec = pts + k * stride;
      x[at] = rec[0];
      y[at] = rec[1];
      if (dim == 3) z[at] = rec[2];
      w[at] = rec[dim];
      if (index != nullptr) index[at] = static_cast<std::uint32_t>(k);
    }
  };
  place(0, n_eval, astart, sx, sy, sz, sw, active_index.data());
  place(n_eval, m, pstart, px, py, pz, pw, nullptr);
  // Each fill advanced start[c] to the start of cell c + 1; shift back.
  for (std::size_t c = ncell; c > 0; --c) {
    astart[c] = astart[c - 1];
    pstart[c] = pstart[c - 1];
  }
  astart[0] = 0;
  pstart[0] = 0;
  const double far = 2.0 * extent + 10.0 * s;
  for (double* v : {sx, sy, sz}) std::fill(v + n_active, v + block, far);
  std::fill(sw + n_active, sw + block, 0.0);
  for (double* v : {px, py, pz}) std::fill(v + n_passive, v + pblock, far);
  std::fill(pw + n_passive, pw + pblock, 0.0);
  std::fill(acc, acc + block, 0.0);
  mark_near_passive(cells, pstart, reach, work_.near_passive, work_.dilation);

  detail::PairSumInput in;
  in.cells = &cells;
  in.start = astart.data();
  in.x = sx;
  in.y = sy;
  in.z = dim == 3 ? sz : nullptr;
  in.weight = sw;
  in.acc = acc;
  in.passive_start = pstart.data();
  in.passive_x = px;
  in.passive_y = py;
  in.passive_z = dim == 3 ? pz : nullptr;
  in.passive_weight = pw;
  in.near_passive = work_.near_passive.data();
  in.own_half_width = s + tol;
  support_rows(dim, reach, edge, s, tol, work_.rows, work_.full_rows);
  in.rows = work_.rows.data();
  in.row_count = work_.rows.size();
  in.full_rows = work_.full_rows.data();
  in.full_row_count = work_.full_rows.size();
  in.far = far;
  in.scratch = &work_.candidates;
  in.scratch_index = &work_.candidate_index;
  detail::pair_sums(to_detail(simd_), kernel_, dim, in);

  // Back to input order; only the evaluated particles are returned.
  const double sigma = with_kernel(kernel_, [&](auto tag) {
    return decltype(tag)::type::sigma(dim, scale_);
  });
  sums.resize(n_eval);
  for (std::size_t k = 0; k < n_active; ++k) sums[active_index[k]] = sigma * acc[k];
}

void KernelPorosityEstimator::solid_sums_brute_force(const double* xyz, const double* diameters,
                                                     std::size_t n_eval, std::size_t n_total,
                                                     std::vector<double>& sums) const {
  require_eval_within_total(n_eval, n_total);
  load_points(xyz, diameters, 1.0, "diameters", n_total);
  const int dim = options_.dim;
  const SmoothingKernel kernel(options_.kernel, dim, options_.h);
  const std::size_t stride = static_cast<std::size_t>(dim) + 1;
  const double* pts = work_.points.data();
  const std::size_t m = work_.points.size() / stride;
  sums.assign(n_eval, 0.0);
  for (std::size_t i = 0; i < n_eval; ++i) {
    double acc = 0.0;
    for (std::size_t j = 0; j < m; ++j) {
      double r2 = 0.0;
      for (int a = 0; a < dim; ++a) {
        const double d = pts[i * stride + a] - pts[j * stride + a];
        r2 += d * d;
      }
      acc += kernel.value(std::sqrt(r2) * scale_) * pts[j * stride + dim];  // r2 in s²
    }
    sums[i] = acc;
  }
}

PorosityResult KernelPorosityEstimator::porosity_from_sums(const std::vector<double>& sums,
                                                           double lambda) const {
  PorosityResult result;
  porosity_from_sums(sums, lambda, result);
  return result;
}

void KernelPorosityEstimator::porosity_from_sums(const std::vector<double>& sums, double lambda,
                                                 PorosityResult& result) const {
  require_positive("lambda", lambda);
  result.porosity.resize(sums.size());
  result.clamped = 0;
  const double floor = options_.porosity_floor;
  for (std::size_t i = 0; i < sums.size(); ++i) {
    const double eps = 1.0 - lambda * sums[i];
    if (eps < floor) {
      result.porosity[i] = floor;
      ++result.clamped;
    } else {
      result.porosity[i] = eps;
    }
  }
}

PorosityResult KernelPorosityEstimator::compute(const double* xyz, const double* diameters,
                                                std::size_t n, double lambda) const {
  require_positive("lambda", lambda);  // before the O(N) work
  std::vector<double> sums;
  solid_sums(xyz, diameters, n, n, sums);
  return porosity_from_sums(sums, lambda);
}

double calibrate_lambda(double sum_of_sums, std::size_t count, double filling_ratio) {
  require_positive("sum_of_sums", sum_of_sums);
  if (count == 0) throw InvalidArgument("count", "must be > 0");
  require_unit_interval("filling_ratio", filling_ratio);
  return filling_ratio * static_cast<double>(count) / sum_of_sums;
}

}  // namespace pcdd
