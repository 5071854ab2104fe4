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
// first-order lag ends up the same distance along). The hull keeps its present heading for the
// turn delay (none when it already moves across towards the offset: it is in the middle of the
// manoeuvre, and predicting it on the route's course would put it up to U * delay * sin(angle)
// off), then moves across at the alteration angle until the offset is reached, then parallel to
// the route. Legs between those moments, each at one velocity.
std::vector<Leg> legs_of(const OwnTrack& own, double track_offset_m, double speed_mps,
                         double look_ahead_s, const AlterationSettings& s) {
  const double fx = std::sin(own.track_heading_rad), fy = std::cos(own.track_heading_rad);
  const double nx = fy, ny = -fx;  // starboard
  const double angle = core::deg_to_rad(s.alteration_deg);
  const double sin_a = std::sin(angle), cos_a = std::cos(angle);
  const double sin_now = std::sin(own.heading_off_track_rad);
  const double cos_now = std::cos(own.heading_off_track_rad);
  const double lag_s = std::abs(speed_mps - own.speed_mps) > 0.05 ? own.speed_lag_s : 0.0;
  auto speed_at = [&](double t) { return t < lag_s ? own.speed_mps : speed_mps; };
  auto sailed_m = [&](double t) {  // distance through the water from now to t
    return own.speed_mps * std::min(t, lag_s) + speed_mps * std::max(0.0, t - lag_s);
  };
  const double gap_now_m = track_offset_m - own.lateral_m;
  const bool moving_towards =
      std::abs(gap_now_m) >= 1.0 && sin_now * gap_now_m > 0.0 && std::abs(sin_now) >= 0.5 * sin_a;
  const double delay_s = moving_towards ? 0.0 : s.turn_delay_s;
  const double gap_m = gap_now_m - sin_now * sailed_m(delay_s);  // left after the delay
  // When the sideways move ends: at the present speed until the lag is over, then the new one.
  double across_end_s = delay_s;
  if (std::abs(gap_m) >= 1.0) {
    double left_m = std::abs(gap_m);
    const double before_lag_s = std::max(0.0, lag_s - delay_s);
    const double first_m = own.speed_mps * sin_a * before_lag_s;
    if (first_m >= left_m && own.speed_mps > 1e-6) {
      across_end_s += left_m / (own.speed_mps * sin_a);
    } else {
      left_m -= first_m;
      across_end_s += before_lag_s + (speed_mps > 1e-6 ? left_m / (speed_mps * sin_a) : 1e9);
    }
  }
  std::vector<double> cuts{0.0, delay_s, lag_s, across_end_s, look_ahead_s};
  std::sort(cuts.begin(), cuts.end());
  const double side = gap_m > 0.0 ? 1.0 : -1.0;
  std::vector<Leg> legs;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double from = cuts[k], to = std::min(cuts[k + 1], look_ahead_s);
    if (to <= from) continue;
    const double mid = 0.5 * (from + to), v = speed_at(mid);
    double c = v, l = 0.0;  // along and across the route
    if (mid < delay_s) {
      c = v * cos_now;
      l = v * sin_now;
    } else if (std::abs(gap_m) >= 1.0 && mid < across_end_s) {
      c = v * cos_a;
      l = side * v * sin_a;
    }
    legs.push_back({to - from, c * fx + l * nx, c * fy + l * ny});
  }
  return legs;
}

// The other vessel's motion: its manoeuvre in hand, or one leg at its velocity over ground.
std::vector<Leg> other_legs(const OtherVessel& other, double look_ahead_s,
                            const AlterationSettings& s) {
  if (other.plan) {
    return legs_of(other.plan->track, other.plan->track_offset_m, other.plan->speed_mps,
                   look_ahead_s, s);
  }
  return {{look_ahead_s, other.hull.east_mps, other.hull.north_mps}};
}

// The closest approach of two vessels, each moving along its legs from its position now.
PredictedPass approach_of_legs(double dx, double dy, const std::vector<Leg>& own,
                               const std::vector<Leg>& other, double look_ahead_s) {
  PredictedPass best{{std::hypot(dx, dy), 0.0}, 0.0};
  double best_wx = 0.0, best_wy = 0.0, ox = 0.0, oy = 0.0;
  std::size_t a = 0, b = 0;
  double a_left = own.empty() ? 0.0 : own[0].duration_s;
  double b_left = other.empty() ? 0.0 : other[0].duration_s;
  double t0 = 0.0;
  while (t0 < look_ahead_s && a < own.size()) {
    // Past its last leg (rounding) the other keeps the last leg's velocity.
    const Leg& ol = b < other.size() ? other[b] : other.back();
    const double oex = other.empty() ? 0.0 : ol.east_mps;
    const double onx = other.empty() ? 0.0 : ol.north_mps;
    double duration = std::min(a_left, look_ahead_s - t0);
    if (b < other.size()) duration = std::min(duration, b_left);
    const double wx = oex - own[a].east_mps, wy = onx - own[a].north_mps;
    if (duration > 0.0) {
      const double w2 = wx * wx + wy * wy;
      const double t = w2 > 1e-12 ? std::clamp(-(dx * wx + dy * wy) / w2, 0.0, duration) : 0.0;
      const double d = std::hypot(dx + wx * t, dy + wy * t);
      if (d < best.cpa.distance_m) {
        best.cpa = {d, t0 + t};
        best_wx = -(dx + wx * t);  // own relative to the other
        best_wy = -(dy + wy * t);
        ox = oex;
        oy = onx;
      }
      dx += wx * duration;
      dy += wy * duration;
      t0 += duration;
    }
    a_left -= duration;
    b_left -= duration;
    if (a_left <= 1e-9 && ++a < own.size()) a_left = own[a].duration_s;
    if (b < other.size() && b_left <= 1e-9 && ++b < other.size()) b_left = other[b].duration_s;
    if (duration <= 0.0 && a_left > 1e-9 && (b >= other.size() || b_left > 1e-9)) break;
  }
  const double o = std::hypot(ox, oy);
  if (o > 1e-6) best.own_ahead_m = (best_wx * ox + best_wy * oy) / o;
  return best;
}

}  // namespace

