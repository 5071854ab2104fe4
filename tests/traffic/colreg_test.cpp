// The open-water rules (COLREG 13-17): closest approach, the situations and who gives way, and
// two coastal feeders crossing at right angles with real pilots and the Nomoto model.
#include "traffic/colreg.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "fleet_on_lanes.h"
#include "seen_hull_at.h"
#include "traffic/open_water_manoeuvres.h"
#include "vessel/hull_clearance.h"

using namespace vw;

namespace {

using fleet_test::seen_hull_at;

}  // namespace

TEST(ClosestApproach, TwoCoursesMeetingAtOnePoint) {
  // a northwards through (0, 1000), b westwards through it: both there after 200 s.
  const auto c =
      traffic::closest_approach(seen_hull_at(0, 0, 0, 5), seen_hull_at(1000, 1000, 270, 5));
  EXPECT_NEAR(c.distance_m, 0.0, 1e-6);
  EXPECT_NEAR(c.time_s, 200.0, 1e-6);
  // Drawing apart: the closest approach lies in the past.
  EXPECT_LT(
      traffic::closest_approach(seen_hull_at(0, 0, 180, 5), seen_hull_at(0, 500, 0, 5)).time_s,
      0.0);
}

TEST(JudgeEncounter, CrossingTheVesselWithTheOtherToStarboardGivesWay) {
  const auto a = seen_hull_at(0, 0, 0, 5);
  const auto from_starboard = traffic::judge_encounter(a, seen_hull_at(1000, 1000, 270, 5));
  EXPECT_EQ(from_starboard.situation, traffic::Situation::crossing);
  EXPECT_TRUE(from_starboard.a_gives_way);
  EXPECT_FALSE(from_starboard.b_gives_way);
  const auto from_port = traffic::judge_encounter(a, seen_hull_at(-1000, 1000, 90, 5));
  EXPECT_EQ(from_port.situation, traffic::Situation::crossing);
  EXPECT_FALSE(from_port.a_gives_way);
  EXPECT_TRUE(from_port.b_gives_way);
}

TEST(JudgeEncounter, HeadOnBothGiveWayOvertakerKeepsClear) {
  const auto head_on =
      traffic::judge_encounter(seen_hull_at(0, 0, 0, 5), seen_hull_at(20, 2000, 180, 5));
  EXPECT_EQ(head_on.situation, traffic::Situation::head_on);
  EXPECT_TRUE(head_on.a_gives_way && head_on.b_gives_way);
  // a comes up from right astern of the slower b.
  const auto overtaking =
      traffic::judge_encounter(seen_hull_at(0, 0, 0, 8), seen_hull_at(10, 800, 0, 4));
  EXPECT_EQ(overtaking.situation, traffic::Situation::overtaking);
  EXPECT_TRUE(overtaking.a_gives_way);
  EXPECT_FALSE(overtaking.b_gives_way);
  // The same, seen from b.
  const auto overtaken =
      traffic::judge_encounter(seen_hull_at(10, 800, 0, 4), seen_hull_at(0, 0, 0, 8));
  EXPECT_TRUE(overtaken.b_gives_way);
  EXPECT_FALSE(overtaken.a_gives_way);
}

TEST(JudgeEncounter, NoSituationWhenTheyPassClearOrFarAhead) {
  // Reciprocal courses on tracks 300 m apart: they pass abeam, clear.
  EXPECT_EQ(
      traffic::judge_encounter(seen_hull_at(0, 0, 0, 5), seen_hull_at(300, 2000, 180, 5)).situation,
      traffic::Situation::none);
  // Crossing, but the closest approach is 20 min away (beyond the look-ahead).
  EXPECT_EQ(traffic::judge_encounter(seen_hull_at(0, 0, 0, 5), seen_hull_at(3000, 3000, 270, 2.5))
                .situation,
            traffic::Situation::none);
}

