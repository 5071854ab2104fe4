#include "pilot/route_turn_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "core/angles.h"

using namespace vw;

namespace {

// K' = 2 at every speed and 45° of rudder: a turning radius of L / (K' · δmax) = 70.0 m.
vessel::VesselType hull(int engines) {
  vessel::VesselType t;
  t.name = "inland";
  t.length_m = 110.0;
  t.beam_m = 11.4;
  t.service_speed_mps = 4.5;
  t.rudder_max_rad = core::deg_to_rad(45.0);
  t.engine_count = engines;
  t.yaw_gain_per_s_by_speed = core::LinearTable({1, 5}, {2 * 1 / 110.0, 2 * 5 / 110.0});
  return t;
}

// 500 m north, an arc of `radius_m` turning `turn_deg` to starboard, 500 m on: one lane.
pilot::RoutePath turn_path(double radius_m, double turn_deg, double width_m) {
  std::vector<std::pair<double, double>> pts{{0.0, 0.0}, {0.0, 500.0}};
  const int n = 60;
  for (int i = 1; i <= n; ++i) {
    const double h = core::deg_to_rad(turn_deg) * i / n;  // heading from north
    pts.emplace_back(radius_m - radius_m * std::cos(h), 500.0 + radius_m * std::sin(h));
  }
  const double h = core::deg_to_rad(turn_deg);
  pts.emplace_back(pts.back().first + 500.0 * std::sin(h), pts.back().second + 500.0 * std::cos(h));
  pilot::RoutePath path;
  path.append_lane("e", 0, 5.0, pts, width_m);
  return path;
}

TEST(RouteTurnCheck, TurningRadiusFromNomotoGainAndRudder) {
  EXPECT_NEAR(pilot::turning_radius_m(hull(1)), 110.0 / (2.0 * core::deg_to_rad(45.0)), 1e-6);
  EXPECT_NEAR(pilot::sailable_radius_m(hull(2)), 0.7 * pilot::turning_radius_m(hull(2)), 1e-9);
}

TEST(RouteTurnCheck, AWideCurveIsSailable) {
  EXPECT_FALSE(pilot::tightest_unsailable_turn(turn_path(250.0, 120.0, 40.0), hull(1)));
}

TEST(RouteTurnCheck, ASharpTurnInANarrowLaneIsRefusedWithWhereAndHowTight) {
  // 120° on R 40 m: over one hull length (110 m) the heading turns 120°, radius 52.5 m < 70 m,
  // and the hull's 70 m circle would cut 70 m into a lane leaving 14 m to the side.
  const auto turn = pilot::tightest_unsailable_turn(turn_path(40.0, 120.0, 40.0), hull(1));
  ASSERT_TRUE(turn);
  EXPECT_EQ(turn->edge_id, "e");
  EXPECT_NEAR(turn->radius_m, 110.0 / core::deg_to_rad(120.0), 1.0);
  EXPECT_NEAR(turn->hull_radius_m, 70.0, 0.1);
  EXPECT_GT(turn->along_m, 500.0);
  EXPECT_LT(turn->along_m, 500.0 + 110.0);
}

TEST(RouteTurnCheck, TheSameTurnIsSailableWhereTheLaneLetsTheHullCutIt) {
  // A 200 m lane leaves 94 m to the side, more than the 70 m the turning circle cuts.
  EXPECT_FALSE(pilot::tightest_unsailable_turn(turn_path(40.0, 120.0, 200.0), hull(1)));
}

TEST(RouteTurnCheck, TwinEnginesMakeTighterTurns) {
  // 100° on R 40 m: radius over one hull length 63 m, below 70 m but above 0.7 × 70 m.
  EXPECT_TRUE(pilot::tightest_unsailable_turn(turn_path(40.0, 100.0, 40.0), hull(1)));
  EXPECT_FALSE(pilot::tightest_unsailable_turn(turn_path(40.0, 100.0, 40.0), hull(2)));
}

}  // namespace
