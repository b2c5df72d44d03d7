// The porosity pair sum compiled three times per kernel (kernel_registry.hpp): portable
// scalar code, AVX2 + FMA (4 lanes) and AVX-512 (8 lanes), each in its own `#pragma GCC
// target` region so that no global -march flag is needed; best_pair_sum_isa() picks one from
// what the CPU reports at run time. The three give the same sums up to rounding (summation
// order, fused multiply–add): tests check each available one against the brute-force sum to
// 1e-12. The x86 parts are compiled only for x86 with GCC's target pragmas and
// unless PCDD_NO_X86_SIMD is defined (CMake option PCDD_X86_SIMD=OFF, and the library
// pcdd_core_portable that tests the fallback on x86); elsewhere the scalar code is the only path.
// The kernels' shape_lanes<V> are templates from outside the target regions, always inlined
// into them (kernel_traits.hpp): GCC's note that their vector return would change the ABI of a
// non-AVX function (-Wpsabi) concerns a call that is never made. Before every include: the
// note is reported at the template's place in its header.
#pragma GCC diagnostic ignored "-Wpsabi"

#include "porosity_pair_sums.hpp"

#if (defined(__x86_64__) || defined(__i386__)) && defined(__GNUC__) && !defined(PCDD_NO_X86_SIMD)
#define PCDD_PAIR_SUMS_X86 1
#include <immintrin.h>
#else
#define PCDD_PAIR_SUMS_X86 0
#endif

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>
#include <cstddef>
#include <cstdint>

#include "pcdd/kernel_registry.hpp"


