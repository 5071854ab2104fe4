// Where two paths cross, how offsets move the crossing, and the conflict zone around it.
#include "traffic/crossing_conflict.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace vw;

namespace {

pilot::RoutePath lane(const std::string& edge, std::pair<double, double> from,
                      std::pair<double, double> to) {
  pilot::RoutePath p;
  p.append_lane(edge, 0, 10.0, {from, to}, 50.0);
  return p;
}

}  // namespace

TEST(CrossingConflict, FirstCrossingOfTwoLanesWithItsDistancesAlongBoth) {
  const auto north = lane("north", {0.0, 0.0}, {0.0, 1000.0});
  const auto east = lane("east", {-50.0, 100.0}, {950.0, 100.0});
  const auto c = traffic::first_crossing(north, 0.0, 1000.0, east, 0.0, 1000.0, 0.5);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->a_along_m, 100.0, 1e-9);
  EXPECT_NEAR(c->b_along_m, 50.0, 1e-9);
  EXPECT_NEAR(c->angle_rad, M_PI / 2, 1e-9);
  // Outside the windows looked at, or at too shallow an angle: none.
  EXPECT_FALSE(traffic::first_crossing(north, 150.0, 1000.0, east, 0.0, 1000.0, 0.5));
  EXPECT_FALSE(traffic::first_crossing(north, 0.0, 1000.0, east, 60.0, 1000.0, 0.5));
  const auto shallow = lane("shallow", {-10.0, 0.0}, {10.0, 1000.0});
  EXPECT_FALSE(traffic::first_crossing(north, 0.0, 1000.0, shallow, 0.0, 1000.0, 0.5));
}

TEST(CrossingConflict, OffsetsMoveTheCrossingAlongTheOtherPath) {
  // North and east: north 10 m to starboard (east) meets the east lane 10 m further along it;
  // east 10 m to starboard (south) meets the north lane 10 m earlier.
  const auto a_off = traffic::offset_crossing_shift(0.0, M_PI / 2, 10.0, 0.0);
  EXPECT_NEAR(a_off.a_m, 0.0, 1e-9);
  EXPECT_NEAR(a_off.b_m, 10.0, 1e-9);
  const auto b_off = traffic::offset_crossing_shift(0.0, M_PI / 2, 0.0, 10.0);
  EXPECT_NEAR(b_off.a_m, -10.0, 1e-9);
  EXPECT_NEAR(b_off.b_m, 0.0, 1e-9);
}

TEST(CrossingConflict, ZoneIsTheHalfWidthsOverSineAroundThePointAndItsShift) {
  // 12 m long, 4 m beam, midships 100 m before the point; the other 4 m beam, margin 2 m, 90°:
  // the zone is ±6 m around the point; the bow is 100 − 6 − 6 = 88 m from it, the stern 112 m
  // from its end.
  const traffic::HullAlong own{0.0, 12.0, 4.0};
  const auto z = traffic::conflict_zone(own, 100.0, 4.0, M_PI / 2, 2.0);
  EXPECT_NEAR(z.bow_to_entry_m, 88.0, 1e-9);
  EXPECT_NEAR(z.stern_to_exit_m, 112.0, 1e-9);
  const auto at_30 = traffic::conflict_zone(own, 100.0, 4.0, M_PI / 6, 2.0);  // twice as long
  EXPECT_NEAR(at_30.bow_to_entry_m, 82.0, 1e-9);
  const auto shifted = traffic::conflict_zone(own, 100.0, 4.0, M_PI / 2, 2.0, -20.0);
  EXPECT_NEAR(shifted.bow_to_entry_m, 68.0, 1e-9);
  EXPECT_NEAR(shifted.stern_to_exit_m, 112.0, 1e-9);
}
