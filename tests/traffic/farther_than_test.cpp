// farther_than against std::hypot: the same answer everywhere, at the limit's edge too.
#include "traffic/farther_than.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace {

TEST(FartherThan, TheSameAsHypotAlsoAtTheLimit) {
  std::mt19937 random(3);
  std::uniform_real_distribution<double> d(-300.0, 300.0), limit(0.0, 400.0);
  int farther = 0;
  for (int k = 0; k < 200000; ++k) {
    const double dx = d(random), dy = d(random);
    double l = limit(random);
    if (k % 4 == 0) l = std::hypot(dx, dy);  // exactly at the limit
    if (k % 4 == 1) l = std::nextafter(std::hypot(dx, dy), 0.0);
    if (k % 4 == 2) l = std::nextafter(std::hypot(dx, dy), 1e9);
    ASSERT_EQ(vw::traffic::farther_than(dx, dy, l), std::hypot(dx, dy) > l) << dx << " " << dy;
    farther += std::hypot(dx, dy) > l;
  }
  EXPECT_GT(farther, 50000);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(vw::traffic::farther_than(nan, 1.0, 5.0), std::hypot(nan, 1.0) > 5.0);
  EXPECT_EQ(vw::traffic::farther_than(nan, inf, 5.0), std::hypot(nan, inf) > 5.0);
  EXPECT_EQ(vw::traffic::farther_than(1.0, 1.0, nan), false);
  EXPECT_EQ(vw::traffic::farther_than(0.0, 0.0, -1.0), true);
  EXPECT_EQ(vw::traffic::farther_than(0.0, 0.0, 0.0), false);
}

}  // namespace
