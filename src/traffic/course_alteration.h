#pragma once
// How a vessel keeps out of the way in open water (COLREG 8, 16, 17 b): an early, substantial
// alteration of course to starboard (the pilot's track offset, moved at a set angle to the
// track), with a reduction of speed only where the alteration alone does not give the passing
// distance. The manoeuvre is chosen from a fixed list of offsets and speeds by predicting the
// own track (straight route, offset reached at the alteration angle after the turn delay) against
// every vessel around: on the manoeuvre it has in hand, if any, else on its present velocity over
// ground.
#include <optional>
#include <vector>

#include "traffic/colreg.h"

namespace vw::traffic {

struct AlterationSettings {
  double alteration_deg = 30.0;  // course change while moving off and back onto the track:
                                 // readily apparent on radar and by sight (rule 8 b)
  double turn_delay_s = 20.0;    // the hull keeps its heading this long after the order (none
                                 // when it already moves across towards the offset)
  double max_offset_m = 2000.0;  // the farthest off its track a vessel goes with sea room (it
                                 // comes back when farther out does not clear)
  double sea_room_lane_width_m = 250.0;  // lanes at least this wide lie in open water: the
                                         // offset may leave them (narrower: stay on the lane)
  double offset_step_m = 50.0;           // offsets tried: 0, 50, ... up to the farthest
  int speed_steps = 10;                  // speeds tried: the free speed in tenths, down to 0
  double planning_margin = 1.2;  // the manoeuvre is planned for this times the safe distance (the
                                 // prediction is simpler than the hull and its pilot)
  double crossing_ahead_margin = 2.0;  // ... and this times it where the give-way vessel of a
                                       // crossing would pass ahead of the stand-on vessel (rule
                                       // 15 asks it to avoid that; the error is largest there)
};

// The own vessel as its manoeuvre starts from it: on a straight route, heading as it heads now.
struct OwnTrack {
  double x_m = 0.0, y_m = 0.0;
  double track_heading_rad = 0.0;  // the route's course
  double lateral_m = 0.0;          // off the route's centre line now, positive to starboard
  double free_speed_mps = 0.0;
  double speed_mps = 0.0;    // through the water now
  double speed_lag_s = 0.0;  // a new speed is reached after about this (its time constant)
  double heading_off_track_rad = 0.0;  // its heading now less the route's course (positive: to
                                       // starboard): a hull already moving across keeps doing so
};

// A manoeuvre a vessel has in hand: the track offset it steers for and the speed ordered.
struct PlannedTrack {
  OwnTrack track;
  double track_offset_m = 0.0;
  double speed_mps = 0.0;
};

// One vessel the manoeuvre is judged against.
struct OtherVessel {
  SeenHull hull;
  double safe_m = 0.0;               // midships distance to keep at the closest approach
  bool must_clear = false;           // own keeps out of its way (else: own must not make it worse)
  bool stand_on_crossing = false;    // own gives way to it in a crossing: passing ahead of it
                                     // needs the crossing-ahead margin
  std::optional<PlannedTrack> plan;  // its manoeuvre in hand; none: its present velocity
};

struct Manoeuvre {
  double track_offset_m = 0.0;  // positive to starboard
  double speed_mps = 0.0;
  bool clears = false;       // every must-clear vessel passes at its safe distance or more
  double worst_ratio = 0.0;  // least closest approach over its safe distance (must-clear)
};

// The closest approach within `look_ahead_s` when own steers for `track_offset_m` at `speed_mps`
// and the other keeps its velocity over ground.
ClosestApproach manoeuvre_approach(const OwnTrack& own, double track_offset_m, double speed_mps,
                                   const SeenHull& other, double look_ahead_s,
                                   const AlterationSettings& s = {});

struct PredictedPass {
  ClosestApproach cpa;
  double own_ahead_m = 0.0;  // at the CPA, own midships ahead of the other's along its course
};

// The same with the other on its manoeuvre in hand (`other.plan`), if it has one.
PredictedPass predicted_pass(const OwnTrack& own, double track_offset_m, double speed_mps,
                             const OtherVessel& other, double look_ahead_s,
                             const AlterationSettings& s = {});

// The first manoeuvre, in the order offsets (from `min_offset_m` outwards to `max_offset_m`, then
// from `min_offset_m` back towards `least_offset_m`, if lower; those on the side of the present
// lateral position that `min_offset_m` lies on first, so that a vessel moving across keeps its
// way) within speeds (free speed down to a stop), that keeps every must-clear vessel at its safe
// distance (times the planning margin, or the crossing-ahead margin) and no other vessel closer
// than its safe distance or, if less, than it would pass with `min_offset_m` at free speed. With
// none: the one with the largest worst ratio, `clears` false.
Manoeuvre choose_manoeuvre(const OwnTrack& own, double min_offset_m, double max_offset_m,
                           const std::vector<OtherVessel>& others, double look_ahead_s,
                           const AlterationSettings& s = {}, double least_offset_m = 1e300);

// Where a vessel whose encounters are over steers on its way back to its track (rule 8: past and
// clear, at full speed): the offset nearest the track, in steps from 0, from which every vessel
// of `others` passes at its safe distance or no closer than if own held its present cross-track;
// with none, that cross-track.
double way_back_offset_m(const OwnTrack& own, const std::vector<OtherVessel>& others,
                         double look_ahead_s, const AlterationSettings& s = {});

// The offset ordered now, moved from `ordered_m` towards `target_m` at the alteration angle over
// one step at `speed_mps`: the pilot then sails about that angle off its track.
double ramped_offset_m(double ordered_m, double target_m, double speed_mps, double dt_s,
                       const AlterationSettings& s = {});

// How far off its track a vessel may go on a lane this wide: the farthest offset in open water,
// else within the lane (its beam and the bank margin kept).
double max_offset_m(double lane_width_m, double own_beam_m, double bank_margin_m,
                    const AlterationSettings& s = {});

}  // namespace vw::traffic
