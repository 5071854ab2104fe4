#include "traffic/head_on.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"

namespace vw::traffic {

namespace {

// Position of b in a's frame: ahead along a's heading and to a's starboard.
std::pair<double, double> ahead_and_starboard_m(const SeenHull& a, const SeenHull& b) {
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
  const double s = std::sin(a.heading_rad), c = std::cos(a.heading_rad);
  return {dx * s + dy * c, dx * c - dy * s};
}

}  // namespace

bool is_head_on(const pilot::RoutePath& a_path, double a_along_m, const SeenHull& a,
                const SeenHull& b, const HeadOnSettings& s) {
  if (std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) > s.range_m) return false;
  const double course_difference = std::abs(core::wrap_pi(a.heading_rad - b.heading_rad));
  if (course_difference < M_PI - 2.0 * core::deg_to_rad(s.reciprocal_within_deg))
    return false;  // quick
  const pilot::PathProjection p =
      a_path.project(b.x_m, b.y_m, a_path.segment_index_at(a_along_m), a_along_m, s.range_m);
  const double ahead_m = p.along_m - a_along_m;
  if (ahead_m <= 0.0) return false;
  const double against =
      std::abs(core::wrap_pi(b.heading_rad - a_path.heading_at_rad(p.along_m) - M_PI));
  if (against > core::deg_to_rad(s.reciprocal_within_deg)) return false;
  if (std::abs(p.cross_track_m) >= head_on_centres_m(a.beam_m, b.beam_m, s)) return false;
  const double closing_mps =
      std::hypot(a.east_mps, a.north_mps) + std::hypot(b.east_mps, b.north_mps);
  return ahead_m < s.warning_time_s * closing_mps;
}

double starboard_offset_m(double own_beam_m, double other_beam_m, double lane_width_m,
                          const HeadOnSettings& s) {
  const double room_m = 0.5 * lane_width_m - s.margins.bank_margin_m - 0.5 * own_beam_m;
  const double needed_m =
      0.5 * (own_beam_m + other_beam_m) + passing_clearance_m(own_beam_m, other_beam_m, s.margins);
  return std::clamp(room_m, 0.0, needed_m);
}

double lanes_apart_m(const pilot::RoutePath& a_path, double a_meeting_along_m,
                     const pilot::RoutePath& b_path, double b_along_m, double window_m) {
  const auto [x_m, y_m] = a_path.point_at(a_meeting_along_m);
  const pilot::PathProjection p =
      b_path.project(x_m, y_m, b_path.segment_index_at(b_along_m), b_along_m, window_m);
  // a's lane centre to b's port is b's lane centre to a's port (reciprocal courses).
  return std::max(0.0, -p.cross_track_m);
}

MeetingOffsets meeting_offsets(double a_beam_m, double a_lane_width_m, double b_beam_m,
                               double b_lane_width_m, double lanes_apart_m,
                               const HeadOnSettings& s) {
  MeetingOffsets o{starboard_offset_m(a_beam_m, b_beam_m, a_lane_width_m, s),
                   starboard_offset_m(b_beam_m, a_beam_m, b_lane_width_m, s)};
  const double needed_m = head_on_centres_m(a_beam_m, b_beam_m, s);
  const double missing_m = needed_m - (std::max(lanes_apart_m, 0.0) + o.a_m + o.b_m);
  if (missing_m > 0.0) {
    o.a_m = std::min(o.a_m + 0.5 * missing_m, needed_m);
    o.b_m = std::min(o.b_m + 0.5 * missing_m, needed_m);
  }
  return o;
}

bool has_passed(const SeenHull& a, const SeenHull& b) {
  return ahead_and_starboard_m(a, b).first < -0.5 * (a.length_m + b.length_m);
}

double lateral_offset_m(const SeenHull& a, const SeenHull& b) {
  return ahead_and_starboard_m(a, b).second;
}

}  // namespace vw::traffic
