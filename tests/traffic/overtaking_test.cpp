// Overtaking decisions, head-on encounter geometry and the pilot's lateral track offset.
#include "traffic/overtaking.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.h"
#include "pilot/route_pilot.h"
#include "traffic/head_on.h"
#include "vessel/nomoto_model.h"
#include "vessel/vessel_library.h"

using namespace vw;

namespace {

std::shared_ptr<const vessel::VesselType> library_type(const std::string& name) {
  static vessel::VesselLibrary library = [] {
    vessel::VesselLibrary l;
    l.add_directory(vessel::default_vessel_library_directory());
    return l;
  }();
  return library.find(name);
}

pilot::RoutePath straight_lane(double width_m, double length_m = 20000.0) {
  pilot::RoutePath p;
  p.append_lane("e", 0, 10.0, {{0, 0}, {0, length_m}}, width_m);
  return p;
}

}  // namespace

TEST(Overtaking, OffsetsGiveThePassingClearanceInsideA55mLane) {
  const auto o = traffic::passing_offsets(11.4, 11.4, 55.0);
  ASSERT_TRUE(o);
  EXPECT_LT(o->overtaker_m, 0.0);  // to port
  EXPECT_GE(o->overtaken_m, 0.0);  // the leader makes room to starboard
  const double hull_gap = (o->overtaken_m - o->overtaker_m) - 11.4;
  EXPECT_NEAR(hull_gap, traffic::passing_clearance_m(11.4, 11.4), 1e-9);
  EXPECT_GT(hull_gap, 11.4);  // more than the near-miss limit
  // Both hulls keep the bank margin.
  EXPECT_GE(-o->overtaker_m + 5.7, 0.0);
  EXPECT_LE(-o->overtaker_m + 5.7, 27.5 - 5.0 + 1e-9);
  EXPECT_LE(o->overtaken_m + 5.7, 27.5 - 5.0 + 1e-9);
}

TEST(Overtaking, NoRoomInA40mCanalOrBesideAPushConvoy) {
  EXPECT_FALSE(traffic::passing_offsets(11.4, 11.4, 40.0));
  EXPECT_FALSE(traffic::passing_offsets(11.4, 22.8, 55.0));
  EXPECT_TRUE(traffic::passing_offsets(8.0, 11.4, 55.0));
}

TEST(Overtaking, DecidesOnlyWhenFasterCloseAndWideEnoughAllTheWay) {
  traffic::OvertakingCase c;
  c.clearance_m = 150.0;
  c.own_length_m = 25.0;
  c.own_beam_m = 8.0;
  c.own_free_speed_mps = 5.5;
  c.leader_length_m = 110.0;
  c.leader_beam_m = 11.4;
  c.leader_speed_mps = 4.5;
  const auto wide = straight_lane(55.0);
  EXPECT_TRUE(traffic::decide_overtaking(c, wide, 1000.0));
  EXPECT_FALSE(traffic::decide_overtaking(c, straight_lane(40.0), 1000.0));

  auto slow = c;
  slow.own_free_speed_mps = 4.6;  // not worth it
  EXPECT_FALSE(traffic::decide_overtaking(slow, wide, 1000.0));
  auto far = c;
  far.clearance_m = 600.0;  // more than 90 s at 5.5 m/s
  EXPECT_FALSE(traffic::decide_overtaking(far, wide, 1000.0));

  // A narrow stretch within the overtaking distance (about 1.8 km) stops it; one beyond does not.
  const double distance = traffic::overtaking_distance_m(150.0, 25.0, 110.0, 5.5, 4.5);
  EXPECT_NEAR(distance, (150.0 + 25.0 + 110.0 + 25.0) / 1.0 * 5.5, 1e-9);
  pilot::RoutePath narrowing;
  narrowing.append_lane("wide", 0, 10.0, {{0, 0}, {0, 2000}}, 55.0);
  narrowing.append_lane("canal", 0, 10.0, {{0, 2000}, {0, 9000}}, 40.0);
  EXPECT_FALSE(traffic::decide_overtaking(c, narrowing, 1000.0));
  pilot::RoutePath later;
  later.append_lane("wide", 0, 10.0, {{0, 0}, {0, 4000}}, 55.0);
  later.append_lane("canal", 0, 10.0, {{0, 4000}, {0, 9000}}, 40.0);
  EXPECT_TRUE(traffic::decide_overtaking(c, later, 1000.0));
  // Unknown widths (0): no pass.
  EXPECT_FALSE(traffic::decide_overtaking(c, straight_lane(0.0), 1000.0));
}

