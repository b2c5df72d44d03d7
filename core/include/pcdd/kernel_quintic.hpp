#pragma once
// Quintic spline (Morris et al. 1997; doc/design.md §1.1), 2D and 3D, support 3h:
//   w(q) = (3−q)^5 − 6(2−q)^5 + 15(1−q)^5, each term dropped beyond its knot (q = r/h),
//   σ_2D = 7 / (478 π h²),  σ_3D = 1 / (120 π h³).
// Its length unit is h itself. Traits of kernel_traits.hpp.
#include "pcdd/constants.hpp"
#include "pcdd/kernel_traits.hpp"

namespace pcdd {

struct QuinticTraits {
  static constexpr const char* name = "quintic";
  static constexpr double support = 3.0;
  static constexpr double w0 = 66.0;  // 3^5 − 6·2^5 + 15·1^5
  static double length_unit(int) { return 1.0; }
  static double sigma(int dim, double s) {
    return dim == 2 ? 7.0 / (478.0 * kPi * s * s) : 1.0 / (120.0 * kPi * s * s * s);
  }
  // ⟨q²⟩ in 2D and 3D (exact rationals; the Wendland kernels match their width to it).
  static double second_moment(int dim) { return dim == 2 ? 2771.0 / 2868.0 : 7.0 / 5.0; }

  static double shape(double q) {
    if (q >= 3.0) return 0.0;
    const double a = 3.0 - q;
    const double a2 = a * a;
    double w = a2 * a2 * a;
    if (q < 2.0) {
      const double b = 2.0 - q;
      const double b2 = b * b;
      w -= 6.0 * b2 * b2 * b;
      if (q < 1.0) {
        const double c = 1.0 - q;
        const double c2 = c * c;
        w += 15.0 * c2 * c2 * c;
      }
    }
    return w;
  }

  static double shape_derivative(double q) {
    if (q >= 3.0) return 0.0;
    const double a = 3.0 - q;
    const double a2 = a * a;
    double dw = -5.0 * a2 * a2;
    if (q < 2.0) {
      const double b = 2.0 - q;
      const double b2 = b * b;
      dw += 30.0 * b2 * b2;
      if (q < 1.0) {
        const double c = 1.0 - q;
        const double c2 = c * c;
        dw -= 75.0 * c2 * c2;
      }
    }
    return dw;
  }

  // Branch-free on every lane: the (2−q) and (1−q) terms are clamped at 0 instead of dropped;
  // (3−q)^5 is left unclamped (the caller masks q >= 3).
  template <class V>
  PCDD_KERNEL_INLINE static typename V::vec shape_lanes(const typename V::vec& q) {
    using vec = typename V::vec;
    const vec zero = V::set1(0.0);
    const vec a = V::sub(V::set1(3.0), q);
    const vec bb = V::max(V::sub(V::set1(2.0), q), zero);
    const vec cc = V::max(V::sub(V::set1(1.0), q), zero);
    const vec a2 = V::mul(a, a), b2 = V::mul(bb, bb), c2 = V::mul(cc, cc);
    const vec a5 = V::mul(V::mul(a2, a2), a);
    const vec b5 = V::mul(V::mul(b2, b2), bb);
    const vec c5 = V::mul(V::mul(c2, c2), cc);
    return V::fmadd(V::set1(15.0), c5, V::fmadd(V::set1(-6.0), b5, a5));
  }
};

}  // namespace pcdd
