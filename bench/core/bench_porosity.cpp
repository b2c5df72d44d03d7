// Kernel porosity estimator (doc/design.md §1.1): cost per particle of the cell-list sum for 2D slabs
// and 3D beds of N uniformly random particles (overlaps allowed: random sequential addition
// cannot reach a solid fraction of 0.5), against the brute-force O(N²) sum at N = 1e4; and
// the same sums with each registered kernel (BM_KernelChoice).
// Figures and the command are in bench/core/README.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <string>
#include <tuple>
#include <random>
#include <vector>

#include "pcdd/kernel.hpp"
#include "pcdd/porosity_estimator.hpp"
#include "pcdd/random_fill.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kD = 54e-6;

struct Case {
  pcdd::PorosityOptions options;
  std::vector<double> xyz, d;
  double side = 0.0;
};

// N particles of diameter d at solid fraction phi: 2D slab of thickness d (square in x–y),
// or a cube in 3D; h = 2.5 d. `presorted`: the particles are handed over in a spatially
// coherent order (sorted by bins of one support, as LIGGGHTS' atom sorting does) instead of
// at random.
Case make_case(int dim, std::size_t n, double phi, bool presorted = false) {
  Case c;
  c.options.dim = dim;
  c.options.h = 2.5 * kD;
  c.options.slab_thickness = kD;
  c.options.porosity_floor = 0.0;
  const double solid = n * kPi * kD * kD * kD / 6.0;
  c.side = dim == 2 ? std::sqrt(solid / (phi * kD)) : std::cbrt(solid / phi);
  std::mt19937_64 rng(12345 + n);
  std::uniform_real_distribution<double> u(0.0, c.side);
  std::vector<std::array<double, 3>> p(n);
  for (auto& x : p) x = {u(rng), u(rng), dim == 3 ? u(rng) : 0.0};
  if (presorted) {
    const double bin = 7.5 * kD;
    auto key = [&](const std::array<double, 3>& x) {
      return std::make_tuple(std::floor(x[2] / bin), std::floor(x[1] / bin), std::floor(x[0] / bin));
    };
    std::sort(p.begin(), p.end(), [&](const auto& a, const auto& b) { return key(a) < key(b); });
  }
  for (const auto& x : p) c.xyz.insert(c.xyz.end(), x.begin(), x.end());
  c.d.assign(n, kD);
  return c;
}

// Mean fraction of a particle's support (disc or ball of radius 3h) that lies inside the
// box, by Monte Carlo: the number of neighbours, hence the work, per particle is this times
// the bulk value. Small boxes are mostly boundary.
double support_inside_box(int dim, double side, double radius) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0), v(-1.0, 1.0);
  const int samples = 400000;
  int inside = 0;
  for (int k = 0; k < samples; ++k) {
    double off[3] = {0, 0, 0};
    double r2;
    do {
      r2 = 0.0;
      for (int a = 0; a < dim; ++a) {
        off[a] = v(rng);
        r2 += off[a] * off[a];
      }
    } while (r2 > 1.0);
    bool in = true;
    for (int a = 0; a < dim; ++a) {
      const double x = side * u(rng) + radius * off[a];
      in = in && x >= 0.0 && x <= side;
    }
    inside += in ? 1 : 0;
  }
  return static_cast<double>(inside) / samples;
}

// PCDD_BENCH_SIMD=scalar|avx2|avx512 times one instruction set instead of the automatic
// choice (bench/core/README.md compares them).
void choose_instruction_set(pcdd::KernelPorosityEstimator& est) {
  const char* v = std::getenv("PCDD_BENCH_SIMD");
  if (v == nullptr) return;
  const std::string s(v);
  est.set_instruction_set(s == "scalar" ? pcdd::PorositySimd::scalar
                          : s == "avx2" ? pcdd::PorositySimd::avx2
                          : s == "avx512" ? pcdd::PorositySimd::avx512
                                          : pcdd::PorositySimd::automatic);
}

void set_counters(benchmark::State& state, std::size_t n) {
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
  // Seconds per particle per call (printed with an SI prefix, e.g. "1.2u" = 1.2 µs).
  state.counters["t_per_particle"] = benchmark::Counter(
      static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate |
                                  benchmark::Counter::kInvert);
}

