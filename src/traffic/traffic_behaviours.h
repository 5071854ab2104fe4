#pragma once
// The behaviours that need the other vessels, decided once per step in the serial part of the
// run loop (docs/traffic-behaviours.md): keep distance to the vessel ahead, overtake where the
// fairway is wide enough, keep to starboard in head-on encounters, wait at locks and bridges.
// The result is one TrafficOrder per vessel (a speed cap and a lateral track offset) that the
// per-vessel pilots apply, wherever they run.
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "traffic/colreg.h"
#include "traffic/course_alteration.h"
#include "traffic/head_on.h"
#include "traffic/open_water_manoeuvres.h"
#include "traffic/overtaking.h"
#include "traffic/restricted_visibility.h"
#include "traffic/track_samples.h"
#include "traffic/traffic_encounters.h"
#include "traffic/vessel_spacing.h"
#include "traffic/waterway_structures.h"

namespace vw::traffic {

struct BehaviourSettings {
  bool overtaking = true;
  bool head_on = true;
  bool give_way_at_crossings = true;
  bool colreg_in_open_water = true;      // crossing, head-on, overtaking on straight courses
  double crossing_look_ahead_s = 120.0;  // predicted conflicts this far ahead are acted on
  SpacingSettings spacing;
  OvertakingSettings overtaking_settings;
  HeadOnSettings head_on_settings;
  ColregSettings colreg;
  AlterationSettings alteration;  // how the open-water give-way vessels alter course
  StandOnSettings stand_on;
  RestrictedVisibilitySettings restricted_visibility;  // COLREG rule 19
  double straight_within_deg = 15.0;  // a route this close to its heading counts as straight
};

struct BehaviourCounters {
  long overtakings_started = 0;
  long overtakings_completed = 0;
  long overtakings_aborted = 0;  // the leader turned off, sped up, or an oncoming vessel came
  long head_on_encounters = 0;
  long give_way_steps = 0;     // vessel-steps slowed down to let a crossing or merging vessel pass
  long colreg_encounters = 0;  // open-water pairs acted on (a pair counted once)
  long colreg_give_way_steps = 0;           // vessel-steps slowed down by a COLREG encounter
  long colreg_course_alteration_steps = 0;  // vessel-steps off the track for one (or returning)
  long colreg_stand_on_acted = 0;  // encounters where the stand-on vessel had to act (rule 17)
  long restricted_visibility_steps = 0;  // vessel-steps at the safe speed of rule 19
};

// Each vessel's place in the vessels of a step, by id (views of the vessels' ids).
using VesselIndex = std::unordered_map<std::string_view, std::size_t>;

class TrafficBehaviours {
 public:
  explicit TrafficBehaviours(std::vector<StructureSpec> structures = {}, BehaviourSettings s = {});

  // One order per vessel (same order as `vessels`); external vessels get none (defaults).
  std::vector<TrafficOrder> decide(const std::vector<EncounterVessel>& vessels, double t_s,
                                   double dt_s);

  // The visibility for the next decisions (world/visibility.h; infinite: unlimited).
  void set_visibility_m(double visibility_m) { visibility_m_ = visibility_m; }

  const BehaviourCounters& counters() const { return counters_; }
  // {"overtakings_started", ..., "head_on_encounters"} for summary.json.
  nlohmann::ordered_json counters_json() const;
  // Which behaviour had the pair in hand at the last decision (for the encounter log):
  // "head_on", "overtaking", "crossing_give_way", "merging", "colreg_crossing", "colreg_head_on",
  // "colreg_overtaking", "following", "held_at_structure"; in restricted visibility the COLREG
  // ones are "restricted_visibility_crossing", ..._head_on, ..._overtaking and, with no other,
  // "restricted_visibility_safe_speed"; with none of them "none_crossing",
  // "none_opposite_lanes" (meeting on the two lanes of a waterway), "none_same_direction".
  std::string explain(const std::string& a, const std::string& b) const;
  // Per structure (summary.json "structures").
  nlohmann::ordered_json structures_json() const { return structures_.summary(); }

