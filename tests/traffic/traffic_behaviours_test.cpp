// Overtaking and head-on encounters with real pilots and the Nomoto model on hand-made lanes.
#include "traffic/traffic_behaviours.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fleet_on_lanes.h"
#include "vessel/hull_clearance.h"

using namespace vw;

namespace {

pilot::RoutePath straight_south(const std::string& edge, double x_m, double length_m,
                                double width_m) {
  pilot::RoutePath p;
  p.append_lane(edge, 0, 10.0, {{x_m, length_m}, {x_m, 0.0}}, width_m);
  return p;
}

struct Meeting {
  double passing_distance_m = 1e9;  // centre to centre when abeam
  double b_east_of_a_m = 0.0;       // when abeam (a heads north: negative is a's port side)
  double min_hull_clearance_m = 1e9;
  long head_on_encounters = 0;
  long colreg_encounters = 0;
};

// Two inland motor cargo ships on the same 100 m wide fairway, one northbound, one southbound.
Meeting meet(bool keep_to_starboard) {
  traffic::BehaviourSettings settings;
  settings.head_on = keep_to_starboard;
  settings.colreg_in_open_water = keep_to_starboard;  // its head-on rule would see them too
  traffic::TrafficBehaviours behaviours({}, settings);
  fleet_test::Fleet fleet;
  fleet.add("a", "inland_motor_cargo",
            fleet_test::straight_north("fairway_north", 0.0, 8000.0, 100.0), 500.0, 4.0);
  fleet.add("b", "inland_motor_cargo", straight_south("fairway_south", 0.0, 8000.0, 100.0), 500.0,
            4.0);
  Meeting m;
  double best_dy = 1e9;
  for (double t = 0; t < 1500; t += 1.0) {
    fleet.step(behaviours, t, 1.0);
    const auto& a = fleet.at(0);
    const auto& b = fleet.at(1);
    m.min_hull_clearance_m = std::min(m.min_hull_clearance_m,
                                      vessel::hull_clearance_m(*a.type, a.state, *b.type, b.state));
    const double dy = std::abs(a.state.y_m - b.state.y_m);
    if (dy < best_dy) {
      best_dy = dy;
      m.passing_distance_m = std::abs(b.state.x_m - a.state.x_m);
      m.b_east_of_a_m = b.state.x_m - a.state.x_m;
    }
  }
  m.head_on_encounters = behaviours.counters().head_on_encounters;
  m.colreg_encounters = behaviours.counters().colreg_encounters;
  return m;
}

struct Pass {
  long started = 0, completed = 0;
  double min_hull_clearance_m = 1e9;
  double overtaker_cross_minus_leader_when_abeam_m = 0.0;
  double overtaker_ahead_at_end_m = 0.0;
};

// A tug (5.5 m/s) comes up behind an inland motor cargo ship (4.5 m/s) on a straight lane.
Pass tug_behind_cargo(double lane_width_m) {
  traffic::TrafficBehaviours behaviours;
  fleet_test::Fleet fleet;
  fleet.add("cargo", "inland_motor_cargo",
            fleet_test::straight_north("river", 0.0, 12000.0, lane_width_m), 1500.0, 4.5);
  fleet.add("tug", "tug", fleet_test::straight_north("river", 0.0, 12000.0, lane_width_m), 1000.0,
            5.5);
  Pass p;
  double best_abeam = 1e9;
  for (double t = 0; t < 1500; t += 1.0) {  // both still under way at the end
    fleet.step(behaviours, t, 1.0);
    const auto& cargo = fleet.at(0);
    const auto& tug = fleet.at(1);
    p.min_hull_clearance_m =
        std::min(p.min_hull_clearance_m,
                 vessel::hull_clearance_m(*cargo.type, cargo.state, *tug.type, tug.state));
    const double abeam = std::abs(tug.last.along_m - cargo.last.along_m);
    if (abeam < best_abeam) {
      best_abeam = abeam;
      p.overtaker_cross_minus_leader_when_abeam_m =
          tug.last.cross_track_m - cargo.last.cross_track_m;
    }
    p.overtaker_ahead_at_end_m = tug.last.along_m - cargo.last.along_m;
  }
  p.started = behaviours.counters().overtakings_started;
  p.completed = behaviours.counters().overtakings_completed;
  return p;
}

}  // namespace

