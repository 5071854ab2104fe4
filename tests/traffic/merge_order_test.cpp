// Merging (issue 19): two routes running onto the same lane at a shallow angle, with real
// pilots and the Nomoto model on hand-made lanes; the merge point and converging stretch.
#include "traffic/merge_order.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fleet_on_lanes.h"
#include "traffic/traffic_behaviours.h"
#include "vessel/hull_clearance.h"

using namespace vw;

namespace {

constexpr double kMergeDeg = 20.0;

// A lane into the merge point (0, 0) on a course of `course_deg`, from `length_m` before it,
// then the common lane northwards.
pilot::RoutePath into_merge(const std::string& edge, double course_deg, double length_m) {
  const double e = std::sin(course_deg * M_PI / 180.0), n = std::cos(course_deg * M_PI / 180.0);
  pilot::RoutePath p;
  p.append_lane(edge, 0, 10.0, {{-length_m * e, -length_m * n}, {0.0, 0.0}}, 50.0);
  p.append_lane("common", 0, 10.0, {{0.0, 0.0}, {0.0, 4000.0}}, 50.0);
  return p;
}

struct Merge {
  double min_hull_clearance_m = 1e9;
  double through_at_merge_s = -1.0;  // midships past the merge point
  double joining_at_merge_s = -1.0;
  double gap_when_joining_merges_m = -1.0;  // along the common lane, stern to bow
};

// Two recreational craft (12 x 4 m, 6 m/s) 400 m before a 20° merge: "through" keeps its
// course onto the common lane, "joining" turns onto it, its bow 10 m nearer the merge point.
Merge merge(bool give_way) {
  traffic::BehaviourSettings settings;
  settings.give_way_at_crossings = give_way;
  settings.colreg_in_open_water = false;
  traffic::TrafficBehaviours behaviours({}, settings);
  fleet_test::Fleet fleet;
  constexpr double kIn_m = 3000.0;
  fleet.add("through", "recreational", into_merge("main", 0.0, kIn_m), kIn_m - 400.0, 6.0);
  fleet.add("joining", "recreational", into_merge("arm", kMergeDeg, kIn_m), kIn_m - 390.0, 6.0);
  Merge m;
  for (double t = 0; t < 400; t += 1.0) {
    fleet.step(behaviours, t, 1.0);
    const auto& through = fleet.at(0);
    const auto& joining = fleet.at(1);
    m.min_hull_clearance_m = std::min(
        m.min_hull_clearance_m,
        vessel::hull_clearance_m(*through.type, through.state, *joining.type, joining.state));
    if (m.through_at_merge_s < 0 && through.last.along_m >= kIn_m) m.through_at_merge_s = t;
    if (m.joining_at_merge_s < 0 && joining.last.along_m >= kIn_m) {
      m.joining_at_merge_s = t;
      m.gap_when_joining_merges_m = through.last.along_m - joining.last.along_m - 12.0;
    }
  }
  return m;
}

}  // namespace

TEST(MergeOrder, TheMergePointIsWhereTwoLanesRunOntoOne) {
  fleet_test::Fleet fleet;
  fleet.add("a", "recreational", into_merge("main", 0.0, 1000.0), 500.0, 5.0);
  fleet.add("b", "recreational", into_merge("arm", kMergeDeg, 1000.0), 400.0, 5.0);
  fleet.add("c", "recreational", into_merge("main", 0.0, 1000.0), 300.0, 5.0);
  const auto seen = fleet.seen();
  const auto ab = traffic::next_merge(seen[0], seen[1], 2);
  ASSERT_TRUE(ab.has_value());
  EXPECT_EQ(ab->a_edge, 1u);
  EXPECT_NEAR(ab->a_along_m, 1000.0, 1e-6);
  EXPECT_NEAR(ab->b_along_m, 1000.0, 1e-6);
  // One behind the other on the same lane: keeping distance's, not a merge.
  EXPECT_FALSE(traffic::next_merge(seen[0], seen[2], 2).has_value());
}

TEST(MergeOrder, AShallowMergeConvergesLongBeforeThePoint) {
  const auto main = into_merge("main", 0.0, 1000.0);
  const auto arm = into_merge("arm", kMergeDeg, 1000.0);
  // 20 m apart where 2 x sin(10°) = 20 m: 57.6 m before the point, found in 5 m steps.
  EXPECT_NEAR(traffic::convergence_m(main, 1000.0, arm, 1000.0, 20.0, 400.0), 60.0, 1e-9);
  const auto square = into_merge("square", 90.0, 1000.0);
  EXPECT_NEAR(traffic::convergence_m(main, 1000.0, square, 1000.0, 20.0, 400.0), 15.0, 1e-9);
}

// The joining craft gives way to the one keeping its course and slots in behind it at a
// following gap; without the behaviour they touch.
TEST(GiveWay, AtAShallowMergeTheJoiningVesselSlotsInBehind) {
  const Merge without = merge(false);
  EXPECT_LE(without.min_hull_clearance_m, 0.0);
  const Merge with = merge(true);
  EXPECT_GT(with.min_hull_clearance_m, 4.0);  // not even a near miss (the larger beam)
  ASSERT_GT(with.through_at_merge_s, 0.0);
  ASSERT_GT(with.joining_at_merge_s, 0.0);
  EXPECT_GT(with.joining_at_merge_s, with.through_at_merge_s);
  EXPECT_GT(with.gap_when_joining_merges_m, 100.0);  // a following gap, not nose to tail
}
