// The smoothing kernels other than the quintic (Wendland C2 and C4, pcdd/kernel_wendland.hpp)
// and what every registered kernel must satisfy (pcdd/kernel_traits.hpp): normalisation by
// independent quadrature, W(0) and W' against the analytic forms of Wendland 1995 / Dehnen &
// Aly 2012, the width matched to the quintic's, the vectorised shape equal to the scalar one,
// and the choice by name.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "pcdd/constants.hpp"
#include "pcdd/errors.hpp"
#include "pcdd/kernel.hpp"

namespace {

using pcdd::kPi;

// ∫_0^support W(r) r^n m(r) dr, m = 2πr (2D) or 4πr² (3D): 10-point Gauss–Legendre on
// `pieces` equal sub-intervals, written here from the abscissae and weights (not the code's).
// Every kernel is a polynomial of degree <= 8 between its knots (the quintic's at h, 2h, 3h
// fall on sub-interval ends for pieces a multiple of 3), so the integrand has degree <= 12
// and the rule (exact to degree 19) leaves only round-off.
double moment(const pcdd::SmoothingKernel& k, int dim, int n, int pieces) {
  static const double x[5] = {0.1488743389816312, 0.4333953941292472, 0.6794095682990244,
                              0.8650633666889845, 0.9739065285171717};
  static const double w[5] = {0.2955242247147529, 0.2692667193099963, 0.2190863625159820,
                              0.1494513491505806, 0.0666713443086881};
  const double L = k.support();
  double total = 0.0;
  for (int p = 0; p < pieces; ++p) {
    const double a = L * p / pieces, b = L * (p + 1) / pieces;
    for (int g = 0; g < 10; ++g) {
      const double r = 0.5 * (a + b) + 0.5 * (b - a) * (g < 5 ? x[g] : -x[g - 5]);
      const double measure = dim == 2 ? 2.0 * kPi * r : 4.0 * kPi * r * r;
      total += 0.5 * (b - a) * w[g % 5] * k.value(r) * std::pow(r, n) * measure;
    }
  }
  return total;
}

// Every registered kernel: a new one is checked by these tests without being named here.
std::vector<std::string> all_kernels() {
  std::vector<std::string> names;
  for (std::size_t k = 0; k < pcdd::Kernels::size; ++k) names.push_back(pcdd::kernel_name(k));
  return names;
}

TEST(Kernels, EveryKernelIntegratesToOneIn2DAnd3D) {
  EXPECT_GE(pcdd::Kernels::size, 3u);
  for (const std::string& name : all_kernels())
    for (int dim : {2, 3})
      for (double h : {1.0, 0.135e-3, 7.3}) {
        const pcdd::SmoothingKernel k(name, dim, h);
        EXPECT_NEAR(moment(k, dim, 0, 3), 1.0, 1e-12) << name << " dim " << dim << " h " << h;
        EXPECT_NEAR(moment(k, dim, 0, 96), 1.0, 1e-12) << name << " dim " << dim << " h " << h;
      }
}

TEST(Kernels, EveryKernelHasTheQuinticsWidthAtTheSameH) {
  // ⟨r²⟩ = ∫ r² W: the same for every kernel at the same h (kernel_wendland.hpp), so that
  // Dehnen & Aly's smoothing scale 2√(⟨r²⟩/dim) agrees too.
  for (int dim : {2, 3}) {
    const double h = 0.37;
    const double quintic = moment(pcdd::SmoothingKernel("quintic", dim, h), dim, 2, 96);
    // The quintic's own by hand: ⟨q²⟩ = 2771/2868 (2D), 7/5 (3D).
    EXPECT_NEAR(quintic, (dim == 2 ? 2771.0 / 2868.0 : 1.4) * h * h, 1e-13);
    for (const std::string& name : all_kernels())
      EXPECT_NEAR(moment(pcdd::SmoothingKernel(name, dim, h), dim, 2, 96), quintic, 1e-13 * h * h)
          << name << " dim " << dim;
  }
  // Dehnen & Aly 2012, Table 1: H/h_DA = 1/(2√(⟨u²⟩/dim)) = 1.936 (C2, 3D), 1.897 (C2, 2D),
  // 2.208 (C4, 3D), 2.171 (C4, 2D).
  auto da = [](const pcdd::SmoothingKernel& k, int dim) {
    return k.support() / (2.0 * std::sqrt(moment(k, dim, 2, 96) / dim));
  };
  EXPECT_NEAR(da(pcdd::SmoothingKernel("wendlandC2", 3, 1.0), 3), 1.936, 5e-4);
  EXPECT_NEAR(da(pcdd::SmoothingKernel("wendlandC2", 2, 1.0), 2), 1.897, 5e-4);
  EXPECT_NEAR(da(pcdd::SmoothingKernel("wendlandC4", 3, 1.0), 3), 2.208, 5e-4);
  EXPECT_NEAR(da(pcdd::SmoothingKernel("wendlandC4", 2, 1.0), 2), 2.171, 5e-4);
}

TEST(Kernels, WendlandCentralValuesSupportsAndValuesMatchTheFormulas) {
  const double h = 2.0;
  // Support H = √7 h (3D), √(8313/1195) h (2D) for C2; √9.1 h, √(30481/3346) h for C4.
  const double c2_3 = std::sqrt(7.0) * h, c2_2 = std::sqrt(8313.0 / 1195.0) * h;
  const double c4_3 = std::sqrt(9.1) * h, c4_2 = std::sqrt(30481.0 / 3346.0) * h;
  const pcdd::KernelOf<pcdd::WendlandC2Traits> a3(3, h), a2(2, h);
  const pcdd::KernelOf<pcdd::WendlandC4Traits> b3(3, h), b2(2, h);
  EXPECT_NEAR(a3.support(), c2_3, 1e-14);
  EXPECT_NEAR(a2.support(), c2_2, 1e-14);
  EXPECT_NEAR(b3.support(), c4_3, 1e-14);
  EXPECT_NEAR(b2.support(), c4_2, 1e-14);
  // W(0) = σ: 21/(2π H³), 7/(π H²), 495/(32π H³), 9/(π H²).
  EXPECT_NEAR(a3.value(0.0), 21.0 / (2.0 * kPi * std::pow(c2_3, 3)), 1e-15);
  EXPECT_NEAR(a2.value(0.0), 7.0 / (kPi * c2_2 * c2_2), 1e-15);
  EXPECT_NEAR(b3.value(0.0), 495.0 / (32.0 * kPi * std::pow(c4_3, 3)), 1e-15);
  EXPECT_NEAR(b2.value(0.0), 9.0 / (kPi * c4_2 * c4_2), 1e-15);
  // Inside: u = 0.3 by hand, and zero from the support on.
  const double u = 0.3;
  EXPECT_NEAR(a3.value(u * c2_3), a3.value(0.0) * std::pow(0.7, 4) * 2.2, 1e-15);
  EXPECT_NEAR(b2.value(u * c4_2), b2.value(0.0) * std::pow(0.7, 6) * (1.0 + 1.8 + 35.0 / 3.0 * 0.09),
              1e-15);
  EXPECT_EQ(a3.value(c2_3), 0.0);
  EXPECT_EQ(b2.value(1.5 * c4_2), 0.0);
  EXPECT_EQ(a2.gradient(c2_2), 0.0);
  EXPECT_EQ(b3.gradient(0.0), 0.0);
}

TEST(Kernels, WendlandGradientsAreTheAnalyticDerivatives) {
  // dw/du: C2 −20 u (1−u)³, C4 −(56/3) u (1 + 5u)(1−u)^5 (differentiated by hand), and the
  // central difference of the value (error η²/6 max|W'''|, far below the tolerance).
  for (int dim : {2, 3}) {
    const double h = 0.37;
    const pcdd::KernelOf<pcdd::WendlandC2Traits> a(dim, h);
    const pcdd::KernelOf<pcdd::WendlandC4Traits> b(dim, h);
    for (int i = 1; i < 300; ++i) {
      const double u = i / 300.0;
      const double t = 1.0 - u;
      const double ra = u * a.support(), rb = u * b.support();
      EXPECT_NEAR(a.gradient(ra), a.sigma() / a.scale() * (-20.0 * u * t * t * t),
                  1e-13 * a.sigma() / a.scale());
      EXPECT_NEAR(b.gradient(rb), b.sigma() / b.scale() * (-56.0 / 3.0 * u * (1 + 5 * u) * std::pow(t, 5)),
                  1e-13 * b.sigma() / b.scale());
      const double eta = 1e-6 * h;
      EXPECT_NEAR(a.gradient(ra), (a.value(ra + eta) - a.value(ra - eta)) / (2 * eta),
                  1e-7 * a.sigma() / a.scale());
      EXPECT_NEAR(b.gradient(rb), (b.value(rb + eta) - b.value(rb - eta)) / (2 * eta),
                  1e-7 * b.sigma() / b.scale());
      EXPECT_LE(a.gradient(ra), 0.0);
      EXPECT_LE(b.gradient(rb), 0.0);
    }
  }
}

// One-lane vector operations, as the pair sums' instruction sets offer them.
struct Lane {
  using vec = double;
  static vec set1(double v) { return v; }
  static vec add(vec a, vec b) { return a + b; }
  static vec sub(vec a, vec b) { return a - b; }
  static vec mul(vec a, vec b) { return a * b; }
  static vec fmadd(vec a, vec b, vec c) { return std::fma(a, b, c); }
  static vec max(vec a, vec b) { return a > b ? a : b; }
};

template <class K>
void expect_lanes_equal_shape() {
  for (int i = 0; i < 4000; ++i) {
    const double x = K::support * i / 3000.0;  // also beyond the support
    const double lanes = K::template shape_lanes<Lane>(x);
    const double scalar = K::shape(x);
    if (x < K::support)
      EXPECT_NEAR(lanes, scalar, 1e-13 * K::w0) << K::name << " x " << x;
    else
      EXPECT_TRUE(std::isfinite(lanes)) << K::name << " x " << x;  // masked by the caller
  }
}

TEST(Kernels, EveryVectorisedShapeEqualsTheScalarOneAndW0IsTheShapeAtZero) {
  for (std::size_t k = 0; k < pcdd::Kernels::size; ++k)
    pcdd::with_kernel(k, [](auto tag) {
      using K = typename decltype(tag)::type;
      expect_lanes_equal_shape<K>();
      EXPECT_EQ(K::w0, K::shape(0.0)) << K::name;
      EXPECT_EQ(K::shape(K::support), 0.0) << K::name;
      EXPECT_EQ(K::shape_derivative(K::support), 0.0) << K::name;
    });
}

TEST(Kernels, ChosenByNameUnknownNamesListTheKnownOnes) {
  EXPECT_EQ(pcdd::kernel_index("quintic"), 0u);
  EXPECT_EQ(std::string(pcdd::kernel_name(pcdd::kernel_index("wendlandC2"))), "wendlandC2");
  EXPECT_EQ(pcdd::known_kernel_names().rfind("quintic, wendlandC2, wendlandC4", 0), 0u);
  try {
    pcdd::kernel_index("Wendland");
    ADD_FAILURE() << "no exception";
  } catch (const pcdd::InvalidArgument& e) {
    EXPECT_EQ(e.argument(), "kernel");
    EXPECT_NE(std::string(e.what()).find("unknown kernel 'Wendland' (known: " + pcdd::known_kernel_names() + ")"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(pcdd::SmoothingKernel("cubic", 3, 1.0), pcdd::InvalidArgument);
  EXPECT_THROW(pcdd::SmoothingKernel("wendlandC2", 4, 1.0), pcdd::InvalidArgument);
  EXPECT_THROW(pcdd::SmoothingKernel("wendlandC2", 3, 0.0), pcdd::InvalidArgument);
  EXPECT_THROW(pcdd::SmoothingKernel("wendlandC4", 3, 1.0).value(-1.0), pcdd::InvalidArgument);
  // The runtime kernel is the traits' kernel.
  const pcdd::SmoothingKernel k("quintic", 2, 0.2);
  const pcdd::QuinticKernel q(2, 0.2);
  EXPECT_EQ(k.value(0.13), q.value(0.13));
  EXPECT_EQ(k.gradient(0.13), q.gradient(0.13));
  EXPECT_EQ(k.support(), q.support());
}

}  // namespace
