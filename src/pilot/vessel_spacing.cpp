#include "pilot/vessel_spacing.h"

#include <algorithm>
#include <cmath>

namespace vw::pilot {

double desired_clearance_m(double own_length_m, double own_speed_mps, const SpacingSettings& s) {
  return std::max(s.min_clearance_lengths * own_length_m, s.time_gap_s * own_speed_mps);
}

double following_speed_mps(double clearance_m, double leader_speed_mps, double own_length_m,
                           double own_speed_mps, const SpacingSettings& s) {
  const double error = clearance_m - desired_clearance_m(own_length_m, own_speed_mps, s);
  return std::max(0.0, leader_speed_mps + error / s.closing_time_s);
}

double stopping_speed_mps(double distance_m, double deceleration_mps2) {
  return std::sqrt(2.0 * deceleration_mps2 * std::max(distance_m, 0.0));
}

}  // namespace vw::pilot
