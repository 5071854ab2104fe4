#pragma once
// Two routes running onto the same lane (a merge, at any angle): the vessels take the common lane
// one after the other. The one that follows keeps its distance to the one ahead as if both were
// on the common lane already, measured along each route to the merge point, and never comes
// closer to it than where the two paths converge (docs/traffic-behaviours.md, "Merging").
#include <cstddef>
#include <optional>

#include "traffic/traffic_encounters.h"
#include "traffic/vessel_spacing.h"

namespace vw::traffic {

// Where the two routes first run onto the same lane from two different lanes within their next
// `edges_ahead` edges (neither vessel on it yet): the route index of that lane and where it begins
// along each path.
struct MergePoint {
  std::size_t a_edge = 0;
  std::size_t b_edge = 0;
  double a_along_m = 0.0;
  double b_along_m = 0.0;
};
std::optional<MergePoint> next_merge(const EncounterVessel& a, const EncounterVessel& b,
                                     std::size_t edges_ahead);

// How far before their merge point the two paths are still closer than `width_m` to each other
// (points at the same distance before the point on each path, every 5 m), at most `max_m`: the
// stretch where hulls converging at a shallow angle already touch.
double convergence_m(const pilot::RoutePath& a, double a_merge_m, const pilot::RoutePath& b,
                     double b_merge_m, double width_m, double max_m);

// How far the vessel's bow is short of `merge_m` along its path (negative: past it).
double bow_to_merge_m(const EncounterVessel& v, double merge_m);

// Where the two are on their ways to the merge: the follower's bow before the merge point, and
// the leader's stern past it (negative: not yet there), each along its own path.
struct MergePositions {
  double follower_bow_to_merge_m = 0.0;
  double leader_stern_past_m = 0.0;
  // The follower's clearance to the leader as if both sailed the common lane already.
  double clearance_m() const { return follower_bow_to_merge_m + leader_stern_past_m; }
};
MergePositions merge_positions(const EncounterVessel& follower, double follower_merge_m,
                               const EncounterVessel& leader, double leader_merge_m);

// The follower's speed cap: spacing's following speed at the clearance (the gap error worked
// off by the time it reaches the merge, at the earliest over spacing's closing time), and no
// faster than it stops from before the converging stretch (`convergence_m` before the merge
// point), or once the leader is on the common lane, before that stretch behind the leader.
double merging_speed_mps(const EncounterVessel& follower, const MergePositions& at,
                         double convergence_m, double leader_speed_mps,
                         const SpacingSettings& spacing);

}  // namespace vw::traffic
