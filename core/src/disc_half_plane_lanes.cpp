// pcdd::disc_half_plane_areas (pcdd/overlap.hpp) on Google Highway: foreach_target.h compiles
// this file once per target, HWY_DYNAMIC_DISPATCH picks the best the CPU has (as
// pcdd_beta_lanes.cpp). Why: a riser particle that crosses one cell face needs one half-plane
// term, whose asin glibc computes one at a time; it was the largest single cost of pcddFoam's
// mapping of the particles to the cells (bench/coupled session 13: ≈ 30 % of it, with the
// per-call overhead of the general rectangle path around it).
#pragma GCC diagnostic ignored "-Wpsabi"

#include <cstddef>

#include "pcdd/constants.hpp"
#include "pcdd/overlap.hpp"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "disc_half_plane_lanes.cpp"  // this file, from core/src on the path
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "hwy/contrib/math/math-inl.h"

HWY_BEFORE_NAMESPACE();
namespace pcdd::detail {
namespace HWY_NAMESPACE {

namespace hn = hwy::HWY_NAMESPACE;

// One vector of lanes from a, r into area.
template <class D>
HWY_INLINE void HalfPlaneBlock(D d, const double* a, const double* r, double* area) {
  const auto zero = hn::Zero(d), one = hn::Set(d, 1.0), minus_one = hn::Set(d, -1.0);
  const auto av = hn::LoadU(d, a);
  const auto rv = hn::LoadU(d, r);
  const auto r2 = hn::Mul(rv, rv);
  // half_plane_area (overlap.cpp): 2 (chord_integral(a, r) + π r²/4), chord_integral =
  // (a √(r² − a²) + r² asin(a/r)) / 2, with a/r clamped to [−1, 1]; 0 and π r² outside.
  const auto h = hn::Sqrt(hn::Max(hn::NegMulAdd(av, av, r2), zero));
  const auto u = hn::Min(hn::Max(hn::Div(av, rv), minus_one), one);
  const auto chord = hn::Mul(hn::Set(d, 0.5), hn::MulAdd(r2, hn::Asin(d, u), hn::Mul(av, h)));
  auto out = hn::Mul(hn::Set(d, 2.0), hn::MulAdd(hn::Set(d, 0.25 * kPi), r2, chord));
  out = hn::IfThenElse(hn::Le(av, hn::Neg(rv)), zero, out);
  // π r² as half_plane_area's kPi * r * r: the same number off the disc.
  out = hn::IfThenElse(hn::Ge(av, rv), hn::Mul(hn::Mul(hn::Set(d, kPi), rv), rv), out);
  hn::StoreU(out, d, area);
}

void DiscHalfPlaneLanes(std::size_t n, const double* a, const double* r, double* area) {
  const hn::ScalableTag<double> d;
  const std::size_t lanes = hn::Lanes(d);
  std::size_t i = 0;
  for (; i + lanes <= n; i += lanes) HalfPlaneBlock(d, a + i, r + i, area + i);
  if (i == n) return;
  // The last, partial block through a full one (padded with a = 0, r = 1): every entry gets
  // the same arithmetic.
  constexpr std::size_t kMax = HWY_MAX_BYTES / sizeof(double);
  HWY_ALIGN double ta[kMax], tr[kMax], tout[kMax];
  for (std::size_t k = 0; k < lanes; ++k) {
    ta[k] = i + k < n ? a[i + k] : 0.0;
    tr[k] = i + k < n ? r[i + k] : 1.0;
  }
  HalfPlaneBlock(d, ta, tr, tout);
  for (std::size_t k = 0; i + k < n; ++k) area[i + k] = tout[k];
}

}  // namespace HWY_NAMESPACE
}  // namespace pcdd::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace pcdd {
namespace detail {
HWY_EXPORT(DiscHalfPlaneLanes);
}  // namespace detail

void disc_half_plane_areas(std::size_t n, const double* a, const double* r, double* area) {
  HWY_DYNAMIC_DISPATCH(detail::DiscHalfPlaneLanes)(n, a, r, area);
}

}  // namespace pcdd
#endif  // HWY_ONCE
