#include "core/interpolation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

using vw::core::LinearTable;

TEST(LinearTable, InterpolatesAndClamps) {
  LinearTable t({0.0, 10.0, 20.0}, {1.0, 3.0, 2.0});
  EXPECT_DOUBLE_EQ(t(5.0), 2.0);
  EXPECT_DOUBLE_EQ(t(15.0), 2.5);
  EXPECT_DOUBLE_EQ(t(-5.0), 1.0);
  EXPECT_DOUBLE_EQ(t(25.0), 2.0);
}

TEST(LinearTable, InverseOfMonotonicTable) {
  LinearTable t({0.0, 100.0, 200.0}, {0.0, 4.0, 6.0});
  EXPECT_DOUBLE_EQ(t.inverse(5.0), 150.0);
  EXPECT_DOUBLE_EQ(t.inverse(t(42.0)), 42.0);
}

TEST(LinearTable, RejectsNonIncreasingXWithItsName) {
  try {
    LinearTable t({0.0, 2.0, 2.0}, {1.0, 2.0, 3.0}, "speed_table");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("speed_table"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("entry 2"), std::string::npos);
  }
}

// The place found once and read in another table on the same x values gives that table's own
// lookup bit for bit, at the points, between them, outside and at the ends.
TEST(LinearTable, PlaceSharedByTablesOnTheSameXGivesTheirOwnLookups) {
  const LinearTable gain({0.3, 1.0, 2.0, 4.0, 6.0, 8.0}, {0.01, 0.05, 0.1, 0.2, 0.3, 0.35});
  const LinearTable time_constant({0.3, 1.0, 2.0, 4.0, 6.0, 8.0}, {40, 12.5, 6.1, 3.3, 2.2, 1.7});
  const LinearTable other_grid({0.0, 5.0}, {1.0, 2.0});
  ASSERT_TRUE(time_constant.same_x_as(gain));
  EXPECT_FALSE(other_grid.same_x_as(gain));
  for (double v = -1.0; v <= 9.0; v += 0.0137) {
    const LinearTable::Place at_v = gain.place(v);
    EXPECT_EQ(gain.at(at_v), gain(v)) << v;
    EXPECT_EQ(time_constant.at(at_v), time_constant(v)) << v;
  }
  for (const double v : gain.x()) EXPECT_EQ(time_constant.at(gain.place(v)), time_constant(v));
  EXPECT_EQ(time_constant.at(gain.place(-5.0)), 40.0);
  EXPECT_EQ(time_constant.at(gain.place(50.0)), 1.7);
}

// The lookup is the interpolation between the two points around x (the first x above it, as a
// search by halves finds it), also exactly at the points.
TEST(LinearTable, LookupInterpolatesBetweenThePointsAroundX) {
  const std::vector<double> xs{-3.0, -1.0, 0.0, 0.5, 2.0, 7.0, 11.0};
  const std::vector<double> ys{4.0, -2.0, 1.5, 1.0, 3.25, -6.0, 0.5};
  const LinearTable t(xs, ys);
  for (std::size_t i = 0; i < xs.size(); ++i) EXPECT_EQ(t(xs[i]), ys[i]);
  for (double x = -4.0; x <= 12.0; x += 0.01) {
    double expected = x <= xs.front() ? ys.front() : ys.back();
    for (std::size_t i = 1; i < xs.size(); ++i) {
      if (x > xs[i - 1] && x < xs[i]) {
        const double f = (x - xs[i - 1]) / (xs[i] - xs[i - 1]);
        expected = ys[i - 1] + f * (ys[i] - ys[i - 1]);
      } else if (x == xs[i]) {
        expected = ys[i];
      }
    }
    EXPECT_EQ(t(x), expected) << x;
  }
  EXPECT_TRUE(std::isnan(t(std::nan(""))));
  EXPECT_EQ(LinearTable::constant(2.5)(123.0), 2.5);
}