 private:
  struct Overtaking {
    std::string leader;
    PassingOffsets offsets;
    double until_s = 0.0;  // given up if not done by then
  };
  void keep_to_starboard(const std::vector<EncounterVessel>& vessels, const VesselIndex& index,
                         std::vector<TrafficOrder>& orders);
  std::vector<char> in_head_on_encounters(const std::vector<EncounterVessel>& vessels,
                                          const VesselIndex& index) const;
  void apply_starboard_offsets(const std::vector<EncounterVessel>& vessels,
                               const VesselIndex& index, std::vector<TrafficOrder>& orders) const;
  void overtake(const std::vector<EncounterVessel>& vessels,
                const std::vector<std::optional<Leader>>& leaders, const VesselIndex& index,
                double t_s, std::vector<TrafficOrder>& orders);
  void give_way(const std::vector<EncounterVessel>& vessels,
                const std::vector<std::optional<Leader>>& leaders, const VesselIndex& index,
                std::vector<TrafficOrder>& orders);
  // A pair whose paths cross ahead: engaged (the yielder chosen once) when their times in the
  // conflict zone overlap. False when the paths do not cross (the sampled rule judges them).
  bool judge_crossing(const EncounterVessel& a, const EncounterVessel& b);
  // Every step: each engaged yielder's speed cap to hold short of the crossing until the other
  // is clear of it; engagements end when either is through.
  void hold_short_at_crossings(const std::vector<EncounterVessel>& vessels,
                               const VesselIndex& index, std::vector<TrafficOrder>& orders,
                               std::vector<bool>& slowed);
  // A pair whose routes run onto the same lane: which of the two takes it first, decided once
  // (merge_order.h); engaged until the follower is on the common lane. False when the two come
  // from the same lane (one behind the other on the same route: not a merge).
  bool judge_merge(const EncounterVessel& a, const EncounterVessel& b);
  // Every step: each engaged follower's speed cap to slot in behind its leader.
  void keep_order_at_merges(const std::vector<EncounterVessel>& vessels, const VesselIndex& index,
                            std::vector<TrafficOrder>& orders, std::vector<bool>& slowed);
  bool in_a_pass_together(const std::string& a, const std::string& b) const;
  // following_ and situations_ for explain().
  void remember_followers_and_courses(const std::vector<EncounterVessel>& vessels,
                                      const std::vector<std::optional<Leader>>& leaders);
  bool is_following(const std::string& follower, const std::string& leader) const;
  std::optional<double> course_last_step(const std::string& id) const;
  void keep_clear_in_open_water(const std::vector<EncounterVessel>& vessels,
                                const std::vector<std::optional<Leader>>& leaders, double dt_s,
                                std::vector<TrafficOrder>& orders);
  // Rule 19: every vessel's speed capped at its safe speed for the visibility.
  void proceed_at_safe_speed(const std::vector<EncounterVessel>& vessels,
                             std::vector<TrafficOrder>& orders);
  // The vessels to keep distance to: the leader, or for a vessel abeam of its partner in a pass
  // the vessel ahead of that partner.
  std::vector<std::optional<Leader>> leaders_past_passes(
      const std::vector<EncounterVessel>& vessels,
      const std::vector<std::optional<Leader>>& leaders) const;
  void keep_distance(const std::vector<EncounterVessel>& vessels,
                     const std::vector<std::optional<Leader>>& leaders,
                     const std::vector<bool>& in_chamber, std::vector<TrafficOrder>& orders) const;

  BehaviourSettings settings_;
  WaterwayStructures structures_;
  std::map<std::string, Overtaking> overtaking_;  // by overtaker
  // Pairs keeping to starboard, with how far apart their lanes lie where they meet
  // (lanes_apart_m, from the pair's first id), found once when the encounter begins.
  std::map<std::pair<std::string, std::string>, double> head_on_;
  BehaviourCounters counters_;
  std::map<std::string, double> give_way_caps_;  // by vessel, from the last judgement
  std::set<std::pair<std::string, std::string>> give_way_pairs_;  // from the last judgement
  struct CrossingEngagement {
    bool first_gives_way = false;  // the pair's first id holds short
    double first_point_m = 0.0;    // the crossing along the first's path
    double second_point_m = 0.0;   // ... and along the second's
    double angle_rad = 0.0;
  };
  // Pairs whose paths cross ahead, with the yielder decided once, until either is through.
  std::map<std::pair<std::string, std::string>, CrossingEngagement> crossings_;
  std::set<std::pair<std::string, std::string>> crossings_judged_;  // found at this judgement
  struct MergeEngagement {
    bool first_leads = false;     // the pair's first id takes the common lane first
    std::size_t first_edge = 0;   // the common lane's index in the first's route
    std::size_t second_edge = 0;  // ... and in the second's
    double convergence_m = 0.0;   // the paths closer than the hulls need before the merge point
  };
  // Pairs about to merge, with the order decided once, until the follower is on the common lane.
  std::map<std::pair<std::string, std::string>, MergeEngagement> merges_;
  struct ColregOrder {
    double track_offset_m = 0.0;  // head-on: to starboard on the lane at once
  };
  std::map<std::string, ColregOrder> colreg_orders_;  // by vessel, from the last judgement
  std::map<std::pair<std::string, std::string>, Situation> colreg_pairs_;  // the last judgement
  struct ColregEngagement {
    Situation situation = Situation::none;
    bool first_gives_way = false;  // the pair's first id (crossing, overtaking)
  };
  // Pairs in an open-water encounter, kept with their roles until they draw apart (a crossing
  // that turns into overtaking is re-judged: rejudged_engagement).
  std::map<std::pair<std::string, std::string>, ColregEngagement> colreg_engaged_;
  OpenWaterManoeuvres manoeuvres_;  // course alterations and speeds, held between judgements
  TrackSamples tracks_;             // give_way's predictions, kept for their buffers
  // Rebuilt at every step for every vessel: flat vectors sorted by id, not trees of nodes.
  std::vector<std::pair<std::string, std::string>> following_;  // (follower, leader), last step
  std::set<std::string> held_;                                  // by a structure, last step
  std::vector<std::pair<std::string, double>> situations_;      // each route's course, last step
  long step_ = -1;
  double visibility_m_ = 1e300;  // unlimited until told
  bool restricted_ = false;      // at the last decision
};

// The speed a vessel would sail free of others: its service speed within the limit of its lane.
double free_speed_mps(const EncounterVessel& v);

// What the head-on logic sees of a vessel.
SeenHull seen_hull(const EncounterVessel& v);

}  // namespace vw::traffic