TEST(SafePassingDistance, VesselsOnCrossingRoutesKeepTheCrossingDistanceWhileHeadingAlike) {
  // A ferry on a northward route, 28 degrees to starboard of it (altering), and a coastal feeder
  // on a north-eastward route, 15 degrees (on its way back to its track): 13 degrees apart, by
  // their headings they would pass abeam, beams and clearance (55 m) apart ...
  const auto ferry = seen_hull_at(0, 0, 28, 10.8, 170.0, 27.0);
  const auto feeder = seen_hull_at(-150, -100, 15, 9.5, 149.0, 23.25);
  const double abeam_m = traffic::safe_passing_distance_m(ferry, feeder);
  EXPECT_LT(abeam_m, 60.0);
  // ... but their routes cross at 45 degrees: the crossing distance, both half lengths and half
  // the longer hull (245 m).
  const double kept_m = traffic::safe_passing_distance_m(ferry, 0.0, feeder, M_PI / 4.0);
  EXPECT_NEAR(kept_m, 0.5 * (170.0 + 149.0) + 85.0, 1e-9);
  // On parallel routes the headings decide, as before.
  EXPECT_NEAR(traffic::safe_passing_distance_m(ferry, 0.0, feeder, 0.0), abeam_m, 1e-9);
}

TEST(GiveWaySpeed, SlowsDownJustEnoughToPassAstern) {
  const auto own = seen_hull_at(0, 0, 0, 5), other = seen_hull_at(1000, 1000, 270, 5);
  const double safe_m = traffic::safe_passing_distance_m(own, other);
  const double v = traffic::give_way_speed_mps(own, other, 5.0, safe_m, 480.0);
  ASSERT_GE(v, 0.0);
  EXPECT_LT(v, 5.0);
  const auto slowed = traffic::closest_approach(seen_hull_at(0, 0, 0, v), other);
  EXPECT_GE(slowed.distance_m, safe_m);
  // A tenth faster would not keep clear.
  EXPECT_LT(traffic::closest_approach(seen_hull_at(0, 0, 0, v + 0.5), other).distance_m, safe_m);
  // Slow, in the other's way: no speed up to 0.5 m/s keeps clear, stopping neither; the other
  // must act. At 5 m/s it would get out of the way.
  EXPECT_LT(traffic::give_way_speed_mps(seen_hull_at(0, 1000, 0, 0.0), other, 0.5, safe_m, 480.0),
            0.0);
  EXPECT_EQ(traffic::give_way_speed_mps(seen_hull_at(0, 1000, 0, 0.0), other, 5.0, safe_m, 480.0),
            5.0);
}

namespace {

struct Crossing {
  double min_hull_clearance_m = 1e9;
  double a_at_crossing_s = -1.0, b_at_crossing_s = -1.0;
  long colreg_encounters = 0;
  double a_max_offset_m = 0.0, a_max_alteration_deg = 0.0, a_min_speed_mps = 1e9;
  double a_final_offset_m = 0.0;
  double b_max_offset_m = 0.0, b_min_speed_mps = 1e9;
};

// Two coastal feeders on straight tracks in open water, a northwards, b westwards from a's
// starboard side; both would reach the crossing at (0, 3000) at the same time.
Crossing feeders_crossing(bool colreg) {
  traffic::BehaviourSettings settings;
  settings.give_way_at_crossings = false;  // the rules of the open water only
  settings.colreg_in_open_water = colreg;
  traffic::TrafficBehaviours behaviours({}, settings);
  fleet_test::Fleet fleet;
  fleet_test::add_feeders_crossing(fleet);
  Crossing c;
  for (double t = 0; t < 700; t += 1.0) {
    fleet.step(behaviours, t, 1.0);
    const auto& a = fleet.at(0);
    const auto& b = fleet.at(1);
    c.min_hull_clearance_m = std::min(c.min_hull_clearance_m,
                                      vessel::hull_clearance_m(*a.type, a.state, *b.type, b.state));
    if (c.a_at_crossing_s < 0 && a.state.y_m >= 3000.0) c.a_at_crossing_s = t;
    c.a_max_offset_m = std::max(c.a_max_offset_m, a.last.cross_track_m);
    c.a_max_alteration_deg = std::max(
        c.a_max_alteration_deg, std::remainder(a.state.heading_rad, 2.0 * M_PI) * 180.0 / M_PI);
    c.a_min_speed_mps = std::min(c.a_min_speed_mps, a.state.speed_mps);
    c.a_final_offset_m = a.last.cross_track_m;
    c.b_max_offset_m = std::max(c.b_max_offset_m, std::abs(b.last.cross_track_m));
    c.b_min_speed_mps = std::min(c.b_min_speed_mps, b.state.speed_mps);
    if (c.b_at_crossing_s < 0 && b.state.x_m <= 0.0) c.b_at_crossing_s = t;
  }
  c.colreg_encounters = behaviours.counters().colreg_encounters;
  return c;
}

}  // namespace

