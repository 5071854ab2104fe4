#pragma once
// Immutable Nomoto-model parameters of a vessel type (seed paper eq. 1; docs/vessel-model.md).
// Every characteristic curve is a piecewise-linear table; see docs/vessel-model.md for the
// sources of the library types.
#include <string>

#include "core/interpolation.h"

namespace vw::vessel {

struct VesselType {
  std::string name;
  std::string description;
  std::string source;  // where the numbers come from

  // Main dimensions.
  double length_m = 0.0;  // length over all
  double beam_m = 0.0;
  double draft_m = 0.0;
  double air_draft_m = 0.0;        // height above the waterline (radar, bridges)
  double service_speed_mps = 0.0;  // what the pilot asks for in open water

  // Rudder: limit and slew rate of the steering gear.
  double rudder_max_rad = 0.0;
  double rudder_rate_radps = 0.0;

  // Engines: 1 (both orders drive the same shaft) or 2 (starboard, port).
  int engine_count = 1;
  double rpm_min = 0.0;  // astern limit (negative)
  double rpm_max = 0.0;
  double rpm_rate_per_s = 0.0;  // how fast the engine follows the order

  // Longitudinal dynamics: dv/dt = (K_l(n) − v) / T_l(v).
  bool constant_speed = false;                       // dv/dt = 0 simplification
  core::LinearTable steady_speed_mps_by_rpm;         // K_l over the mean revolutions (n_s + n_p)/2
  core::LinearTable speed_time_constant_s_by_speed;  // T_l(v), v in m/s

  // Yaw dynamics: dω/dt = (−H(ω) + K_q(v)·δ + K_d(v)·(n_p − n_s)) / T_q(v), H(ω) = ω + n3·ω³.
  core::LinearTable yaw_gain_per_s_by_speed;       // K_q(v), rad/s of ω per rad of δ
  core::LinearTable yaw_time_constant_s_by_speed;  // T_q(v)
  core::LinearTable norrbin_n3_s2_by_speed;        // n3(v) in s²/rad²; 0 for the linear model
  core::LinearTable differential_yaw_radps_per_rpm_by_speed;  // K_d per rpm of n_p − n_s (more port
                                                              // thrust turns to starboard)

  // Reference-point offsets of eq. 1: L_l·ω is a lateral (starboard) velocity, L_q·ω a
  // longitudinal one.
  double lateral_arm_m = 0.0;       // L_l
  double longitudinal_arm_m = 0.0;  // L_q

  // Drift weights of eq. 2: how much of the water current and of the wind moves the hull.
  double current_weight = 1.0;  // w_d
  double wind_weight = 0.0;     // w_w
};

}  // namespace vw::vessel