namespace pcdd::detail {
namespace {

// One lane: the reference implementation, and the path for CPUs without AVX2.
struct Scalar {
  using vec = double;
  using mask = bool;
  static constexpr std::size_t L = 1;
  static vec set1(double v) { return v; }
  static vec load(const double* p) { return *p; }
  static void store(double* p, vec v) { *p = v; }
  static vec add(vec a, vec b) { return a + b; }
  static vec sub(vec a, vec b) { return a - b; }
  static vec mul(vec a, vec b) { return a * b; }
  static vec fmadd(vec a, vec b, vec c) { return a * b + c; }
  static vec max(vec a, vec b) { return a > b ? a : b; }
  static vec sqrt(vec a) { return std::sqrt(a); }
  static mask less(vec a, vec b) { return a < b; }
  static mask lanes(std::size_t j, std::size_t b, std::size_t e) { return j >= b && j < e; }
  static mask mask_and(mask a, mask b) { return a && b; }
  static bool none(mask m) { return !m; }
  static vec select(mask m, vec v) { return m ? v : 0.0; }
  static double sum(vec v) { return v; }
  // Packing: the lanes where m is set, in order, to dst (which has room for L values).
  static unsigned count(mask m) { return m ? 1u : 0u; }
  static void compress_store(double* dst, mask, vec v) { *dst = v; }
  static void compress_index(std::uint32_t* dst, mask, std::uint32_t j) { *dst = j; }
};
using V = Scalar;
#include "porosity_pair_sums.inc"

void run_scalar(std::size_t kernel, int dim, const PairSumInput& in) {
  pair_sums_of(Kernels{}, kernel, dim, in);
}

}  // namespace

#if PCDD_PAIR_SUMS_X86
namespace avx2 {
#pragma GCC push_options
#pragma GCC target("avx2,fma")
namespace {
// For each 4-bit lane mask, the 32-bit permutation that moves the selected doubles to the front.
struct CompressTable {
  alignas(32) std::int32_t perm[16][8];
  constexpr CompressTable() : perm{} {
    for (int k = 0; k < 16; ++k) {
      int out = 0;
      for (int l = 0; l < 4; ++l)
        if (k & (1 << l)) {
          perm[k][out++] = 2 * l;
          perm[k][out++] = 2 * l + 1;
        }
      while (out < 8) perm[k][out++] = 0;
    }
  }
};
constexpr CompressTable kCompress{};
struct V256 {
  using vec = __m256d;
  using mask = __m256d;  // all-ones lanes where true
  static constexpr std::size_t L = 4;
  static vec set1(double v) { return _mm256_set1_pd(v); }
  static vec load(const double* p) { return _mm256_loadu_pd(p); }
  static void store(double* p, vec v) { _mm256_storeu_pd(p, v); }
  static vec add(vec a, vec b) { return _mm256_add_pd(a, b); }
  static vec sub(vec a, vec b) { return _mm256_sub_pd(a, b); }
  static vec mul(vec a, vec b) { return _mm256_mul_pd(a, b); }
  static vec fmadd(vec a, vec b, vec c) { return _mm256_fmadd_pd(a, b, c); }
  static vec max(vec a, vec b) { return _mm256_max_pd(a, b); }
  static vec sqrt(vec a) { return _mm256_sqrt_pd(a); }
  static mask less(vec a, vec b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
  // Lanes of the step at j (an aligned start) that hold points of the run [b, e).
  static mask lanes(std::size_t j, std::size_t b, std::size_t e) {
    if (j >= b && j + L <= e) return _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
    const __m256d lane = _mm256_add_pd(_mm256_set_pd(3.0, 2.0, 1.0, 0.0),
                                       _mm256_set1_pd(static_cast<double>(j)));
    return _mm256_and_pd(
        _mm256_cmp_pd(lane, _mm256_set1_pd(static_cast<double>(b)), _CMP_GE_OQ),
        _mm256_cmp_pd(lane, _mm256_set1_pd(static_cast<double>(e)), _CMP_LT_OQ));
  }
  static mask mask_and(mask a, mask b) { return _mm256_and_pd(a, b); }
  static constexpr bool none(mask) { return false; }  // not worth a branch for 4 lanes
  static vec select(mask m, vec v) { return _mm256_and_pd(m, v); }
  static double sum(vec v) {
    const __m128d s = _mm_add_pd(_mm256_castpd256_pd128(v), _mm256_extractf128_pd(v, 1));
    return _mm_cvtsd_f64(_mm_add_sd(s, _mm_unpackhi_pd(s, s)));
  }
  static unsigned count(mask m) {
    return static_cast<unsigned>(__builtin_popcount(_mm256_movemask_pd(m)));
  }
  static void compress_store(double* dst, mask m, vec v) {
    const __m256i perm = _mm256_load_si256(
        reinterpret_cast<const __m256i*>(kCompress.perm[_mm256_movemask_pd(m)]));
    _mm256_storeu_pd(dst, _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(v), perm)));
  }
  static void compress_index(std::uint32_t* dst, mask m, std::uint32_t j) {
    const unsigned bits = static_cast<unsigned>(_mm256_movemask_pd(m));
    unsigned out = 0;
    for (unsigned l = 0; l < 4; ++l) {
      dst[out] = j + l;
      out += (bits >> l) & 1u;
    }
  }
};
using V = V256;
#include "porosity_pair_sums.inc"
}  // namespace
void run(std::size_t kernel, int dim, const PairSumInput& in) {
  pair_sums_of(Kernels{}, kernel, dim, in);
}
#pragma GCC pop_options
}  // namespace avx2

