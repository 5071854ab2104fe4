#include "traffic/merge_order.h"

#include <algorithm>
#include <cmath>

namespace vw::traffic {

namespace {
constexpr double kConvergenceStep_m = 5.0;
}  // namespace

std::optional<MergePoint> next_merge(const EncounterVessel& a, const EncounterVessel& b,
                                     std::size_t edges_ahead) {
  const auto& ra = *a.route_edges;
  const auto& rb = *b.route_edges;
  for (std::size_t k = a.edge_index + 1; k < ra.size() && k <= a.edge_index + edges_ahead; ++k) {
    for (std::size_t m = b.edge_index + 1; m < rb.size() && m <= b.edge_index + edges_ahead; ++m) {
      // From two lanes onto one; the same lane before it is one route behind the other.
      if (ra[k] == rb[m] && ra[k - 1] != rb[m - 1])
        return MergePoint{k, m, a.path->edges()[k].start_m, b.path->edges()[m].start_m};
    }
  }
  return std::nullopt;
}

double convergence_m(const pilot::RoutePath& a, double a_merge_m, const pilot::RoutePath& b,
                     double b_merge_m, double width_m, double max_m) {
  for (double x = 0.0; x < max_m; x += kConvergenceStep_m) {
    const auto [ax, ay] = a.point_at(a_merge_m - x);
    const auto [bx, by] = b.point_at(b_merge_m - x);
    if (std::hypot(ax - bx, ay - by) >= width_m) return x;
  }
  return max_m;
}

double bow_to_merge_m(const EncounterVessel& v, double merge_m) {
  return merge_m - (v.along_m + 0.5 * v.type->length_m);
}

MergePositions merge_positions(const EncounterVessel& follower, double follower_merge_m,
                               const EncounterVessel& leader, double leader_merge_m) {
  return {bow_to_merge_m(follower, follower_merge_m),
          leader.along_m - 0.5 * leader.type->length_m - leader_merge_m};
}

double merging_speed_mps(const EncounterVessel& follower, const MergePositions& at,
                         double convergence_m, double leader_speed_mps,
                         const SpacingSettings& spacing) {
  const auto& type = *follower.type;
  const double own_mps = follower.state->speed_mps;
  // The gap error is worked off by the time the follower gets to the merge, not sooner than
  // spacing's closing time: far from it, a vessel drops back gradually (the column behind it
  // must follow).
  SpacingSettings dropping_back = spacing;
  dropping_back.closing_time_s =
      std::max(spacing.closing_time_s, at.follower_bow_to_merge_m / std::max(own_mps, 0.5));
  const double keep_mps = following_speed_mps(at.clearance_m(), leader_speed_mps, type.length_m,
                                              own_mps, dropping_back);
  // Stop short of the converging stretch until the leader is at the merge, then short of the
  // stretch behind it.
  const double hold_m =
      at.follower_bow_to_merge_m + std::max(at.leader_stern_past_m, 0.0) - convergence_m;
  const double hold_mps = std::max(0.0, stopping_speed_mps(type, hold_m, kHoldShortStoppingSafety));
  return std::min(keep_mps, hold_mps);
}

}  // namespace vw::traffic
