#pragma once
// Keeping a safe distance to the vessel ahead on the same lane: the skipper closes up to a gap of
// `desired_clearance` and then matches the leader's speed.

namespace vw::pilot {

struct SpacingSettings {
  double min_clearance_lengths = 1.0;  // never closer than one own ship length ...
  double time_gap_s = 60.0;            // ... or one minute at the own speed
  double closing_time_s = 90.0;        // how fast a gap error is worked off
};

// Clearance (stern of the leader to bow of the follower) the follower wants at its speed.
double desired_clearance_m(double own_length_m, double own_speed_mps, const SpacingSettings& s = {});

// Highest speed that keeps the desired clearance: the leader's speed plus the gap error over the
// closing time, never negative.
double following_speed_mps(double clearance_m, double leader_speed_mps, double own_length_m,
                           double own_speed_mps, const SpacingSettings& s = {});

// Highest speed from which the vessel still stops within `distance_m` at a gentle deceleration
// (waiting before a closed bridge or lock gate); 0 at or past the stop line.
double stopping_speed_mps(double distance_m, double deceleration_mps2 = 0.03);

}  // namespace vw::pilot