TEST(HeadOn, ComingDownTheOwnLaneIsHeadOnTheOtherLaneOfTheRiverIsNot) {
  pilot::RoutePath a_path;
  // Straight 1 km, then a bend to starboard of radius 700 m: the other lane 55 m to port.
  std::vector<std::pair<double, double>> shape{{0, 0}, {0, 1000}};
  for (int i = 1; i <= 18; ++i) {
    const double r = core::deg_to_rad(5.0 * i);
    shape.emplace_back(700.0 - 700.0 * std::cos(r), 1000.0 + 700.0 * std::sin(r));
  }
  a_path.append_lane("up", 0, 5.0, shape, 55.0);
  traffic::SeenHull a{0, 0, 0.0, 0, 4.5, 110, 11.4};      // north
  traffic::SeenHull b{0, 900, M_PI, 0, -4.5, 110, 11.4};  // south, dead ahead
  EXPECT_TRUE(traffic::is_head_on(a_path, 0.0, a, b));
  traffic::SeenHull lane_apart = b;
  lane_apart.x_m = -55.0;  // the other direction's lane of the demo river
  EXPECT_FALSE(traffic::is_head_on(a_path, 0.0, a, lane_apart));
  // In the bend, on the other lane (to port of the path, 55 m off), heading against it: not
  // head-on, although on straight courses they would seem to close in on each other.
  const double r = core::deg_to_rad(30.0);
  traffic::SeenHull in_bend{700.0 - 755.0 * std::cos(r),
                            1000.0 + 755.0 * std::sin(r),
                            core::wrap_two_pi(r + M_PI),
                            -4.5 * std::sin(r),
                            -4.5 * std::cos(r),
                            110,
                            11.4};
  EXPECT_FALSE(traffic::is_head_on(a_path, 0.0, a, in_bend));
  traffic::SeenHull same_way{0, 900, 0.0, 0, 3.0, 110, 11.4};
  EXPECT_FALSE(traffic::is_head_on(a_path, 0.0, a, same_way));
  traffic::SeenHull far_away{0,    1000, M_PI, 0,
                             -0.1, 110,  11.4};  // met only in more than the warning time
  a.north_mps = 0.1;
  EXPECT_FALSE(traffic::is_head_on(a_path, 0.0, a, far_away));
}

TEST(HeadOn, StarboardOffsetWithinTheLaneAndPassedOnceAstern) {
  EXPECT_NEAR(traffic::starboard_offset_m(11.4, 11.4, 55.0), 27.5 - 5.0 - 5.7, 1e-9);
  EXPECT_NEAR(traffic::starboard_offset_m(11.4, 11.4, 500.0), 11.4 + 14.4, 1e-9);  // only as needed
  EXPECT_EQ(traffic::starboard_offset_m(11.4, 11.4, 0.0), 0.0);
  traffic::SeenHull a{0, 0, 0.0, 0, 4.5, 110, 11.4};
  traffic::SeenHull b{-30, 50, M_PI, 0, -4.5, 110, 11.4};
  EXPECT_FALSE(traffic::has_passed(a, b));
  EXPECT_LT(traffic::lateral_offset_m(a, b), 0.0);  // to port
  b.y_m = -120.0;
  EXPECT_TRUE(traffic::has_passed(a, b));
}

