#pragma once
// Encounters in open water by the collision regulations (COLREG 13-17): from two vessels'
// positions and velocities over ground, the closest point of approach, the situation (head-on,
// crossing, overtaking) and which vessel keeps out of the way. Straight courses: the caller
// uses it only where both routes run straight over the look-ahead (docs/traffic-behaviours.md).
#include "traffic/head_on.h"

namespace vw::traffic {

enum class Situation { none, head_on, crossing, overtaking };

const char* situation_name(Situation s);

struct ColregSettings {
  double range_m = 4000.0;           // pairs farther apart are not judged
  double look_ahead_s = 480.0;       // act on a closest approach this far ahead
  double head_on_within_deg = 12.0;  // reciprocal courses, each seeing the other ahead, within
  double abaft_beam_deg = 22.5;      // overtaking: coming up from more than this abaft the beam
  double passing_clearance_lengths = 0.5;  // hull gap wanted at the CPA, in the longer hull
  double min_passing_clearance_m = 30.0;   // ... but at least this
  double parallel_within_deg = 20.0;       // courses this close to parallel pass abeam
  double min_lane_width_m = 100.0;         // open water: both lanes at least this wide (rivers and
                                           // canals have the along-route rules)
};

struct ClosestApproach {
  double distance_m = 0.0;  // midships to midships
  double time_s = 0.0;      // from now; negative when the two are already drawing apart
};

// Straight courses at the present velocities over ground.
ClosestApproach closest_approach(const SeenHull& a, const SeenHull& b);

// The midships distance at the CPA below which the two hulls come closer than the passing
// clearance: abeam on (nearly) parallel or reciprocal courses, whatever the headings otherwise.
double safe_passing_distance_m(const SeenHull& a, const SeenHull& b, const ColregSettings& s = {});

// The same for two vessels whose routes run at the courses given: the larger of the distances on
// their headings and on their routes' courses. Two vessels on crossing routes keep the crossing
// distance while their manoeuvres (an alteration to starboard, the way back to the track) happen
// to make their headings nearly parallel: one more turn and a hull points at the other.
double safe_passing_distance_m(const SeenHull& a, double a_route_course_rad, const SeenHull& b,
                               double b_route_course_rad, const ColregSettings& s = {});

struct ColregEncounter {
  Situation situation = Situation::none;  // none: the CPA is safe or too far ahead
  bool a_gives_way = false;
  bool b_gives_way = false;  // head-on: both
  ClosestApproach cpa;
};

// Rule 13 b: which of the two, if either, comes up from more than `abaft_beam_deg` abaft the
// other's beam (by the other's heading).
enum class ComingUp { neither, a, b };
ComingUp coming_up_from_abaft(const SeenHull& a, const SeenHull& b, const ColregSettings& s = {});

// Rule 13 over an encounter in hand: a crossing in which one vessel now comes up from abaft the
// other's beam, the two still closing, has turned into overtaking, and the overtaking vessel
// keeps out of the way whatever the crossing's roles were. An overtaking stays overtaking (13 d),
// and head-on stays head-on. Returns the encounter with its situation and roles judged again.
ColregEncounter rejudged_engagement(const ColregEncounter& engaged, const SeenHull& a,
                                    const SeenHull& b, const ColregSettings& s = {});

// Head-on (14): nearly reciprocal courses with each ahead of the other: both alter to
// starboard. Overtaking (13): the vessel coming up from abaft the other's beam keeps out of the
// way. Crossing (15): the vessel that has the other on its own starboard side gives way.
ColregEncounter judge_encounter(const SeenHull& a, const SeenHull& b, const ColregSettings& s = {});

// The highest speed through its present course (at most `free_speed_mps`) at which `own`
// passes `other` no closer than `safe_m`, other keeping its velocity; searched in tenths of the
// free speed. Negative when even stopping does not keep it clear (the other must act).
double give_way_speed_mps(const SeenHull& own, const SeenHull& other, double free_speed_mps,
                          double safe_m, double look_ahead_s);

}  // namespace vw::traffic
