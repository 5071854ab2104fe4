#pragma once
// A polyline moved sideways to its starboard (right-hand) side, keeping its segments parallel:
// each direction of a two-way link is laid beside the other with a gap between their lanes.
#include <vector>

#include "enc2sumo/network.h"

namespace vw::converters {

// `shape` offset by `offset_m` to the right of its direction of travel (mitred corners; a
// negative offset moves it to port).
std::vector<XY> offset_to_starboard(const std::vector<XY>& shape, double offset_m);

}  // namespace vw::converters