TEST(OpenWaterCrossing, GiveWayVesselPassesAsternOfTheStandOnVessel) {
  const Crossing without = feeders_crossing(false);
  EXPECT_LE(without.min_hull_clearance_m, 0.0);  // they meet at the crossing
  const Crossing with = feeders_crossing(true);
  EXPECT_EQ(with.colreg_encounters, 1);
  EXPECT_GT(with.min_hull_clearance_m, 23.25);  // not even a near miss (the larger beam)
  EXPECT_GT(with.b_at_crossing_s, 0.0);         // the stand-on vessel crosses first
  EXPECT_GT(with.a_at_crossing_s, with.b_at_crossing_s);
  // Rules 8 and 16: a alters course to starboard, substantially, without slowing down much,
  // and is back on its track once past and clear; b (rule 17) keeps its course and speed.
  EXPECT_GT(with.a_max_offset_m, 150.0);
  EXPECT_GT(with.a_max_alteration_deg, 20.0);
  EXPECT_LT(with.a_max_alteration_deg, 60.0);
  EXPECT_GT(with.a_min_speed_mps, 8.0);
  EXPECT_LT(std::abs(with.a_final_offset_m), 20.0);
  EXPECT_LT(with.b_max_offset_m, 10.0);
  EXPECT_NEAR(with.b_min_speed_mps, without.b_min_speed_mps, 0.05);
}

namespace {

// The two feeders of add_feeders_crossing judged once by the manoeuvres alone, with no
// encounter in hand (as if the encounter rules had not seen them): which of them act.
std::pair<bool, bool> act_as_last_resort(double b_start_m) {
  fleet_test::Fleet fleet;
  fleet.add("a", "coastal_feeder", fleet_test::straight_north("north", 0.0, 8000.0, 300.0), 300.0,
            9.5);
  pilot::RoutePath west;
  west.append_lane("west", 0, 10.0, {{3000.0, 3000.0}, {-5000.0, 3000.0}}, 300.0);
  fleet.add("b", "coastal_feeder", west, b_start_m, 9.5);
  traffic::OpenWaterManoeuvres manoeuvres;
  const auto vessels = fleet.seen();
  manoeuvres.judge(vessels, {{1}, {0}}, {}, {2000.0, 2000.0}, {}, traffic::ColregSettings{}, 480.0);
  return {manoeuvres.altering("a"), manoeuvres.altering("b")};
}

}  // namespace

TEST(OpenWaterLastResort, BothActWhenTheyWouldMeetSoonWithNoEncounterInHand) {
  // Both at the crossing after 284 s: within the 300 s of rule 17 b, so both act, roles or not.
  const auto [a_acts, b_acts] = act_as_last_resort(300.0);
  EXPECT_TRUE(a_acts);
  EXPECT_TRUE(b_acts);
  // b 2 km farther along: it crosses a's track long before a gets there; nobody acts.
  const auto [a_clear, b_clear] = act_as_last_resort(2300.0);
  EXPECT_FALSE(a_clear);
  EXPECT_FALSE(b_clear);
}

