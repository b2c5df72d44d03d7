#pragma once
// A number for a message: %g with the given significant digits, so that small values stay
// readable (std::to_string(2.5e-7) is "0.000000", std::to_string(-1e-9) "-0.000000").
#include <cstdio>
#include <string>

namespace pcdd {

inline std::string number_text(double v, int significant_digits = 6) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", significant_digits, v);
  return buf;
}

}  // namespace pcdd
