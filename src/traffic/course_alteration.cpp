#include "traffic/course_alteration.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/angles.h"

namespace vw::traffic {
namespace {

struct Leg {
  double duration_s = 0.0;
  double east_mps = 0.0, north_mps = 0.0;
};

// Own motion: the speed ordered is reached after the speed lag (before it the present speed: a
// first-order lag ends up the same distance along), the hull starts moving sideways after the
// turn delay, at the alteration angle until the offset is reached, then parallel to the route.
// Legs between those moments, each at one velocity.
std::vector<Leg> legs_of(const OwnTrack& own, double track_offset_m, double speed_mps,
                         double look_ahead_s, const AlterationSettings& s) {
  const double fx = std::sin(own.track_heading_rad), fy = std::cos(own.track_heading_rad);
  const double nx = fy, ny = -fx;  // starboard
  const double gap_m = track_offset_m - own.lateral_m;
  const double angle = core::deg_to_rad(s.alteration_deg);
  const double sin_a = std::sin(angle), cos_a = std::cos(angle);
  const double lag_s = std::abs(speed_mps - own.speed_mps) > 0.05 ? own.speed_lag_s : 0.0;
  auto speed_at = [&](double t) { return t < lag_s ? own.speed_mps : speed_mps; };
  // When the sideways move ends: at the present speed until the lag is over, then the new one.
  double across_end_s = s.turn_delay_s;
  if (std::abs(gap_m) >= 1.0) {
    double left_m = std::abs(gap_m);
    const double before_lag_s = std::max(0.0, lag_s - s.turn_delay_s);
    const double first_m = own.speed_mps * sin_a * before_lag_s;
    if (first_m >= left_m && own.speed_mps > 1e-6) {
      across_end_s += left_m / (own.speed_mps * sin_a);
    } else {
      left_m -= first_m;
      across_end_s += before_lag_s + (speed_mps > 1e-6 ? left_m / (speed_mps * sin_a) : 1e9);
    }
  }
  std::vector<double> cuts{0.0, s.turn_delay_s, lag_s, across_end_s, look_ahead_s};
  std::sort(cuts.begin(), cuts.end());
  const double side = gap_m > 0.0 ? 1.0 : -1.0;
  std::vector<Leg> legs;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double from = cuts[k], to = std::min(cuts[k + 1], look_ahead_s);
    if (to <= from) continue;
    const double mid = 0.5 * (from + to), v = speed_at(mid);
    const bool across = std::abs(gap_m) >= 1.0 && mid > s.turn_delay_s && mid < across_end_s;
    const double c = across ? v * cos_a : v, l = across ? side * v * sin_a : 0.0;
    legs.push_back({to - from, c * fx + l * nx, c * fy + l * ny});
  }
  return legs;
}

}  // namespace

ClosestApproach manoeuvre_approach(const OwnTrack& own, double track_offset_m, double speed_mps,
                                   const SeenHull& other, double look_ahead_s,
                                   const AlterationSettings& s) {
  double dx = other.x_m - own.x_m, dy = other.y_m - own.y_m;
  ClosestApproach best{std::hypot(dx, dy), 0.0};
  double t0 = 0.0;
  for (const Leg& leg : legs_of(own, track_offset_m, speed_mps, look_ahead_s, s)) {
    const double duration = std::min(leg.duration_s, look_ahead_s - t0);
    if (duration <= 0.0) break;
    const double wx = other.east_mps - leg.east_mps, wy = other.north_mps - leg.north_mps;
    const double w2 = wx * wx + wy * wy;
    const double t = w2 > 1e-12 ? std::clamp(-(dx * wx + dy * wy) / w2, 0.0, duration) : 0.0;
    const double d = std::hypot(dx + wx * t, dy + wy * t);
    if (d < best.distance_m) best = {d, t0 + t};
    dx += wx * duration;
    dy += wy * duration;
    t0 += duration;
  }
  return best;
}

Manoeuvre choose_manoeuvre(const OwnTrack& own, double min_offset_m, double max_offset_m,
                           const std::vector<OtherVessel>& others, double look_ahead_s,
                           const AlterationSettings& s) {
  // What each vessel must keep: the safe distance, or for those own does not keep out of the
  // way of, no less than they pass now (own must not make their encounters worse).
  std::vector<double> required_m(others.size());
  for (std::size_t k = 0; k < others.size(); ++k) {
    required_m[k] = others[k].safe_m;
    if (others[k].must_clear) continue;
    const double now_m =
        manoeuvre_approach(own, min_offset_m, own.free_speed_mps, others[k].hull, look_ahead_s, s)
            .distance_m;
    required_m[k] = std::min(required_m[k], now_m - 1.0);
  }
  Manoeuvre best;
  best.worst_ratio = -1.0;
  const double last_m = std::max(min_offset_m, max_offset_m);
  const int steps = std::max(s.speed_steps, 1);
  for (int tenth = steps; tenth >= 0; --tenth) {
    const double v = own.free_speed_mps * tenth / steps;
    const int offsets = static_cast<int>(std::ceil((last_m - min_offset_m) / s.offset_step_m));
    for (int step = 0; step <= offsets; ++step) {
      const double offset = std::min(min_offset_m + step * s.offset_step_m, last_m);
      double worst = std::numeric_limits<double>::infinity();
      bool others_kept = true;
      for (std::size_t k = 0; k < others.size(); ++k) {
        const double d_m =
            manoeuvre_approach(own, offset, v, others[k].hull, look_ahead_s, s).distance_m;
        if (others[k].must_clear) {
          worst = std::min(worst, d_m / std::max(s.planning_margin * others[k].safe_m, 1.0));
        } else if (d_m < required_m[k]) {
          others_kept = false;
        }
      }
      if (worst >= 1.0 && others_kept) return {offset, v, true, worst};
      if (others_kept && worst > best.worst_ratio) best = {offset, v, false, worst};
    }
  }
  if (best.worst_ratio < 0.0) best = {min_offset_m, 0.0, false, 0.0};
  return best;
}

double ramped_offset_m(double ordered_m, double target_m, double speed_mps, double dt_s,
                       const AlterationSettings& s) {
  const double step_m =
      std::max(speed_mps, 0.0) * std::sin(core::deg_to_rad(s.alteration_deg)) * dt_s;
  return ordered_m < target_m ? std::min(target_m, ordered_m + step_m)
                              : std::max(target_m, ordered_m - step_m);
}

double max_offset_m(double lane_width_m, double own_beam_m, double bank_margin_m,
                    const AlterationSettings& s) {
  if (lane_width_m >= s.sea_room_lane_width_m) return s.max_offset_m;
  return std::max(0.0, 0.5 * lane_width_m - bank_margin_m - 0.5 * own_beam_m);
}

}  // namespace vw::traffic
