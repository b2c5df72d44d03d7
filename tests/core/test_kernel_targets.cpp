// The kernel porosity on every Highway target compiled into pcdd_core and supported by this
// CPU (core/src/porosity_pair_sums.cpp), not only the widest one the automatic choice takes:
// Highway's test mock (hwy::SetSupportedTargetsForTest) makes each the best in turn, e.g. on
// an AVX-512 machine AVX3, AVX2, SSE4, SSSE3 and the scalar fallback (the list is the
// library's: the same HWY_DISABLED_TARGETS, tests/core/CMakeLists.txt). Each target's sums, for
// every kernel, in 2D and 3D, with contributing-only points (ghosts) and a wall, equal the
// O(N²) sum (the independent reference) and the one-lane reference path to 1e-12.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "hwy/targets.h"
#include "pcdd/errors.hpp"
#include "pcdd/kernel.hpp"
#include "pcdd/porosity_estimator.hpp"

namespace {

constexpr double kD = 54e-6;

// The estimator's name for a Highway target it may run as its automatic choice.
pcdd::PorositySimd expected_name(std::int64_t target) {
  if (target == HWY_AVX3) return pcdd::PorositySimd::avx512;
  if (target == HWY_AVX2) return pcdd::PorositySimd::avx2;
  if (target == HWY_SCALAR) return pcdd::PorositySimd::scalar;
  return pcdd::PorositySimd::automatic;  // SSE4, NEON, SVE, EMU128, ...: Highway's choice
}

struct MockTargets {  // undoes the mock however a test ends
  ~MockTargets() { hwy::SetSupportedTargetsForTest(0); }
};

TEST(PairSumTargets, EveryCompiledTargetEqualsBruteForceAndTheOneLanePath) {
  using pcdd::KernelPorosityEstimator;
  using pcdd::PorositySimd;
  const std::vector<std::int64_t> targets = hwy::SupportedAndGeneratedTargets();
  ASSERT_FALSE(targets.empty());
  // The named paths exist exactly where Highway compiled and the CPU supports them.
  const std::int64_t usable = hwy::SupportedTargets() & HWY_TARGETS;
  EXPECT_TRUE(KernelPorosityEstimator::instruction_set_available(PorositySimd::scalar));
  EXPECT_EQ(KernelPorosityEstimator::instruction_set_available(PorositySimd::avx2),
            (usable & HWY_AVX2) != 0);
  EXPECT_EQ(KernelPorosityEstimator::instruction_set_available(PorositySimd::avx512),
            (usable & HWY_AVX3) != 0);

  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const MockTargets restore;
  for (int dim : {2, 3}) {
    std::vector<double> xyz, d;
    for (int i = 0; i < 2000; ++i) {
      xyz.insert(xyz.end(),
                 {30 * kD * u(rng), 25 * kD * u(rng), (dim == 3 ? 20 * kD : kD) * u(rng)});
      d.push_back(kD * (0.5 + u(rng)));
    }
    for (std::size_t k = 0; k < pcdd::Kernels::size; ++k) {
      pcdd::PorosityOptions o;
      o.kernel = pcdd::kernel_name(k);
      o.dim = dim;
      o.h = 2.5 * kD;
      o.slab_thickness = kD;
      o.planes.push_back({::pcdd::Vec3(0, 0, 0), ::pcdd::Vec3(1, 0, 0)});
      std::vector<double> one_lane, brute;
      {
        KernelPorosityEstimator est(o);
        est.set_instruction_set(PorositySimd::scalar);
        est.solid_sums(xyz.data(), d.data(), 1500, 2000, one_lane);
        est.solid_sums_brute_force(xyz.data(), d.data(), 1500, 2000, brute);
      }
      ASSERT_EQ(one_lane.size(), brute.size());
      for (std::size_t i = 0; i < brute.size(); ++i)
        ASSERT_NEAR(one_lane[i], brute[i], 1e-12 * brute[i]) << o.kernel << " dim " << dim;
      for (std::int64_t target : targets) {
        SCOPED_TRACE(std::string(hwy::TargetName(target)) + ", " + o.kernel + ", dim " +
                     std::to_string(dim));
        hwy::SetSupportedTargetsForTest(target);  // the best (and only) one the CPU "has"
        KernelPorosityEstimator est(o);
        EXPECT_EQ(est.instruction_set(), expected_name(target));
        std::vector<double> sums;
        est.solid_sums(xyz.data(), d.data(), 1500, 2000, sums);
        hwy::SetSupportedTargetsForTest(0);
        ASSERT_EQ(sums.size(), brute.size());
        for (std::size_t i = 0; i < sums.size(); ++i) {
          ASSERT_NEAR(sums[i], brute[i], 1e-12 * brute[i]) << "i " << i;
          ASSERT_NEAR(sums[i], one_lane[i], 1e-12 * one_lane[i]) << "i " << i;
        }
      }
    }
  }
  std::printf("targets run:");
  for (std::int64_t target : targets) std::printf(" %s", hwy::TargetName(target));
  std::printf("\n");
}

}  // namespace
