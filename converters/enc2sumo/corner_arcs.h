#pragma once
// Polyline corners replaced by circular arcs. A hull cannot follow a corner: it sails an arc of
// its turning radius, and a route whose corners are arcs at least that wide can be sailed as
// drawn (the departure turn check, docs/traffic-behaviours.md "Turns a hull cannot make").
#include <functional>
#include <vector>

#include "enc2sumo/network.h"

namespace vw::converters {

struct CornerArcOptions {
  double radius_m = 400.0;      // the arc's radius where the segments leave room for it
  double end_keep_m = 100.0;    // straight kept at both ends (netconvert cuts edges at junctions)
  double max_step_rad = 0.087;  // arc drawn in steps of at most 5 degrees
  double min_turn_rad = 0.017;  // corners turning less than 1 degree stay as they are
};

// `shape` with every inner corner turned into an arc of options.radius_m, or of the largest
// radius the neighbouring segments leave room for (each corner may use half of a segment it
// shares with another corner). `arc_ok(points)` says whether an arc may be laid (e.g. as far
// from the shore as the shape); when it refuses, the radius is halved (three times at most),
// and a corner no arc fits stays a corner.
std::vector<XY> round_corners(const std::vector<XY>& shape, const CornerArcOptions& options,
                              const std::function<bool(const std::vector<XY>&)>& arc_ok);

}  // namespace vw::converters
