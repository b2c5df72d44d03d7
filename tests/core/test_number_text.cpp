// pcdd::number_text: small, large, negative and non-finite values as printf's %g writes them.
#include "pcdd/number_text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

TEST(NumberText, SmallValuesStayReadable) {
  EXPECT_EQ(pcdd::number_text(1e-8), "1e-08");
  EXPECT_EQ(pcdd::number_text(2.5e-7), "2.5e-07");
  EXPECT_EQ(pcdd::number_text(-1e-9), "-1e-09");
  EXPECT_EQ(pcdd::number_text(2e-5), "2e-05");
  EXPECT_EQ(pcdd::number_text(1e-300), "1e-300");
}

TEST(NumberText, DigitsLargeAndNonFinite) {
  EXPECT_EQ(pcdd::number_text(0.1 + 0.2), "0.3");
  EXPECT_EQ(pcdd::number_text(0.1 + 0.2, 17), "0.30000000000000004");
  EXPECT_EQ(pcdd::number_text(123456789.0), "1.23457e+08");
  EXPECT_EQ(pcdd::number_text(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(pcdd::number_text(-std::numeric_limits<double>::infinity()), "-inf");
}
