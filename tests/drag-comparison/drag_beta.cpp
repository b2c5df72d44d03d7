// pcdd_drag_beta: beta [kg/s] of one drag law of pcdd::core, for the DPMFoam comparison
// (run_dpmfoam.py evaluates the project's law at DPMFoam's own cell porosity and slip), and the
// registry of laws for the scripts, tutorials and docs that go through every law.
//   pcdd_drag_beta < lines "LAW EPS SLIP D RHO_G MU_G"  ->  one line "beta" (%.17g) per input line
//   pcdd_drag_beta --list  ->  the names of every law, one per line (pcdd::drag_law_names: the one
//                              list that tutorials/dragComparison, the stability matrix and the
//                              tutorials' studies run)
//   pcdd_drag_beta --coefficients  ->  "LAW KEY PUBLISHED RANGE MEANING" per declared coefficient
//                              (pcddFoam: entries of <LAW>Coeffs; uniform_gas_peer:
//                              --drag-coefficient KEY VALUE)
#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include "pcdd/drag_law.hpp"

int main(int argc, char** argv) {
  if (argc == 2 && std::string(argv[1]) == "--list") {
    for (const std::string& name : pcdd::drag_law_names()) std::printf("%s\n", name.c_str());
    return 0;
  }
  if (argc == 2 && std::string(argv[1]) == "--coefficients") {
    for (const std::string& name : pcdd::drag_law_names())
      for (const pcdd::DragCoefficient& c : pcdd::drag_law_coefficients(name)) {
        char range[80];
        if (std::isfinite(c.upper))
          std::snprintf(range, sizeof range, "(%.15g,%.15g]", c.lower, c.upper);
        else
          std::snprintf(range, sizeof range, "(%.15g,inf)", c.lower);
        std::printf("%s %s %.15g %s %s\n", name.c_str(), c.name.c_str(), c.published, range,
                    c.meaning.c_str());
      }
    return 0;
  }
  if (argc != 1) {
    std::fprintf(stderr,
                 "usage: pcdd_drag_beta [--list | --coefficients] < \"LAW EPS SLIP D RHO_G MU_G\" lines\n");
    return 2;
  }
  std::string law;
  double eps, slip, d, rho, mu;
  while (std::cin >> law >> eps >> slip >> d >> rho >> mu) {
    try {
      std::printf("%.17g\n", pcdd::make_drag_law(law)->beta({eps, slip, d, rho, mu}));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "pcdd_drag_beta: %s\n", e.what());
      return 1;
    }
  }
  return 0;
}
