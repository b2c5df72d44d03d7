// The porosity pair sum (porosity_pair_sums.inc) on Google Highway: foreach_target.h compiles
// this file once per target of HWY_TARGETS (on x86: SSSE3, SSE4, AVX2, AVX-512 = "AVX3" and
// the scalar fallback; on Arm: NEON, SVE being left out in core/CMakeLists.txt; elsewhere what
// the compiler's flags allow),
// each pass inside Highway's own target-attribute region, so no global -march flag is needed.
// HWY_EXPORT's table and HWY_DYNAMIC_DISPATCH pick the best one the CPU has at run time; the
// others stay callable by target for tests and benchmarks (pair_sums). Every path gives the
// same sums up to rounding (summation order over lanes, fused multiply–add): tests check each
// against the brute-force sum to 1e-12, and paths with the same lane count and FMA give the
// same bits. The kernels' shape_lanes<V> are templates from outside the target regions,
// always inlined into them (kernel_traits.hpp): GCC's note that their vector return would
// change the ABI of a non-AVX function (-Wpsabi) concerns a call that is never made. Before
// every include: the note is reported at the template's place in its header.
#pragma GCC diagnostic ignored "-Wpsabi"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "porosity_pair_sums.hpp"
#include "pcdd/kernel_registry.hpp"