namespace avx512 {
#pragma GCC push_options
#pragma GCC target("avx512f")
namespace {
struct V512 {
  using vec = __m512d;
  using mask = __mmask8;
  static constexpr std::size_t L = 8;
  static vec set1(double v) { return _mm512_set1_pd(v); }
  static vec load(const double* p) { return _mm512_loadu_pd(p); }
  static void store(double* p, vec v) { _mm512_storeu_pd(p, v); }
  static vec add(vec a, vec b) { return _mm512_add_pd(a, b); }
  static vec sub(vec a, vec b) { return _mm512_sub_pd(a, b); }
  static vec mul(vec a, vec b) { return _mm512_mul_pd(a, b); }
  static vec fmadd(vec a, vec b, vec c) { return _mm512_fmadd_pd(a, b, c); }
  // The all-lanes masked forms: GCC 12's unmasked ones start from _mm512_undefined_pd(), which
  // -Wmaybe-uninitialized reports once inlined. Same instructions.
  static vec max(vec a, vec b) { return _mm512_maskz_max_pd(0xFF, a, b); }
  static vec sqrt(vec a) { return _mm512_maskz_sqrt_pd(0xFF, a); }
  static mask less(vec a, vec b) { return _mm512_cmp_pd_mask(a, b, _CMP_LT_OQ); }
  static mask lanes(std::size_t j, std::size_t b, std::size_t e) {
    const unsigned lo = b > j ? static_cast<unsigned>(b - j) : 0u;  // < L
    const unsigned hi = e - j >= L ? 0xFFu : (1u << (e - j)) - 1u;
    return static_cast<mask>(hi & ~((1u << lo) - 1u));
  }
  static mask mask_and(mask a, mask b) { return static_cast<mask>(a & b); }
  static constexpr bool none(mask) { return false; }  // not worth a branch for 8 lanes
  static vec select(mask m, vec v) { return _mm512_maskz_mov_pd(m, v); }
  static double sum(vec v) {
    const __m256d h = _mm256_add_pd(_mm512_maskz_extractf64x4_pd(0xFF, v, 0),
                                      _mm512_maskz_extractf64x4_pd(0xFF, v, 1));
    const __m128d s = _mm_add_pd(_mm256_castpd256_pd128(h), _mm256_extractf128_pd(h, 1));
    return _mm_cvtsd_f64(_mm_add_sd(s, _mm_unpackhi_pd(s, s)));
  }
  static unsigned count(mask m) { return static_cast<unsigned>(__builtin_popcount(m)); }
  // The register form of vcompresspd and one store: the memory form is slow on AMD cores.
  static void compress_store(double* dst, mask m, vec v) {
    _mm512_storeu_pd(dst, _mm512_maskz_compress_pd(m, v));
  }
  static void compress_index(std::uint32_t* dst, mask m, std::uint32_t j) {
    alignas(64) static constexpr std::int32_t kIota[16] = {0, 1, 2,  3,  4,  5,  6,  7,
                                                           8, 9, 10, 11, 12, 13, 14, 15};
    const __m512i lane = _mm512_add_epi32(_mm512_set1_epi32(static_cast<int>(j)),
                                          _mm512_load_si512(kIota));
    const __m512i packed = _mm512_maskz_compress_epi32(m, lane);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst),
                        _mm512_maskz_extracti64x4_epi64(0xFF, packed, 0));
  }
};
using V = V512;
#include "porosity_pair_sums.inc"
}  // namespace
void run(std::size_t kernel, int dim, const PairSumInput& in) {
  pair_sums_of(Kernels{}, kernel, dim, in);
}
#pragma GCC pop_options
}  // namespace avx512
#endif  // PCDD_PAIR_SUMS_X86

bool pair_sum_isa_available(PairSumIsa isa) {
  switch (isa) {
    case PairSumIsa::scalar:
      return true;
#if PCDD_PAIR_SUMS_X86
    case PairSumIsa::avx2:
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case PairSumIsa::avx512:
      return __builtin_cpu_supports("avx512f");
#else
    case PairSumIsa::avx2:
    case PairSumIsa::avx512:
      return false;  // not compiled for this CPU
#endif
  }
  return false;
}

PairSumIsa best_pair_sum_isa() {
  if (pair_sum_isa_available(PairSumIsa::avx512)) return PairSumIsa::avx512;
  if (pair_sum_isa_available(PairSumIsa::avx2)) return PairSumIsa::avx2;
  return PairSumIsa::scalar;
}

void pair_sums(PairSumIsa isa, std::size_t kernel, int dim, const PairSumInput& in) {
  switch (isa) {
#if PCDD_PAIR_SUMS_X86
    case PairSumIsa::avx512:
      avx512::run(kernel, dim, in);
      return;
    case PairSumIsa::avx2:
      avx2::run(kernel, dim, in);
      return;
#else
    case PairSumIsa::avx512:
    case PairSumIsa::avx2:  // never available here (pair_sum_isa_available)
#endif
    case PairSumIsa::scalar:
      break;
  }
  run_scalar(kernel, dim, in);
}

}  // namespace pcdd::detail
