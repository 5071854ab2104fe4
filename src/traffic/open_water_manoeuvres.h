#pragma once
// The manoeuvres of the vessels in open-water encounters (COLREG 8, 13-17), kept from one
// judgement of the encounters to the next: every vessel that keeps out of the way alters course
// to starboard (and slows down where that is not enough), judged against all vessels around it,
// holds the alteration while its encounters last and returns to its track once they are past
// and clear. Each vessel judges the others on the manoeuvres they have in hand (those decided
// earlier in the same judgement included), not on their present velocities alone. A stand-on vessel
// keeps course and speed; it acts (rule 17 b) only when the best manoeuvre of the give-way vessel
// does not clear it and the closest approach is near.
#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "traffic/course_alteration.h"
#include "traffic/traffic_encounters.h"

namespace vw::traffic {

using VesselPair = std::pair<std::string, std::string>;  // ids in order

struct StandOnSettings {
  double acts_within_s = 300.0;  // the stand-on vessel acts no earlier before the closest approach
  double last_resort_within_s = 300.0;  // any two vessels whose plans meet this soon both act
};

// One vessel keeping out of the way of another in an encounter the rules judged.
struct KeepOutOfWay {
  std::size_t own = 0, other = 0;  // into the vessels
  VesselPair pair;
  double time_to_cpa_s = 0.0;
  bool crossing = false;  // a crossing (rule 15): own should not pass ahead of the other
};

struct OpenWaterCounts {
  long stand_on_acted = 0;  // (stand-on vessel, give-way vessel) judgements
};

class OpenWaterManoeuvres {
 public:
  explicit OpenWaterManoeuvres(AlterationSettings alteration = {}, StandOnSettings stand_on = {})
      : alteration_(alteration), stand_on_(stand_on) {}

  // A judgement: `duties` the encounters in hand, `neighbours[i]` the vessels around vessel i
  // that the rules judge it against, `max_offset_m[i]` its sea room to starboard, `engaged` the
  // pairs whose encounters still last.
  OpenWaterCounts judge(const std::vector<EncounterVessel>& vessels,
                        const std::vector<std::vector<std::size_t>>& neighbours,
                        const std::vector<KeepOutOfWay>& duties,
                        const std::vector<double>& max_offset_m,
                        const std::set<VesselPair>& engaged, const ColregSettings& colreg,
                        double look_ahead_s);

  // Every step: the offsets ordered move towards their targets; the orders get them and the
  // speed caps. Returns how many vessels are slowed down and how many are off their tracks.
  std::pair<long, long> apply(const std::vector<EncounterVessel>& vessels, double dt_s,
                              std::vector<TrafficOrder>& orders);

  // True while the vessel has a manoeuvre in hand: off its track, on its way back, or slowed.
  bool altering(const std::string& id) const { return manoeuvres_.count(id) > 0; }

 private:
  struct Held {
    double ordered_m = 0.0;  // the offset ordered now
    double target_m = 0.0;
    double speed_cap_mps = 1e9;
    std::set<VesselPair> pairs;  // the encounters it acts for
  };
  // What the others predict of vessel i: its hull and its manoeuvre in hand, if any.
  OtherVessel as_seen(const std::vector<EncounterVessel>& vessels, std::size_t i) const;
  // For every vessel, the neighbours that both on their manoeuvres in hand (or courses) would
  // pass closer than the safe distance within the last-resort time.
  std::vector<std::vector<std::size_t>> pairs_meeting_soon(
      const std::vector<EncounterVessel>& vessels,
      const std::vector<std::vector<std::size_t>>& neighbours, const ColregSettings& colreg) const;
  // Last-resort pairs hold their manoeuvres until the two draw apart or their closest approach
  // lies beyond the look-ahead.
  void forget_last_resort_pairs_drawing_apart(const std::vector<EncounterVessel>& vessels,
                                              const ColregSettings& colreg);
  AlterationSettings alteration_;
  StandOnSettings stand_on_;
  std::map<std::string, Held> manoeuvres_;  // by vessel
  std::set<VesselPair> last_resort_;        // pairs acting by rules 8 e / 17 b, until apart
};

}  // namespace vw::traffic