// The .inc's lambdas are always inlined into its function: left to GCC's size heuristics, the
// large function kept one (the kernel polynomial) as an out-of-line call in a first version.
#if defined(__GNUC__)
#define PCDD_INLINE_LAMBDA __attribute__((always_inline))
#else
#define PCDD_INLINE_LAMBDA
#endif

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "porosity_pair_sums.cpp"  // this file, from core/src on the path
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace pcdd::detail {
namespace HWY_NAMESPACE {
namespace {

namespace hn = hwy::HWY_NAMESPACE;

// For each mask of L 64-bit lanes (bit i = lane i), the permutation of their 32-bit halves
// that moves the set lanes to the front: output halves 2i, 2i + 1 read the source halves
// 2s, 2s + 1 of the i-th set lane s (unused outputs read lane 0). A 32-bit permute by a table
// entry needs no conversion of 64-bit indices (one load, then one permute per vector on AVX2).
template <std::size_t L>
struct CompressHalves {
  struct Table {
    std::uint32_t index[1u << L][2 * L];
  };
  static constexpr Table make() {
    Table t{};
    for (std::uint32_t k = 0; k < (1u << L); ++k) {
      std::uint32_t out = 0;
      for (std::uint32_t lane = 0; lane < L; ++lane)
        if (k & (1u << lane)) {
          t.index[k][out++] = 2 * lane;
          t.index[k][out++] = 2 * lane + 1;
        }
      while (out < 2 * L) t.index[k][out++] = 0;
    }
    return t;
  }
  alignas(64) static constexpr Table kTable = make();
};

// The vector operations the pair sum (porosity_pair_sums.inc) and the kernels' shape_lanes<V>
// (kernel_traits.hpp) are written in, on Highway's operations for the descriptor Tag (lane
// type and count). The lane type is chosen here, once: a single-precision kernel would be
// Lanes<hn::ScalableTag<float>> (twice the lanes) with the .inc's buffers in float.
template <class Tag>
struct Lanes {
  using D = Tag;
  using T = hn::TFromD<D>;
  using vec = hn::Vec<D>;
  using mask = hn::Mask<D>;
  // Fixed-width targets only: the packing's orders are tables per lane count (SVE's is known
  // at run time only; its targets are left out, core/CMakeLists.txt).
  static_assert(!HWY_HAVE_SCALABLE, "scalable vectors (SVE, RVV) are not supported");
  static constexpr std::size_t kMaxLanes = hn::MaxLanes(D());
  static std::size_t lane_count() { return hn::Lanes(D()); }
  static vec set1(double v) { return hn::Set(D(), static_cast<T>(v)); }
  static vec load(const T* p) { return hn::LoadU(D(), p); }
  static void store(T* p, vec v) { hn::StoreU(v, D(), p); }
  static vec add(vec a, vec b) { return hn::Add(a, b); }
  static vec sub(vec a, vec b) { return hn::Sub(a, b); }
  static vec mul(vec a, vec b) { return hn::Mul(a, b); }
  static vec fmadd(vec a, vec b, vec c) { return hn::MulAdd(a, b, c); }  // a·b + c
#if HWY_TARGET == HWY_SCALAR
  // Highway's scalar Max tests both operands for NaN first (two more branches in the kernel's
  // polynomial); the vector targets' Max is one instruction.
  static vec max(vec a, vec b) { return hn::IfThenElse(hn::Gt(a, b), a, b); }
#else
  static vec max(vec a, vec b) { return hn::Max(a, b); }
#endif
  static vec sqrt(vec a) { return hn::Sqrt(a); }
  static mask less(vec a, vec b) { return hn::Lt(a, b); }
  // Lanes of the step at j that hold points of the run [b, e). Always inlined (GCC kept it
  // out of line); the operations the kernels' shape_lanes call must not be: they are called
  // from header code compiled for the baseline, inlined into this target's code only later.
  HWY_INLINE static mask lanes(std::size_t j, std::size_t b, std::size_t e) {
    const std::size_t n = lane_count();
    const std::size_t lo = b > j ? std::min(b - j, n) : 0;
    const std::size_t hi = e > j ? std::min(e - j, n) : 0;
    return hn::AndNot(hn::FirstN(D(), lo), hn::FirstN(D(), hi));
  }
  static mask mask_and(mask a, mask b) { return hn::And(a, b); }
  // A test worth its branch for one lane only.
  static bool none(mask m) {
    if constexpr (kMaxLanes == 1) return hn::AllFalse(D(), m);
    return false;
  }
  static vec select(mask m, vec v) { return hn::IfThenElseZero(m, v); }
  // The sum over lanes by halves (lower + upper, recursively): a fixed order, the same on
  // every target of the same width and the one of the code before Highway (Highway's
  // SumOfLanes pairs neighbouring lanes on AVX2). HWY_SCALAR has one lane and no halves.
#if HWY_TARGET == HWY_SCALAR
  static T sum(vec v) { return hn::GetLane(hn::SumOfLanes(D(), v)); }
#else
  template <class DV>
  static T sum_of(DV, hn::Vec<DV> v) {
    if constexpr (hn::MaxLanes(DV()) == 1) {
      return hn::GetLane(v);
    } else {
      const hn::Half<DV> dh;
      return sum_of(dh, hn::Add(hn::LowerHalf(dh, v), hn::UpperHalf(dh, v)));
    }
  }
  static T sum(vec v) { return sum_of(D(), v); }
#endif
  // Packing: the lanes where m is set, in order, to the front (dst has room for a whole
  // vector). Not Highway's 64-bit Compress: in Highway 1.0.3 it permutes (AVX2, AVX-512) by a
  // table held in a local constexpr array, which GCC 12 copies onto the stack on every call
  // (bench/core/README.md, "Session 11: Highway").
  using DU = hn::RebindToUnsigned<D>;
  using D32 = hn::Repartition<std::uint32_t, D>;  // a double as its two 32-bit halves
  using DI = hn::Rebind<std::uint32_t, D>;        // one 32-bit index per double
#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL
  // AVX-512 compresses 32-bit lanes natively (Highway's Compress of u32): each double as
  // its two halves, under the mask with every bit doubled; the indices as 32-bit lanes.
  struct Packing {
    hn::Mask<D32> halves;
    hn::Mask<DI> index;
    unsigned count;
  };
  HWY_INLINE static Packing packing(mask m) {
    const DU du;
    const auto ones = hn::BitCast(du, hn::VecFromMask(D(), m));
    return {hn::MaskFromVec(hn::BitCast(D32(), ones)),
            hn::MaskFromVec(hn::TruncateTo(DI(), ones)),
            static_cast<unsigned>(hn::CountTrue(D(), m))};
  }
  static unsigned count(const Packing& p) { return p.count; }
  HWY_INLINE static void compress_store(T* dst, const Packing& p, vec v) {
    hn::StoreU(hn::BitCast(D(), hn::Compress(hn::BitCast(D32(), v), p.halves)), D(), dst);
  }
  HWY_INLINE static void compress_index(std::uint32_t* dst, const Packing& p, std::uint32_t j) {
    const DI di;
    hn::StoreU(hn::Compress(hn::Add(hn::Iota(di, 0), hn::Set(di, j)), p.index), di, dst);
  }
#elif HWY_TARGET == HWY_SCALAR
  // One lane (no halves to permute): written whether kept or not; the count decides.
  struct Packing {
    unsigned count;
  };
  static Packing packing(mask m) { return {static_cast<unsigned>(hn::CountTrue(D(), m))}; }
  static unsigned count(const Packing& p) { return p.count; }
  static void compress_store(T* dst, const Packing&, vec v) { hn::StoreU(v, D(), dst); }
  static void compress_index(std::uint32_t* dst, const Packing&, std::uint32_t j) { *dst = j; }
#else
  // Elsewhere the same permutation of the halves from a static table (CompressHalves), loaded
  // once per mask for the four coordinates, the weight and the index, and applied with
  // TableLookupLanes, Highway's portable permute.
  using Order = decltype(hn::IndicesFromVec(D32(), hn::Zero(D32())));
  struct Packing {
    Order order;
    unsigned count;
  };
  HWY_INLINE static Packing packing(mask m) {
    std::uint8_t bits[8] = {};
    hn::StoreMaskBits(D(), m, bits);
    const std::uint32_t* index = CompressHalves<kMaxLanes>::kTable.index[bits[0]];
    return {hn::IndicesFromVec(D32(), hn::LoadU(D32(), index)),
            static_cast<unsigned>(hn::CountTrue(D(), m))};
  }
  static unsigned count(const Packing& p) { return p.count; }
  HWY_INLINE static void compress_store(T* dst, const Packing& p, vec v) {
    const auto packed = hn::TableLookupLanes(hn::BitCast(D32(), v), p.order);
    hn::StoreU(hn::BitCast(D(), packed), D(), dst);
  }
  // Their indices j, j + 1, ..., stored as 32-bit values.
  HWY_INLINE static void compress_index(std::uint32_t* dst, const Packing& p, std::uint32_t j) {
    // j + Iota(0), not Iota(j): Highway 1.0.3 fills Iota(j) lane by lane through memory.
    const auto index = hn::Add(hn::Iota(DU(), 0), hn::Set(DU(), static_cast<hn::TFromD<DU>>(j)));
    const auto packed = hn::TableLookupLanes(hn::BitCast(D32(), index), p.order);
    hn::StoreU(hn::TruncateTo(DI(), hn::BitCast(DU(), packed)), DI(), dst);
  }
#endif
};

#include "porosity_pair_sums.inc"

}  // namespace

// The widest vectors of this target.
void PairSums(std::size_t kernel, int dim, const PairSumInput& in) {
  pair_sums_of<Lanes<hn::ScalableTag<double>>>(Kernels{}, kernel, dim, in);
}

// Which target this table entry is (the tables of HWY_EXPORT are indexed by Highway's own
// target order; this names each entry).
std::int64_t PairSumsTarget() { return HWY_TARGET; }

#if HWY_TARGET == HWY_STATIC_TARGET
// One lane of the baseline target (plain scalar code where that is HWY_SCALAR): the reference.
void PairSumsOneLane(std::size_t kernel, int dim, const PairSumInput& in) {
  pair_sums_of<Lanes<hn::CappedTag<double, 1>>>(Kernels{}, kernel, dim, in);
}
#endif

}  // namespace HWY_NAMESPACE
}  // namespace pcdd::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace pcdd::detail {