TEST(HeadOnEncounter, BothKeepToStarboardAndPassPortToPort) {
  const Meeting without = meet(false);
  const Meeting with = meet(true);
  // Without the behaviour both sail down the centre line into each other.
  EXPECT_LT(without.passing_distance_m, 5.0);
  EXPECT_LE(without.min_hull_clearance_m, 0.0);
  EXPECT_EQ(without.head_on_encounters, 0);
  // With it the passing distance grows beyond both beams plus the passing clearance (on a lane
  // this wide the open-water rule sees them first, 4 km apart; they are then apart when the
  // fairway's rule would look, 1.5 km) ...
  EXPECT_EQ(without.colreg_encounters, 0);
  EXPECT_EQ(with.head_on_encounters + with.colreg_encounters, 1);
  EXPECT_GT(with.passing_distance_m, without.passing_distance_m + 40.0);
  EXPECT_GT(with.min_hull_clearance_m, 11.4);  // no near miss
  // ... and the southbound ship is on the northbound ship's port (west) side: port to port.
  EXPECT_LT(with.b_east_of_a_m, -40.0);
}

// Two tankers (183 x 32.2 m) meet on a 50 m fairway whose two directions share one centre line
// (a net laying both lanes on the edge's line, as tests/radar/data/US4MD81M_small_craft.net.xml
// does): within their lanes each could keep only 3.9 m to starboard, and the hulls would touch.
TEST(HeadOnEncounter, HullsTooWideForTheSharedLaneStillPassClear) {
  traffic::TrafficBehaviours behaviours;  // lanes under 100 m: no open-water rules
  fleet_test::Fleet fleet;
  fleet.add("a", "tanker", fleet_test::straight_north("north", 0.0, 9000.0, 50.0), 500.0, 7.0);
  fleet.add("b", "tanker", straight_south("south", 0.0, 9000.0, 50.0), 500.0, 7.0);
  double min_clearance_m = 1e9, b_east_of_a_abeam_m = 0.0, best_dy = 1e9;
  for (double t = 0; t < 900; t += 1.0) {
    fleet.step(behaviours, t, 1.0);
    const auto& a = fleet.at(0);
    const auto& b = fleet.at(1);
    min_clearance_m =
        std::min(min_clearance_m, vessel::hull_clearance_m(*a.type, a.state, *b.type, b.state));
    const double dy = std::abs(a.state.y_m - b.state.y_m);
    if (dy < best_dy) {
      best_dy = dy;
      b_east_of_a_abeam_m = b.state.x_m - a.state.x_m;
    }
  }
  EXPECT_EQ(behaviours.counters().head_on_encounters, 1);
  EXPECT_LT(best_dy, 50.0);               // they did meet
  EXPECT_LT(b_east_of_a_abeam_m, -50.0);  // port to port, well apart
  EXPECT_GT(min_clearance_m, 20.0);       // before: the hulls overlapped
}

TEST(Overtaking, TugPassesCargoShipToPortWhereTheLaneIsWide) {
  const Pass p = tug_behind_cargo(55.0);
  EXPECT_EQ(p.started, 1);
  EXPECT_EQ(p.completed, 1);
  EXPECT_LT(p.overtaker_cross_minus_leader_when_abeam_m, -20.0);  // on the cargo ship's port side
  EXPECT_GT(p.min_hull_clearance_m, 11.4);                        // no near miss
  EXPECT_GT(p.overtaker_ahead_at_end_m, 100.0);                   // it got past
}

