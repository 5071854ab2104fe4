// The IMO standard manoeuvres against analytic solutions derived here, and the library types
// against the IMO MSC.137(76) criteria.
#include "vessel/maneuvers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/angles.h"
#include "test_vessel_types.h"
#include "vessel/vessel_library.h"

using namespace vw;
using core::deg_to_rad;
using core::rad_to_deg;
using vessel::ManeuverSettings;
using vessel::ManeuverTest;

namespace {

const vessel::VesselLibrary& library() {
  static const vessel::VesselLibrary l = [] {
    vessel::VesselLibrary lib;
    lib.add_directory(vessel::default_vessel_library_directory());
    return lib;
  }();
  return l;
}

ManeuverSettings settings(ManeuverTest test, double rudder_deg, double heading_deg = 0.0) {
  ManeuverSettings s;
  s.test = test;
  s.rudder_deg = rudder_deg;
  s.heading_change_deg = heading_deg > 0.0 ? heading_deg : std::abs(rudder_deg);
  return s;
}

const vessel::ImoCriterion& criterion(const vessel::ManeuverResult& r, const std::string& name) {
  for (const auto& c : r.criteria) {
    if (c.name == name) return c;
  }
  throw std::runtime_error("no criterion " + name);
}

}  // namespace

// Linear Nomoto at constant speed: the steady circle has radius U / (K·δ).
TEST(Maneuvers, LinearMarinerSteadyRadiusIsSpeedOverGainTimesRudder) {
  const auto mariner = library().find("mariner");
  for (double rudder : {5.0, 10.0, 20.0}) {
    const auto r = vessel::run_maneuver(*mariner, settings(ManeuverTest::turn, rudder));
    const double expected = 7.7175 / (0.185 * deg_to_rad(rudder));
    ASSERT_TRUE(r.steady_radius_m.has_value()) << rudder;
    EXPECT_NEAR(*r.steady_radius_m, expected, 0.005 * expected) << "rudder " << rudder;
    EXPECT_NEAR(*r.steady_rot_degps, rad_to_deg(0.185 * deg_to_rad(rudder)),
                0.005 * rad_to_deg(0.185 * deg_to_rad(rudder)));
  }
}

// Norrbin: the steady rate of turn solves n3·r³ + r = K·δ (frigate at 9 m/s: K 0.18, n3 0.6).
TEST(Maneuvers, FrigateNorrbinSteadyRateSolvesTheCubic) {
  const auto frigate = library().find("frigate");
  for (double speed : {6.0, 9.0, 12.0}) {
    const double k = speed == 6.0 ? 0.08 : speed == 9.0 ? 0.18 : 0.23;
    const double n3 = speed == 6.0 ? 0.4 : speed == 9.0 ? 0.6 : 0.3;
    auto s = settings(ManeuverTest::turn, 35.0);
    s.speed_mps = speed;
    const auto r = vessel::run_maneuver(*frigate, s);
    const double kd = k * deg_to_rad(35.0);
    double rate = kd;  // Newton on n3 r³ + r − Kδ
    for (int i = 0; i < 60; ++i)
      rate -= (n3 * rate * rate * rate + rate - kd) / (3 * n3 * rate * rate + 1);
    ASSERT_TRUE(r.steady_rot_degps && r.steady_radius_m);
    EXPECT_NEAR(*r.steady_rot_degps, rad_to_deg(rate), 0.005 * rad_to_deg(rate)) << speed;
    EXPECT_NEAR(*r.steady_radius_m, speed / rate, 0.005 * speed / rate) << speed;
    // Above 6 m/s the cubic term moves the rate by more than the tolerance: the test can tell.
    if (speed > 6.0) {
      EXPECT_GT(kd - rate, 0.005 * kd) << speed;
    }
  }
}

