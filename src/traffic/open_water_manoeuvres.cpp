#include "traffic/open_water_manoeuvres.h"

#include <algorithm>
#include <optional>
#include <string_view>
#include <utility>

#include "core/angles.h"
#include "traffic/traffic_behaviours.h"

namespace vw::traffic {
namespace {

OwnTrack track_of(const EncounterVessel& v) {
  const double speed_mps = std::max(v.state->speed_mps, 0.0);
  const double track_heading_rad = v.path->heading_at_rad(v.along_m);
  return OwnTrack{v.state->x_m,
                  v.state->y_m,
                  track_heading_rad,
                  v.cross_track_m,
                  free_speed_mps(v),
                  speed_mps,
                  v.type->speed_time_constant_s_by_speed(speed_mps),
                  core::wrap_pi(v.state->heading_rad - track_heading_rad)};
}

// The distance two vessels keep at their closest approach, by their headings and their routes.
double safe_between(const EncounterVessel& a, const EncounterVessel& b,
                    const ColregSettings& colreg) {
  return safe_passing_distance_m(seen_hull(a), a.path->heading_at_rad(a.along_m), seen_hull(b),
                                 b.path->heading_at_rad(b.along_m), colreg);
}

}  // namespace

OtherVessel OpenWaterManoeuvres::as_seen(const std::vector<EncounterVessel>& vessels,
                                         std::size_t i) const {
  OtherVessel o{seen_hull(vessels[i]), 0.0, false, false, std::nullopt};
  const auto it = manoeuvres_.find(*vessels[i].id);
  if (it != manoeuvres_.end()) {
    o.plan = PlannedTrack{track_of(vessels[i]), it->second.target_m,
                          std::min(it->second.speed_cap_mps, free_speed_mps(vessels[i]))};
  }
  return o;
}

OpenWaterCounts OpenWaterManoeuvres::judge(const std::vector<EncounterVessel>& vessels,
                                           const std::vector<std::vector<std::size_t>>& neighbours,
                                           const std::vector<KeepOutOfWay>& duties,
                                           const std::vector<double>& max_offset_m,
                                           const std::set<VesselPair>& engaged,
                                           const ColregSettings& colreg, double look_ahead_s) {
  OpenWaterCounts counts;
  const std::size_t n = vessels.size();
  forget_last_resort_pairs_drawing_apart(vessels, colreg);
  // Encounters that are over no longer hold a manoeuvre: back to the track at full speed.
  for (auto& [id, held] : manoeuvres_) {
    std::erase_if(held.pairs,
                  [&](const VesselPair& p) { return !engaged.count(p) && !last_resort_.count(p); });
    if (held.pairs.empty()) {
      held.target_m = 0.0;
      held.speed_cap_mps = 1e9;
    }
  }
  // The way back (rule 8: past and clear) is judged too: onto the offset nearest the track from
  // which every vessel around passes at its safe distance, or no closer than if the vessel held
  // its present cross-track; with none, it holds that. A vessel swinging back across a stream it
  // had just cleared made the next encounter itself, too late for the others to answer. All are
  // judged on the others seen going straight back, then set, so that no vessel's
  // way back depends on whether its neighbour came before it in the list.
  std::vector<std::pair<Held*, double>> ways_back;
  for (std::size_t i = 0; i < n; ++i) {
    const auto it = manoeuvres_.find(*vessels[i].id);
    if (it == manoeuvres_.end() || !it->second.pairs.empty()) continue;
    std::vector<OtherVessel> others;
    for (std::size_t j : neighbours[i]) {
      others.push_back(as_seen(vessels, j));
      others.back().safe_m = safe_between(vessels[i], vessels[j], colreg);
    }
    ways_back.emplace_back(
        &it->second, way_back_offset_m(track_of(vessels[i]), others, look_ahead_s, alteration_));
  }
  for (auto& [held, target_m] : ways_back) held->target_m = target_m;
  std::vector<std::vector<std::size_t>> keep_clear_of(n);
  std::vector<std::vector<VesselPair>> acts_for(n);
  std::vector<std::vector<const KeepOutOfWay*>> duties_of(n);
  for (const KeepOutOfWay& d : duties) {
    keep_clear_of[d.own].push_back(d.other);
    acts_for[d.own].push_back(d.pair);
    duties_of[d.own].push_back(&d);
  }
  auto own_track = [&](std::size_t i) { return track_of(vessels[i]); };
  auto others_of = [&](std::size_t i, const std::vector<std::size_t>& clear_of) {
    std::vector<OtherVessel> others;
    for (std::size_t j : neighbours[i]) {
      OtherVessel other = as_seen(vessels, j);
      other.safe_m = safe_between(vessels[i], vessels[j], colreg);
      other.must_clear = std::find(clear_of.begin(), clear_of.end(), j) != clear_of.end();
      other.stand_on_crossing =
          other.must_clear &&
          std::any_of(duties_of[i].begin(), duties_of[i].end(),
                      [&](const KeepOutOfWay* d) { return d->other == j && d->crossing; });
      others.push_back(std::move(other));
    }
    return others;
  };
  auto decide = [&](std::size_t i, const std::vector<std::size_t>& clear_of,
                    const std::vector<VesselPair>& pairs) {
    const OwnTrack own = own_track(i);
    Held& held = manoeuvres_[*vessels[i].id];
    // While its encounters last the vessel alters further if need be; it comes back towards its
    // track only when no offset farther out clears at that speed (in a stream of crossing
    // vessels the next one is met before the last encounter is over, and a vessel held at its
    // farthest offset had only its speed left).
    const double min_offset_m = std::min(held.target_m, max_offset_m[i]);
    const Manoeuvre m = choose_manoeuvre(own, min_offset_m, max_offset_m[i], others_of(i, clear_of),
                                         look_ahead_s, alteration_, 0.0);
    held.target_m = m.track_offset_m;
    held.speed_cap_mps = m.speed_mps < free_speed_mps(vessels[i]) - 1e-9 ? m.speed_mps : 1e9;
    held.pairs.insert(pairs.begin(), pairs.end());
    return std::pair{own, m};
  };
  // The give-way vessels, in the vessels' order; then the stand-on vessels that must act.
  std::vector<std::vector<std::size_t>> stand_on_for(n);
  std::vector<std::vector<VesselPair>> stand_on_pairs(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (keep_clear_of[i].empty()) continue;
    const auto [own, m] = decide(i, keep_clear_of[i], acts_for[i]);
    if (m.clears) continue;
    for (const KeepOutOfWay* d : duties_of[i]) {
      const OtherVessel other = as_seen(vessels, d->other);
      const double passes_m =
          predicted_pass(own, m.track_offset_m, m.speed_mps, other, look_ahead_s, alteration_)
              .cpa.distance_m;
      if (passes_m >= safe_between(vessels[i], vessels[d->other], colreg)) continue;
      if (d->time_to_cpa_s > stand_on_.acts_within_s) continue;  // the give-way may still act
      stand_on_for[d->other].push_back(i);
      stand_on_pairs[d->other].push_back(d->pair);
      ++counts.stand_on_acted;
    }
  }
  for (std::size_t j = 0; j < n; ++j) {
    if (stand_on_for[j].empty()) continue;
    std::vector<std::size_t> clear_of = keep_clear_of[j];
    clear_of.insert(clear_of.end(), stand_on_for[j].begin(), stand_on_for[j].end());
    // To starboard and by its speed (never to port: rule 17 c).
    decide(j, clear_of, stand_on_pairs[j]);
  }
  // Last resort (rules 8 e, 17 b): two vessels whose manoeuvres in hand (or courses) still bring
  // them closer than their safe distance soon both act, whatever their roles. In the streams one
  // vessel's manoeuvre makes the next pair's encounter, seen on the present velocities only once
  // it is too late for the one that should give way.
  const auto meeting = pairs_meeting_soon(vessels, neighbours, colreg);
  for (std::size_t i = 0; i < n; ++i) {
    if (meeting[i].empty()) continue;
    std::vector<std::size_t> clear_of = keep_clear_of[i];
    clear_of.insert(clear_of.end(), stand_on_for[i].begin(), stand_on_for[i].end());
    clear_of.insert(clear_of.end(), meeting[i].begin(), meeting[i].end());
    std::vector<VesselPair> pairs;
    for (std::size_t j : meeting[i]) {
      pairs.push_back(std::minmax(*vessels[i].id, *vessels[j].id));
      last_resort_.insert(pairs.back());
    }
    decide(i, clear_of, pairs);
  }
  return counts;
}

std::vector<std::vector<std::size_t>> OpenWaterManoeuvres::pairs_meeting_soon(
    const std::vector<EncounterVessel>& vessels,
    const std::vector<std::vector<std::size_t>>& neighbours, const ColregSettings& colreg) const {
  std::vector<std::vector<std::size_t>> meeting(vessels.size());
  for (std::size_t i = 0; i < vessels.size(); ++i) {
    const OtherVessel self = as_seen(vessels, i);
    const OwnTrack own = self.plan ? self.plan->track : track_of(vessels[i]);
    const double offset_m = self.plan ? self.plan->track_offset_m : own.lateral_m;
    const double speed_mps = self.plan ? self.plan->speed_mps : own.speed_mps;
    for (std::size_t j : neighbours[i]) {
      if (j < i) continue;
      const OtherVessel other = as_seen(vessels, j);
      const double passes_m = predicted_pass(own, offset_m, speed_mps, other,
                                             stand_on_.last_resort_within_s, alteration_)
                                  .cpa.distance_m;
      if (passes_m >= safe_between(vessels[i], vessels[j], colreg)) continue;
      meeting[i].push_back(j);
      meeting[j].push_back(i);
    }
  }
  return meeting;
}

void OpenWaterManoeuvres::forget_last_resort_pairs_drawing_apart(
    const std::vector<EncounterVessel>& vessels, const ColregSettings& colreg) {
  std::map<std::string_view, std::size_t> at;
  for (std::size_t i = 0; i < vessels.size(); ++i) at[*vessels[i].id] = i;
  std::erase_if(last_resort_, [&](const VesselPair& p) {
    const auto a = at.find(p.first), b = at.find(p.second);
    if (a == at.end() || b == at.end()) return true;
    const ClosestApproach c =
        closest_approach(seen_hull(vessels[a->second]), seen_hull(vessels[b->second]));
    return c.time_s <= 0.0 || c.time_s > colreg.look_ahead_s;
  });
}

std::pair<long, long> OpenWaterManoeuvres::apply(const std::vector<EncounterVessel>& vessels,
                                                 double dt_s, std::vector<TrafficOrder>& orders) {
  long slowed = 0, altering = 0;
  std::set<std::string> present;
  for (std::size_t i = 0; i < vessels.size(); ++i) {
    const auto it = manoeuvres_.find(*vessels[i].id);
    if (it == manoeuvres_.end()) continue;
    present.insert(it->first);
    Held& h = it->second;
    h.ordered_m =
        ramped_offset_m(h.ordered_m, h.target_m, vessels[i].state->speed_mps, dt_s, alteration_);
    orders[i].track_offset_m = std::max(orders[i].track_offset_m, h.ordered_m);
    orders[i].speed_cap_mps = std::min(orders[i].speed_cap_mps, h.speed_cap_mps);
    if (h.speed_cap_mps < 1e8) ++slowed;
    if (h.ordered_m > 0.0) ++altering;
  }
  // Back on the track with nothing in hand, or gone: forgotten.
  std::erase_if(manoeuvres_, [&](const auto& entry) {
    const Held& h = entry.second;
    return !present.count(entry.first) ||
           (h.pairs.empty() && h.ordered_m <= 0.0 && h.target_m <= 0.0);
  });
  return {slowed, altering};
}

}  // namespace vw::traffic