TEST(Overtaking, TugFollowsInANarrowCanal) {
  const Pass p = tug_behind_cargo(40.0);
  EXPECT_EQ(p.started, 0);
  EXPECT_LT(p.overtaker_ahead_at_end_m, -100.0);  // still behind
  EXPECT_GT(p.min_hull_clearance_m, 0.0);         // and kept its distance
}

namespace {

struct Crossing {
  double min_hull_clearance_m = 1e9;
  double main_at_crossing_s = -1.0, arm_at_crossing_s = -1.0;
  long give_way_steps = 0;
};

// A ship on the main fairway (northwards through (0, 2000)) and one coming out of a side arm from
// the west, across it onto an edge eastwards: both would reach the crossing at the same time.
Crossing cross(bool give_way) {
  traffic::BehaviourSettings settings;
  settings.give_way_at_crossings = give_way;
  settings.colreg_in_open_water = false;  // the along-route rule alone (colreg_test.cpp)
  traffic::TrafficBehaviours behaviours({}, settings);
  fleet_test::Fleet fleet;
  fleet.add("main", "inland_motor_cargo", fleet_test::straight_north("main", 0.0, 5000.0, 55.0),
            200.0, 4.5);
  pilot::RoutePath arm;
  arm.append_lane("arm", 0, 10.0, {{-2000.0, 2000.0}, {-60.0, 2000.0}}, 40.0);
  arm.append_lane("east", 0, 10.0, {{60.0, 2000.0}, {3000.0, 2000.0}}, 40.0);
  fleet.add("arm", "inland_motor_cargo", arm, 200.0, 4.5);
  Crossing c;
  for (double t = 0; t < 1200; t += 1.0) {
    fleet.step(behaviours, t, 1.0);
    const auto& m = fleet.at(0);
    const auto& a = fleet.at(1);
    c.min_hull_clearance_m = std::min(c.min_hull_clearance_m,
                                      vessel::hull_clearance_m(*m.type, m.state, *a.type, a.state));
    if (c.main_at_crossing_s < 0 && m.state.y_m >= 2000.0) c.main_at_crossing_s = t;
    if (c.arm_at_crossing_s < 0 && a.state.x_m >= 0.0) c.arm_at_crossing_s = t;
  }
  c.give_way_steps = behaviours.counters().give_way_steps;
  return c;
}

}  // namespace

TEST(GiveWay, VesselOutOfASideArmLetsTheFairwayTrafficPass) {
  const Crossing without = cross(false);
  EXPECT_LE(without.min_hull_clearance_m, 0.0);  // they meet at the crossing
  const Crossing with = cross(true);
  EXPECT_GT(with.give_way_steps, 0);
  EXPECT_GT(with.min_hull_clearance_m, 11.4);                  // not even a near miss
  EXPECT_GT(with.arm_at_crossing_s, with.main_at_crossing_s);  // the fairway vessel first
  EXPECT_GT(with.main_at_crossing_s, 0.0);
}

