#include "traffic/overtaking.h"

#include <algorithm>
#include <limits>

namespace vw::traffic {

double required_passing_width_m(double own_beam_m, double other_beam_m,
                                const OvertakingSettings& s) {
  return own_beam_m + other_beam_m + passing_clearance_m(own_beam_m, other_beam_m, s) +
         2.0 * s.bank_margin_m;
}

double overtaking_distance_m(double clearance_m, double own_length_m, double leader_length_m,
                             double own_speed_mps, double leader_speed_mps,
                             const OvertakingSettings& s) {
  const double closing_mps = own_speed_mps - leader_speed_mps;
  if (closing_mps <= 1e-6) return std::numeric_limits<double>::infinity();
  // Relative to the leader the overtaker covers the gap behind, both hulls and the gap ahead.
  const double relative_m = std::max(clearance_m, 0.0) + own_length_m + leader_length_m +
                            s.gap_ahead_lengths * own_length_m;
  return relative_m / closing_mps * own_speed_mps;
}

std::optional<PassingOffsets> passing_offsets(double own_beam_m, double leader_beam_m,
                                              double lane_width_m, const OvertakingSettings& s) {
  if (lane_width_m < required_passing_width_m(own_beam_m, leader_beam_m, s)) return std::nullopt;
  // Centre-to-centre distance abeam; the overtaker goes as far to port as the lane allows
  // (never more than needed), the leader gives the rest to starboard.
  const double separation_m =
      0.5 * (own_beam_m + leader_beam_m) + passing_clearance_m(own_beam_m, leader_beam_m, s);
  const double own_room_m = 0.5 * lane_width_m - s.bank_margin_m - 0.5 * own_beam_m;
  PassingOffsets o;
  o.overtaker_m = -std::min(separation_m, own_room_m);
  o.overtaken_m = separation_m + o.overtaker_m;
  return o;
}

std::optional<PassingOffsets> decide_overtaking(const OvertakingCase& c,
                                                const pilot::RoutePath& own_path,
                                                double own_along_m, const OvertakingSettings& s) {
  if (c.own_free_speed_mps - c.leader_speed_mps < s.min_speed_gain_mps) return std::nullopt;
  if (c.clearance_m > s.start_time_gap_s * c.own_free_speed_mps) return std::nullopt;
  const double distance_m = overtaking_distance_m(c.clearance_m, c.own_length_m, c.leader_length_m,
                                                  c.own_free_speed_mps, c.leader_speed_mps, s);
  if (distance_m > s.max_overtaking_distance_m) return std::nullopt;
  if (own_along_m + distance_m > own_path.length_m())
    return std::nullopt;  // no room before the end
  const double width_m = own_path.min_width_m(own_along_m, own_along_m + distance_m);
  return passing_offsets(c.own_beam_m, c.leader_beam_m, width_m, s);
}

}  // namespace vw::traffic
