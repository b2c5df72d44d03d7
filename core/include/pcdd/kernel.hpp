#pragma once
// Smoothing kernels W(r, h) of the porosity estimator (doc/design.md §1.1), 2D and 3D: the
// traits of each kernel (kernel_traits.hpp; registered in kernel_registry.hpp) as objects
// with a smoothing length, and the choice of a kernel by name.
#include <cstddef>
#include <string>
#include <type_traits>
#include <utility>

#include "pcdd/kernel_registry.hpp"
#include "pcdd/kernel_traits.hpp"

namespace pcdd {

// Throws InvalidArgument naming "dim" (not 2 or 3) or "h" (not > 0).
void check_kernel_arguments(int dim, double h);

// The kernel K with smoothing length h. value(r) = σ · K::shape(r / s), s = K::length_unit · h.
template <class K>
class KernelOf {
 public:
  KernelOf(int dim, double h) : dim_(dim), h_(h) {
    check_kernel_arguments(dim, h);
    scale_ = K::length_unit(dim) * h;
    sigma_ = K::sigma(dim, scale_);
  }
  double value(double r) const;     // W(r, h), r >= 0   [1/m^dim]
  double gradient(double r) const;  // dW/dr at r         [1/m^(dim+1)], <= 0
  double support() const { return K::support * scale_; }
  double h() const { return h_; }
  int dim() const { return dim_; }
  double sigma() const { return sigma_; }  // normalisation σ [1/m^dim]
  double scale() const { return scale_; }  // the kernel's length unit s [m]
  static double shape(double x) { return K::shape(x); }
  static double shape_derivative(double x) { return K::shape_derivative(x); }

 private:
  int dim_;
  double h_;
  double scale_ = 0.0;
  double sigma_ = 0.0;
};

using QuinticKernel = KernelOf<QuinticTraits>;

// Throws InvalidArgument naming "r" when r is negative or NaN.
void check_kernel_distance(double r);

template <class K>
double KernelOf<K>::value(double r) const {
  if (!(r >= 0.0)) check_kernel_distance(r);
  return sigma_ * K::shape(r / scale_);
}

template <class K>
double KernelOf<K>::gradient(double r) const {
  if (!(r >= 0.0)) check_kernel_distance(r);
  return sigma_ / scale_ * K::shape_derivative(r / scale_);
}

// The kernels by name: index in Kernels of `name`; InvalidArgument("kernel", "unknown kernel
// 'x' (known: quintic, ...)") otherwise.
std::size_t kernel_index(const std::string& name);
const char* kernel_name(std::size_t index);
std::string known_kernel_names();  // "quintic, wendlandC2, ..."

// f(KernelTag<K>{}) for the kernel K at `index` of Kernels (index < Kernels::size).
template <class F, class... Ks>
decltype(auto) with_kernel_in(KernelTypeList<Ks...>, std::size_t index, F&& f) {
  using R = decltype(f(KernelTag<QuinticTraits>{}));
  if constexpr (std::is_void_v<R>) {
    std::size_t i = 0;
    ((i++ == index ? (f(KernelTag<Ks>{}), 0) : 0), ...);
  } else {
    R result{};
    std::size_t i = 0;
    ((i++ == index ? (result = f(KernelTag<Ks>{}), 0) : 0), ...);
    return result;
  }
}
template <class F>
decltype(auto) with_kernel(std::size_t index, F&& f) {
  return with_kernel_in(Kernels{}, index, std::forward<F>(f));
}

// A kernel chosen at run time (by name), for references and adapters.
class SmoothingKernel {
 public:
  // Throws InvalidArgument naming "kernel", "dim" or "h".
  SmoothingKernel(const std::string& name, int dim, double h);
  double value(double r) const;
  double gradient(double r) const;
  double support() const { return support_; }
  double sigma() const { return sigma_; }
  double scale() const { return scale_; }
  const char* name() const { return kernel_name(index_); }

 private:
  std::size_t index_;
  double scale_, sigma_, support_;
  double (*shape_)(double);
  double (*shape_derivative_)(double);
};

}  // namespace pcdd