namespace {

struct AbeamAhead {
  bool abeam = false;            // the pass reached the overtaker abeam, just ahead
  double overtaker_cap_mps = 0;  // their speed caps with a stopped vessel close ahead
  double overtaken_cap_mps = 0;
  double overtaker_speed_mps = 0, overtaken_speed_mps = 0;
};

// A recreational craft overtakes a tug on a 50 m lane (the coastal surveillance scenario's
// columns); once it is abeam with its midships just ahead, a stopped tug 100 m ahead of both.
AbeamAhead pass_with_a_vessel_ahead() {
  traffic::TrafficBehaviours behaviours;
  fleet_test::Fleet fleet;
  fleet.add("tug", "tug", fleet_test::straight_north("lane", 0.0, 8000.0, 50.0), 1000.0, 3.0);
  fleet.add("yacht", "recreational", fleet_test::straight_north("lane", 0.0, 8000.0, 50.0), 850.0,
            6.0);
  AbeamAhead r;
  double t = 0.0;
  for (; t < 600.0 && !r.abeam; t += 1.0) {
    fleet.step(behaviours, t, 1.0);
    const auto& tug = fleet.at(0);
    const auto& yacht = fleet.at(1);
    const double ahead_m = yacht.last.along_m - tug.last.along_m;
    const double lateral_gap_m =
        std::abs(yacht.last.cross_track_m - tug.last.cross_track_m) - 0.5 * (8.0 + 4.0);
    r.abeam = ahead_m > 0.0 && ahead_m < 5.0 && lateral_gap_m > 8.0;
  }
  if (!r.abeam) return r;
  const double front_m = std::max(fleet.at(0).last.along_m, fleet.at(1).last.along_m);
  fleet.add("stopped", "tug", fleet_test::straight_north("lane", 0.0, 8000.0, 50.0),
            front_m + 100.0, 0.0);
  const auto orders = behaviours.decide(fleet.seen(), t, 1.0);
  r.overtaken_cap_mps = orders[0].speed_cap_mps;
  r.overtaker_cap_mps = orders[1].speed_cap_mps;
  r.overtaken_speed_mps = fleet.at(0).state.speed_mps;
  r.overtaker_speed_mps = fleet.at(1).state.speed_mps;
  return r;
}

}  // namespace

// Abeam of each other in a pass neither follows the other; both keep their distance to the
// vessel ahead (before, the one whose nearest vessel ahead was its partner sailed free and ran
// into it: 19 collisions in the coastal surveillance scenario's first 10 minutes).
TEST(Overtaking, BothKeepDistanceToTheVesselAheadWhileAbeam) {
  const AbeamAhead r = pass_with_a_vessel_ahead();
  ASSERT_TRUE(r.abeam);
  EXPECT_LT(r.overtaken_cap_mps, r.overtaken_speed_mps - 0.5);
  EXPECT_LT(r.overtaker_cap_mps, r.overtaker_speed_mps - 0.5);
}

namespace {

// A lane through a junction at the origin, in from `length_m` before it on a course of
// `course_deg` and out on the same course (the junction's connector crosses the origin).
pilot::RoutePath through_junction(const std::string& name, double course_deg, double length_m) {
  const double e = std::sin(course_deg * M_PI / 180.0), n = std::cos(course_deg * M_PI / 180.0);
  pilot::RoutePath p;
  p.append_lane(name + "_in", 0, 10.0, {{-length_m * e, -length_m * n}, {-20.0 * e, -20.0 * n}},
                50.0);
  p.append_lane(name + "_out", 0, 10.0, {{20.0 * e, 20.0 * n}, {length_m * e, length_m * n}}, 50.0);
  return p;
}

struct JunctionCrossing {
  double min_hull_clearance_m = 1e9;  // of every pair
  double north_at_point_s = -1.0;     // when the midships is past the crossing
  double south_east_at_point_s = -1.0;
  // The south-eastbound craft's bow before the crossing (along its path) when the northbound
  // one's stern passes it; its least speed.
  double south_east_bow_short_m = -1e9;
  double south_east_min_speed_mps = 1e9;
  double follower_min_clearance_m = 1e9;  // the craft behind it, to it
};

// Two recreational craft (12 x 4 m, 6 m/s) whose lanes cross in a junction at 130° (the chart
// net's junction turns where the columns met): "north" gets there 1 s before "south_east", too
// close for both; a third craft follows "south_east" on its lane 100 m behind.
JunctionCrossing cross_at_junction(bool give_way) {
  traffic::BehaviourSettings settings;
  settings.give_way_at_crossings = give_way;
  settings.colreg_in_open_water = false;
  traffic::TrafficBehaviours behaviours({}, settings);
  fleet_test::Fleet fleet;
  constexpr double kLength_m = 3000.0;
  fleet.add("north", "recreational", through_junction("north", 0.0, kLength_m), kLength_m - 600.0,
            6.0);
  fleet.add("south_east", "recreational", through_junction("south_east", 130.0, kLength_m),
            kLength_m - 606.0, 6.0);
  fleet.add("x_follower", "recreational", through_junction("south_east", 130.0, kLength_m),
            kLength_m - 706.0, 6.0);
  JunctionCrossing c;
  for (double t = 0; t < 300; t += 1.0) {
    fleet.step(behaviours, t, 1.0);
    for (std::size_t i = 0; i < fleet.size(); ++i) {
      for (std::size_t j = i + 1; j < fleet.size(); ++j) {
        const auto& a = fleet.at(i);
        const auto& b = fleet.at(j);
        c.min_hull_clearance_m = std::min(
            c.min_hull_clearance_m, vessel::hull_clearance_m(*a.type, a.state, *b.type, b.state));
      }
    }
    const auto& n = fleet.at(0);
    const auto& se = fleet.at(1);
    const auto& f = fleet.at(2);
    c.follower_min_clearance_m = std::min(
        c.follower_min_clearance_m, vessel::hull_clearance_m(*se.type, se.state, *f.type, f.state));
    if (c.north_at_point_s < 0 && n.last.along_m >= kLength_m) c.north_at_point_s = t;
    if (c.south_east_at_point_s < 0 && se.last.along_m >= kLength_m) c.south_east_at_point_s = t;
    if (c.south_east_bow_short_m == -1e9 && n.last.along_m - 0.5 * n.type->length_m >= kLength_m)
      c.south_east_bow_short_m = kLength_m - (se.last.along_m + 0.5 * se.type->length_m);
    c.south_east_min_speed_mps = std::min(c.south_east_min_speed_mps, se.state.speed_mps);
  }
  return c;
}

}  // namespace

