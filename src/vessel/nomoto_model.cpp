#include "vessel/nomoto_model.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"

namespace vw::vessel {
namespace {

double move_towards(double actual, double order, double max_change) {
  return actual + std::clamp(order - actual, -max_change, max_change);
}

bool is_finite(const VesselState& s) {
  return std::isfinite(s.x_m) && std::isfinite(s.y_m) && std::isfinite(s.heading_rad) &&
         std::isfinite(s.speed_mps) && std::isfinite(s.rot_radps);
}

// Which of the type's speed curves have the yaw gain's speed points (the library's yaw curves
// do): those are read at the place in the table found once per derivative, the same numbers as
// a lookup of each. Found once per step, not per derivative.
struct SharedSpeedGrid {
  bool yaw_time_constant = false;
  bool norrbin_n3 = false;
  bool differential_yaw = false;
  bool speed_time_constant = false;
};

SharedSpeedGrid shared_speed_grid(const VesselType& type) {
  const core::LinearTable& gain = type.yaw_gain_per_s_by_speed;
  return {type.yaw_time_constant_s_by_speed.same_x_as(gain),
          type.norrbin_n3_s2_by_speed.same_x_as(gain),
          type.differential_yaw_radps_per_rpm_by_speed.same_x_as(gain),
          type.speed_time_constant_s_by_speed.same_x_as(gain)};
}

StateDerivative derivative(const VesselType& type, const SharedSpeedGrid& shared,
                           const VesselState& s, const world::FlowVector& drift) {
  StateDerivative d;
  const double v = s.speed_mps;
  const core::LinearTable::Place at_v = type.yaw_gain_per_s_by_speed.place(v);
  auto by_speed = [&](const core::LinearTable& table, bool on_gain_grid) {
    return on_gain_grid ? table.at(at_v) : table(v);
  };
  if (!type.constant_speed) {
    const double mean_rpm = 0.5 * (s.rpm_starboard + s.rpm_port);
    d.speed_mps2 = (type.steady_speed_mps_by_rpm(mean_rpm) - v) /
                   by_speed(type.speed_time_constant_s_by_speed, shared.speed_time_constant);
  }
  const double w = s.rot_radps;
  const double n3 = by_speed(type.norrbin_n3_s2_by_speed, shared.norrbin_n3);
  const double h = w + n3 * w * w * w;
  const double rudder_yaw = type.yaw_gain_per_s_by_speed.at(at_v) * s.rudder_rad;
  // The port screw pushing harder turns the hull to starboard.
  const double thrust_yaw =
      by_speed(type.differential_yaw_radps_per_rpm_by_speed, shared.differential_yaw) *
      (s.rpm_port - s.rpm_starboard);
  d.rot_radps2 = (-h + rudder_yaw + thrust_yaw) /
                 by_speed(type.yaw_time_constant_s_by_speed, shared.yaw_time_constant);
  d.heading_radps = w;
  const double sin_psi = std::sin(s.heading_rad);
  const double cos_psi = std::cos(s.heading_rad);
  d.x_mps = v * sin_psi + type.lateral_arm_m * w * cos_psi + type.longitudinal_arm_m * w * sin_psi +
            drift.east_mps;
  d.y_mps = v * cos_psi - type.lateral_arm_m * w * sin_psi + type.longitudinal_arm_m * w * cos_psi +
            drift.north_mps;
  return d;
}

void rk4(const VesselType& type, const SharedSpeedGrid& shared, const world::FlowVector& drift,
         double dt_s, VesselState& state) {
  auto advanced = [&](const StateDerivative& d, double h) {
    VesselState s = state;
    s.speed_mps += h * d.speed_mps2;
    s.rot_radps += h * d.rot_radps2;
    s.heading_rad += h * d.heading_radps;
    s.x_m += h * d.x_mps;
    s.y_m += h * d.y_mps;
    return s;
  };
  const StateDerivative k1 = derivative(type, shared, state, drift);
  const StateDerivative k2 = derivative(type, shared, advanced(k1, 0.5 * dt_s), drift);
  const StateDerivative k3 = derivative(type, shared, advanced(k2, 0.5 * dt_s), drift);
  const StateDerivative k4 = derivative(type, shared, advanced(k3, dt_s), drift);
  auto combine = [&](double a, double b, double c, double e) {
    return (a + 2.0 * b + 2.0 * c + e) / 6.0;
  };
  state.speed_mps += dt_s * combine(k1.speed_mps2, k2.speed_mps2, k3.speed_mps2, k4.speed_mps2);
  state.rot_radps += dt_s * combine(k1.rot_radps2, k2.rot_radps2, k3.rot_radps2, k4.rot_radps2);
  state.heading_rad +=
      dt_s * combine(k1.heading_radps, k2.heading_radps, k3.heading_radps, k4.heading_radps);
  state.x_m += dt_s * combine(k1.x_mps, k2.x_mps, k3.x_mps, k4.x_mps);
  state.y_m += dt_s * combine(k1.y_mps, k2.y_mps, k3.y_mps, k4.y_mps);
  state.heading_rad = core::wrap_two_pi(state.heading_rad);
}

}  // namespace

world::FlowVector drift_velocity(const VesselType& type, const world::FlowVector& current,
                                 const world::FlowVector& wind) {
  return {type.current_weight * current.east_mps + type.wind_weight * wind.east_mps,
          type.current_weight * current.north_mps + type.wind_weight * wind.north_mps};
}

StateDerivative nomoto_derivative(const VesselType& type, const VesselState& s,
                                  const world::FlowVector& drift) {
  return derivative(type, shared_speed_grid(type), s, drift);
}

void apply_actuators(const VesselType& type, const VesselOrders& orders, double dt_s,
                     VesselState& state) {
  const double rudder_order =
      std::clamp(orders.rudder_rad, -type.rudder_max_rad, type.rudder_max_rad);
  state.rudder_rad = move_towards(state.rudder_rad, rudder_order, type.rudder_rate_radps * dt_s);
  const double rpm_starboard_order = std::clamp(orders.rpm_starboard, type.rpm_min, type.rpm_max);
  const double rpm_port_order = std::clamp(orders.rpm_port, type.rpm_min, type.rpm_max);
  state.rpm_starboard =
      move_towards(state.rpm_starboard, rpm_starboard_order, type.rpm_rate_per_s * dt_s);
  state.rpm_port = move_towards(state.rpm_port, rpm_port_order, type.rpm_rate_per_s * dt_s);
}

void rk4_step(const VesselType& type, const world::FlowVector& drift, double dt_s,
              VesselState& state) {
  rk4(type, shared_speed_grid(type), drift, dt_s, state);
}

bool advance_vessel(const VesselType& type, const VesselOrders& orders,
                    const world::Environment& environment, double t_s, double dt_s,
                    double max_substep_s, VesselState& state) {
  const VesselState before = state;
  const int substeps = std::max(1, static_cast<int>(std::ceil(dt_s / max_substep_s - 1e-9)));
  const double h = dt_s / substeps;
  const SharedSpeedGrid shared = shared_speed_grid(type);
  for (int i = 0; i < substeps; ++i) {
    const double t = t_s + i * h;
    apply_actuators(type, orders, h, state);
    const auto drift = drift_velocity(type, environment.current->at(state.x_m, state.y_m, t),
                                      environment.wind->at(state.x_m, state.y_m, t));
    rk4(type, shared, drift, h, state);
  }
  if (!is_finite(state)) {
    state = before;
    return false;
  }
  if (dt_s > 0.0) {
    state.ground_east_mps = (state.x_m - before.x_m) / dt_s;
    state.ground_north_mps = (state.y_m - before.y_m) / dt_s;
  }
  return true;
}

}  // namespace vw::vessel
