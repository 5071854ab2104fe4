#pragma once
// Where two vessels' routes cross (the lanes' crossing inside a junction, or a lane crossed by
// another), and what each vessel must do about it: the yielder holds short of the point until
// the other's stern is clear of it (CEVNI 6.16; docs/traffic-behaviours.md, "Giving way").
#include <optional>

#include "pilot/route_path.h"

namespace vw::traffic {

// The first point, ahead along route a, where a's path between `a_from_m` and `a_to_m` crosses
// b's path between `b_from_m` and `b_to_m` at `min_angle_rad`..π − `min_angle_rad`.
struct PathCrossing {
  double a_along_m = 0.0;  // distance along a's path of the point
  double b_along_m = 0.0;
  double angle_rad = 0.0;  // between the two paths' directions there, 0..π
};
std::optional<PathCrossing> first_crossing(const pilot::RoutePath& a, double a_from_m,
                                           double a_to_m, const pilot::RoutePath& b,
                                           double b_from_m, double b_to_m, double min_angle_rad);

// How far the crossing moves along each path when the vessels sail off their lanes' centre
// lines (cross-track offsets, positive to starboard): the crossing of the two offset lines,
// the paths taken straight through the point on their nautical headings there.
struct CrossingShift {
  double a_m = 0.0;
  double b_m = 0.0;
};
CrossingShift offset_crossing_shift(double a_heading_rad, double b_heading_rad, double a_offset_m,
                                    double b_offset_m);

struct HullAlong {
  double along_m = 0.0;  // midships along its own path
  double length_m = 0.0;
  double beam_m = 0.0;
};

// The stretch of a vessel's path on which its hull would come within `margin_m` of the other's
// hull sailing the other path: the point ± (other's half beam + own half beam + margin) / sin θ.
// With a `shift_m` (offset_crossing_shift) the stretch covers the point and the shifted point.
// Distances from the vessel: its bow to the stretch's start, its stern to the stretch's end.
struct ConflictZone {
  double bow_to_entry_m = 0.0;   // negative: the bow is in the zone (or past it)
  double stern_to_exit_m = 0.0;  // negative: the whole hull is clear beyond it
};
ConflictZone conflict_zone(const HullAlong& own, double point_along_m, double other_beam_m,
                           double angle_rad, double margin_m, double shift_m = 0.0);

}  // namespace vw::traffic