TEST(GiveWay, YielderHoldsShortOfTheJunctionCrossingUntilTheOtherIsThrough) {
  const JunctionCrossing without = cross_at_junction(false);
  EXPECT_LE(without.min_hull_clearance_m, 0.0);  // the two touch in the junction
  const JunctionCrossing with = cross_at_junction(true);
  EXPECT_GT(with.min_hull_clearance_m, 4.0);  // not even a near miss (the larger beam)
  ASSERT_GT(with.north_at_point_s, 0.0);
  EXPECT_GT(with.south_east_at_point_s, with.north_at_point_s);  // the first there goes first
  // Held short: when the other's stern is past the point, the yielder's bow is still more than
  // the other's half beam off its path (2 m / sin 130° ≈ 2.6 m) before the point.
  EXPECT_GT(with.south_east_bow_short_m, 2.6);
  EXPECT_LT(with.south_east_min_speed_mps, 4.0);   // it slowed down for it
  EXPECT_GT(with.follower_min_clearance_m, 12.0);  // the craft behind keeps its distance
}

namespace {

struct HeldShortThenSet {
  double yielder_cap_mps = 0.0;  // both caps at the second look, the yielder's bow in the zone
  double other_cap_mps = 0.0;
};

// Two tugs (25 x 8 m) whose lanes cross at right angles in a junction: "east" is held short of
// the crossing at 0.2 m/s, its bow 30 m off the conflict zone, while "north" comes at 3 m/s,
// 150 m off. Then (as a current would) "east" is found with its bow `east_in_zone_m` into the
// zone, and "north" 49 m off it, too close to stop at 3 m/s.
HeldShortThenSet set_into_the_zone(double east_in_zone_m) {
  traffic::BehaviourSettings settings;
  settings.colreg_in_open_water = false;
  traffic::TrafficBehaviours behaviours({}, settings);
  constexpr double kLength_m = 3000.0;
  // The zone along each path: the point ± (half beams + the crossing margin, larger beam +
  // 15 m) at 90°; a midships half a hull behind the bow.
  constexpr double kZoneEntry_m = kLength_m - (4.0 + 4.0 + 8.0 + 15.0), kHalfHull_m = 12.5;
  auto look = [&](double east_bow_to_entry_m, double north_bow_to_entry_m, double t_s) {
    fleet_test::Fleet fleet;
    fleet.add("east", "tug", through_junction("east", 90.0, kLength_m),
              kZoneEntry_m - kHalfHull_m - east_bow_to_entry_m, 0.2);
    fleet.add("north", "tug", through_junction("north", 0.0, kLength_m),
              kZoneEntry_m - kHalfHull_m - north_bow_to_entry_m, 3.0);
    return behaviours.decide(fleet.seen(), t_s, 1.0);
  };
  const auto first = look(30.0, 150.0, 0.0);
  EXPECT_LT(first[0].speed_cap_mps, 3.0);  // "east" gives way: it would get there later
  EXPECT_GT(first[1].speed_cap_mps, 100.0);
  const auto second = look(-east_in_zone_m, 49.0, 1.0);
  return {second[0].speed_cap_mps, second[1].speed_cap_mps};
}

}  // namespace