void BM_CellList(benchmark::State& state) {
  const int dim = static_cast<int>(state.range(0));
  const double phi = state.range(1) / 100.0;
  const std::size_t n = static_cast<std::size_t>(state.range(2));
  const Case c = make_case(dim, n, phi, state.range(3) != 0);
  pcdd::KernelPorosityEstimator est(c.options);
  choose_instruction_set(est);
  std::vector<double> sums;
  // Warm-up call: the estimator keeps its buffers between calls, as in a DEM run where it is
  // called every few steps; without it the first-touch page faults of ~50 MB of buffers at
  // N = 1e6 would be timed (measured: +200 ns/particle in 2D).
  est.solid_sums(c.xyz.data(), c.d.data(), n, n, sums);
  for (auto _ : state) {
    est.solid_sums(c.xyz.data(), c.d.data(), n, n, sums);
    benchmark::DoNotOptimize(sums.data());
  }
  set_counters(state, n);
  state.counters["support_inside"] = support_inside_box(dim, c.side, est.support());
}

void BM_BruteForce(benchmark::State& state) {
  const int dim = static_cast<int>(state.range(0));
  const double phi = state.range(1) / 100.0;
  const std::size_t n = static_cast<std::size_t>(state.range(2));
  const Case c = make_case(dim, n, phi);
  const pcdd::KernelPorosityEstimator est(c.options);
  std::vector<double> sums;
  for (auto _ : state) {
    est.solid_sums_brute_force(c.xyz.data(), c.d.data(), n, n, sums);
    benchmark::DoNotOptimize(sums.data());
  }
  set_counters(state, n);
}

// Reference riser fill (doc/design.md §2): 8230 particles, d = 54 µm, 2.5 mm × 40 mm slab of
// thickness d, h = 2.5 d, mirror walls at x = 0 and x = 2.5 mm (none at inlet and outlet).
// Reports the calibrated λ, the mean ε and the clamp count as counters.
void BM_RiserFill(benchmark::State& state) {
  const std::size_t n = 8230;
  const double w = 2.5e-3, hgt = 40e-3;
  pcdd::Fill f = pcdd::random_sequential_addition_2d(n, kD, w, hgt, 2024);
  if (state.range(1)) {
    // Variant: in the order LIGGGHTS keeps its atoms in (atom sorting by bins of half the
    // neighbour cut-off, 2 r + skin as in bench/liggghts/in.riser_bench, x fastest): the
    // order the plugin hands over, which sets the branch patterns of the O(N) passes.
    const double bin = 0.5 * (kD + 5.4e-6);
    std::vector<std::size_t> idx(n);
    for (std::size_t i = 0; i < n; ++i) idx[i] = i;
    auto key = [&](std::size_t i) {
      return std::make_pair(std::floor(f.xyz[3 * i + 1] / bin), std::floor(f.xyz[3 * i] / bin));
    };
    std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
    pcdd::Fill sorted = f;
    for (std::size_t k = 0; k < n; ++k) {
      for (int a = 0; a < 3; ++a) sorted.xyz[3 * k + a] = f.xyz[3 * idx[k] + a];
      sorted.d[k] = f.d[idx[k]];
    }
    f = sorted;
  }
  pcdd::PorosityOptions o;
  o.dim = 2;
  o.h = 2.5 * kD;
  o.slab_thickness = kD;
  o.planes.push_back({::pcdd::Vec3(0, 0, 0), ::pcdd::Vec3(1, 0, 0)});
  o.planes.push_back({::pcdd::Vec3(w, 0, 0), ::pcdd::Vec3(-1, 0, 0)});
  if (state.range(0)) {  // variant: mirrors at the bottom and top as well
    o.planes.push_back({::pcdd::Vec3(0, 0, 0), ::pcdd::Vec3(0, 1, 0)});
    o.planes.push_back({::pcdd::Vec3(0, hgt, 0), ::pcdd::Vec3(0, -1, 0)});
  }
  pcdd::KernelPorosityEstimator est(o);
  choose_instruction_set(est);
  const double filling = n * (kPi * kD * kD * kD / 6.0) / (w * hgt * kD);
  std::vector<double> sums;
  pcdd::PorosityResult r;
  double lambda = 0.0;
  for (auto _ : state) {
    est.solid_sums(f.xyz.data(), f.d.data(), n, n, sums);
    double total = 0.0;
    for (double s : sums) total += s;
    lambda = pcdd::calibrate_lambda(total, n, filling);
    r = est.porosity_from_sums(sums, lambda);
  }
  double mean = 0.0, lo = 1.0, hi = 0.0;
  for (double e : r.porosity) {
    mean += e / n;
    lo = std::min(lo, e);
    hi = std::max(hi, e);
  }
  set_counters(state, n);
  state.counters["filling_ratio"] = filling;
  state.counters["lambda"] = lambda;
  state.counters["mean_eps"] = mean;
  state.counters["min_eps"] = lo;
  state.counters["max_eps"] = hi;
  state.counters["clamped"] = static_cast<double>(r.clamped);
}

