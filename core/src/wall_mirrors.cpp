#include "pcdd/wall_mirrors.hpp"

#include <cmath>

namespace pcdd {
namespace {

// δ = (x − p)·n̂ of record x, the terms in axis order (as the image formula below).
template <int D>
double plane_distance(const double* x, const double* p, const double* n) {
  double delta = (x[0] - p[0]) * n[0] + (x[1] - p[1]) * n[1];
  if (D == 3) delta += (x[2] - p[2]) * n[2];
  return delta;
}

// Images are written into room made at the end of `records` for one image per point (the
// most a wall can add; RecordBuffer does not fill it), then the unused room is cut off: one
// pass, no per-value push_back, and the caller's buffer keeps its capacity between calls.
// The branch on "near the wall" is kept: LIGGGHTS sorts its atoms in space, which makes it
// predictable, and an always-written image cost more there (measured, bench/core/README.md).
template <int D, int S>
void mirror_plane(int stride_arg, const MirrorPlane& w, double reach, RecordBuffer& records) {
  const std::size_t stride = static_cast<std::size_t>(S > 0 ? S : stride_arg);
  const std::size_t m = records.size() / stride;  // images of this wall are not mirrored again
  const double p[3] = {w.point[0], w.point[1], w.point[2]};
  const double n[3] = {w.unit_normal[0], w.unit_normal[1], w.unit_normal[2]};
  records.resize(2 * m * stride);
  const double* x = records.data();
  double* out = records.data() + m * stride;
  for (std::size_t k = 0; k < m; ++k, x += stride) {
    const double delta = plane_distance<D>(x, p, n);
    if (delta < 0.0 || delta >= reach) continue;  // outside the wall, or beyond the support
    for (int a = 0; a < D; ++a) out[a] = x[a] - 2.0 * delta * n[a];
    for (std::size_t a = D; a < stride; ++a) out[a] = x[a];
    out += stride;
  }
  records.resize(static_cast<std::size_t>(out - records.data()));
}

void mirror_cylinder(int dim, int stride, const MirrorCylinder& w, double reach,
                     RecordBuffer& records) {
  const std::size_t m = records.size() / stride;
  records.resize(2 * m * stride);
  double* out = records.data() + m * stride;
  for (std::size_t k = 0; k < m; ++k) {
    const double* x = records.data() + k * stride;
    double radial[3] = {0.0, 0.0, 0.0};
    for (int a = 0; a < dim; ++a) radial[a] = x[a] - w.axis_point[a];
    if (dim == 3) {
      const double along = radial[0] * w.unit_axis[0] + radial[1] * w.unit_axis[1] +
                           radial[2] * w.unit_axis[2];
      for (int a = 0; a < 3; ++a) radial[a] -= along * w.unit_axis[a];
    }
    double rho2 = 0.0;
    for (int a = 0; a < dim; ++a) rho2 += radial[a] * radial[a];
    const double rho = std::sqrt(rho2);
    const double delta = w.radius - rho;
    // On the axis the ray is undefined; that only matters for a pipe narrower than the
    // support, where no mirror is meaningful anyway.
    if (delta < 0.0 || delta >= reach || rho == 0.0) continue;
    const double shift = 2.0 * delta / rho;  // moves the point from radius ρ to 2R − ρ
    for (int a = 0; a < dim; ++a) out[a] = x[a] + shift * radial[a];
    for (int a = dim; a < stride; ++a) out[a] = x[a];
    // Polar Jacobian: the map ρ → 2R − ρ keeps dρ and dθ, so a ring of area ρ dρ dθ maps to
    // one of area (2R − ρ) dρ dθ. Weighting the image by (2R − ρ)/ρ makes images of a uniform
    // fill as dense as the fill itself; unweighted they would be sparser by ρ/(2R − ρ) and a
    // particle at the wall would lose ≈ 0.87 d/R of its kernel sum.
    if (stride > dim) out[dim] *= (2.0 * w.radius - rho) / rho;
    out += stride;
  }
  records.resize(static_cast<std::size_t>(out - records.data()));
}

}  // namespace

void append_wall_mirrors(int dim, int stride, const std::vector<MirrorPlane>& planes,
                         const std::vector<MirrorCylinder>& cylinders, double reach,
                         RecordBuffer& records) {
  // The estimator's records are the coordinates and one weight: that stride is unrolled.
  for (const MirrorPlane& p : planes) {
    if (dim == 2) {
      if (stride == 3) mirror_plane<2, 3>(stride, p, reach, records);
      else mirror_plane<2, 0>(stride, p, reach, records);
    } else {
      if (stride == 4) mirror_plane<3, 4>(stride, p, reach, records);
      else mirror_plane<3, 0>(stride, p, reach, records);
    }
  }
  for (const MirrorCylinder& c : cylinders) mirror_cylinder(dim, stride, c, reach, records);
}

}  // namespace pcdd
