// The hand-over onto a named lane (TrafficBackend::move_along_lane) with SUMO in-process: after
// SUMO's next step the vessel's bow is on the lane abreast of the point given (on the centre
// line, or as far to the side as SUMO had it on that lane), at the speed given; a point too far
// from there or off the lane is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "../temp_path.h"
#include "coupling/traffic_backend.h"

namespace vw::coupling {
namespace {

namespace fs = std::filesystem;

struct OneVessel {
  std::unique_ptr<TrafficBackend> sumo;
  Shape lane;  // river_1_down_0, where it departs
};

// One cargo vessel departing at t = 0 on the demo waterway's river, stepped until it is in.
OneVessel one_vessel_on_the_river(const std::string& name) {
  const fs::path dir = vw::test::process_temp_path("move_along_lane_" + name);
  fs::create_directories(dir);
  const fs::path routes = dir / "one.rou.xml";
  std::ofstream(routes) << R"(<routes>
  <vType id="cargo" vClass="ship" length="100" width="11" maxSpeed="8"/>
  <route id="down" edges="river_1_down river_2_down"/>
  <vehicle id="v0" type="cargo" route="down" depart="0" departSpeed="2"/>
</routes>
)";
  OneVessel v;
  v.sumo = start_libsumo({"-n", std::string(VW_SOURCE_DIR) + "/sumo_net/demo/demo.net.xml", "-r",
                          routes.string(), "--step-length", "1", "--no-step-log", "true"});
  for (int i = 0; i < 5 && v.sumo->departed_ids().empty(); ++i) v.sumo->step();
  v.lane = v.sumo->route_lanes("v0").at(0).shape;
  return v;
}

// The point `along_m` along the lane's first segment and `aside_m` to its left.
std::pair<double, double> on_first_segment(const Shape& lane, double along_m, double aside_m) {
  const double dx = lane[1].first - lane[0].first;
  const double dy = lane[1].second - lane[0].second;
  const double len_m = std::hypot(dx, dy);
  return {lane[0].first + (along_m * dx - aside_m * dy) / len_m,
          lane[0].second + (along_m * dy + aside_m * dx) / len_m};
}

// SUMO's angle (clockwise from north) of the lane's first segment.
double first_segment_deg(const Shape& lane) {
  return std::atan2(lane[1].first - lane[0].first, lane[1].second - lane[0].second) * 180.0 / M_PI;
}

TEST(MoveAlongLane, AfterSumosStepTheBowIsOnTheCentreLineAbreastOfThePoint) {
  OneVessel v = one_vessel_on_the_river("abreast");
  const auto [x_m, y_m] = on_first_segment(v.lane, 500.0, 0.6);
  ASSERT_TRUE(v.sumo->move_along_lane("v0", "river_1_down", 0, x_m, y_m, 3.0, 1.0));
  v.sumo->step();
  const Placement p = v.sumo->placement("v0");
  const auto [centre_x_m, centre_y_m] = on_first_segment(v.lane, 500.0, 0.0);
  EXPECT_LT(std::hypot(p.x_m - centre_x_m, p.y_m - centre_y_m), 0.05);
  EXPECT_NEAR(p.speed_mps, 3.0, 1e-6);
  EXPECT_NEAR(std::remainder(p.angle_deg - first_segment_deg(v.lane), 360.0), 0.0, 0.1);
  // The speed is held: SUMO's next step carries it 3 m further.
  v.sumo->step();
  const Placement q = v.sumo->placement("v0");
  const auto [next_x_m, next_y_m] = on_first_segment(v.lane, 503.0, 0.0);
  EXPECT_LT(std::hypot(q.x_m - next_x_m, q.y_m - next_y_m), 0.05);
}

// Faster than SUMO lets the vessel sail on its lane: SUMO's step carries it at that lane's speed
// for it, and the bow still ends abreast of the point, not short of it.
TEST(MoveAlongLane, AboveTheLanesSpeedForTheVesselTheBowStillEndsAbreast) {
  OneVessel v = one_vessel_on_the_river("capped");
  const auto [x_m, y_m] = on_first_segment(v.lane, 500.0, 0.0);
  ASSERT_TRUE(v.sumo->move_along_lane("v0", "river_1_down", 0, x_m, y_m, 30.0, 1.0));
  v.sumo->step();
  const Placement p = v.sumo->placement("v0");
  EXPECT_LT(std::hypot(p.x_m - x_m, p.y_m - y_m), 0.05);
  EXPECT_LT(p.speed_mps, 30.0);
}

// On the lane SUMO has it on, SUMO keeps the vessel's lateral position (set by the last
// moveToXY): a point within the offset of it is taken, one further from it refused.
TEST(MoveAlongLane, OnItsLaneSumoKeepsTheVesselsLateralPosition) {
  OneVessel v = one_vessel_on_the_river("lateral");
  const auto [x_m, y_m] = on_first_segment(v.lane, 300.0, 8.0);
  v.sumo->move("v0", "river_1_down", 0, x_m, y_m, first_segment_deg(v.lane));
  v.sumo->step();
  const auto [near_x_m, near_y_m] = on_first_segment(v.lane, 400.0, 8.6);
  ASSERT_TRUE(v.sumo->move_along_lane("v0", "river_1_down", 0, near_x_m, near_y_m, 3.0, 1.0));
  v.sumo->step();
  const Placement p = v.sumo->placement("v0");
  const auto [kept_x_m, kept_y_m] = on_first_segment(v.lane, 400.0, 8.0);
  EXPECT_LT(std::hypot(p.x_m - kept_x_m, p.y_m - kept_y_m), 0.05);
  const auto [centre_x_m, centre_y_m] = on_first_segment(v.lane, 500.0, 0.5);
  EXPECT_FALSE(v.sumo->move_along_lane("v0", "river_1_down", 0, centre_x_m, centre_y_m, 3.0, 1.0));
}

TEST(MoveAlongLane, APointTooFarFromTheCentreLineOrOffTheLaneIsRefused) {
  OneVessel v = one_vessel_on_the_river("refused");
  const Placement before = v.sumo->placement("v0");
  const auto [aside_x_m, aside_y_m] = on_first_segment(v.lane, 500.0, 1.5);
  EXPECT_FALSE(v.sumo->move_along_lane("v0", "river_1_down", 0, aside_x_m, aside_y_m, 3.0, 1.0));
  // 2 m along at 3 m/s: SUMO's step would have to start it before the lane's start.
  const auto [start_x_m, start_y_m] = on_first_segment(v.lane, 2.0, 0.0);
  EXPECT_FALSE(v.sumo->move_along_lane("v0", "river_1_down", 0, start_x_m, start_y_m, 3.0, 1.0));
  const auto [behind_x_m, behind_y_m] = on_first_segment(v.lane, -20.0, 0.0);
  EXPECT_FALSE(v.sumo->move_along_lane("v0", "river_1_down", 0, behind_x_m, behind_y_m, 0.0, 1.0));
  // Refused moves leave the vessel where SUMO had it.
  const Placement after = v.sumo->placement("v0");
  EXPECT_DOUBLE_EQ(after.x_m, before.x_m);
  EXPECT_DOUBLE_EQ(after.y_m, before.y_m);
}

// Near its departure point a vessel is handed over as moveToXY would leave it: after SUMO's step
// its bow is abreast of the point and its speed is the distance covered over the step, at most
// the lane's speed for the vessel, as after moveToXY over the same distance.
TEST(MoveAlongLane, AsMoveLeavesTheBowAndTheSpeedMoveToXYLeaves) {
  OneVessel v = one_vessel_on_the_river("as_move");
  const double angle_deg = first_segment_deg(v.lane);
  const auto at = [&](double along_m) { return on_first_segment(v.lane, along_m, 0.0); };
  const auto bow_is_at = [&](double along_m) {
    const Placement p = v.sumo->placement("v0");
    const auto [x_m, y_m] = at(along_m);
    EXPECT_LT(std::hypot(p.x_m - x_m, p.y_m - y_m), 1e-6) << "at " << along_m << " m";
    return p.speed_mps;
  };
  // Where SUMO has it now (departed at 2 m/s), then 2 m further by moveToXY: 2 m/s.
  const Placement start = v.sumo->placement("v0");
  const double dx = v.lane[1].first - v.lane[0].first, dy = v.lane[1].second - v.lane[0].second;
  const double s0_m = ((start.x_m - v.lane[0].first) * dx + (start.y_m - v.lane[0].second) * dy) /
                      std::hypot(dx, dy);
  const auto [x0_m, y0_m] = at(s0_m + 2.0);
  v.sumo->move("v0", "river_1_down", 0, x0_m, y0_m, angle_deg);
  v.sumo->step();
  EXPECT_NEAR(bow_is_at(s0_m + 2.0), 2.0, 1e-6);
  // 2.5 m in the step, by moveTo and then by moveToXY: 2.5 m/s both times (to within the µm by
  // which moveToXY's foot point on the lane differs from ours).
  const auto [x1_m, y1_m] = at(s0_m + 4.5);
  ASSERT_TRUE(v.sumo->move_along_lane_as_move("v0", "river_1_down", 0, x1_m, y1_m, 1.0));
  v.sumo->step();
  EXPECT_NEAR(bow_is_at(s0_m + 4.5), 2.5, 1e-5);
  const auto [x2_m, y2_m] = at(s0_m + 7.0);
  v.sumo->move("v0", "river_1_down", 0, x2_m, y2_m, angle_deg);
  v.sumo->step();
  EXPECT_NEAR(bow_is_at(s0_m + 7.0), 2.5, 1e-5);  // its own foot point: within µm
  // 30 m in a step, faster than the vessel may sail: the same capped speed both ways.
  const auto [x3_m, y3_m] = at(s0_m + 37.0);
  ASSERT_TRUE(v.sumo->move_along_lane_as_move("v0", "river_1_down", 0, x3_m, y3_m, 1.0));
  v.sumo->step();
  const double capped_by_move_to_mps = bow_is_at(s0_m + 37.0);
  const auto [x4_m, y4_m] = at(s0_m + 67.0);
  v.sumo->move("v0", "river_1_down", 0, x4_m, y4_m, angle_deg);
  v.sumo->step();
  const double capped_by_move_to_xy_mps = bow_is_at(s0_m + 67.0);
  EXPECT_LT(capped_by_move_to_xy_mps, 30.0);
  EXPECT_NEAR(capped_by_move_to_mps, capped_by_move_to_xy_mps, 1e-9);
  // A point behind SUMO's bow, or too far aside, is left to moveToXY.
  const auto [back_x_m, back_y_m] = at(s0_m + 62.0);
  EXPECT_FALSE(v.sumo->move_along_lane_as_move("v0", "river_1_down", 0, back_x_m, back_y_m, 1.0));
  const auto [aside_x_m, aside_y_m] = on_first_segment(v.lane, s0_m + 72.0, 1.5);
  EXPECT_FALSE(v.sumo->move_along_lane_as_move("v0", "river_1_down", 0, aside_x_m, aside_y_m, 1.0));
}

}  // namespace
}  // namespace vw::coupling
