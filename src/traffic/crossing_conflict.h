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

struct HullAlong {
  double along_m = 0.0;  // midships along its own path
  double length_m = 0.0;
  double beam_m = 0.0;
};

// The stretch of a vessel's path on which its hull would come within `margin_m` of the other's
// hull sailing the other path: the point ± (other's half beam + own half beam + margin) / sin θ.
// Distances from the vessel: its bow to the stretch's start, its stern to the stretch's end.
struct ConflictZone {
  double bow_to_entry_m = 0.0;   // negative: the bow is in the zone (or past it)
  double stern_to_exit_m = 0.0;  // negative: the whole hull is clear beyond it
};
ConflictZone conflict_zone(const HullAlong& own, double point_along_m, double other_beam_m,
                           double angle_rad, double margin_m);

}  // namespace vw::traffic
