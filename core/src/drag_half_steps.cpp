// The analytic half steps of pcdd/drag_half_steps.hpp. The passes are plain loops over the
// particles with restrict-qualified pointers: the compiler vectorises them for the baseline
// instruction set (they are bound by memory traffic, so wider vectors would not help much).
#include "pcdd/drag_half_steps.hpp"

#include "pcdd/analytic_drag_step.hpp"

namespace pcdd {

void DragHalfSteps::resize(std::size_t n) {
  const std::size_t old = gain_mass_.size();
  c_.resize(3 * n);
  a_.resize(n);
  gain_.resize(n);
  impulse_part_.resize(3 * n);
  next_force_.resize(3 * n);
  gain_mass_.resize(n);
  beta_.resize(n);
  u_.resize(3 * n);
  f_gas_.resize(3 * n);
  for (std::size_t i = old; i < n; ++i) clear(i);
}

void DragHalfSteps::compute_gain(std::size_t i, double m) {
  const double beta = beta_[i];
  const double gain = analytic_drag_factor(beta, m, h_) * h_ / m;
  gain_[i] = gain;
  a_[i] = gain * beta;
  for (int k = 0; k < 3; ++k) c_[3 * i + k] = gain * (beta * u_[3 * i + k] + f_gas_[3 * i + k]);
  gain_mass_[i] = m;
}

void DragHalfSteps::set_gas(std::size_t i, double beta, const double* u, const double* f_gas,
                            double m) {
  beta_[i] = beta;
  for (int k = 0; k < 3; ++k) {
    u_[3 * i + k] = u[k];
    f_gas_[3 * i + k] = f_gas[k];
    impulse_part_[3 * i + k] = 0.0;
  }
  compute_gain(i, m);
}

void DragHalfSteps::set_gas(std::size_t first, std::size_t count, const double* beta,
                            const double* u, const double* f_gas, const double* mass) {
  const double h = h_;
  {
    double* __restrict b = beta_.data() + first;
    double* __restrict gm = gain_mass_.data() + first;
    double* __restrict g = gain_.data() + first;
    double* __restrict a = a_.data() + first;
    const double* __restrict m = mass + first;
    const double* __restrict bin = beta;
    for (std::size_t j = 0; j < count; ++j) {
      // analytic_drag_factor's series branch for every particle (x below its limit for all
      // but the stiffest); the others are redone below with the factor itself.
      const double x = bin[j] * h / m[j];
      const double phi = analytic_drag_factor_series(x);
      b[j] = bin[j];
      gm[j] = m[j];
      g[j] = phi * h / m[j];
      a[j] = g[j] * bin[j];
    }
  }
  for (std::size_t j = 0; j < count; ++j)
    if (!(beta[j] * h / mass[first + j] < kDragFactorSeriesLimit)) {
      gain_[first + j] = analytic_drag_factor(beta[j], mass[first + j], h) * h / mass[first + j];
      a_[first + j] = gain_[first + j] * beta[j];
    }
  {
    double* __restrict uu = u_.data() + 3 * first;
    double* __restrict fg = f_gas_.data() + 3 * first;
    double* __restrict c = c_.data() + 3 * first;
    double* __restrict part = impulse_part_.data() + 3 * first;
    const double* __restrict g = gain_.data() + first;
    const double* __restrict b = beta_.data() + first;
    const double* __restrict uin = u;
    const double* __restrict fin = f_gas;
    for (std::size_t j = 0; j < count; ++j)
      for (std::size_t k = 3 * j; k < 3 * j + 3; ++k) {
        uu[k] = uin[k];
        fg[k] = fin[k];
        c[k] = g[j] * (b[j] * uin[k] + fin[k]);
        part[k] = 0.0;
      }
  }
}

void DragHalfSteps::clear(std::size_t i) {
  beta_[i] = 0.0;
  gain_mass_[i] = 0.0;  // gain computed at the next pass, for the mass the particle has then
  gain_[i] = a_[i] = 0.0;
  for (int k = 0; k < 3; ++k) {
    u_[3 * i + k] = f_gas_[3 * i + k] = c_[3 * i + k] = 0.0;
    impulse_part_[3 * i + k] = next_force_[3 * i + k] = 0.0;
  }
}

void DragHalfSteps::refresh_gains(std::size_t first, std::size_t last, const double* mass) {
  // One branch-free pass (vectorised) that finds whether any mass changed; the per-particle
  // pass only when one did.
  const double* __restrict recorded = gain_mass_.data();
  int changed = 0;
  for (std::size_t i = first; i < last; ++i) changed |= recorded[i] != mass[i];
  if (!changed) return;
  for (std::size_t i = first; i < last; ++i)
    if (gain_mass_[i] != mass[i]) compute_gain(i, mass[i]);
}

namespace {

// The per-step pass of both_halves, with every array restrict-qualified as a parameter (GCC
// then vectorises it without run-time overlap checks per particle).
void both_halves_pass(std::size_t first, std::size_t last, double h,
                      const double* __restrict c, const double* __restrict a,
                      const double* __restrict g, const double* __restrict m,
                      double* __restrict part, double* __restrict next, double* __restrict v,
                      double* __restrict f) {
  const double inv_h = 1.0 / h, two_h = 2.0 * h;
  for (std::size_t i = first; i < last; ++i) {
    const double ai = a[i], gi = g[i], mi = m[i], m_over_h = mi * inv_h;
    for (std::size_t j = 3 * i; j < 3 * i + 3; ++j) {
      const double f_raw = f[j], v_a = v[j];
      const double dv_left = c[j] - ai * v_a + gi * f_raw;
      const double v_j = v_a + dv_left;
      const double dv_right = c[j] - ai * v_j + gi * f_raw;
      part[j] += mi * (dv_left + dv_right) - two_h * f_raw;
      v[j] = v_j;
      f[j] = 0.0;
      next[j] = m_over_h * dv_right;
    }
  }
}

}  // namespace

void DragHalfSteps::both_halves(std::size_t first, std::size_t last, const double* mass,
                                double* v, double* f) {
  refresh_gains(first, last, mass);
  both_halves_pass(first, last, h_, c_.data(), a_.data(), gain_.data(), mass,
                   impulse_part_.data(), next_force_.data(), v, f);
}

namespace {

// The passes of the step that closes a coupling step and of a run's setup (restrict-qualified
// as both_halves_pass).
void left_half_pass(std::size_t first, std::size_t last, double h, const double* __restrict c,
                    const double* __restrict a, const double* __restrict g,
                    const double* __restrict m, double* __restrict part,
                    double* __restrict next, double* __restrict v, double* __restrict f) {
  for (std::size_t i = first; i < last; ++i) {
    const double ai = a[i], gi = g[i], mi = m[i];
    for (std::size_t j = 3 * i; j < 3 * i + 3; ++j) {
      const double f_raw = f[j];
      const double dv = c[j] - ai * v[j] + gi * f_raw;
      part[j] += mi * dv - h * f_raw;
      v[j] += dv;
      f[j] = 0.0;
      next[j] = f_raw;
    }
  }
}

// From v and F_raw (`f_raw`), the right half's force m Δv / h into `f_right` (which may be
// f_raw itself: each value is read before it is written).
void right_half_pass(std::size_t first, std::size_t last, double h, const double* c,
                     const double* __restrict a, const double* __restrict g,
                     const double* __restrict m, double* __restrict part,
                     const double* __restrict v, const double* f_raw_in, double* f_right) {
  const double inv_h = 1.0 / h;
  for (std::size_t i = first; i < last; ++i) {
    const double ai = a[i], gi = g[i], mi = m[i], m_over_h = mi * inv_h;
    for (std::size_t j = 3 * i; j < 3 * i + 3; ++j) {
      const double f_raw = f_raw_in[j];
      const double dv = c[j] - ai * v[j] + gi * f_raw;
      part[j] += mi * dv - h * f_raw;
      f_right[j] = m_over_h * dv;
    }
  }
}

}  // namespace

void DragHalfSteps::left_half(std::size_t first, std::size_t last, const double* mass,
                              double* v, double* f) {
  refresh_gains(first, last, mass);
  left_half_pass(first, last, h_, c_.data(), a_.data(), gain_.data(), mass, impulse_part_.data(),
                 next_force_.data(), v, f);
}

void DragHalfSteps::right_half_after_left(std::size_t first, std::size_t last,
                                          const double* mass, const double* v) {
  refresh_gains(first, last, mass);
  right_half_pass(first, last, h_, c_.data(), a_.data(), gain_.data(), mass,
                  impulse_part_.data(), v, next_force_.data(), next_force_.data());
}

void DragHalfSteps::right_half(std::size_t first, std::size_t last, const double* mass,
                               const double* v, double* f) {
  refresh_gains(first, last, mass);
  right_half_pass(first, last, h_, c_.data(), a_.data(), gain_.data(), mass,
                  impulse_part_.data(), v, f, f);
}

void DragHalfSteps::copy(std::size_t from, std::size_t to) {
  double buf[kValuesPerParticle];
  pack(from, buf);
  unpack(to, buf);
}

void DragHalfSteps::pack(std::size_t i, double* buf) const {
  double* p = buf;
  for (int k = 0; k < 3; ++k) {
    *p++ = c_[3 * i + k];
    *p++ = impulse_part_[3 * i + k];
    *p++ = next_force_[3 * i + k];
    *p++ = u_[3 * i + k];
    *p++ = f_gas_[3 * i + k];
  }
  *p++ = a_[i];
  *p++ = gain_[i];
  *p++ = gain_mass_[i];
  *p++ = beta_[i];
}

void DragHalfSteps::unpack(std::size_t i, const double* buf) {
  const double* p = buf;
  for (int k = 0; k < 3; ++k) {
    c_[3 * i + k] = *p++;
    impulse_part_[3 * i + k] = *p++;
    next_force_[3 * i + k] = *p++;
    u_[3 * i + k] = *p++;
    f_gas_[3 * i + k] = *p++;
  }
  a_[i] = *p++;
  gain_[i] = *p++;
  gain_mass_[i] = *p++;
  beta_[i] = *p++;
}

}  // namespace pcdd
