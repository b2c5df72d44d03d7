#pragma once
// Wendland kernels C2 and C4 (Wendland 1995, the functions ψ_{3,1} and ψ_{3,2}, positive
// definite in up to 3 dimensions, hence usable in 2D and 3D), with the 2D and 3D
// normalisations of Dehnen & Aly 2012 (MNRAS 425, 1068), Table 1. In the kernel's own length
// unit, the support radius H (u = r/H):
//   C2: w(u) = (1−u)^4 (1 + 4u),             σ_2D = 7/(π H²),  σ_3D = 21/(2π H³)
//   C4: w(u) = (1−u)^6 (1 + 6u + 35/3 u²),   σ_2D = 9/(π H²),  σ_3D = 495/(32π H³)
// and w = 0 for u >= 1.
//
// The user's h means the same smoothing width for every kernel: H is chosen so that the
// kernel's second moment ⟨r²⟩ equals the quintic's at the same h (Dehnen & Aly's smoothing
// scale is 2√(⟨r²⟩/dim), so both have the same D&A scale), H = h √(⟨q²⟩_quintic / ⟨u²⟩):
//   C2: H = √7 h = 2.646 h (3D),  √(8313/1195) h = 2.638 h (2D);
//   C4: H = √9.1 h = 3.017 h (3D), √(30481/3346) h = 3.018 h (2D);
// (quintic: support 3h). Dehnen & Aly's H/h_DA of 1.936 (C2, 3D), 1.897 (C2, 2D), 2.208 (C4,
// 3D), 2.171 (C4, 2D) follow from the same moments ⟨u²⟩ below.
// Traits of kernel_traits.hpp.
#include <cmath>

#include "pcdd/constants.hpp"
#include "pcdd/kernel_quintic.hpp"
#include "pcdd/kernel_traits.hpp"

namespace pcdd {

// The same width as the quintic at the same h (see the header comment).
inline double width_matched_to_quintic(int dim, double second_moment) {
  return std::sqrt(QuinticTraits::second_moment(dim) / second_moment);
}

struct WendlandC2Traits {
  static constexpr const char* name = "wendlandC2";
  static constexpr double support = 1.0;
  static constexpr double w0 = 1.0;
  static double second_moment(int dim) { return dim == 2 ? 5.0 / 36.0 : 1.0 / 5.0; }
  static double length_unit(int dim) { return width_matched_to_quintic(dim, second_moment(dim)); }
  static double sigma(int dim, double s) {
    return dim == 2 ? 7.0 / (kPi * s * s) : 21.0 / (2.0 * kPi * s * s * s);
  }
  static double shape(double u) {
    if (u >= 1.0) return 0.0;
    const double t = 1.0 - u, t2 = t * t;
    return t2 * t2 * (1.0 + 4.0 * u);
  }
  static double shape_derivative(double u) {
    if (u >= 1.0) return 0.0;
    const double t = 1.0 - u;
    return -20.0 * u * t * t * t;
  }
  // (1−u) clamped at 0: zero beyond the support, and no large powers of far padding points.
  template <class V>
  PCDD_KERNEL_INLINE static typename V::vec shape_lanes(const typename V::vec& u) {
    using vec = typename V::vec;
    const vec t = V::max(V::sub(V::set1(1.0), u), V::set1(0.0));
    const vec t2 = V::mul(t, t);
    return V::mul(V::mul(t2, t2), V::fmadd(V::set1(4.0), u, V::set1(1.0)));
  }
};

struct WendlandC4Traits {
  static constexpr const char* name = "wendlandC4";
  static constexpr double support = 1.0;
  static constexpr double w0 = 1.0;
  static double second_moment(int dim) { return dim == 2 ? 7.0 / 66.0 : 2.0 / 13.0; }
  static double length_unit(int dim) { return width_matched_to_quintic(dim, second_moment(dim)); }
  static double sigma(int dim, double s) {
    return dim == 2 ? 9.0 / (kPi * s * s) : 495.0 / (32.0 * kPi * s * s * s);
  }
  static double shape(double u) {
    if (u >= 1.0) return 0.0;
    const double t = 1.0 - u, t2 = t * t;
    return t2 * t2 * t2 * (1.0 + u * (6.0 + u * (35.0 / 3.0)));
  }
  static double shape_derivative(double u) {
    if (u >= 1.0) return 0.0;
    const double t = 1.0 - u, t2 = t * t;
    return -(56.0 / 3.0) * u * (1.0 + 5.0 * u) * t2 * t2 * t;
  }
  template <class V>
  PCDD_KERNEL_INLINE static typename V::vec shape_lanes(const typename V::vec& u) {
    using vec = typename V::vec;
    const vec t = V::max(V::sub(V::set1(1.0), u), V::set1(0.0));
    const vec t2 = V::mul(t, t);
    const vec poly = V::fmadd(u, V::fmadd(u, V::set1(35.0 / 3.0), V::set1(6.0)), V::set1(1.0));
    return V::mul(V::mul(V::mul(t2, t2), t2), poly);
  }
};

}  // namespace pcdd
