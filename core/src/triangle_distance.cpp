#include "pcdd/triangle_distance.hpp"

namespace pcdd {
namespace {

Point3 sub(const Point3& u, const Point3& v) { return {u[0] - v[0], u[1] - v[1], u[2] - v[2]}; }
double dot(const Point3& u, const Point3& v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; }
Point3 along(const Point3& o, const Point3& e, double t) {
  return {o[0] + t * e[0], o[1] + t * e[1], o[2] + t * e[2]};
}

// Nearest point of segment [o, o + e] to p (e may be zero).
Point3 closest_on_segment(const Point3& p, const Point3& o, const Point3& e) {
  const double ee = dot(e, e);
  if (!(ee > 0.0)) return o;
  double t = dot(sub(p, o), e) / ee;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  return along(o, e, t);
}

}  // namespace

Point3 closest_point_on_triangle(const Point3& p, const Point3& a, const Point3& b,
                                 const Point3& c) {
  const Point3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;  // vertex region A

  const Point3 bp = sub(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return b;  // vertex region B

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 && d1 - d3 > 0.0)
    return along(a, ab, d1 / (d1 - d3));  // edge region AB

  const Point3 cp = sub(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return c;  // vertex region C

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 && d2 - d6 > 0.0)
    return along(a, ac, d2 / (d2 - d6));  // edge region AC

  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0 && (d4 - d3) + (d5 - d6) > 0.0)
    return along(b, sub(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6)));  // edge region BC

  const double sum = va + vb + vc;
  if (!(sum > 0.0)) {
    // Zero-area triangle: the nearest of its three edges.
    const Point3 q[3] = {closest_on_segment(p, a, ab), closest_on_segment(p, a, ac),
                         closest_on_segment(p, b, sub(c, b))};
    int best = 0;
    double best_d = dot(sub(p, q[0]), sub(p, q[0]));
    for (int k = 1; k < 3; ++k) {
      const double d = dot(sub(p, q[k]), sub(p, q[k]));
      if (d < best_d) {
        best_d = d;
        best = k;
      }
    }
    return q[best];
  }
  const double v = vb / sum, w = vc / sum;  // face region: barycentric (1 − v − w, v, w)
  return {a[0] + ab[0] * v + ac[0] * w, a[1] + ab[1] * v + ac[1] * w,
          a[2] + ab[2] * v + ac[2] * w};
}

}  // namespace pcdd