HWY_EXPORT(PairSums);
HWY_EXPORT(PairSumsTarget);

namespace {

using PairSumsFunction = void (*)(std::size_t, int, const PairSumInput&);

// The entry of the dispatch table compiled for `target`, or null. Entry 0 is Highway's
// first-call initialiser, not a target.
PairSumsFunction compiled_for(std::int64_t target) {
  constexpr std::size_t n = sizeof(HWY_DISPATCH_TABLE(PairSums)) / sizeof(PairSumsFunction);
  for (std::size_t i = 1; i < n; ++i) {
    if (HWY_DISPATCH_TABLE(PairSumsTarget)[i] == nullptr) continue;
    if (HWY_DISPATCH_TABLE(PairSumsTarget)[i]() == target) return HWY_DISPATCH_TABLE(PairSums)[i];
  }
  return nullptr;
}

}  // namespace

bool pair_sum_target_available(std::int64_t target) {
  if (target == kPairSumOneLane) return true;
  return (hwy::SupportedTargets() & target) != 0 && compiled_for(target) != nullptr;
}

// Highway's run-time choice, as HWY_DYNAMIC_DISPATCH makes it: the CPU is asked once (and
// again after hwy::SetSupportedTargetsForTest), not on every call.
std::int64_t best_pair_sum_target() { return HWY_DYNAMIC_DISPATCH(PairSumsTarget)(); }

void pair_sums(std::int64_t target, std::size_t kernel, int dim, const PairSumInput& in) {
  if (target == kPairSumOneLane) {
    HWY_STATIC_DISPATCH(PairSumsOneLane)(kernel, dim, in);
  } else if (target == best_pair_sum_target()) {
    HWY_DYNAMIC_DISPATCH(PairSums)(kernel, dim, in);
  } else {
    compiled_for(target)(kernel, dim, in);  // available: checked by the caller
  }
}

}  // namespace pcdd::detail
#endif  // HWY_ONCE
