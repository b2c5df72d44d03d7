#pragma once
// What a smoothing kernel of the porosity estimator (doc/design.md §1.1) is: a traits type with
// only static members, used everywhere the kernel is (the estimator, its scalar and vectorised
// pair sums, the wall mirrors' reach, the DEM and gas-side adapters' cut-offs). A kernel is
//   W(r, h) = σ(dim, s) · w(r / s),   s = length_unit(dim) · h,
// where h is the user's smoothing length and s the kernel's own length unit (the quintic's is
// h itself; the Wendland kernels' is their support radius). Members:
//   static constexpr const char* name;     the name a user selects it by ("quintic")
//   static constexpr double support;       w(x) = 0 for x >= support (x in units of s)
//   static constexpr double w0;            w(0), the self term
//   static double length_unit(int dim);    s / h
//   static double sigma(int dim, double s);  normalisation: ∫ W dA = 1 (2D), ∫ W dV = 1 (3D)
//   static double second_moment(int dim);  ⟨x²⟩ = ∫ x² w dV / ∫ w dV, x = r / s
//   static double shape(double x);         w(x), x >= 0, zero for x >= support
//   static double shape_derivative(double x);  dw/dx
//   template <class V> static typename V::vec shape_lanes(const typename V::vec& x);
//       w(x) on every lane of a vector of the pair sums' lanes V (core/src/porosity_pair_sums.cpp:
//       Highway's operations for one target and lane type; any x >= 0; the caller zeroes the
//       lanes outside the support, so the value there only has to be finite)
// A kernel is registered in kernel_registry.hpp; nothing else needs to name it.
#include <cstddef>

// The vectorised shape (shape_lanes) is defined in the kernel's header, outside the Highway
// target regions of core/src/porosity_pair_sums.cpp, so it must be inlined into the region's
// own function to run on that region's vectors: PCDD_KERNEL_INLINE forces that.
#if defined(__GNUC__)
#define PCDD_KERNEL_INLINE [[gnu::always_inline]] inline
#else
#define PCDD_KERNEL_INLINE inline
#endif

namespace pcdd {

template <class... Kernels>
struct KernelTypeList {
  static constexpr std::size_t size = sizeof...(Kernels);
};

// Stands for the kernel K in a generic lambda (with_kernel, kernel.hpp).
template <class K>
struct KernelTag {
  using type = K;
};

}  // namespace pcdd
