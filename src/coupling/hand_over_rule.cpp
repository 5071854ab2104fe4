#include "coupling/hand_over_rule.h"

#include <cmath>

namespace vw::coupling {

bool needs_hand_over(const HandOverCase& c, const HandOverSettings& settings) {
  if (c.exact_required) return true;
  // SUMO moves a vessel it carries along its lane at its speed; its angle is the lane's there.
  const double angle_rad = c.sumo.angle_deg * M_PI / 180.0;
  const double ahead_m = c.sumo.speed_mps * c.step_s;
  const double next_x_m = c.sumo.x_m + ahead_m * std::sin(angle_rad);
  const double next_y_m = c.sumo.y_m + ahead_m * std::cos(angle_rad);
  return std::hypot(next_x_m - c.bow_x_m, next_y_m - c.bow_y_m) > settings.tolerance_m;
}

}  // namespace vw::coupling
