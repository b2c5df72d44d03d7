// Recomputes the kernel porosity of a LIGGGHTS dump (columns id x y z radius eps) with
// pcdd::core's KernelPorosityEstimator on one process and compares it with the eps column
// written by fix porosity/kernel (which evaluated local particles plus MPI/periodic ghosts).
//
// usage: porosity_checker DUMP --dim D [--normal AXIS] --h H [--thickness T] [--floor F]
//          [--plane AXIS POS SIGN]... [--lambda L | --fill PHI --lambda-plugin L] [--kernel NAME]
//          --tol TOL
// Periodic images are not reproduced here: use it on boxes whose kernel support does not cross
// a periodic boundary (walls or free boundaries).
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "pcdd/errors.hpp"
#include "pcdd/porosity_estimator.hpp"

namespace {

struct Dump {
  std::vector<double> xyz, diameters, eps;
};

Dump read_dump(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::string line;
  Dump d;
  while (std::getline(in, line))
    if (line.rfind("ITEM: ATOMS", 0) == 0) break;
  while (std::getline(in, line)) {
    if (line.rfind("ITEM:", 0) == 0) break;  // only the first snapshot
    std::istringstream s(line);
    double id, x, y, z, r, e;
    if (!(s >> id >> x >> y >> z >> r >> e)) continue;
    d.xyz.insert(d.xyz.end(), {x, y, z});
    d.diameters.push_back(2.0 * r);
    d.eps.push_back(e);
  }
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2) throw std::runtime_error("usage: porosity_checker DUMP options...");
    pcdd::PorosityOptions opt;
    double lambda = -1.0, fill = -1.0, lambda_plugin = -1.0, tol = -1.0;
    for (int i = 2; i < argc; ++i) {
      const std::string a = argv[i];
      auto next = [&]() -> double {
        if (i + 1 >= argc) throw std::runtime_error(a + " needs a value");
        return std::atof(argv[++i]);
      };
      if (a == "--dim") opt.dim = static_cast<int>(next());
      else if (a == "--normal") opt.slab_normal_axis = static_cast<int>(next());
      else if (a == "--h") opt.h = next();
      else if (a == "--thickness") opt.slab_thickness = next();
      else if (a == "--floor") opt.porosity_floor = next();
      else if (a == "--lambda") lambda = next();
      else if (a == "--fill") fill = next();
      else if (a == "--lambda-plugin") lambda_plugin = next();
      else if (a == "--tol") tol = next();
      else if (a == "--kernel") {
        if (i + 1 >= argc) throw std::runtime_error(a + " needs a value");
        opt.kernel = argv[++i];
      }
      else if (a == "--plane") {
        const int axis = static_cast<int>(next());
        const double pos = next(), sign = next();
        ::pcdd::Vec3 p = ::pcdd::Vec3::Zero(), n = ::pcdd::Vec3::Zero();
        p[axis] = pos;
        n[axis] = sign;
        opt.planes.push_back(pcdd::PlaneWall{p, n});
      } else throw std::runtime_error("unknown option " + a);
    }
    if (tol <= 0.0) throw std::runtime_error("--tol is required");
    const Dump d = read_dump(argv[1]);
    const std::size_t n = d.diameters.size();
    if (n == 0) throw std::runtime_error("no particles in the dump");

    pcdd::KernelPorosityEstimator est(opt);
    std::vector<double> sums;
    est.solid_sums(d.xyz.data(), d.diameters.data(), n, n, sums);
    if (lambda <= 0.0) {
      double total = 0.0;
      for (double s : sums) total += s;
      lambda = pcdd::calibrate_lambda(total, n, fill);
      const double rel = std::abs(lambda - lambda_plugin) / lambda;
      std::cout << "lambda: core " << lambda << ", plugin " << lambda_plugin << ", rel. diff " << rel
                << "\n";
      if (!(rel <= tol)) {
        std::cout << "FAIL: lambda differs by more than " << tol << "\n";
        return 1;
      }
    }
    const pcdd::PorosityResult res = est.porosity_from_sums(sums, lambda);
    double worst = 0.0;
    std::size_t worst_i = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double rel = std::abs(res.porosity[i] - d.eps[i]) / std::abs(res.porosity[i]);
      if (rel > worst) worst = rel, worst_i = i;
    }
    std::cout.precision(17);
    std::cout << n << " particles, max relative difference plugin vs core " << worst
              << " (particle " << worst_i + 1 << ": plugin " << d.eps[worst_i] << ", core "
              << res.porosity[worst_i] << ")\n";
    if (!(worst <= tol)) {
      std::cout << "FAIL: exceeds " << tol << "\n";
      return 1;
    }
    std::cout << "PASS\n";
    return 0;
  } catch (const std::exception& e) {
    std::cout << "FAIL: " << e.what() << "\n";
    return 1;
  }
}
