#pragma once
// Orders from an external system (autopilot, ship handling simulator, collision avoidance under
// test) given over TraCI as vehicle parameters (docs/traci.md). Parses and checks each order
// against the vessel type; a rejected order leaves the last valid one in force.
#include <optional>
#include <string>

#include "pilot/route_pilot.h"
#include "vessel/vessel_state.h"
#include "vessel/vessel_type.h"

namespace vw::pilot {

// The parameter keys of the protocol.
namespace helm_keys {
inline constexpr const char* kControl = "vw.control";  // "external" | "pilot"
inline constexpr const char* kRudderDeg = "vw.rudder_deg";
inline constexpr const char* kRpmStarboard = "vw.rpm_s";
inline constexpr const char* kRpmPort = "vw.rpm_p";
inline constexpr const char* kHeadingDeg = "vw.heading_deg";  // autopilot set point, true
inline constexpr const char* kSpeedMps = "vw.speed_mps";      // autopilot set point
inline constexpr const char* kTimeoutS = "vw.timeout_s";      // lease without orders
inline constexpr const char* kError = "vw.error";             // written by us
inline constexpr const char* kRotDegps = "vw.rot_degps";      // written by us
inline constexpr const char* kStwMps = "vw.stw_mps";
inline constexpr const char* kRudderActualDeg = "vw.rudder_actual_deg";
inline constexpr const char* kRpmStarboardActual = "vw.rpm_s_actual";
inline constexpr const char* kRpmPortActual = "vw.rpm_p_actual";
inline constexpr const char* kTrueHeadingDeg = "vw.true_heading_deg";  // SUMO's angle is grid
inline constexpr const char* kOrderKeys[] = {kRudderDeg,  kRpmStarboard, kRpmPort,
                                             kHeadingDeg, kSpeedMps,     kTimeoutS};
inline constexpr const char* kPublishedKeys[] = {
    kError,         kRotDegps,      kStwMps, kRudderActualDeg, kRpmStarboardActual,
    kRpmPortActual, kTrueHeadingDeg};
}  // namespace helm_keys

// One order (an order key of helm_keys) against the type's limits: the error naming the key, the
// value and the allowed range, or nullopt.
std::optional<std::string> check_order(const vessel::VesselType& type, const std::string& key,
                                       const std::string& value);

// What a TraCI client may set on a "vw." key, checked before SUMO takes it: vw.control's two
// values, orders against the type (null: the vessel is not under way yet, so only that the value
// is a number), keys vwsim writes are read-only, any other vw.* key is unknown (a misspelling).
// An empty value is refused like any other text that is not a control mode or a number (only
// the keys vwsim writes may be cleared).
std::optional<std::string> check_helm_parameter(const vessel::VesselType* type,
                                                const std::string& key, const std::string& value);

class ExternalHelm {
 public:
  explicit ExternalHelm(const vessel::VesselType& type) : type_(&type) {}

  // Takes the vessel over with its current actuator state as the standing orders.
  void take_over(const vessel::VesselState& state, double t_s);
  void hand_back() { external_ = false; }
  bool external() const { return external_; }

  // One order (key, text value) at time t. Returns an error message naming the key, the value
  // and the allowed range when the order is rejected; the previous order stays in force.
  std::optional<std::string> apply(const std::string& key, const std::string& value, double t_s);

  // Whether the lease ran out: no order for longer than the timeout.
  bool timed_out(double t_s) const { return external_ && t_s - last_order_t_s_ > timeout_s_; }
  double timeout_s() const { return timeout_s_; }

  // The orders for this step: direct orders, with the autopilot set points (when given)
  // steering the rudder and the engines through the pilot's controllers. The heading set point
  // is from true north (docs/frames.md): the model's grid heading is compared with it through
  // the grid convergence γ at the vessel (core::true_north_grid_rad, 0 for a net without
  // projection).
  vessel::VesselOrders orders(const RoutePilot& pilot, const vessel::VesselState& state,
                              double true_north_grid_rad) const;

 private:
  const vessel::VesselType* type_;
  bool external_ = false;
  vessel::VesselOrders direct_;
  std::optional<double> heading_set_point_true_rad_;
  std::optional<double> speed_set_point_mps_;
  double last_order_t_s_ = 0.0;
  double timeout_s_ = 30.0;
};

}  // namespace vw::pilot
