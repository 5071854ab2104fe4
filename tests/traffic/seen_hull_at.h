#pragma once
// A hull as the open-water rules see it, from a position, a heading and a speed: the test
// cases of the encounter geometry write vessels this way.
#include <cmath>

#include "traffic/head_on.h"

namespace vw::fleet_test {

inline traffic::SeenHull seen_hull_at(double x_m, double y_m, double heading_deg, double speed_mps,
                                      double length_m = 150.0, double beam_m = 23.0) {
  const double h = heading_deg * M_PI / 180.0;
  return {x_m, y_m, h, speed_mps * std::sin(h), speed_mps * std::cos(h), length_m, beam_m};
}

}  // namespace vw::fleet_test