// The same sums with each registered kernel (pcdd/kernel_registry.hpp) at the same h:
// case 0 = the riser fill with side walls (as BM_RiserFill), 1 = 2D slab φ = 0.5, 2 = 3D
// φ = 0.1, 3 = 3D φ = 0.5 (N = 1e4 each, as BM_CellList). Counters: the kernel's support in h
// and the mean number of particles within it per particle (itself included, wall images not).
void BM_KernelChoice(benchmark::State& state) {
  const std::size_t kernel = static_cast<std::size_t>(state.range(0));
  const int which = static_cast<int>(state.range(1));
  Case c;
  if (which == 0) {
    const std::size_t n = 8230;
    const double w = 2.5e-3, hgt = 40e-3;
    const pcdd::Fill f = pcdd::random_sequential_addition_2d(n, kD, w, hgt, 2024);
    c.xyz = f.xyz;
    c.d = f.d;
    c.options.dim = 2;
    c.options.h = 2.5 * kD;
    c.options.slab_thickness = kD;
    c.options.planes.push_back({::pcdd::Vec3(0, 0, 0), ::pcdd::Vec3(1, 0, 0)});
    c.options.planes.push_back({::pcdd::Vec3(w, 0, 0), ::pcdd::Vec3(-1, 0, 0)});
  } else {
    c = make_case(which == 1 ? 2 : 3, 10000, which == 2 ? 0.1 : 0.5);
  }
  c.options.kernel = pcdd::kernel_name(kernel);
  pcdd::KernelPorosityEstimator est(c.options);
  choose_instruction_set(est);
  const std::size_t n = c.d.size();
  std::vector<double> sums;
  est.solid_sums(c.xyz.data(), c.d.data(), n, n, sums);
  for (auto _ : state) {
    est.solid_sums(c.xyz.data(), c.d.data(), n, n, sums);
    benchmark::DoNotOptimize(sums.data());
  }
  set_counters(state, n);
  state.SetLabel(est.kernel_name());
  state.counters["support_in_h"] = est.support() / c.options.h;
  // Neighbours within the support (brute force over the real particles, once, untimed).
  double pairs = 0.0;
  const double s2 = est.support() * est.support();
  const int dim = c.options.dim;
  for (std::size_t i = 0; i < n; i += 10)
    for (std::size_t j = 0; j < n; ++j) {
      double r2 = 0.0;
      for (int a = 0; a < dim; ++a) r2 += (c.xyz[3 * i + a] - c.xyz[3 * j + a]) * (c.xyz[3 * i + a] - c.xyz[3 * j + a]);
      pairs += r2 < s2 ? 1.0 : 0.0;
    }
  state.counters["neighbours"] = pairs / static_cast<double>((n + 9) / 10);
}

void kernel_choice_args(benchmark::internal::Benchmark* b) {
  for (int which = 0; which < 4; ++which)
    for (std::size_t k = 0; k < pcdd::Kernels::size; ++k) b->Args({static_cast<long>(k), which});
}

void cell_list_args(benchmark::internal::Benchmark* b) {
  for (int dim : {2, 3})
    for (int phi : {10, 50})
      for (int n : {10000, 100000, 1000000}) b->Args({dim, phi, n, 0});
  // Input order check at the largest N: spatially sorted input instead of random order.
  for (int dim : {2, 3})
    for (int phi : {10, 50}) b->Args({dim, phi, 1000000, 1});
}

void brute_force_args(benchmark::internal::Benchmark* b) {
  for (int dim : {2, 3})
    for (int phi : {10, 50}) b->Args({dim, phi, 10000});
}

}  // namespace

BENCHMARK(BM_CellList)->Apply(cell_list_args)->ArgNames({"dim", "phi%", "N", "presorted"})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BruteForce)->Apply(brute_force_args)->ArgNames({"dim", "phi%", "N"})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RiserFill)
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({0, 1})
    ->ArgNames({"mirror_bottom_top", "liggghts_order"})
    ->Unit(benchmark::kMillisecond);

BENCHMARK(BM_KernelChoice)
    ->Apply(kernel_choice_args)
    ->ArgNames({"kernel", "case"})
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
