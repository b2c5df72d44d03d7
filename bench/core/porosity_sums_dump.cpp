// Writes the kernel porosity's sums, as raw doubles, for fixed particle sets, every kernel and
// every instruction set the CPU has; or compares two such files bit by bit. Built against two
// versions of pcdd_core (the same source), it tells whether a change of the pair sums keeps
// their bits (bench/core/README.md, "Session 11: Highway"):
//   porosity_sums_dump write FILE
//   porosity_sums_dump compare OLD NEW
// The sets: the reference riser fill with its side walls (doc/design.md §2); a 3D box with
// ghosts (n_eval < n_total), a plane and a cylinder; a dense 3D cluster (runs of candidates
// far longer than a vector).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "pcdd/kernel.hpp"
#include "pcdd/porosity_estimator.hpp"
#include "pcdd/random_fill.hpp"

namespace {

constexpr double kD = 54e-6;

struct Set {
  const char* name;
  pcdd::PorosityOptions options;
  std::vector<double> xyz, d;
  std::size_t n_eval;
};

std::vector<Set> sets() {
  std::vector<Set> out;
  {
    const double w = 2.5e-3, hgt = 40e-3;
    const pcdd::Fill f = pcdd::random_sequential_addition_2d(8230, kD, w, hgt, 2024);
    Set s{"riser fill, side walls", {}, f.xyz, f.d, f.d.size()};
    s.options.dim = 2;
    s.options.h = 2.5 * kD;
    s.options.slab_thickness = kD;
    s.options.planes.push_back({::pcdd::Vec3(0, 0, 0), ::pcdd::Vec3(1, 0, 0)});
    s.options.planes.push_back({::pcdd::Vec3(w, 0, 0), ::pcdd::Vec3(-1, 0, 0)});
    out.push_back(s);
  }
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto box = [&](const char* name, std::size_t n, double side, std::size_t n_eval) {
    Set s{name, {}, {}, {}, n_eval};
    for (std::size_t i = 0; i < n; ++i) {
      for (int a = 0; a < 3; ++a) s.xyz.push_back(side * u(rng));
      s.d.push_back(kD * (0.6 + 0.8 * u(rng)));
    }
    s.options.dim = 3;
    s.options.h = 2.5 * kD;
    return s;
  };
  {
    Set s = box("3D box, ghosts, plane and cylinder", 12000, 40 * kD, 10000);
    s.options.planes.push_back({::pcdd::Vec3(0, 0, 0), ::pcdd::Vec3(0, 0, 1)});
    s.options.cylinders.push_back(
        {::pcdd::Vec3(20 * kD, 20 * kD, 0), ::pcdd::Vec3(0, 0, 1), 21 * kD});
    out.push_back(s);
  }
  out.push_back(box("3D dense cluster", 3000, 6 * kD, 3000));
  return out;
}

constexpr pcdd::PorositySimd kSimd[] = {pcdd::PorositySimd::scalar, pcdd::PorositySimd::avx2,
                                        pcdd::PorositySimd::avx512,
                                        pcdd::PorositySimd::automatic};
// Names of its own: the library's (porosity_simd_name) may differ between the two versions.
constexpr const char* kSimdName[] = {"scalar", "avx2", "avx512", "automatic"};

int write(const char* file) {
  std::FILE* f = std::fopen(file, "wb");
  if (f == nullptr) {
    std::fprintf(stderr, "cannot write %s\n", file);
    return 1;
  }
  for (const Set& s : sets())
    for (std::size_t k = 0; k < pcdd::Kernels::size; ++k)
      for (int i = 0; i < 4; ++i) {
        const pcdd::PorositySimd simd = kSimd[i];
        if (!pcdd::KernelPorosityEstimator::instruction_set_available(simd)) continue;
        pcdd::PorosityOptions o = s.options;
        o.kernel = pcdd::kernel_name(k);
        pcdd::KernelPorosityEstimator est(o);
        est.set_instruction_set(simd);
        std::vector<double> sums;
        est.solid_sums(s.xyz.data(), s.d.data(), s.n_eval, s.d.size(), sums);
        char label[160];
        std::snprintf(label, sizeof label, "%s | %s | %s", s.name, o.kernel.c_str(),
                      kSimdName[i]);
        const unsigned long n = sums.size();
        std::fwrite(label, 1, sizeof label, f);
        std::fwrite(&n, sizeof n, 1, f);
        std::fwrite(sums.data(), sizeof(double), n, f);
      }
  std::fclose(f);
  return 0;
}

struct Block {
  std::string label;
  std::vector<double> v;
};

std::vector<Block> read(const char* file) {
  std::vector<Block> out;
  std::FILE* f = std::fopen(file, "rb");
  if (f == nullptr) return out;
  char label[160];
  unsigned long n = 0;
  while (std::fread(label, 1, sizeof label, f) == sizeof label &&
         std::fread(&n, sizeof n, 1, f) == 1) {
    Block b{label, std::vector<double>(n)};
    if (std::fread(b.v.data(), sizeof(double), n, f) != n) break;
    out.push_back(std::move(b));
  }
  std::fclose(f);
  return out;
}

int compare(const char* a, const char* b) {
  const std::vector<Block> old_sums = read(a), new_sums = read(b);
  int differing = 0;
  for (const Block& o : old_sums) {
    const auto it = std::find_if(new_sums.begin(), new_sums.end(),
                                 [&](const Block& x) { return x.label == o.label; });
    if (it == new_sums.end()) {
      std::printf("%-70s only in %s\n", o.label.c_str(), a);
      continue;
    }
    std::size_t bits = 0;
    double rel = 0.0;
    for (std::size_t i = 0; i < o.v.size() && i < it->v.size(); ++i) {
      if (std::memcmp(&o.v[i], &it->v[i], sizeof(double)) != 0) ++bits;
      rel = std::max(rel, std::abs(o.v[i] - it->v[i]) / std::abs(o.v[i]));
    }
    differing += bits != 0 || o.v.size() != it->v.size();
    std::printf("%-70s %zu values, %zu bitwise different, max relative difference %.3g\n",
                o.label.c_str(), o.v.size(), bits, rel);
  }
  return differing == 0 ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "write") return write(argv[2]);
  if (argc == 4 && std::string(argv[1]) == "compare") return compare(argv[2], argv[3]);
  std::fprintf(stderr, "usage: %s write FILE | compare OLD NEW\n", argv[0]);
  return 1;
}