// Set a metre into the zone's margin, the yielder stops there and the other, which could no
// longer stop short, passes clear; deeper in, past half the margin, it would block the other's
// way: it goes on through and the other holds short.
TEST(GiveWay, YielderSetIntoTheZonesMarginStopsThereDeeperInItGoesThrough) {
  const HeldShortThenSet margin = set_into_the_zone(1.0);
  EXPECT_DOUBLE_EQ(margin.yielder_cap_mps, 0.0);
  EXPECT_GT(margin.other_cap_mps, 100.0);
  const HeldShortThenSet deeper = set_into_the_zone(15.0);
  EXPECT_GT(deeper.yielder_cap_mps, 100.0);
  EXPECT_LT(deeper.other_cap_mps, 3.0);
}

namespace {

// The cap a recreational craft gets behind a tug (25 m) crawling at 0.2 m/s on a straight lane,
// its bow `gap_m` short of the tug's stern, at `own_mps` through the water.
double cap_behind_crawling_tug(double gap_m, double own_mps) {
  traffic::BehaviourSettings settings;
  settings.colreg_in_open_water = false;
  traffic::TrafficBehaviours behaviours({}, settings);
  fleet_test::Fleet fleet;
  const double tug_midships_m = 1000.0;
  fleet.add("tug", "tug", fleet_test::straight_north("north", 0.0, 3000.0, 60.0), tug_midships_m,
            0.2);
  const double craft_m = fleet_test::library_type("recreational")->length_m;
  const double tug_m = fleet_test::library_type("tug")->length_m;
  fleet.add("craft", "recreational", fleet_test::straight_north("north", 0.0, 3000.0, 60.0),
            tug_midships_m - 0.5 * tug_m - gap_m - 0.5 * craft_m, own_mps);
  return behaviours.decide(fleet.seen(), 0.0, 1.0)[1].speed_cap_mps;
}

}  // namespace

// A crawling follower set within half its least clearance (half its length) of its leader backs
// off, whatever the leader's speed: otherwise wind or current setting it more than the leader
// holds it there, nose to tail (the queues of the 20-site hour, the structures demo's). Farther
// off, or under way (where the regular cap stops it), it is not sent astern.
TEST(Following, CrawlingFollowerTooCloseInLineBacksOff) {
  EXPECT_LT(cap_behind_crawling_tug(1.0, 0.3), -0.1);
  EXPECT_LT(cap_behind_crawling_tug(1.0, 0.3), cap_behind_crawling_tug(3.0, 0.3));  // the closer
  EXPECT_GE(cap_behind_crawling_tug(1.0, 0.3), -0.3);                               // at most 0.3
  EXPECT_GE(cap_behind_crawling_tug(20.0, 0.3), 0.0);  // outside the least gap: the regular cap
  EXPECT_GE(cap_behind_crawling_tug(1.0, 3.0), 0.0);   // under way: the regular cap (0 here)
}
