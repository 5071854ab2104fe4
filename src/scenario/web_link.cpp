#include "scenario/web_link.h"

#include <cmath>

#include "core/angles.h"

namespace vw::scenario {

web::LivePicture live_picture_of(const VesselsById& vessels, const core::NetGeoreference* geo,
                                 double t_s, double utc_s) {
  web::LivePicture picture;
  picture.t_s = t_s;
  picture.utc_s = utc_s;
  picture.vessels.reserve(vessels.size());
  for (const auto& [id, v] : vessels) {
    const auto& s = v->state;
    web::LiveVessel w;
    w.id = id;
    w.type = v->type;
    if (geo) {
      const core::GeoPoint g = geo->to_geo({s.x_m, s.y_m});
      w.lat_deg = g.lat_deg;
      w.lon_deg = g.lon_deg;
    }
    // As truth.csv: heading and course from true north at the vessel.
    const double gamma = core::true_north_grid_rad(geo, {s.x_m, s.y_m});
    w.heading_deg = core::rad_to_deg(core::grid_to_true_rad(s.heading_rad, gamma));
    w.speed_mps = s.speed_mps;
    w.sog_mps = std::hypot(s.ground_east_mps, s.ground_north_mps);
    w.cog_deg =
        core::rad_to_deg(core::true_course_rad({s.ground_east_mps, s.ground_north_mps}, gamma));
    w.rot_degps = core::rad_to_deg(s.rot_radps);
    w.rudder_deg = core::rad_to_deg(s.rudder_rad);
    w.rpm = 0.5 * (s.rpm_starboard + s.rpm_port);
    w.control = v->client_helm.external() ? "external" : v->helm_in_command ? "scheduled" : "pilot";
    picture.vessels.push_back(std::move(w));
  }
  return picture;
}

void follow_web_run_control(web::WebStation& station, RealTimePacer& pacer, double t_s) {
  const bool was_paused = station.wait_while_paused();
  const double factor = station.run_factor();
  if (was_paused || factor != pacer.factor()) pacer.change_factor(factor, t_s);
}

void hand_web_orders_to_sumo(web::WebStation& station, const VesselsById& vessels,
                             coupling::TrafficBackend& backend) {
  long unapplied = 0;
  for (const auto& order : station.take_orders()) {
    if (!vessels.count(order.vessel_id)) {
      ++unapplied;
      continue;
    }
    try {
      for (const auto& [key, value] : order.parameters)
        backend.set_vessel_parameter(order.vessel_id, key, value);
    } catch (const coupling::BackendError&) {
      ++unapplied;
    }
  }
  if (unapplied) station.count_unapplied(unapplied);
}

}  // namespace vw::scenario
