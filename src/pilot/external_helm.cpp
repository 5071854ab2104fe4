#include "pilot/external_helm.h"

#include <cmath>
#include <cstdio>

#include "core/angles.h"
#include "core/geodesy.h"
#include "core/strict_number.h"

namespace vw::pilot {
namespace {

std::string range_error(const std::string& key, const std::string& value, double low, double high,
                        const char* unit) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, "%s=%s rejected: must be a number from %g to %g %s",
                key.c_str(), value.c_str(), low, high, unit);
  return buffer;
}

}  // namespace

void ExternalHelm::take_over(const vessel::VesselState& state, double t_s) {
  external_ = true;
  direct_ = {state.rudder_rad, state.rpm_starboard, state.rpm_port};
  heading_set_point_true_rad_.reset();
  speed_set_point_mps_.reset();
  last_order_t_s_ = t_s;
}

std::optional<std::string> check_order(const vessel::VesselType& type, const std::string& key,
                                       const std::string& value) {
  using namespace helm_keys;
  const auto v = core::parse_strict_number(value);
  const double max_rudder_deg = core::rad_to_deg(type.rudder_max_rad);
  if (key == kRudderDeg) {
    if (!v || std::abs(*v) > max_rudder_deg)
      return range_error(key, value, -max_rudder_deg, max_rudder_deg, "deg");
  } else if (key == kRpmStarboard || key == kRpmPort) {
    if (!v || *v < type.rpm_min || *v > type.rpm_max)
      return range_error(key, value, type.rpm_min, type.rpm_max, "rpm");
  } else if (key == kHeadingDeg) {
    if (!v || *v < 0.0 || *v >= 360.0)
      return range_error(key, value, 0.0, 360.0, "deg (exclusive)");
  } else if (key == kSpeedMps) {
    const double low = type.steady_speed_mps_by_rpm(type.rpm_min);
    const double high = type.steady_speed_mps_by_rpm(type.rpm_max);
    if (!v || *v < low || *v > high) return range_error(key, value, low, high, "m/s");
  } else if (key == kTimeoutS) {
    if (!v || *v < 1.0 || *v > 3600.0) return range_error(key, value, 1.0, 3600.0, "s");
  } else {
    return key + " is not an order key";
  }
  return std::nullopt;
}

std::optional<std::string> check_helm_parameter(const vessel::VesselType* type,
                                                const std::string& key, const std::string& value) {
  using namespace helm_keys;
  if (key == kControl) {
    if (value == "external" || value == "pilot") return std::nullopt;
    return key + "=" + value + " rejected: must be external or pilot";
  }
  for (const char* order : kOrderKeys) {
    if (key != order) continue;
    if (type) return check_order(*type, key, value);
    if (!core::parse_strict_number(value)) return key + "=" + value + " rejected: must be a number";
    return std::nullopt;
  }
  for (const char* published : kPublishedKeys) {
    if (key != published) continue;
    if (value.empty()) return std::nullopt;  // a client may clear it (to see the next error)
    return key + " is written by vwsim: read it, do not set it";
  }
  std::string known = kControl;
  for (const char* order : kOrderKeys) known += std::string(", ") + order;
  return "unknown key " + key + " (vwsim's keys: " + known + "; docs/traci.md)";
}

std::optional<std::string> ExternalHelm::apply(const std::string& key, const std::string& value,
                                               double t_s) {
  using namespace helm_keys;
  if (auto error = check_order(*type_, key, value)) return error;
  const double v = *core::parse_strict_number(value);
  if (key == kRudderDeg) {
    direct_.rudder_rad = core::deg_to_rad(v);
    heading_set_point_true_rad_.reset();  // a rudder order switches the autopilot off
  } else if (key == kRpmStarboard || key == kRpmPort) {
    (key == kRpmStarboard ? direct_.rpm_starboard : direct_.rpm_port) = v;
    speed_set_point_mps_.reset();
  } else if (key == kHeadingDeg) {
    heading_set_point_true_rad_ = core::deg_to_rad(v);
  } else if (key == kSpeedMps) {
    speed_set_point_mps_ = v;
  } else if (key == kTimeoutS) {
    timeout_s_ = v;
  }
  last_order_t_s_ = t_s;
  return std::nullopt;
}

vessel::VesselOrders ExternalHelm::orders(const RoutePilot& pilot, const vessel::VesselState& state,
                                          double true_north_grid_rad) const {
  vessel::VesselOrders o = direct_;
  if (heading_set_point_true_rad_) {
    const double set_point_grid_rad =
        core::true_to_grid_rad(*heading_set_point_true_rad_, true_north_grid_rad);
    const double error = core::wrap_pi(set_point_grid_rad - state.heading_rad);
    o.rudder_rad = pilot.rudder_order_rad(error, state.rot_radps, state.speed_mps);
  }
  if (speed_set_point_mps_) {
    o.rpm_starboard = o.rpm_port = pilot.rpm_order(*speed_set_point_mps_, state.speed_mps);
  }
  return o;
}

}  // namespace vw::pilot
