#pragma once
// Links that leave a node together. Two tree links of different classes may leave a node at
// nearly the same bearing and run side by side for hundreds of metres before they part; a route
// arriving over one and leaving over the other then turns back on itself at the node (a U-turn
// the departure turn check refuses). Such a pair is joined into one shared link up to where
// they part, with a new node there, so the turn between them is made where they diverge.
#include "enc2sumo/network.h"

namespace vw::converters {

struct SharedStartOptions {
  // Two links run together while one stays this close to the other: this multiple of the wider
  // one's lane width, plus what they may diverge at this angle (nearly the same bearing).
  double together_lane_widths = 1.0;
  double together_angle_deg = 8.0;
  // They are joined when they run together at least this far ...
  double min_shared_m = 200.0;
  // ... and each keeps at least this much of its own beyond the new node.
  double min_rest_m = 200.0;
};

// Joins every such pair of `net` (grid networks; the waterway axis has no parallel links). The
// shared link is a new link (the next free id) along the start of the one laid in deeper water,
// whose attributes it keeps; the two links keep their ids and run from the new node on. Pairs
// too short to leave both a rest are left as they are.
void join_shared_starts(Network& net, const SharedStartOptions& options);

}  // namespace vw::converters
