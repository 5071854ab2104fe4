#pragma once
// Keeping a safe distance to the vessel ahead on the same lane: the skipper closes up to a gap of
// `desired_clearance` and then matches the leader's speed.

#include "vessel/vessel_type.h"

namespace vw::traffic {

struct SpacingSettings {
  double min_clearance_lengths = 1.0;  // never closer than one own ship length ...
  double time_gap_s = 60.0;            // ... or one minute at the own speed
  double closing_time_s = 90.0;        // how fast a gap error is worked off
};

// Clearance (stern of the leader to bow of the follower) the follower wants at its speed.
double desired_clearance_m(double own_length_m, double own_speed_mps,
                           const SpacingSettings& s = {});

// Highest speed that keeps the desired clearance: the leader's speed plus the gap error over the
// closing time, never negative.
double following_speed_mps(double clearance_m, double leader_speed_mps, double own_length_m,
                           double own_speed_mps, const SpacingSettings& s = {});

// Closer behind the leader than half the least clearance (at most 20 m): a speed through the
// water below 0 (backing off, at most 0.3 m/s), whatever the leader does; +∞ farther off. For a
// follower at a crawl (TrafficBehaviours): one set towards its leader by wind or current more
// than the leader is (a light craft behind a tug) would otherwise settle where the gap error's
// pull balances the difference of the two drifts, closing time × that short of the desired gap:
// nose to tail.
double backing_off_speed_mps(double clearance_m, double own_length_m,
                             const SpacingSettings& s = {});

// Distance the vessel needs to stop from `speed_mps` at full astern, by the type's own speed
// model (dv/dt = (v_steady(rpm_min) − v) / T(v)), with the time the engines take to reverse.
double stopping_distance_m(const vessel::VesselType& type, double speed_mps);

// Highest speed from which the vessel still stops within `distance_m` (with a margin: the
// stopping distance times `safety`). Past the stop line it is negative: the vessel backs up to
// the line (a waiting vessel holds its place against wind and current). Waiting before a closed
// bridge or lock door.
double stopping_speed_mps(const vessel::VesselType& type, double distance_m, double safety = 1.5);

// The safety a vessel holding short of another's way uses (at a crossing's zone, before a merge's
// converging stretch): its stopping distance times this fits before the line.
constexpr double kHoldShortStoppingSafety = 1.2;

}  // namespace vw::traffic
