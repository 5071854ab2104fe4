#pragma once
// One-to-one matching of truths and tracks in a plane, restricted to pairs closer than a gate:
// the pairs within the gate are found through a grid of gate-sized cells, split into connected
// groups, and each group is solved exactly by the Hungarian method (core/assignment.h). Pairs at or
// beyond the gate are never matched, so the result is the optimum of
//   Σ over matched pairs of (dᵖ − gateᵖ)
// which is what GOSPA (α = 2) and OSPA minimise with cut-off c = gate, and with p = 1 the
// gated nearest-distance assignment the SIAP association uses (docs/score.md).
#include <vector>

namespace vw::score {

struct PlanePoint {
  double x_m = 0.0;
  double y_m = 0.0;
};

struct GatedPair {
  int truth = 0;
  int track = 0;
  double distance_m = 0.0;
};

// Every truth-track pair closer than gate_m, by truth then track index.
std::vector<GatedPair> pairs_within(const std::vector<PlanePoint>& truths,
                                    const std::vector<PlanePoint>& tracks, double gate_m);

// The optimal matching over `pairs` (from pairs_within with the same gate): per truth the
// matched track, or −1.
std::vector<int> optimal_matching(const std::vector<GatedPair>& pairs, int truth_count,
                                  int track_count, double gate_m, double p);

}  // namespace vw::score
