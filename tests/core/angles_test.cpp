#include "core/angles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

using namespace vw::core;

TEST(Angles, WrapPiKeepsHalfOpenInterval) {
  EXPECT_NEAR(wrap_pi(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_pi(-3 * kPi / 2), kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_pi(kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_two_pi(-0.1), 2 * kPi - 0.1, 1e-12);
}

TEST(Angles, WrapTwoPiIsTheFmodFormBitForBit) {
  // wrap_two_pi skips fmod within one turn: the same bits as fmod, also at the edges and for
  // signed zeros, NaN and infinities.
  auto by_fmod = [](double a_rad) {
    double a = std::fmod(a_rad, 2.0 * kPi);
    if (a < 0.0) a += 2.0 * kPi;
    if (a >= 2.0 * kPi) a = 0.0;
    return a;
  };
  std::vector<double> angles{0.0,
                             -0.0,
                             2.0 * kPi,
                             -2.0 * kPi,
                             std::nextafter(2.0 * kPi, 0.0),
                             std::nextafter(-2.0 * kPi, 0.0),
                             std::nextafter(2.0 * kPi, 10.0),
                             -1e-300,
                             std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity()};
  for (int i = -20000; i <= 20000; ++i) angles.push_back(i * 0.000977 + 1e-7 * i * i);
  for (int i = 1; i <= 20000; ++i) angles.push_back(-0.000977 * i);  // down to −19.5 rad
  for (const double a : angles) {
    const double got = wrap_two_pi(a), want = by_fmod(a);
    EXPECT_TRUE(std::memcmp(&got, &want, sizeof got) == 0) << a;
  }
}

TEST(Angles, NauticalHeadingIsClockwiseFromNorth) {
  EXPECT_NEAR(rad_to_deg(heading_of_rad(0, 1)), 0.0, 1e-12);
  EXPECT_NEAR(rad_to_deg(heading_of_rad(1, 0)), 90.0, 1e-12);
  EXPECT_NEAR(rad_to_deg(heading_of_rad(0, -1)), 180.0, 1e-12);
  EXPECT_NEAR(rad_to_deg(heading_of_rad(-1, 0)), 270.0, 1e-12);
}

TEST(Angles, KnotIsNauticalMilePerHour) { EXPECT_NEAR(kn_to_mps(10.0), 5.14444, 1e-5); }
