// pcdd_drag_beta: beta [kg/s] of one drag law of pcdd::core, for the DPMFoam comparison
// (run_dpmfoam.py evaluates the project's law at DPMFoam's own cell porosity and slip).
//   pcdd_drag_beta < lines "LAW EPS SLIP D RHO_G MU_G"  ->  one line "beta" (%.17g) per input line
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include "pcdd/drag_law.hpp"

int main() {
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