TEST(HeadOn, LanesOnTheSameWaterGiveTheMissingSeparationToBoth) {
  // Two tankers (32.2 m beam) need 32.2 + 35.2 = 67.4 m between their centres abeam.
  const double needed_m = traffic::head_on_centres_m(32.2, 32.2);
  EXPECT_NEAR(needed_m, 67.4, 1e-9);
  // Lanes of the two directions 75 m apart (side by side): within the lanes, as before.
  const auto apart = traffic::meeting_offsets(32.2, 50.0, 32.2, 50.0, 75.0);
  EXPECT_NEAR(apart.a_m, 25.0 - 5.0 - 16.1, 1e-9);
  EXPECT_NEAR(apart.b_m, apart.a_m, 1e-9);
  // Both directions on one centre line: 3.9 m each would leave the hulls overlapping; each takes
  // half of what is missing, beyond its lane.
  const auto shared = traffic::meeting_offsets(32.2, 50.0, 32.2, 50.0, 0.0);
  EXPECT_NEAR(shared.a_m + shared.b_m, needed_m, 1e-9);
  EXPECT_NEAR(shared.a_m, shared.b_m, 1e-9);
  // A tug and a feeder 20 m apart: the tug's lane room (16 m) and the feeder's (8.375 m) plus
  // the 20 m leave 41.875 - 44.375 < 0 missing: unchanged.
  const auto close = traffic::meeting_offsets(8.0, 50.0, 23.25, 50.0, 20.0);
  EXPECT_NEAR(close.a_m, 16.0, 1e-9);
  EXPECT_NEAR(close.b_m, 8.375, 1e-9);
  // How far apart the lanes lie: b's southbound lane 75 m west (to a's port), or on a's line.
  pilot::RoutePath north, south_west, south_same;
  north.append_lane("n", 0, 8.0, {{0, 0}, {0, 5000}}, 50.0);
  south_west.append_lane("s", 0, 8.0, {{-75, 5000}, {-75, 0}}, 50.0);
  south_same.append_lane("s", 0, 8.0, {{0, 5000}, {0, 0}}, 50.0);
  EXPECT_NEAR(traffic::lanes_apart_m(north, 2000.0, south_west, 1000.0, 1500.0), 75.0, 1e-9);
  EXPECT_NEAR(traffic::lanes_apart_m(north, 2000.0, south_same, 1000.0, 1500.0), 0.0, 1e-9);
  // b's lane to a's starboard (lanes crossing): counted as the same water.
  pilot::RoutePath south_east;
  south_east.append_lane("s", 0, 8.0, {{75, 5000}, {75, 0}}, 50.0);
  EXPECT_EQ(traffic::lanes_apart_m(north, 2000.0, south_east, 1000.0, 1500.0), 0.0);
}

TEST(RoutePilot, SailsParallelAtTheTrackOffset) {
  const auto type = library_type("inland_motor_cargo");
  const auto path = straight_lane(55.0, 8000.0);
  pilot::RoutePilot pilot(*type);
  vessel::VesselState s;
  s.speed_mps = 4.0;
  s.rpm_starboard = s.rpm_port = type->steady_speed_mps_by_rpm.inverse(4.0);
  pilot.locate(path, s);
  pilot.set_track_offset_m(-15.0);
  const world::Environment env;
  double cross = 0.0;
  for (double t = 0; t < 900; t += 1.0) {
    const auto out = pilot.steer(path, s);
    cross = out.cross_track_m;
    vessel::advance_vessel(*type, out.orders, env, t, 1.0, 0.1, s);
  }
  EXPECT_NEAR(cross, -15.0, 1.5);  // to port of the centre line
  pilot.set_track_offset_m(0.0);
  for (double t = 900; t < 1800; t += 1.0) {
    const auto out = pilot.steer(path, s);
    cross = out.cross_track_m;
    vessel::advance_vessel(*type, out.orders, env, t, 1.0, 0.1, s);
  }
  EXPECT_NEAR(cross, 0.0, 1.5);
}
