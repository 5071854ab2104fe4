// COLREG rule 19: the safe speed as a function of the visibility, and a crossing in fog where
// the vessel that would stand on in clear weather acts too.
#include "traffic/restricted_visibility.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fleet_on_lanes.h"
#include "traffic/vessel_spacing.h"
#include "vessel/hull_clearance.h"

using namespace vw;

namespace {

constexpr double kNauticalMile_m = 1852.0;

}  // namespace

TEST(SafeSpeed, StopsWithinHalfTheVisibilityAndGrowsWithIt) {
  const traffic::RestrictedVisibilitySettings s;
  for (const char* name : {"coastal_feeder", "tanker", "tug", "ferry", "inland_motor_cargo"}) {
    SCOPED_TRACE(name);
    const auto type = fleet_test::library_type(name);
    const double free_mps = type->service_speed_mps;
    double previous_mps = 0.0;
    for (double visibility_m : {100.0, 500.0, 1000.0, 2000.0, 3000.0, 3700.0}) {
      const double v = traffic::safe_speed_mps(*type, visibility_m, free_mps, s);
      EXPECT_GE(v, previous_mps);  // more visibility, never slower
      EXPECT_GE(v, std::min(s.steerage_way_mps, free_mps));
      EXPECT_LE(v, free_mps);
      // Above steerage way the stop fits into half the visibility, a little faster would not.
      if (v > s.steerage_way_mps && v < free_mps) {
        EXPECT_LE(traffic::stopping_distance_m(*type, v), 0.5 * visibility_m);
        EXPECT_GT(traffic::stopping_distance_m(*type, v + 0.05), 0.5 * visibility_m);
      }
      previous_mps = v;
    }
    // Two nautical miles and more: not restricted, the free speed.
    EXPECT_EQ(traffic::safe_speed_mps(*type, 2.0 * kNauticalMile_m + 1.0, free_mps, s), free_mps);
    // In dense fog steerage way is the floor.
    EXPECT_EQ(traffic::safe_speed_mps(*type, 50.0, free_mps, s), std::min(1.5, free_mps));
  }
}

namespace {

struct FogCrossing {
  double min_hull_clearance_m = 1e9;
  double a_max_offset_m = 0.0, b_max_offset_m = 0.0;
  // Once slowed down to the safe speed (the speed lag takes minutes): the most after that.
  double a_max_speed_late_mps = 1e9, b_max_speed_late_mps = 1e9;
  long restricted_steps = 0;
};

// The two coastal feeders of colreg_test.cpp: a northwards, b westwards from a's starboard side,
// both bound for the crossing at (0, 3000) at the same time.
FogCrossing feeders_crossing(double visibility_m, double safe_mps = 0.0) {
  traffic::BehaviourSettings settings;
  settings.give_way_at_crossings = false;  // the rules of the open water only
  traffic::TrafficBehaviours behaviours({}, settings);
  behaviours.set_visibility_m(visibility_m);
  fleet_test::Fleet fleet;
  fleet_test::add_feeders_crossing(fleet);
  FogCrossing c;
  for (double t = 0; t < 1500; t += 1.0) {
    fleet.step(behaviours, t, 1.0);
    const auto& a = fleet.at(0);
    const auto& b = fleet.at(1);
    if (a.arrived || b.arrived) break;
    c.min_hull_clearance_m = std::min(c.min_hull_clearance_m,
                                      vessel::hull_clearance_m(*a.type, a.state, *b.type, b.state));
    c.a_max_offset_m = std::max(c.a_max_offset_m, a.last.cross_track_m);
    c.b_max_offset_m = std::max(c.b_max_offset_m, b.last.cross_track_m);
    for (const auto& [v, most] :
         {std::pair{&a, &c.a_max_speed_late_mps}, std::pair{&b, &c.b_max_speed_late_mps}}) {
      if (*most > 1e8 && v->state.speed_mps <= safe_mps + 0.05) *most = 0.0;
      if (*most < 1e8) *most = std::max(*most, v->state.speed_mps);
    }
  }
  c.restricted_steps = behaviours.counters().restricted_visibility_steps;
  return c;
}

}  // namespace

TEST(FogCrossing, BothVesselsSlowDownAndAlterToStarboard) {
  const FogCrossing clear = feeders_crossing(1e300);
  EXPECT_EQ(clear.restricted_steps, 0);
  EXPECT_LT(clear.b_max_offset_m, 10.0);  // clear weather: b stands on (colreg_test.cpp)
  const double visibility_m = 1000.0;
  const auto feeder = fleet_test::library_type("coastal_feeder");
  const double safe_mps =
      traffic::safe_speed_mps(*feeder, visibility_m, 9.5, traffic::RestrictedVisibilitySettings{});
  ASSERT_LT(safe_mps, 9.5);
  const FogCrossing fog = feeders_crossing(visibility_m, safe_mps);
  EXPECT_GT(fog.restricted_steps, 0);
  // Both slow down to the safe speed and stay there; neither stands on: both alter
  // to starboard, and they pass clear (more than the larger beam).
  EXPECT_LE(fog.a_max_speed_late_mps, safe_mps + 0.05);
  EXPECT_LE(fog.b_max_speed_late_mps, safe_mps + 0.05);
  EXPECT_GT(fog.a_max_offset_m, 50.0);
  EXPECT_GT(fog.b_max_offset_m, 50.0);
  EXPECT_GT(fog.min_hull_clearance_m, 23.25);
}
