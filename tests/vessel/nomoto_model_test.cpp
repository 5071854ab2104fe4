#include "vessel/nomoto_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_vessel_types.h"

using namespace vw;
using vessel::testing::constant_coefficient_type;

namespace {

world::Environment calm() { return world::Environment{}; }

vessel::VesselState straight_ahead(double speed_mps) {
  vessel::VesselState s;
  s.speed_mps = speed_mps;
  return s;
}

}  // namespace

// First-order Nomoto: ω(t) = Kδ(1 − e^(−t/T)) for a rudder step at t = 0.
TEST(NomotoModel, YawStepResponseMatchesAnalyticSolution) {
  const double k = 0.185, t_yaw = 107.3, u = 7.7175;
  const auto type = constant_coefficient_type(k, t_yaw, u);
  auto s = straight_ahead(u);
  const double delta = core::deg_to_rad(10.0);
  s.rudder_rad = delta;
  vessel::VesselOrders orders{delta, 0.0, 0.0};
  const auto env = calm();
  double t = 0.0;
  for (int i = 0; i < 3000; ++i) {  // 300 s at 0.1 s
    ASSERT_TRUE(vessel::advance_vessel(type, orders, env, t, 0.1, 0.1, s));
    t += 0.1;
    if (i % 100 == 99) {
      const double expected = k * delta * (1.0 - std::exp(-t / t_yaw));
      ASSERT_NEAR(s.rot_radps, expected, 1e-9 * k * delta) << "t=" << t;
    }
  }
  // The heading is the integral: ψ(t) = Kδ(t − T(1 − e^(−t/T))).
  const double psi = k * delta * (t - t_yaw * (1.0 - std::exp(-t / t_yaw)));
  EXPECT_NEAR(s.heading_rad, core::wrap_two_pi(psi), 1e-7);
}

// In the steady turn the vessel runs on a circle of radius U / (Kδ).
TEST(NomotoModel, SteadyTurningRadiusIsSpeedOverYawRate) {
  const double k = 0.08, t_yaw = 20.0, u = 6.0;
  const auto type = constant_coefficient_type(k, t_yaw, u);
  auto s = straight_ahead(u);
  const double delta = core::deg_to_rad(20.0);
  s.rudder_rad = delta;
  s.rot_radps = k * delta;  // start in the steady turn
  const auto env = calm();
  double min_x = 1e9, max_x = -1e9;
  for (int i = 0; i < 20000; ++i) {
    vessel::advance_vessel(type, {delta, 0, 0}, env, i * 0.05, 0.05, 0.05, s);
    min_x = std::min(min_x, s.x_m);
    max_x = std::max(max_x, s.x_m);
  }
  const double radius = u / (k * delta);
  EXPECT_NEAR((max_x - min_x) / 2.0, radius, 0.005 * radius);
}

// Norrbin: the steady rate of turn solves n3·r³ + r = Kδ.
TEST(NomotoModel, NorrbinSteadyStateSolvesCubic) {
  const double k = 0.18, t_yaw = 27.0, u = 9.0, n3 = 100.0;
  const auto type = constant_coefficient_type(k, t_yaw, u, n3);
  auto s = straight_ahead(u);
  const double delta = core::deg_to_rad(30.0);
  const auto env = calm();
  for (int i = 0; i < 6000; ++i)
    vessel::advance_vessel(type, {delta, 0, 0}, env, i * 0.1, 0.1, 0.1, s);
  // Newton's method on f(r) = n3 r³ + r − Kδ, independent of the model code.
  double r = k * delta;
  for (int i = 0; i < 50; ++i) r -= (n3 * r * r * r + r - k * delta) / (3 * n3 * r * r + 1);
  EXPECT_LT(r, 0.8 * k * delta);  // the cubic term really matters here
  EXPECT_NEAR(s.rot_radps, r, 1e-6);
}

TEST(NomotoModel, CurrentMovesDriftingVesselAtWeightedSpeed) {
  auto type = constant_coefficient_type(0.1, 30.0, 1.0);
  type.current_weight = 0.8;
  auto s = straight_ahead(0.0);
  world::Environment env;
  env.current = std::make_shared<world::UniformFlowField>(world::FlowVector{0.5, -0.25});
  for (int i = 0; i < 100; ++i) vessel::advance_vessel(type, {0, 0, 0}, env, i, 1.0, 0.1, s);
  EXPECT_NEAR(s.x_m, 0.8 * 0.5 * 100, 1e-9);
  EXPECT_NEAR(s.y_m, -0.8 * 0.25 * 100, 1e-9);
  EXPECT_NEAR(s.ground_east_mps, 0.4, 1e-12);
}

TEST(NomotoModel, HeadingRateEqualsRateOfTurn) {
  const auto type = constant_coefficient_type(0.1, 30.0, 5.0);
  auto s = straight_ahead(5.0);
  s.rot_radps = 0.02;
  const auto d = vessel::nomoto_derivative(type, s, {});
  EXPECT_DOUBLE_EQ(d.heading_radps, 0.02);
}

