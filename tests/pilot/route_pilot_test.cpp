#include "pilot/route_pilot.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.h"
#include "vessel/nomoto_model.h"

using namespace vw;

namespace {

vessel::VesselType inland_type() {
  vessel::VesselType t;
  t.name = "inland";
  t.length_m = 110.0;
  t.beam_m = 11.4;
  t.draft_m = 3.5;
  t.service_speed_mps = 4.5;
  t.rudder_max_rad = core::deg_to_rad(45.0);
  t.rudder_rate_radps = core::deg_to_rad(8.0);
  t.rpm_min = -300;
  t.rpm_max = 600;
  t.rpm_rate_per_s = 30;
  t.steady_speed_mps_by_rpm = core::LinearTable({-300, 0, 600}, {-2, 0, 5});
  t.speed_time_constant_s_by_speed = core::LinearTable({0.5, 5}, {400, 40});
  // K' = T' = 2: K = 2U/L, T = 2L/U.
  t.yaw_gain_per_s_by_speed = core::LinearTable({1, 5}, {2 * 1 / 110.0, 2 * 5 / 110.0});
  t.yaw_time_constant_s_by_speed = core::LinearTable({1, 5}, {2 * 110 / 1.0, 2 * 110 / 5.0});
  t.norrbin_n3_s2_by_speed = core::LinearTable::constant(0.0);
  t.differential_yaw_radps_per_rpm_by_speed = core::LinearTable::constant(0.0);
  return t;
}

struct Trip {
  double max_cross_track_after_settling_m = 0.0;
  double final_cross_track_m = 0.0;
  bool arrived = false;
  double time_s = 0.0;
  double speed_at_half_mps = 0.0;
};

Trip sail(const vessel::VesselType& type, const pilot::RoutePath& path, vessel::VesselState s,
          double settle_s) {
  pilot::RoutePilot pilot(type);
  pilot.locate(path, s);
  Trip trip;
  const world::Environment env;
  for (double t = 0; t < 20000; t += 1.0) {
    const auto out = pilot.steer(path, s);
    if (out.arrived) {
      trip.arrived = true;
      trip.time_s = t;
      break;
    }
    if (t > settle_s) {
      trip.max_cross_track_after_settling_m =
          std::max(trip.max_cross_track_after_settling_m, std::abs(out.cross_track_m));
    }
    if (std::abs(out.along_m - path.length_m() / 2) < 5) trip.speed_at_half_mps = s.speed_mps;
    trip.final_cross_track_m = out.cross_track_m;
    vessel::advance_vessel(type, out.orders, env, t, 1.0, 0.1, s);
  }
  return trip;
}

}  // namespace

TEST(RoutePilot, ConvergesOntoStraightPathFromOffset) {
  const auto type = inland_type();
  pilot::RoutePath path;
  path.append_lane("e", 0, 10.0, {{0, 0}, {0, 5000}});
  vessel::VesselState s;
  s.x_m = 40.0;  // 40 m off the track
  s.speed_mps = 4.5;
  s.rpm_starboard = s.rpm_port = 540;
  const Trip trip = sail(type, path, s, 400.0);
  EXPECT_TRUE(trip.arrived);
  EXPECT_LT(trip.max_cross_track_after_settling_m, 2.0);
}

TEST(RoutePilot, FollowsABendWithinTheLane) {
  const auto type = inland_type();
  pilot::RoutePath path;
  // Straight 1 km, a 90° bend of radius 800 m, straight 1 km.
  std::vector<std::pair<double, double>> shape{{0, 0}, {0, 1000}};
  for (int i = 1; i <= 36; ++i) {
    const double a = core::deg_to_rad(2.5 * i);
    shape.emplace_back(800.0 - 800.0 * std::cos(a), 1000.0 + 800.0 * std::sin(a));
  }
  shape.emplace_back(1800.0, 1800.0);
  path.append_lane("bend", 0, 10.0, shape);
  vessel::VesselState s;
  s.speed_mps = 4.5;
  s.rpm_starboard = s.rpm_port = 540;
  const Trip trip = sail(type, path, s, 0.0);
  EXPECT_TRUE(trip.arrived);
  // A 55 m lane: the ship keeps well inside half of it.
  EXPECT_LT(trip.max_cross_track_after_settling_m, 15.0);
}

TEST(RoutePilot, KeepsTheLaneSpeedLimit) {
  const auto type = inland_type();
  pilot::RoutePath path;
  path.append_lane("slow", 0, 2.5, {{0, 0}, {0, 6000}});
  vessel::VesselState s;
  s.speed_mps = 4.5;
  s.rpm_starboard = s.rpm_port = 540;
  const Trip trip = sail(type, path, s, 0.0);
  EXPECT_NEAR(trip.speed_at_half_mps, 2.5, 0.05);
}

TEST(RoutePilot, RudderOrderSaturatesAndOpposesRateOfTurn) {
  const auto type = inland_type();
  pilot::RoutePilot pilot(type);
  EXPECT_DOUBLE_EQ(pilot.rudder_order_rad(1.0, 0.0, 4.5), type.rudder_max_rad);
  EXPECT_DOUBLE_EQ(pilot.rudder_order_rad(-1.0, 0.0, 4.5), -type.rudder_max_rad);
  EXPECT_LT(pilot.rudder_order_rad(0.0, 0.01, 4.5), 0.0);
}