ClosestApproach manoeuvre_approach(const OwnTrack& own, double track_offset_m, double speed_mps,
                                   const SeenHull& other, double look_ahead_s,
                                   const AlterationSettings& s) {
  return predicted_pass(own, track_offset_m, speed_mps,
                        OtherVessel{other, 0.0, false, false, std::nullopt}, look_ahead_s, s)
      .cpa;
}

PredictedPass predicted_pass(const OwnTrack& own, double track_offset_m, double speed_mps,
                             const OtherVessel& other, double look_ahead_s,
                             const AlterationSettings& s) {
  return approach_of_legs(other.hull.x_m - own.x_m, other.hull.y_m - own.y_m,
                          legs_of(own, track_offset_m, speed_mps, look_ahead_s, s),
                          other_legs(other, look_ahead_s, s), look_ahead_s);
}

Manoeuvre choose_manoeuvre(const OwnTrack& own, double min_offset_m, double max_offset_m,
                           const std::vector<OtherVessel>& others, double look_ahead_s,
                           const AlterationSettings& s, double least_offset_m) {
  // What each vessel must keep: the safe distance, or for those own does not keep out of the
  // way of, no less than they pass now (own must not make their encounters worse).
  std::vector<double> required_m(others.size());
  for (std::size_t k = 0; k < others.size(); ++k) {
    required_m[k] = others[k].safe_m;
    if (others[k].must_clear) continue;
    const double now_m =
        predicted_pass(own, min_offset_m, own.free_speed_mps, others[k], look_ahead_s, s)
            .cpa.distance_m;
    required_m[k] = std::min(required_m[k], now_m - 1.0);
  }
  Manoeuvre best;
  best.worst_ratio = -1.0;
  const double last_m = std::max(min_offset_m, max_offset_m);
  // Outwards from the offset in hand first (further to starboard), then back towards the track.
  std::vector<double> offsets;
  const int outwards = static_cast<int>(std::ceil((last_m - min_offset_m) / s.offset_step_m));
  for (int step = 0; step <= outwards; ++step)
    offsets.push_back(std::min(min_offset_m + step * s.offset_step_m, last_m));
  for (double back = min_offset_m - s.offset_step_m; back > least_offset_m - 1e-9;
       back -= s.offset_step_m) {
    offsets.push_back(back);
  }
  // A vessel on its way across (out, or back towards its track) keeps that way while an offset
  // on it clears: a reversal swings its heading by twice the alteration angle, and the others,
  // who predict it on the manoeuvre in hand, mispredict it at every such swing.
  const double moving_m = min_offset_m - own.lateral_m;
  if (std::abs(moving_m) >= 0.5 * s.offset_step_m) {
    std::stable_partition(offsets.begin(), offsets.end(),
                          [&](double o) { return (o - own.lateral_m) * moving_m >= 0.0; });
  }
  const int steps = std::max(s.speed_steps, 1);
  for (int tenth = steps; tenth >= 0; --tenth) {
    const double v = own.free_speed_mps * tenth / steps;
    for (const double offset : offsets) {
      double worst = std::numeric_limits<double>::infinity();
      bool others_kept = true;
      for (std::size_t k = 0; k < others.size(); ++k) {
        const PredictedPass pass = predicted_pass(own, offset, v, others[k], look_ahead_s, s);
        const double d_m = pass.cpa.distance_m;
        if (others[k].must_clear) {
          const bool ahead = others[k].stand_on_crossing && pass.own_ahead_m > 0.0;
          const double margin = ahead ? s.crossing_ahead_margin : s.planning_margin;
          worst = std::min(worst, d_m / std::max(margin * others[k].safe_m, 1.0));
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

double way_back_offset_m(const OwnTrack& own, const std::vector<OtherVessel>& others,
                         double look_ahead_s, const AlterationSettings& s) {
  const double hold_m = std::max(own.lateral_m, 0.0);
  std::vector<double> required_m;
  for (const OtherVessel& other : others) {
    const double held_m =
        predicted_pass(own, hold_m, own.free_speed_mps, other, look_ahead_s, s).cpa.distance_m;
    required_m.push_back(std::min(other.safe_m, held_m - 1.0));
  }
  for (double offset_m = 0.0; offset_m < hold_m; offset_m += s.offset_step_m) {
    bool kept = true;
    for (std::size_t k = 0; k < others.size() && kept; ++k) {
      kept = predicted_pass(own, offset_m, own.free_speed_mps, others[k], look_ahead_s, s)
                 .cpa.distance_m >= required_m[k];
    }
    if (kept) return offset_m;
  }
  return hold_m;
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