TEST(NomotoModel, SpeedApproachesSteadySpeedWithTimeConstant) {
  auto type = constant_coefficient_type(0.1, 30.0, 5.0);
  type.constant_speed = false;
  type.speed_time_constant_s_by_speed = core::LinearTable::constant(50.0);
  auto s = straight_ahead(0.0);
  s.rpm_starboard = s.rpm_port = 60.0;  // steady speed 3 m/s
  const auto env = calm();
  for (int i = 0; i < 500; ++i)
    vessel::advance_vessel(type, {0, 60, 60}, env, i * 0.1, 0.1, 0.1, s);
  EXPECT_NEAR(s.speed_mps, 3.0 * (1.0 - std::exp(-50.0 / 50.0)), 1e-7);
}

TEST(NomotoModel, ReferencePointOffsetsAddLateralAndLongitudinalVelocity) {
  auto type = constant_coefficient_type(0.1, 30.0, 5.0);
  type.lateral_arm_m = 10.0;
  type.longitudinal_arm_m = 4.0;
  vessel::VesselState s = straight_ahead(5.0);
  s.rot_radps = 0.1;
  s.heading_rad = 0.0;  // north: starboard is east
  const auto d = vessel::nomoto_derivative(type, s, {});
  EXPECT_NEAR(d.x_mps, 10.0 * 0.1, 1e-12);
  EXPECT_NEAR(d.y_mps, 5.0 + 4.0 * 0.1, 1e-12);
}

TEST(NomotoModel, RudderFollowsOrderAtItsRateAndStopsAtItsLimit) {
  auto type = constant_coefficient_type(0.1, 30.0, 5.0);
  type.rudder_rate_radps = core::deg_to_rad(2.5);
  vessel::VesselState s = straight_ahead(5.0);
  vessel::apply_actuators(type, {core::deg_to_rad(50.0), 0, 0}, 4.0, s);
  EXPECT_NEAR(core::rad_to_deg(s.rudder_rad), 10.0, 1e-9);
  vessel::apply_actuators(type, {core::deg_to_rad(50.0), 0, 0}, 100.0, s);
  EXPECT_NEAR(core::rad_to_deg(s.rudder_rad), 35.0, 1e-9);
}

TEST(NomotoModel, NonFiniteStepIsRefusedAndStateKept) {
  auto type = constant_coefficient_type(0.1, 30.0, 5.0);
  vessel::VesselState s = straight_ahead(5.0);
  s.x_m = 12.0;
  s.rot_radps = std::numeric_limits<double>::quiet_NaN();
  const vessel::VesselState before = s;
  EXPECT_FALSE(vessel::advance_vessel(type, {0, 0, 0}, calm(), 0.0, 1.0, 0.1, s));
  EXPECT_EQ(s.x_m, before.x_m);
  EXPECT_TRUE(std::isnan(s.rot_radps));
}

// RK4 is fourth order: halving the step cuts the error about sixteen-fold.
TEST(NomotoModel, Rk4ConvergesWithFourthOrder) {
  const double k = 0.185, t_yaw = 10.0, u = 7.7;
  const auto type = constant_coefficient_type(k, t_yaw, u);
  const double delta = 0.3;
  auto heading_error = [&](double h) {
    auto s = straight_ahead(u);
    s.rudder_rad = delta;
    const int n = static_cast<int>(std::lround(20.0 / h));
    for (int i = 0; i < n; ++i) vessel::rk4_step(type, {}, h, s);
    const double exact = k * delta * (20.0 - t_yaw * (1.0 - std::exp(-20.0 / t_yaw)));
    return std::abs(s.heading_rad - exact);
  };
  const double e1 = heading_error(2.0);
  const double e2 = heading_error(1.0);
  EXPECT_GT(e1 / e2, 12.0);
  EXPECT_LT(e1 / e2, 20.0);
}

// Twin screws: the port engine pushing harder turns the hull to starboard, and the steady rate
// of turn is K_d·(n_p − n_s) with the rudder amidships.
TEST(NomotoModel, DifferentialThrustTurnsAwayFromTheStrongerScrew) {
  auto type = constant_coefficient_type(0.1, 20.0, 2.0);
  type.engine_count = 2;
  type.differential_yaw_radps_per_rpm_by_speed = core::LinearTable::constant(2e-4);
  auto s = straight_ahead(2.0);
  s.rpm_starboard = 20.0;
  s.rpm_port = 80.0;
  for (int i = 0; i < 4000; ++i)
    vessel::advance_vessel(type, {0.0, 20.0, 80.0}, calm(), i * 0.1, 0.1, 0.1, s);
  EXPECT_NEAR(s.rot_radps, 2e-4 * (80.0 - 20.0), 1e-9);
}