// Rudder step at 10 s moving at the rudder rate ρ: for τ = t − 10 s up to τ1 = δ/ρ
// ω = Kρ(τ − T(1 − e^(−τ/T))), afterwards ω = Kδ + (ω(τ1) − Kδ)e^(−(τ−τ1)/T).
TEST(Maneuvers, StepResponseFollowsFirstOrderRampThenStep) {
  const double k = 0.185, t_yaw = 107.3, u = 7.7175, rho = 5.0, delta = 10.0;
  auto type = vessel::testing::constant_coefficient_type(k, t_yaw, u);
  type.rudder_rate_radps = deg_to_rad(rho);
  auto s = settings(ManeuverTest::step, delta);
  s.duration_s = 400.0;
  s.step_s = 0.05;
  s.max_substep_s = 0.05;
  const auto r = vessel::run_maneuver(type, s);
  const double tau1 = delta / rho;
  const double kr = k * deg_to_rad(rho), kd = k * deg_to_rad(delta);
  const double w1 = kr * (tau1 - t_yaw * (1 - std::exp(-tau1 / t_yaw)));
  for (const auto& sample : r.samples) {
    const double tau = sample.t_s - 10.0;
    double expected = 0.0;
    if (tau > 0 && tau <= tau1) expected = kr * (tau - t_yaw * (1 - std::exp(-tau / t_yaw)));
    if (tau > tau1) expected = kd + (w1 - kd) * std::exp(-(tau - tau1) / t_yaw);
    ASSERT_NEAR(deg_to_rad(sample.r_degps), expected, 0.005 * kd) << "t=" << sample.t_s;
  }
  // The rudder never moves faster than its rate and stops at the order.
  for (std::size_t i = 1; i < r.samples.size(); ++i) {
    const double rate = (r.samples[i].delta_deg - r.samples[i - 1].delta_deg) / 0.05;
    ASSERT_LE(std::abs(rate), rho + 1e-9);
  }
  EXPECT_NEAR(r.samples.back().delta_deg, delta, 1e-12);
}

// Zig-zag with an instantaneous rudder on a constant-coefficient first-order model: the heading
// reaches H at τ_H, where Kδ(τ − T(1 − e^(−τ/T))) = H; the rate there is r = Kδ(1 − e^(−τ_H/T));
// after the reversal the heading goes on by T·r − Kδ·T·ln(1 + r/(Kδ)).
TEST(Maneuvers, ZigZagFirstOvershootMatchesAnalyticSolution) {
  const double k = 0.2, t_yaw = 40.0, u = 6.0;
  auto type = vessel::testing::constant_coefficient_type(k, t_yaw, u);
  for (double h : {10.0, 20.0}) {
    auto s = settings(ManeuverTest::zigzag, h, h);
    s.step_s = 0.01;
    s.max_substep_s = 0.01;
    const auto r = vessel::run_maneuver(type, s);
    const double kd = k * deg_to_rad(h), target = deg_to_rad(h);
    double tau = 1.0;  // Newton on the heading equation
    for (int i = 0; i < 60; ++i) {
      const double f = kd * (tau - t_yaw * (1 - std::exp(-tau / t_yaw))) - target;
      tau -= f / (kd * (1 - std::exp(-tau / t_yaw)));
    }
    const double rate = kd * (1 - std::exp(-tau / t_yaw));
    const double overshoot = rad_to_deg(t_yaw * rate - kd * t_yaw * std::log(1 + rate / kd));
    ASSERT_TRUE(r.overshoot1_deg.has_value());
    EXPECT_NEAR(*r.overshoot1_deg, overshoot, 0.005 * overshoot) << "zig-zag " << h;
    ASSERT_TRUE(r.overshoot2_deg.has_value());
    EXPECT_GT(*r.overshoot2_deg, 0.0);
  }
}

TEST(Maneuvers, PortTurnMirrorsStarboardTurn) {
  const auto feeder = library().find("coastal_feeder");
  const auto stbd = vessel::run_maneuver(*feeder, settings(ManeuverTest::turn, 35.0));
  const auto port = vessel::run_maneuver(*feeder, settings(ManeuverTest::turn, -35.0));
  ASSERT_TRUE(stbd.tactical_diameter_m && port.tactical_diameter_m);
  EXPECT_NEAR(*stbd.advance_m, *port.advance_m, 1e-6);
  EXPECT_NEAR(*stbd.tactical_diameter_m, *port.tactical_diameter_m, 1e-6);
  EXPECT_NEAR(stbd.samples.back().x_m, -port.samples.back().x_m, 1e-6);
}

TEST(Maneuvers, ApproachIsStraightAndSteadyUntilTheRudderOrder) {
  const auto tanker = library().find("tanker");
  const auto r = vessel::run_maneuver(*tanker, settings(ManeuverTest::turn, 35.0));
  for (const auto& s : r.samples) {
    if (s.t_s > 10.0 + 1e-9) break;
    ASSERT_EQ(s.x_m, 0.0);
    ASSERT_EQ(s.delta_deg, 0.0);
    ASSERT_NEAR(s.v_mps, tanker->service_speed_mps, 1e-9);
  }
  EXPECT_NEAR(r.samples[100].y_m, 10.0 * tanker->service_speed_mps, 1e-6);
}

