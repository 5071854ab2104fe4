#include "pilot/head_on.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"

namespace vw::pilot {

namespace {

// Position of b in a's frame: ahead along a's heading and to a's starboard.
std::pair<double, double> ahead_and_starboard_m(const SeenHull& a, const SeenHull& b) {
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
  const double s = std::sin(a.heading_rad), c = std::cos(a.heading_rad);
  return {dx * s + dy * c, dx * c - dy * s};
}

bool within_bow_sector(const SeenHull& a, const SeenHull& b, double sector_rad) {
  const double bearing = core::heading_of_rad(b.x_m - a.x_m, b.y_m - a.y_m);
  return std::abs(core::wrap_pi(bearing - a.heading_rad)) <= sector_rad;
}

}  // namespace

ClosestApproach closest_approach(const SeenHull& a, const SeenHull& b) {
  const double rx = b.x_m - a.x_m, ry = b.y_m - a.y_m;
  const double vx = b.east_mps - a.east_mps, vy = b.north_mps - a.north_mps;
  const double v2 = vx * vx + vy * vy;
  const double t = v2 > 1e-9 ? -(rx * vx + ry * vy) / v2 : 0.0;
  return {t, std::hypot(rx + vx * t, ry + vy * t)};
}

bool is_head_on(const SeenHull& a, const SeenHull& b, const HeadOnSettings& s) {
  const double course_difference = std::abs(core::wrap_pi(a.heading_rad - b.heading_rad));
  if (course_difference < M_PI - core::deg_to_rad(s.reciprocal_within_deg)) return false;
  if (std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) > s.range_m) return false;
  const double sector = core::deg_to_rad(s.bow_sector_deg);
  if (!within_bow_sector(a, b, sector) || !within_bow_sector(b, a, sector)) return false;
  const ClosestApproach cpa = closest_approach(a, b);
  if (cpa.time_s <= 0.0 || cpa.time_s > s.warning_time_s) return false;
  const double centres_m =
      0.5 * (a.beam_m + b.beam_m) + passing_clearance_m(a.beam_m, b.beam_m, s.margins);
  return cpa.distance_m < centres_m;
}

double starboard_offset_m(double own_beam_m, double other_beam_m, double lane_width_m,
                          const HeadOnSettings& s) {
  const double room_m = 0.5 * lane_width_m - s.margins.bank_margin_m - 0.5 * own_beam_m;
  const double needed_m =
      0.5 * (own_beam_m + other_beam_m) + passing_clearance_m(own_beam_m, other_beam_m, s.margins);
  return std::clamp(room_m, 0.0, needed_m);
}

bool has_passed(const SeenHull& a, const SeenHull& b) {
  return ahead_and_starboard_m(a, b).first < -0.5 * (a.length_m + b.length_m);
}

double lateral_offset_m(const SeenHull& a, const SeenHull& b) { return ahead_and_starboard_m(a, b).second; }

}  // namespace vw::pilot
