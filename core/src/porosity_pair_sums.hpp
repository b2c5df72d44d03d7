#pragma once
// Internal to pcdd::core: the inner kernel sum of the porosity estimator (doc/design.md §1.1),
// written once with Google Highway's portable vector operations and compiled for every
// instruction set Highway targets on this CPU family (porosity_pair_sums.cpp): x86 SSSE3 /
// SSE4 / AVX2 / AVX-512, Arm NEON, or its scalar fallback elsewhere; one of them is picked at
// run time, so the library needs no -march flag.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hwy/targets.h"  // the target bits (HWY_AVX2, HWY_AVX3, ...)

#include "pcdd/cell_list.hpp"
#include "pcdd/porosity_estimator.hpp"  // detail::ForwardRow

namespace pcdd::detail {

// The evaluated (active) points and the contributing-only (passive) ones (MPI ghosts, wall
// images), each set in cell order on the grid of `cells` as separate arrays (x, y, z in units
// of the kernel's length unit s, in which its support is the traits' `support`; weight V_j/t),
// each padded with at least kPairSumPadding entries after the last point so that
// whole vectors can be read past the end of a run; start / passive_start are the sets' cell
// starts (cell_count() + 1 entries). acc (active, padded the same) receives the unnormalised
// sums Σ_j w(r/s) V_j/t. near_passive[c] is non-zero where a cell of c's row within the
// support's reach along x holds a passive point.
struct PairSumInput {
  const CellList* cells = nullptr;
  const std::uint32_t* start = nullptr;
  const double* x = nullptr;
  const double* y = nullptr;
  const double* z = nullptr;  // 3D only
  const double* weight = nullptr;
  double* acc = nullptr;
  const std::uint32_t* passive_start = nullptr;
  const double* passive_x = nullptr;
  const double* passive_y = nullptr;
  const double* passive_z = nullptr;  // 3D only
  const double* passive_weight = nullptr;
  const std::uint8_t* near_passive = nullptr;
  double own_half_width = 0.0;  // the support plus the rounding margin
  const ForwardRow* rows = nullptr;  // forward rows of the pair-once search
  std::size_t row_count = 0;
  const ForwardRow* full_rows = nullptr;  // every row of the support, for passive points
  std::size_t full_row_count = 0;
  double far = 0.0;  // a coordinate outside every support, for padding
  std::vector<double>* scratch = nullptr;  // candidate buffers, kept between calls
  std::vector<std::uint32_t>* scratch_index = nullptr;
};

// Whole vectors are read past a run's end: room for the widest vector of any Highway target
// (SVE, RVV: up to 2048 bits = 32 doubles; not compiled today, 8 doubles on AVX-512).
constexpr std::size_t kPairSumPadding = 32;

// The code paths, as Highway target bits (hwy/targets.h), plus kPairSumOneLane: the same
// algorithm on one lane of the baseline target, the reference the others are tested against.
constexpr std::int64_t kPairSumOneLane = 0;
// Compiled and supported by this CPU (a Highway target bit, or kPairSumOneLane).
bool pair_sum_target_available(std::int64_t target);
// The widest supported and compiled target: Highway's own run-time choice (HWY_DYNAMIC_DISPATCH).
std::int64_t best_pair_sum_target();
// `kernel`: index in Kernels (kernel_registry.hpp). `target` must be available.
void pair_sums(std::int64_t target, std::size_t kernel, int dim, const PairSumInput& in);

}  // namespace pcdd::detail
