#include "scenario/traci_orders.h"

#include <cstdio>
#include <string>

#include "core/angles.h"
#include "pilot/external_helm.h"

namespace vw::scenario {

void exchange_traci_orders(coupling::TrafficBackend& backend, Vessel& v,
                           const core::NetGeoreference* georeference, double t_s,
                           TraciCounters& counters) {
  const std::string& id = v.id;
  namespace keys = pilot::helm_keys;
  const std::string control = backend.vessel_parameter(id, keys::kControl);
  if (control == "external" && !v.client_helm.external()) {
    v.client_helm.take_over(v.state, t_s);
    ++counters.take_overs;
  } else if ((control == "pilot" || control.empty()) && v.client_helm.external()) {
    v.client_helm.hand_back();
    v.return_to_pilot();
    ++counters.hand_backs;
  } else if (!control.empty() && control != "external" && control != "pilot") {
    backend.set_vessel_parameter(id, keys::kError,
                                 "vw.control=" + control + " rejected: must be external or pilot");
    backend.set_vessel_parameter(id, keys::kControl,
                                 v.client_helm.external() ? "external" : "pilot");
    ++counters.orders_rejected;
  }
  if (!v.client_helm.external()) return;
  for (const char* key : keys::kOrderKeys) {
    const std::string value = backend.vessel_parameter(id, key);
    if (value.empty()) continue;
    backend.set_vessel_parameter(id, key, "");
    if (const auto error = v.client_helm.apply(key, value, t_s)) {
      backend.set_vessel_parameter(id, keys::kError, *error);
      ++counters.orders_rejected;
    } else {
      ++counters.orders_applied;
    }
  }
  if (v.client_helm.timed_out(t_s)) {
    v.client_helm.hand_back();
    v.return_to_pilot();
    backend.set_vessel_parameter(id, keys::kControl, "pilot");
    backend.set_vessel_parameter(id, keys::kError,
                                 "control returned to the pilot: no order for " +
                                     std::to_string(v.client_helm.timeout_s()) + " s");
    ++counters.timeouts;
    return;
  }
  char buffer[32];
  auto publish = [&](const char* key, double value) {
    std::snprintf(buffer, sizeof buffer, "%.6f", value);
    backend.set_vessel_parameter(id, key, buffer);
  };
  publish(keys::kRotDegps, core::rad_to_deg(v.state.rot_radps));
  publish(keys::kStwMps, v.state.speed_mps);
  publish(keys::kRudderActualDeg, core::rad_to_deg(v.state.rudder_rad));
  publish(keys::kRpmStarboardActual, v.state.rpm_starboard);
  publish(keys::kRpmPortActual, v.state.rpm_port);
  const double gamma_rad =
      v.true_north.true_north_grid_rad(georeference, {v.state.x_m, v.state.y_m});
  publish(keys::kTrueHeadingDeg,
          core::rad_to_deg(core::grid_to_true_rad(v.state.heading_rad, gamma_rad)));
}

}  // namespace vw::scenario
