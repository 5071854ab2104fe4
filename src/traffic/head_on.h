#pragma once
// Head-on encounters (COLREG 14, CEVNI 6.04): two vessels on reciprocal courses that would pass
// closer than is safe each keep to the starboard side of their fairway, so they pass port to port.
#include "traffic/overtaking.h"

namespace vw::traffic {

struct HeadOnSettings {
  double reciprocal_within_deg = 30.0;  // b heads against a's path within this
  double warning_time_s = 360.0;        // act this long before they meet
  double range_m = 1500.0;              // and never for a vessel farther away than this
  OvertakingSettings margins;           // bank margin and passing clearance
};

// The distance between the two centre lines abeam that both hulls need in a head-on encounter:
// half of both beams and the passing clearance.
inline double head_on_centres_m(double a_beam_m, double b_beam_m, const HeadOnSettings& s = {}) {
  return 0.5 * (a_beam_m + b_beam_m) + passing_clearance_m(a_beam_m, b_beam_m, s.margins);
}

// What one vessel's encounter logic sees of another (or of itself).
struct SeenHull {
  double x_m = 0.0, y_m = 0.0;
  double heading_rad = 0.0;
  double east_mps = 0.0, north_mps = 0.0;  // over ground
  double length_m = 0.0, beam_m = 0.0;
};

// True when b comes down a's route towards a: b lies ahead on a's path within the range, closer
// to it than the separation both hulls need abeam, heading against the path's direction, and
// the two meet within the warning time. Along the path, not on straight courses: in a bend the
// vessels of a two-lane river would otherwise seem to meet head-on with every passing.
bool is_head_on(const pilot::RoutePath& a_path, double a_along_m, const SeenHull& a,
                const SeenHull& b, const HeadOnSettings& s = {});

// How far to starboard a vessel keeps in a head-on encounter: as far as its lane allows
// (bank margin kept) but no farther than the separation both hulls need abeam.
double starboard_offset_m(double own_beam_m, double other_beam_m, double lane_width_m,
                          const HeadOnSettings& s = {});

// How far b's lane centre line lies to a's port where the two would meet, `a_meeting_along_m`
// along a's path (b's path searched from `b_along_m` over `window_m`); lanes that cross or lie on
// the same water give 0. Lanes of the two directions of a fairway side by side are about a lane
// width apart; a net that lays both directions on one centre line has them at 0.
double lanes_apart_m(const pilot::RoutePath& a_path, double a_meeting_along_m,
                     const pilot::RoutePath& b_path, double b_along_m, double window_m);

struct MeetingOffsets {
  double a_m = 0.0, b_m = 0.0;  // to starboard, from each one's lane centre line
};

// The offsets of a head-on pair: each keeps to starboard within its own lane
// (starboard_offset_m); where the two lanes lie closer than that leaves the centres apart
// (lanes_apart_m: both directions on the same water), each also takes half of what is still
// missing, beyond its lane if need be, up to the separation both hulls need abeam. Otherwise two
// hulls as wide as the lane would meet nearly on its centre line.
MeetingOffsets meeting_offsets(double a_beam_m, double a_lane_width_m, double b_beam_m,
                               double b_lane_width_m, double lanes_apart_m,
                               const HeadOnSettings& s = {});

// True once b is abaft a's beam and clear astern of it (the encounter is over).
bool has_passed(const SeenHull& a, const SeenHull& b);

// Lateral position of b as a sees it: positive when b is on a's starboard side.
double lateral_offset_m(const SeenHull& a, const SeenHull& b);

}  // namespace vw::traffic
