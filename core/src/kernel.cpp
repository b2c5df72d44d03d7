#include "pcdd/kernel.hpp"

#include <string>

#include "pcdd/errors.hpp"

namespace pcdd {

void check_kernel_arguments(int dim, double h) {
  if (dim != 2 && dim != 3)
    throw InvalidArgument("dim", "must be 2 or 3, got " + std::to_string(dim));
  require_positive("h", h);
}

void check_kernel_distance(double r) { require_non_negative("r", r); }

namespace {
template <class... Ks>
const char* name_at(KernelTypeList<Ks...>, std::size_t index) {
  const char* names[] = {Ks::name...};
  return index < sizeof...(Ks) ? names[index] : "?";
}
}  // namespace

const char* kernel_name(std::size_t index) { return name_at(Kernels{}, index); }

std::string known_kernel_names() {
  std::string names;
  for (std::size_t k = 0; k < Kernels::size; ++k) names += (k ? ", " : "") + std::string(kernel_name(k));
  return names;
}

std::size_t kernel_index(const std::string& name) {
  for (std::size_t k = 0; k < Kernels::size; ++k)
    if (name == kernel_name(k)) return k;
  throw InvalidArgument("kernel", "unknown kernel '" + name + "' (known: " + known_kernel_names() + ")");
}

SmoothingKernel::SmoothingKernel(const std::string& name, int dim, double h)
    : index_(kernel_index(name)) {
  check_kernel_arguments(dim, h);
  with_kernel(index_, [&](auto tag) {
    using K = typename decltype(tag)::type;
    scale_ = K::length_unit(dim) * h;
    sigma_ = K::sigma(dim, scale_);
    support_ = K::support * scale_;
    shape_ = &K::shape;
    shape_derivative_ = &K::shape_derivative;
  });
}

double SmoothingKernel::value(double r) const {
  if (!(r >= 0.0)) check_kernel_distance(r);
  return sigma_ * shape_(r / scale_);
}

double SmoothingKernel::gradient(double r) const {
  if (!(r >= 0.0)) check_kernel_distance(r);
  return sigma_ / scale_ * shape_derivative_(r / scale_);
}

}  // namespace pcdd
