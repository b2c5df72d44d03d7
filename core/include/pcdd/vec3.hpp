#pragma once
// A point or a direction in 3D, with the few operations core's wall descriptions and their tests
// use (dot, norm, normalised, sums, scaling). core has no other linear algebra — the cell list,
// the triangle distance and the pair sums work on plain arrays — so it depends on no library.
#include <cmath>

namespace pcdd {

struct Vec3 {
  double v[3] = {0.0, 0.0, 0.0};

  Vec3() = default;
  Vec3(double x, double y, double z) : v{x, y, z} {}
  static Vec3 Zero() { return Vec3(); }

  double& operator[](int k) { return v[k]; }
  double operator[](int k) const { return v[k]; }
  double x() const { return v[0]; }
  double y() const { return v[1]; }
  double z() const { return v[2]; }

  bool allFinite() const {
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
  }
  double dot(const Vec3& o) const { return v[0] * o.v[0] + v[1] * o.v[1] + v[2] * o.v[2]; }
  double squaredNorm() const { return dot(*this); }
  double norm() const { return std::sqrt(squaredNorm()); }
  Vec3 normalized() const {  // the zero vector stays zero (as Eigen's)
    const double n = norm();
    return n > 0.0 ? Vec3(v[0] / n, v[1] / n, v[2] / n) : Vec3();
  }

  Vec3& operator+=(const Vec3& o) {
    for (int k = 0; k < 3; ++k) v[k] += o.v[k];
    return *this;
  }
  Vec3& operator-=(const Vec3& o) {
    for (int k = 0; k < 3; ++k) v[k] -= o.v[k];
    return *this;
  }
  Vec3& operator*=(double s) {
    for (double& c : v) c *= s;
    return *this;
  }
};

inline Vec3 operator+(Vec3 a, const Vec3& b) { return a += b; }
inline Vec3 operator-(Vec3 a, const Vec3& b) { return a -= b; }
inline Vec3 operator-(const Vec3& a) { return Vec3(-a[0], -a[1], -a[2]); }
inline Vec3 operator*(Vec3 a, double s) { return a *= s; }
inline Vec3 operator*(double s, Vec3 a) { return a *= s; }
inline Vec3 operator/(const Vec3& a, double s) { return Vec3(a[0] / s, a[1] / s, a[2] / s); }

}  // namespace pcdd
