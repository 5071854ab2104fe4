#include "traffic/vessel_spacing.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vw::traffic {

namespace {
constexpr double kMaxBackingSpeed_mps = 0.3;
constexpr double kBackingTime_s = 60.0;  // an overshoot is worked off over about this
// Inside its least gap a follower backs off faster: the set that brought it there goes on.
constexpr double kBackingOffTime_s = 15.0;
// The least gap: half the least clearance, at most this (the set closes it in minutes; a long
// ship crawling in a queue keeps its place).
constexpr double kLeastGapCap_m = 20.0;

// Backing up slowly to work off an overshoot over about `time_s`.
double backing_speed_mps(double overshoot_m, double time_s) {
  return -std::min(kMaxBackingSpeed_mps, overshoot_m / time_s);
}
}  // namespace

double desired_clearance_m(double own_length_m, double own_speed_mps, const SpacingSettings& s) {
  return std::max(s.min_clearance_lengths * own_length_m, s.time_gap_s * own_speed_mps);
}

double following_speed_mps(double clearance_m, double leader_speed_mps, double own_length_m,
                           double own_speed_mps, const SpacingSettings& s) {
  const double error = clearance_m - desired_clearance_m(own_length_m, own_speed_mps, s);
  return std::max(0.0, leader_speed_mps + error / s.closing_time_s);
}

double backing_off_speed_mps(double clearance_m, double own_length_m, const SpacingSettings& s) {
  const double least_m = std::min(0.5 * desired_clearance_m(own_length_m, 0.0, s), kLeastGapCap_m);
  if (clearance_m >= least_m) return std::numeric_limits<double>::infinity();
  return backing_speed_mps(least_m - clearance_m, kBackingOffTime_s);
}

double stopping_distance_m(const vessel::VesselType& type, double speed_mps) {
  if (speed_mps <= 0.0) return 0.0;
  const double astern_mps = type.steady_speed_mps_by_rpm(type.rpm_min);
  const double reverse_s = (type.rpm_max - type.rpm_min) / std::max(type.rpm_rate_per_s, 1e-6);
  // ∫ v dv / a(v) from 0 to v, midpoint rule; before that, the pilot's reaction (its speed
  // tracking time, PilotSettings) and half the reversing time at the initial speed.
  constexpr int kSteps = 32;
  constexpr double kReaction_s = 20.0;
  double distance_m = (kReaction_s + 0.5 * reverse_s) * speed_mps;
  const double dv = speed_mps / kSteps;
  for (int k = 0; k < kSteps; ++k) {
    const double v = (k + 0.5) * dv;
    const double deceleration = (v - astern_mps) / type.speed_time_constant_s_by_speed(v);
    distance_m += v * dv / std::max(deceleration, 1e-6);
  }
  return distance_m;
}

double stopping_speed_mps(const vessel::VesselType& type, double distance_m, double safety) {
  // Past the line (overshot, or pushed by wind or current): back up slowly.
  if (distance_m <= 0.0) return backing_speed_mps(-distance_m, kBackingTime_s);
  double lo = 0.0, hi = std::max(type.service_speed_mps, 0.5);
  if (safety * stopping_distance_m(type, hi) <= distance_m) return hi;
  for (int i = 0; i < 30; ++i) {
    const double mid = 0.5 * (lo + hi);
    (safety * stopping_distance_m(type, mid) <= distance_m ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace vw::traffic
