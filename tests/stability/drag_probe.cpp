// β of pcdd::core's drag laws for the stability matrix (tests/stability/stability_matrix.py):
// reads lines "LAW EPS SLIP D RHO_G MU_G" from stdin and prints, per line, "LAW EPS SLIP BETA"
// (%.17g) or "LAW EPS SLIP error: MESSAGE" when the law refuses the input. The script checks
// that they are finite and uses them in the relaxation it expects of coupled runs; their
// values are checked against the published formulas by tests/core/test_drag_laws.cpp. `--list` prints the names of every law
// (pcdd::drag_law_names), one per line: the laws the script goes through.
#include <cstdio>
#include <exception>
#include <iostream>
#include <sstream>
#include <string>

#include "pcdd/drag_law.hpp"

int main(int argc, char** argv) {
  if (argc == 2 && std::string(argv[1]) == "--list") {
    for (const std::string& name : pcdd::drag_law_names()) std::printf("%s\n", name.c_str());
    return 0;
  }
  std::string line;
  while (std::getline(std::cin, line)) {
    std::istringstream in(line);
    std::string law;
    pcdd::DragInput d{};
    if (!(in >> law >> d.porosity >> d.slip >> d.diameter >> d.gas_density >> d.gas_viscosity))
      continue;
    std::printf("%s %.17g %.17g ", law.c_str(), d.porosity, d.slip);
    try {
      std::printf("%.17g\n", pcdd::make_drag_law(law)->beta(d));
    } catch (const std::exception& e) {
      std::printf("error: %s\n", e.what());
    }
  }
  return 0;
}
