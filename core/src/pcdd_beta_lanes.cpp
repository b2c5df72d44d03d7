// PCDD's β for many particles (pcdd_beta_lanes.hpp) on Google Highway: foreach_target.h
// compiles this file once per target, HWY_DYNAMIC_DISPATCH picks the best the CPU has (as
// porosity_pair_sums.cpp). Per particle the law costs two powers, which glibc's pow computes
// one at a time (≈ 40 ns per particle: on the gas side's critical path of the concurrent
// coupling scheme, bench/coupled session 12); here x^y = exp(y ln x) with Highway's Exp and
// Log (each within 1 ulp), on all lanes at once. The inputs are checked first, lane-wise, by
// the comparisons of pcdd::validate; the first bad particle is reported, not computed.
#pragma GCC diagnostic ignored "-Wpsabi"

#include <cstddef>

#include <cmath>

#include "pcdd_beta_lanes.hpp"
#include "pcdd/constants.hpp"
#include "pcdd/errors.hpp"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "pcdd_beta_lanes.cpp"  // this file, from core/src on the path
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "hwy/contrib/math/math-inl.h"

HWY_BEFORE_NAMESPACE();
namespace pcdd::detail {
namespace HWY_NAMESPACE {

namespace hn = hwy::HWY_NAMESPACE;

std::size_t PcddBetaLanes(const DragInputs& in, double* out, std::size_t* done) {
  const hn::ScalableTag<double> d;
  const std::size_t lanes = hn::Lanes(d);
  const auto zero = hn::Zero(d), one = hn::Set(d, 1.0);
  const auto inf = hn::Set(d, HUGE_VAL);
  const auto three_pi = hn::Set(d, 3.0 * kPi);
  const auto minus_1_7 = hn::Set(d, -1.7), exponent = hn::Set(d, 0.687);
  const auto c015 = hn::Set(d, 0.15);
  // One block of lanes from i (all lanes valid: the tail is done by the scalar law).
  for (std::size_t i = 0; i + lanes <= in.n; i += lanes) {
    const auto eps = hn::LoadU(d, in.porosity + i);
    const auto slip = hn::LoadU(d, in.slip + i);
    const auto dia = hn::LoadU(d, in.diameter + i);
    const auto rho = hn::LoadU(d, in.gas_density + i);
    const auto mu = hn::LoadU(d, in.gas_viscosity + i);
    // pcdd::validate's comparisons (each false for NaN; ±inf fails a bound).
    const auto ok = hn::And(
        hn::And(hn::And(hn::Gt(eps, zero), hn::Le(eps, one)),
                hn::And(hn::Ge(slip, zero), hn::Lt(slip, inf))),
        hn::And(hn::And(hn::And(hn::Gt(dia, zero), hn::Lt(dia, inf)),
                        hn::And(hn::Gt(rho, zero), hn::Lt(rho, inf))),
                hn::And(hn::Gt(mu, zero), hn::Lt(mu, inf))));
    if (!hn::AllTrue(d, ok)) {
      for (std::size_t k = 0; k < lanes; ++k) {
        const DragInput one_in = in.at(i + k);
        try {
          validate(one_in);
        } catch (const InvalidArgument&) {
          return i + k;
        }
      }
    }
    const auto re = hn::Div(hn::Mul(hn::Mul(rho, slip), dia), mu);
    const auto log_eps = hn::Log(d, eps);
    const auto eps_term = hn::Exp(d, hn::Mul(minus_1_7, log_eps));
    // (Re/ε)^0.687, 0 at zero slip (Log(0) is not used: that lane's result is replaced).
    const auto ratio = hn::Div(re, eps);
    const auto moving = hn::Gt(ratio, zero);
    const auto safe = hn::IfThenElse(moving, ratio, one);
    const auto re_term =
        hn::IfThenElseZero(moving, hn::Exp(d, hn::Mul(exponent, hn::Log(d, safe))));
    const auto stokes = hn::Mul(hn::Mul(three_pi, mu), dia);
    hn::StoreU(hn::Mul(hn::Mul(stokes, eps_term), hn::MulAdd(c015, re_term, one)), d, out + i);
  }
  *done = in.n - in.n % lanes;  // the rest is the caller's
  return in.n;
}

}  // namespace HWY_NAMESPACE
}  // namespace pcdd::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace pcdd::detail {

HWY_EXPORT(PcddBetaLanes);

std::size_t pcdd_beta_lanes(const DragInputs& in, double* beta, std::size_t* done) {
  return HWY_DYNAMIC_DISPATCH(PcddBetaLanes)(in, beta, done);
}

}  // namespace pcdd::detail
#endif  // HWY_ONCE
