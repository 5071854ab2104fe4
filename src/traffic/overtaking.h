#pragma once
// When a faster vessel may overtake a slower one on the same lane, and where both sail while
// it does: the overtaker passes on the leader's port side (CEVNI 6.10, COLREG 13), the overtaken
// vessel makes room to starboard only as far as needed. Offsets are from the lane's centre line,
// positive to starboard (RoutePilot::set_track_offset_m).
#include <algorithm>
#include <optional>

#include "pilot/route_path.h"

namespace vw::traffic {

struct OvertakingSettings {
  double bank_margin_m = 5.0;         // from each hull's outer side to the edge of the lane
  double passing_margin_m = 3.0;      // hull clearance abeam beyond the larger beam
  double min_speed_gain_mps = 0.3;    // a smaller speed advantage is not worth a pass
  double min_leader_speed_mps = 1.0;  // slower leaders wait in a queue or manoeuvre: follow them
  double gap_ahead_lengths = 1.0;     // back to the track once own stern is this many own lengths
                                      // ahead of the leader's bow
  double start_time_gap_s =
      90.0;  // start when the gap (stern to bow) is less than this at own speed
  double max_overtaking_distance_m = 8000.0;  // a longer pass is not begun
};

// Hull clearance the two keep abeam: more than the larger beam, the near-miss limit.
// (Inline: the head-on search asks for it at every pair in range.)
inline double passing_clearance_m(double own_beam_m, double other_beam_m,
                                  const OvertakingSettings& s = {}) {
  return std::max(own_beam_m, other_beam_m) + s.passing_margin_m;
}

// Lane width both hulls need abeam: both beams, the passing clearance and a bank margin each side.
double required_passing_width_m(double own_beam_m, double other_beam_m,
                                const OvertakingSettings& s = {});

// How far the overtaker sails from `clearance_m` behind the leader (stern to bow) until its stern
// is the gap ahead of the leader's bow; infinite when it is not faster.
double overtaking_distance_m(double clearance_m, double own_length_m, double leader_length_m,
                             double own_speed_mps, double leader_speed_mps,
                             const OvertakingSettings& s = {});

struct PassingOffsets {
  double overtaker_m = 0.0;  // ≤ 0: to port
  double overtaken_m = 0.0;  // ≥ 0: to starboard
};

// Offsets that give the passing clearance in a lane of this width, or none when it is too narrow.
std::optional<PassingOffsets> passing_offsets(double own_beam_m, double leader_beam_m,
                                              double lane_width_m,
                                              const OvertakingSettings& s = {});

struct OvertakingCase {
  double clearance_m = 0.0;  // leader's stern to own bow, along the lane
  double own_length_m = 0.0, own_beam_m = 0.0;
  double own_free_speed_mps = 0.0;  // what the overtaker would sail without the leader
  double leader_length_m = 0.0, leader_beam_m = 0.0;
  double leader_speed_mps = 0.0;
};

// The decision: overtake (with the offsets) when the overtaker is close behind, clearly faster
// and the lanes ahead leave room for both over the whole overtaking distance; else follow.
std::optional<PassingOffsets> decide_overtaking(const OvertakingCase& c,
                                                const pilot::RoutePath& own_path,
                                                double own_along_m,
                                                const OvertakingSettings& s = {});

}  // namespace vw::traffic