TEST(RejudgedEngagement, ACrossingTurnedIntoOvertakingMakesTheOvertakingVesselGiveWay) {
  // a northwards; b was on a's starboard bow when the crossing began (a gave way) and is now on
  // its starboard quarter, 135 deg off a's heading, closing at 10 m/s: it overtakes a.
  const auto a = seen_hull_at(0, 0, 0, 5);
  const auto b = seen_hull_at(400, -400, 330, 10);
  traffic::ColregEncounter crossing;
  crossing.situation = traffic::Situation::crossing;
  crossing.a_gives_way = true;
  crossing.cpa = traffic::closest_approach(a, b);
  ASSERT_GT(crossing.cpa.time_s, 0.0);
  const auto now = traffic::rejudged_engagement(crossing, a, b);
  EXPECT_EQ(now.situation, traffic::Situation::overtaking);
  EXPECT_FALSE(now.a_gives_way);
  EXPECT_TRUE(now.b_gives_way);
  // b still forward of 22.5 deg abaft a's beam (abeam): the crossing and its roles stay.
  const auto abeam = seen_hull_at(400, 0, 330, 10);
  crossing.cpa = traffic::closest_approach(a, abeam);
  const auto kept = traffic::rejudged_engagement(crossing, a, abeam);
  EXPECT_EQ(kept.situation, traffic::Situation::crossing);
  EXPECT_TRUE(kept.a_gives_way);
  EXPECT_FALSE(kept.b_gives_way);
  // An overtaking stays one, with its roles, whatever the bearing does after (rule 13 d).
  traffic::ColregEncounter overtaking = crossing;
  overtaking.situation = traffic::Situation::overtaking;
  overtaking.cpa = traffic::closest_approach(a, b);
  const auto still = traffic::rejudged_engagement(overtaking, a, b);
  EXPECT_EQ(still.situation, traffic::Situation::overtaking);
  EXPECT_TRUE(still.a_gives_way);
}

namespace {

// One vessel of a hand-set step for TrafficBehaviours::decide, on a straight lane of its own.
struct HandSet {
  std::string id;
  std::shared_ptr<const vessel::VesselType> type;
  pilot::RoutePath path;
  std::vector<std::pair<std::string, int>> route_edges;
  std::vector<double> edge_lengths_m{40000.0};
  vessel::VesselState state;

  HandSet(std::string vessel_id, const std::string& type_name, double x_m, double y_m,
          double heading_deg, double speed_mps)
      : id(std::move(vessel_id)), type(fleet_test::library_type(type_name)) {
    const double h = heading_deg * M_PI / 180.0;
    const double ex = std::sin(h), ey = std::cos(h);
    path.append_lane(
        id + "_lane", 0, 12.0,
        {{x_m - 20000.0 * ex, y_m - 20000.0 * ey}, {x_m + 20000.0 * ex, y_m + 20000.0 * ey}},
        300.0);
    route_edges.emplace_back(id + "_lane", 0);
    state.x_m = x_m;
    state.y_m = y_m;
    state.heading_rad = h;
    state.speed_mps = speed_mps;
    state.ground_east_mps = speed_mps * ex;
    state.ground_north_mps = speed_mps * ey;
  }
  traffic::EncounterVessel seen() const {
    return {&id,   type.get(), &state, &route_edges, &edge_lengths_m, 0, 20000.0,
            &path, 20000.0,    0.0,    false};
  }
};

}  // namespace

TEST(OpenWaterRoles, ACrossingThatTurnsIntoOvertakingIsJudgedAgain) {
  traffic::BehaviourSettings settings;
  settings.give_way_at_crossings = false;  // the rules of the open water only
  traffic::TrafficBehaviours behaviours({}, settings);
  // The judgement at step 0: b, a ferry, on the feeder a's starboard bow (66 deg), both at
  // (0, 2000) after 210 s: a crossing, a gives way.
  const HandSet a("a", "coastal_feeder", 0.0, 0.0, 0.0, 9.5);
  const HandSet b_bow("b", "ferry", 1969.0, 863.0, 300.0, 10.8);
  behaviours.decide({a.seen(), b_bow.seen()}, 0.0, 1.0);
  ASSERT_EQ(behaviours.explain("a", "b"), "colreg_crossing");
  // By the next judgement (every 5 steps) b has come round onto a's starboard quarter, 135 deg
  // off a's heading, and closes from there at 10.8 m/s: it now overtakes a.
  const HandSet b_quarter("b", "ferry", 600.0, -600.0, 345.0, 10.8);
  for (int step = 1; step <= 5; ++step) behaviours.decide({a.seen(), b_quarter.seen()}, step, 1.0);
  EXPECT_EQ(behaviours.explain("a", "b"), "colreg_overtaking");
}
