#pragma once
// COLREG rule 19, conduct of vessels in restricted visibility (docs/traffic-behaviours.md
// "Restricted visibility"): below a visibility threshold every vessel proceeds at a safe speed,
// one at which it can stop within a part of the visibility by going full astern, never below
// steerage way; and no vessel stands on in an open-water crossing: both keep out of the
// way, altering course to starboard for a vessel forward of the beam (rule 19 d) and slowing down
// where that is not enough.
#include "vessel/vessel_type.h"

namespace vw::traffic {

struct RestrictedVisibilitySettings {
  double below_m = 3704.0;         // 2 nautical miles: visibility under this is restricted
  double stop_within_share = 0.5;  // stop within half the visibility
  double steerage_way_mps = 1.5;   // about 3 knots: slower, the rudder no longer steers well
};

bool visibility_restricted(double visibility_m, const RestrictedVisibilitySettings& s);

// The safe speed in restricted visibility: the highest speed up to `free_speed_mps` from which
// the vessel stops within stop_within_share of the visibility at full astern, with the pilot's
// reaction and the engines' reversing (stopping_distance_m, vessel_spacing.h), and at least
// steerage way (or the free speed, if slower). Unrestricted visibility: the free speed.
double safe_speed_mps(const vessel::VesselType& type, double visibility_m, double free_speed_mps,
                      const RestrictedVisibilitySettings& s);

}  // namespace vw::traffic
