// The kernel porosity of pcdd_core_portable: the library compiled without the x86 pair sums
// (PCDD_NO_X86_SIMD, core/CMakeLists.txt), i.e. the code a non-x86 CPU runs. Only the scalar
// path is available, it is the automatic choice, and every kernel's sums equal the O(N²) sum.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "pcdd/errors.hpp"
#include "pcdd/kernel.hpp"
#include "pcdd/porosity_estimator.hpp"

namespace {

constexpr double kD = 54e-6;

TEST(PortablePairSums, OnlyTheScalarPathExistsAndEqualsBruteForceForEveryKernel) {
  using pcdd::KernelPorosityEstimator;
  using pcdd::PorositySimd;
  EXPECT_TRUE(KernelPorosityEstimator::instruction_set_available(PorositySimd::scalar));
  EXPECT_FALSE(KernelPorosityEstimator::instruction_set_available(PorositySimd::avx2));
  EXPECT_FALSE(KernelPorosityEstimator::instruction_set_available(PorositySimd::avx512));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int dim : {2, 3}) {
    std::vector<double> xyz, d;
    for (int i = 0; i < 2000; ++i) {
      xyz.insert(xyz.end(), {30 * kD * u(rng), 25 * kD * u(rng), (dim == 3 ? 20 * kD : kD) * u(rng)});
      d.push_back(kD * (0.5 + u(rng)));
    }
    for (std::size_t k = 0; k < pcdd::Kernels::size; ++k) {
      pcdd::PorosityOptions o;
      o.kernel = pcdd::kernel_name(k);
      o.dim = dim;
      o.h = 2.5 * kD;
      o.slab_thickness = kD;
      o.planes.push_back({::pcdd::Vec3(0, 0, 0), ::pcdd::Vec3(1, 0, 0)});
      KernelPorosityEstimator est(o);
      EXPECT_EQ(est.instruction_set(), PorositySimd::scalar);
      EXPECT_THROW(est.set_instruction_set(PorositySimd::avx2), pcdd::InvalidArgument);
      std::vector<double> fast, brute;
      est.solid_sums(xyz.data(), d.data(), 1500, 2000, fast);
      est.solid_sums_brute_force(xyz.data(), d.data(), 1500, 2000, brute);
      ASSERT_EQ(fast.size(), brute.size());
      for (std::size_t i = 0; i < fast.size(); ++i)
        ASSERT_NEAR(fast[i], brute[i], 1e-12 * brute[i]) << o.kernel << " dim " << dim << " i " << i;
    }
  }
}

}  // namespace