// The tactical diameter lies between the steady diameter and the steady diameter plus the
// lag of the turn (a geometric consistency check of the figures).
TEST(Maneuvers, TurningCircleFiguresAreConsistent) {
  for (const auto& name : library().names()) {
    const auto type = library().find(name);
    const auto r = vessel::run_maneuver(*type, settings(ManeuverTest::turn, 35.0));
    ASSERT_TRUE(r.advance_m && r.transfer_m && r.tactical_diameter_m && r.steady_radius_m) << name;
    EXPECT_GT(*r.tactical_diameter_m, 2.0 * *r.steady_radius_m * 0.98) << name;
    EXPECT_GT(*r.advance_m, *r.steady_radius_m) << name;
    EXPECT_LT(*r.transfer_m, *r.tactical_diameter_m) << name;
  }
}

// MSC.137(76) applies to ships of 100 m and more (§1.2): those library types meet every
// criterion. The smaller types (tug, recreational) must meet the turning criteria, which scale
// with L; their zig-zag figures are printed for information (docs/vessel-model.md).
TEST(Maneuvers, EveryLibraryTypeMeetsTheImoCriteria) {
  std::printf("%-20s %8s %8s %8s %8s %8s %8s %8s %8s %8s\n", "type", "L/V_s", "adv/L", "TD/L",
              "R35/L", "init/L", "os1010", "lim", "os2_1010", "os2020");
  for (const auto& name : library().names()) {
    const auto type = library().find(name);
    const auto turn = vessel::run_maneuver(*type, settings(ManeuverTest::turn, 35.0));
    const auto zz10 = vessel::run_maneuver(*type, settings(ManeuverTest::zigzag, 10.0, 10.0));
    const auto zz20 = vessel::run_maneuver(*type, settings(ManeuverTest::zigzag, 20.0, 20.0));
    const auto init = vessel::run_maneuver(*type, settings(ManeuverTest::step, 10.0));
    const double l = type->length_m;
    std::printf("%-20s %8.1f %8.2f %8.2f %8.2f %8.2f %8.2f %8.2f %8.2f %8.2f\n", name.c_str(),
                l / type->service_speed_mps, *turn.advance_m / l, *turn.tactical_diameter_m / l,
                *turn.steady_radius_m / l, init.initial_turning_m.value_or(-1) / l,
                zz10.overshoot1_deg.value_or(-1),
                vessel::imo_first_overshoot_limit_deg(l / type->service_speed_mps),
                zz10.overshoot2_deg.value_or(-1), zz20.overshoot1_deg.value_or(-1));
    const bool imo_applies = l >= 100.0;
    for (const auto* r : {&turn, &zz10, &zz20}) {
      if (!imo_applies && r != &turn) continue;
      for (const auto& c : r->criteria) {
        if (c.name == "initial_turning") continue;  // judged on the 10° step below
        EXPECT_TRUE(c.standard_conditions) << name << " " << c.name;
        EXPECT_TRUE(c.met) << name << ": " << c.name << " = " << c.value.value_or(-1) << " > "
                           << c.limit;
      }
    }
    const auto& initial = criterion(init, "initial_turning");
    EXPECT_TRUE(initial.standard_conditions && initial.met)
        << name << ": initial turning " << initial.value.value_or(-1) << " > " << initial.limit;
  }
}

// A type that answers the helm too slowly fails, so the verdict can be negative.
TEST(Maneuvers, SluggishShipFailsTheZigZagCriterion) {
  // L/V = 50 m / 6 m/s < 10 s: the limit is 10°, and a slow helm overshoots more than that.
  auto type = vessel::testing::constant_coefficient_type(0.1, 200.0, 6.0);
  type.length_m = 50.0;
  type.rudder_rate_radps = deg_to_rad(0.5);
  const auto r = vessel::run_maneuver(type, settings(ManeuverTest::zigzag, 10.0, 10.0));
  const auto& c = criterion(r, "first_overshoot_10_10");
  ASSERT_TRUE(c.value.has_value());
  EXPECT_DOUBLE_EQ(c.limit, 10.0);
  EXPECT_FALSE(c.met);
}

TEST(Maneuvers, ImoOvershootLimitsFollowLengthOverSpeed) {
  EXPECT_DOUBLE_EQ(vessel::imo_first_overshoot_limit_deg(5.0), 10.0);
  EXPECT_DOUBLE_EQ(vessel::imo_first_overshoot_limit_deg(20.0), 15.0);
  EXPECT_DOUBLE_EQ(vessel::imo_first_overshoot_limit_deg(30.0), 20.0);
  EXPECT_DOUBLE_EQ(vessel::imo_second_overshoot_limit_deg(9.9), 25.0);
  EXPECT_DOUBLE_EQ(vessel::imo_second_overshoot_limit_deg(20.0), 32.5);
  EXPECT_DOUBLE_EQ(vessel::imo_second_overshoot_limit_deg(31.0), 40.0);
}
