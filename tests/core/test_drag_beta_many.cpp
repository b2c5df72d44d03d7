// DragLaw::beta_many (pcdd/drag_law.hpp): β of many particles at once against beta() of each,
// for every registered law — bitwise where the law has no vectorised form, within 4 ulps
// for PCDD's (Highway's Exp and Log, core/src/pcdd_beta_lanes.cpp) — over the riser's range of
// porosity, slip and particle size, for every length (the vector blocks and the scalar tail),
// and the first bad input reported by its index wherever it is.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "pcdd/drag_law.hpp"
#include "pcdd/errors.hpp"

namespace {

struct Particles {
  std::vector<double> eps, slip, d, rho, mu;
  pcdd::DragInputs inputs() const {
    return {eps.size(), eps.data(), slip.data(), d.data(), rho.data(), mu.data()};
  }
};

// n particles spread over ε in [0.36, 1], slip in [0, 8] m/s (0 included), d 20–200 µm.
Particles riser_like(std::size_t n) {
  Particles p;
  for (std::size_t i = 0; i < n; ++i) {
    const double s = n > 1 ? double(i) / double(n - 1) : 0.5;
    p.eps.push_back(i % 7 == 3 ? 1.0 : 0.36 + 0.64 * std::fmod(0.618 * i + 0.1, 1.0));
    p.slip.push_back(i % 5 == 0 ? 0.0 : 8.0 * s * s);
    p.d.push_back(20e-6 + 180e-6 * std::fmod(0.37 * i, 1.0));
    p.rho.push_back(1.2);
    p.mu.push_back(1.8e-5 * (1.0 + 0.01 * std::sin(double(i))));
  }
  return p;
}

TEST(DragBetaMany, EveryLawGivesItsOwnBetaForEveryLength) {
  for (const std::string& name : pcdd::drag_law_names()) {
    const auto law = pcdd::make_drag_law(name);
    // PCDD's lanes: a few ulps of exp(y ln x) against pow; the others call beta() itself.
    const double tolerance = name == "PCDD" ? 4 * std::numeric_limits<double>::epsilon() : 0.0;
    for (std::size_t n : {0, 1, 2, 3, 7, 8, 9, 15, 16, 17, 33, 1000}) {
      const Particles p = riser_like(n);
      std::vector<double> many(n, -1.0);
      ASSERT_EQ(law->beta_many(p.inputs(), many.data()), n) << name;
      for (std::size_t i = 0; i < n; ++i) {
        const double one = law->beta(p.inputs().at(i));
        EXPECT_NEAR(many[i], one, tolerance * one) << name << ", n = " << n << ", particle " << i;
      }
    }
  }
}

TEST(DragBetaMany, TheFirstBadInputIsReportedByItsIndex) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const std::string& name : pcdd::drag_law_names()) {
    const auto law = pcdd::make_drag_law(name);
    for (std::size_t bad : {0, 5, 12, 998}) {       // inside the vector blocks and in the tail
      for (int field = 0; field < 5; ++field) {
        Particles p = riser_like(999);
        double* column[] = {p.eps.data(), p.slip.data(), p.d.data(), p.rho.data(), p.mu.data()};
        column[field][bad] = field == 0 ? 1.5 : (field == 1 ? -1.0 : nan);
        if (bad + 40 < 999) column[field][bad + 40] = nan;  // a later one is not the first
        std::vector<double> many(999);
        EXPECT_EQ(law->beta_many(p.inputs(), many.data()), bad) << name << " field " << field;
        EXPECT_THROW(law->beta(p.inputs().at(bad)), pcdd::InvalidArgument);
      }
    }
  }
}

}  // namespace
