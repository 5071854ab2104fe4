#include "pilot/route_turn_check.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"

namespace vw::pilot {

double turning_radius_m(const vessel::VesselType& type) {
  const double v_ref = std::max(type.service_speed_mps, 0.5);
  return v_ref / std::max(type.yaw_gain_per_s_by_speed(v_ref) * type.rudder_max_rad, 1e-6);
}

double sailable_radius_m(const vessel::VesselType& type) {
  return turning_radius_m(type) * (type.engine_count == 2 ? 0.7 : 1.0);
}

std::optional<TightTurn> tightest_unsailable_turn(const RoutePath& path,
                                                  const vessel::VesselType& type) {
  const double window_m = type.length_m;
  const double step_m = std::max(5.0, 0.1 * window_m);
  const double hull_radius_m = sailable_radius_m(type);
  std::optional<TightTurn> tightest;
  for (double s = 0.0; s + window_m <= path.length_m(); s += step_m) {
    const double turn_rad =
        std::abs(core::wrap_pi(path.heading_at_rad(s + window_m) - path.heading_at_rad(s)));
    const double radius_m = window_m / std::max(turn_rad, 1e-9);
    if (radius_m >= hull_radius_m || (tightest && radius_m >= tightest->radius_m)) continue;
    // A corner the hull's own turning circle cuts within its lane is sailable: that arc lies
    // R (1 / cos(turn / 2) - 1) inside the corner, and the lane leaves half its width minus
    // half the beam to either side of the track.
    const double room_m = 0.5 * (path.min_width_m(s, s + window_m) - type.beam_m);
    if (turn_rad < M_PI - 1e-3 &&
        hull_radius_m * (1.0 / std::cos(0.5 * turn_rad) - 1.0) <= room_m) {
      continue;
    }
    tightest = TightTurn{path.edge_at(s + 0.5 * window_m).edge_id, s + 0.5 * window_m, radius_m,
                         hull_radius_m};
  }
  return tightest;
}

}  // namespace vw::pilot
