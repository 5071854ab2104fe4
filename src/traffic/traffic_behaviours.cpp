#include "traffic/traffic_behaviours.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string_view>
#include <tuple>

#include "core/angles.h"
#include "traffic/crossing_conflict.h"
#include "traffic/farther_than.h"
#include "traffic/head_on_windows.h"
#include "traffic/merge_order.h"

namespace vw::traffic {
namespace {

// Closer than in the fairway: a twentieth of the own length (less than the lock's 10 m gaps)
// or five seconds at the own speed.
const SpacingSettings kChamberSpacing{0.05, 5.0, 60.0};
constexpr double kCrawl_mps = 0.5;  // below it a hull hardly steers against the set
constexpr long kHeadOnEvery = 5;
constexpr long kGiveWayEvery = 5;
constexpr double kGiveWayRange_m = 900.0;    // two vessels 120 s from a crossing at up to 5.3 m/s
constexpr std::size_t kMergeEdgesAhead = 2;  // the give-way rule's merges: within two edges

// True when the two routes run onto the same lane within their next `edges_ahead` edges but the
// vessels are not on it yet: they are about to merge.
bool about_to_merge(const EncounterVessel& a, const EncounterVessel& b, std::size_t edges_ahead) {
  const auto& ra = *a.route_edges;
  const auto& rb = *b.route_edges;
  for (std::size_t k = a.edge_index + 1; k < ra.size() && k <= a.edge_index + edges_ahead; ++k) {
    for (std::size_t m = b.edge_index + 1; m < rb.size() && m <= b.edge_index + edges_ahead; ++m) {
      if (ra[k] == rb[m]) return true;
    }
  }
  return false;
}

// A hash of a route's (edge, lane), for a quick test before comparing names: equal lanes, equal
// hashes. kNoLane past a route's end (equal to it only makes about_to_merge look).
std::size_t lane_hash(const std::pair<std::string, int>& lane) {
  return std::hash<std::string_view>{}(lane.first) * 31u + static_cast<std::size_t>(lane.second);
}
constexpr std::size_t kNoLane = 0;

// On a lane at least `min_lane_width_m` wide: open water, where the open-water rules pair it.
bool on_open_water_lane(const EncounterVessel& v, double min_lane_width_m) {
  return !(v.path->edges()[v.edge_index].width_m < min_lane_width_m);
}

}  // namespace

double free_speed_mps(const EncounterVessel& v) {
  const double limit = v.path->edges()[v.edge_index].speed_limit_mps;
  return limit > 0.0 ? std::min(v.type->service_speed_mps, limit) : v.type->service_speed_mps;
}

SeenHull seen_hull(const EncounterVessel& v) {
  const auto& s = *v.state;
  return {
      s.x_m,         s.y_m, s.heading_rad, s.ground_east_mps, s.ground_north_mps, v.type->length_m,
      v.type->beam_m};
}

TrafficBehaviours::TrafficBehaviours(std::vector<StructureSpec> structures, BehaviourSettings s)
    : settings_(s), structures_(std::move(structures)), manoeuvres_(s.alteration, s.stand_on) {}

nlohmann::ordered_json TrafficBehaviours::counters_json() const {
  nlohmann::ordered_json j;
  j["overtakings_started"] = counters_.overtakings_started;
  j["overtakings_completed"] = counters_.overtakings_completed;
  j["overtakings_aborted"] = counters_.overtakings_aborted;
  j["head_on_encounters"] = counters_.head_on_encounters;
  j["give_way_vessel_steps"] = counters_.give_way_steps;
  j["colreg_encounters"] = counters_.colreg_encounters;
  j["colreg_give_way_vessel_steps"] = counters_.colreg_give_way_steps;
  j["colreg_course_alteration_vessel_steps"] = counters_.colreg_course_alteration_steps;
  j["colreg_stand_on_acted"] = counters_.colreg_stand_on_acted;
  j["restricted_visibility_vessel_steps"] = counters_.restricted_visibility_steps;
  return j;
}

std::vector<TrafficOrder> TrafficBehaviours::decide(const std::vector<EncounterVessel>& vessels,
                                                    double t_s, double dt_s) {
  ++step_;
  restricted_ = visibility_restricted(visibility_m_, settings_.restricted_visibility);
  std::vector<TrafficOrder> orders(vessels.size());
  std::vector<bool> in_chamber(vessels.size(), false);
  VesselIndex index;
  index.reserve(vessels.size());
  for (std::size_t i = 0; i < vessels.size(); ++i) index.emplace(*vessels[i].id, i);
  const auto leaders = find_leaders(vessels);
  if (!structures_.empty()) structures_.update(vessels, t_s, dt_s, orders, in_chamber);
  held_.clear();
  for (std::size_t i = 0; i < vessels.size(); ++i) {
    if (in_chamber[i] || orders[i].speed_cap_mps < 1e8) held_.insert(*vessels[i].id);
  }
  if (settings_.head_on) keep_to_starboard(vessels, index, orders);
  if (settings_.overtaking) overtake(vessels, leaders, index, t_s, orders);
  if (settings_.colreg_in_open_water) keep_clear_in_open_water(vessels, leaders, dt_s, orders);
  if (settings_.give_way_at_crossings) give_way(vessels, leaders, index, orders);
  const auto kept = leaders_past_passes(vessels, leaders);
  keep_distance(vessels, kept, in_chamber, orders);
  if (restricted_) proceed_at_safe_speed(vessels, orders);
  remember_followers_and_courses(vessels, kept);
  for (std::size_t i = 0; i < vessels.size(); ++i) {
    if (vessels[i].external) orders[i] = TrafficOrder{};
  }
  return orders;
}

void TrafficBehaviours::remember_followers_and_courses(
    const std::vector<EncounterVessel>& vessels,
    const std::vector<std::optional<Leader>>& leaders) {
  following_.clear();
  situations_.clear();
  for (std::size_t i = 0; i < vessels.size(); ++i) {
    situations_.emplace_back(*vessels[i].id, vessels[i].path->heading_at_rad(vessels[i].along_m));
    if (leaders[i]) following_.emplace_back(*vessels[i].id, *vessels[leaders[i]->index].id);
  }
  // The run loop gives the vessels in id order: sorting is then a check.
  if (!std::is_sorted(following_.begin(), following_.end()))
    std::sort(following_.begin(), following_.end());
  if (!std::is_sorted(situations_.begin(), situations_.end()))
    std::sort(situations_.begin(), situations_.end());
}

bool TrafficBehaviours::is_following(const std::string& follower, const std::string& leader) const {
  return std::binary_search(following_.begin(), following_.end(), std::pair{follower, leader});
}

std::optional<double> TrafficBehaviours::course_last_step(const std::string& id) const {
  const auto it =
      std::lower_bound(situations_.begin(), situations_.end(), id,
                       [](const auto& e, const std::string& key) { return e.first < key; });
  if (it == situations_.end() || it->first != id) return std::nullopt;
  return it->second;
}

void TrafficBehaviours::proceed_at_safe_speed(const std::vector<EncounterVessel>& vessels,
                                              std::vector<TrafficOrder>& orders) {
  for (std::size_t i = 0; i < vessels.size(); ++i) {
    if (vessels[i].external) continue;
    const double safe_mps =
        safe_speed_mps(*vessels[i].type, visibility_m_, free_speed_mps(vessels[i]),
                       settings_.restricted_visibility);
    orders[i].speed_cap_mps = std::min(orders[i].speed_cap_mps, safe_mps);
    ++counters_.restricted_visibility_steps;
  }
}

bool TrafficBehaviours::in_a_pass_together(const std::string& a, const std::string& b) const {
  const auto pass_a = overtaking_.find(a), pass_b = overtaking_.find(b);
  return (pass_a != overtaking_.end() && pass_a->second.leader == b) ||
         (pass_b != overtaking_.end() && pass_b->second.leader == a);
}

std::string TrafficBehaviours::explain(const std::string& a, const std::string& b) const {
  const auto pair = std::minmax(a, b);
  if (head_on_.count(pair)) return "head_on";
  if (in_a_pass_together(a, b)) return "overtaking";
  if (give_way_pairs_.count(pair)) return "crossing_give_way";
  if (merges_.count(pair)) return "merging";
  const auto colreg = colreg_pairs_.find(pair);
  if (colreg != colreg_pairs_.end()) {
    return std::string(restricted_ ? "restricted_visibility_" : "colreg_") +
           situation_name(colreg->second);
  }
  if (is_following(a, b) || is_following(b, a)) return "following";
  if (held_.count(a) || held_.count(b)) return "held_at_structure";
  if (restricted_) return "restricted_visibility_safe_speed";
  // No behaviour had them in hand: say how they met (on separate lanes, where each should
  // have kept to its own).
  const auto sa = course_last_step(a), sb = course_last_step(b);
  if (!sa || !sb) return "none";
  const double difference = std::abs(core::wrap_pi(*sa - *sb));
  if (difference > M_PI - core::deg_to_rad(30.0)) return "none_opposite_lanes";
  if (difference < core::deg_to_rad(30.0)) return "none_same_direction";
  return "none_crossing";
}

void TrafficBehaviours::keep_to_starboard(const std::vector<EncounterVessel>& vessels,
                                          const VesselIndex& index,
                                          std::vector<TrafficOrder>& orders) {
  const auto& s = settings_.head_on_settings;
  // Encounters end once the two have passed each other (or one left the run).
  for (auto it = head_on_.begin(); it != head_on_.end();) {
    const auto a = index.find(it->first.first), b = index.find(it->first.second);
    const bool over = a == index.end() || b == index.end() ||
                      has_passed(seen_hull(vessels[a->second]), seen_hull(vessels[b->second]));
    it = over ? head_on_.erase(it) : std::next(it);
  }
  // New encounters are looked for every kHeadOnEvery steps: they are seen minutes ahead, and
  // going through all pairs costs more than the rest of the behaviours in dense traffic.
  if (step_ % kHeadOnEvery != 0) return apply_starboard_offsets(vessels, index, orders);
  const std::vector<char> met = in_head_on_encounters(vessels, index);
  HeadOnWindows windows;
  windows.build(vessels, s.range_m);
  for_each_pair_within(vessels, s.range_m, [&](std::size_t i, std::size_t j) {
    const auto& a = vessels[i];
    const auto& b = vessels[j];
    // Off each other's paths by more than both hulls need abeam: is_head_on is false.
    const double centres_m = head_on_centres_m(a.type->beam_m, b.type->beam_m, s);
    if (windows.surely_off(i, b.state->x_m, b.state->y_m, centres_m) ||
        windows.surely_off(j, a.state->x_m, a.state->y_m, centres_m)) {
      return;
    }
    const auto pair = std::minmax(*a.id, *b.id);
    if (met[i] && met[j] && head_on_.count(pair)) return;
    if (!is_head_on(*a.path, a.along_m, seen_hull(a), seen_hull(b), s) ||
        !is_head_on(*b.path, b.along_m, seen_hull(b), seen_hull(a), s)) {
      return;
    }
    // Where they meet at their speeds over ground: how far apart their lanes lie there.
    const auto& first = *a.id == pair.first ? a : b;
    const auto& second = *a.id == pair.first ? b : a;
    const double v_first = std::hypot(first.state->ground_east_mps, first.state->ground_north_mps);
    const double v_second =
        std::hypot(second.state->ground_east_mps, second.state->ground_north_mps);
    const double apart_m = std::hypot(a.state->x_m - b.state->x_m, a.state->y_m - b.state->y_m);
    const double first_meets_m = apart_m * v_first / std::max(v_first + v_second, 1e-6);
    head_on_.emplace(pair, lanes_apart_m(*first.path, first.along_m + first_meets_m, *second.path,
                                         second.along_m, s.range_m));
    ++counters_.head_on_encounters;
  });
  apply_starboard_offsets(vessels, index, orders);
}

// One flag per vessel: in one of the head-on encounters (a quick test before the pairs' set).
std::vector<char> TrafficBehaviours::in_head_on_encounters(
    const std::vector<EncounterVessel>& vessels, const VesselIndex& index) const {
  std::vector<char> met(vessels.size(), 0);
  for (const auto& [pair, apart_m] : head_on_)
    met[index.at(pair.first)] = met[index.at(pair.second)] = 1;
  return met;
}

void TrafficBehaviours::apply_starboard_offsets(const std::vector<EncounterVessel>& vessels,
                                                const VesselIndex& index,
                                                std::vector<TrafficOrder>& orders) const {
  const auto& s = settings_.head_on_settings;
  for (const auto& [pair, apart_m] : head_on_) {
    const std::size_t a = index.at(pair.first), b = index.at(pair.second);
    const auto& va = vessels[a];
    const auto& vb = vessels[b];
    const MeetingOffsets o =
        meeting_offsets(va.type->beam_m, va.path->edges()[va.edge_index].width_m, vb.type->beam_m,
                        vb.path->edges()[vb.edge_index].width_m, apart_m, s);
    orders[a].track_offset_m = std::max(orders[a].track_offset_m, o.a_m);
    orders[b].track_offset_m = std::max(orders[b].track_offset_m, o.b_m);
  }
}

void TrafficBehaviours::overtake(const std::vector<EncounterVessel>& vessels,
                                 const std::vector<std::optional<Leader>>& leaders,
                                 const VesselIndex& index, double t_s,
                                 std::vector<TrafficOrder>& orders) {
  const auto& s = settings_.overtaking_settings;
  // In a head-on encounter, held by a structure, or in a pass: one flag per vessel.
  std::vector<char> busy = in_head_on_encounters(vessels, index);
  // Nobody jumps the queue before a lock or bridge, nor begins a pass while keeping out of the
  // way of a vessel in open water (off its track for it).
  for (std::size_t i = 0; i < vessels.size(); ++i) {
    if (orders[i].speed_cap_mps < 1e8 || manoeuvres_.altering(*vessels[i].id)) busy[i] = 1;
  }
  for (auto it = overtaking_.begin(); it != overtaking_.end();) {
    const auto o = index.find(it->first), l = index.find(it->second.leader);
    bool done = false, aborted = o == index.end() || l == index.end();
    if (!aborted) {
      const auto& own = vessels[o->second];
      const auto& leader = vessels[l->second];
      const auto ahead_m = along_offset_m(own, leader);  // the leader's midships ahead of own
      const double hulls_m = 0.5 * (own.type->length_m + leader.type->length_m);
      // The leader slows into a queue (for a merge or a crossing ahead) before the overtaker
      // has come up alongside: it drops back and follows.
      const bool leader_queues =
          ahead_m && *ahead_m > hulls_m && leader.state->speed_mps < s.min_leader_speed_mps;
      aborted = !ahead_m || busy[o->second] || busy[l->second] || own.external || leader.external ||
                t_s > it->second.until_s ||
                *ahead_m - hulls_m > 1.5 * s.start_time_gap_s * free_speed_mps(own) ||
                leader_queues;
      done = !aborted && -*ahead_m - hulls_m >= s.gap_ahead_lengths * own.type->length_m;
      if (!aborted && !done) {
        orders[o->second].track_offset_m = it->second.offsets.overtaker_m;
        orders[l->second].track_offset_m =
            std::max(orders[l->second].track_offset_m, it->second.offsets.overtaken_m);
        busy[o->second] = 1;
        busy[l->second] = 1;
      }
    }
    if (aborted) ++counters_.overtakings_aborted;
    if (done) ++counters_.overtakings_completed;
    it = aborted || done ? overtaking_.erase(it) : std::next(it);
  }
  // Nor while either is to let another vessel take a merge first: it is about to slow down.
  std::vector<char> yielding_at_merge(vessels.size(), 0);
  for (const auto& [pair, e] : merges_) {
    const auto f = index.find(e.first_leads ? pair.second : pair.first);
    if (f != index.end()) yielding_at_merge[f->second] = 1;
  }
  for (std::size_t i = 0; i < vessels.size(); ++i) {
    if (!leaders[i]) continue;
    const std::size_t j = leaders[i]->index;
    const auto& own = vessels[i];
    const auto& leader = vessels[j];
    if (busy[i] || busy[j] || own.external || leader.external) continue;
    if (yielding_at_merge[i] || yielding_at_merge[j]) continue;
    if (leader.state->speed_mps < s.min_leader_speed_mps) continue;  // a queue, not a slow vessel
    OvertakingCase c;
    c.clearance_m = leaders[i]->clearance_m;
    c.own_length_m = own.type->length_m;
    c.own_beam_m = own.type->beam_m;
    c.own_free_speed_mps = free_speed_mps(own);
    c.leader_length_m = leader.type->length_m;
    c.leader_beam_m = leader.type->beam_m;
    c.leader_speed_mps = leader.state->speed_mps;
    const auto offsets = decide_overtaking(c, *own.path, own.along_m, s);
    if (!offsets) continue;
    const double distance_m =
        overtaking_distance_m(c.clearance_m, c.own_length_m, c.leader_length_m,
                              c.own_free_speed_mps, c.leader_speed_mps, s);
    // The leader must stay on own lanes for the whole pass, with room ahead of it to come back.
    if (shared_route_ahead_m(own, leader) < distance_m) continue;
    if (leaders[j] &&
        leaders[j]->clearance_m <
            (1.0 + s.gap_ahead_lengths) * c.own_length_m +
                desired_clearance_m(c.own_length_m, c.own_free_speed_mps, settings_.spacing)) {
      continue;
    }
    overtaking_[*own.id] =
        Overtaking{*leader.id, *offsets, t_s + 3.0 * distance_m / c.own_free_speed_mps};
    ++counters_.overtakings_started;
    orders[i].track_offset_m = offsets->overtaker_m;
    orders[j].track_offset_m = std::max(orders[j].track_offset_m, offsets->overtaken_m);
    busy[i] = 1;
    busy[j] = 1;
  }
}

void TrafficBehaviours::give_way(const std::vector<EncounterVessel>& vessels,
                                 const std::vector<std::optional<Leader>>& leaders,
                                 const VesselIndex& index, std::vector<TrafficOrder>& orders) {
  // Paths that cross (off open water) go to judge_crossing: the yielder holds short of the
  // crossing. Merges, and paths that come close without crossing (CEVNI 6.16): sail both
  // routes ahead at free speed; where the two would come within a hull length of each other,
  // the vessel that reaches the conflict by changing edges (out of a harbour or side arm,
  // across the other lane) gives way to the one that stays on its edge; both changing: the one
  // farther from it. It slows down so that it gets there only after the other has cleared it.
  constexpr double kSample_s = 5.0;
  const double min_crossing_rad = core::deg_to_rad(30.0);
  const double look_ahead_s = settings_.crossing_look_ahead_s;
  // The pairs are judged every kGiveWayEvery steps (the cost grows with the square of the
  // density); the caps found hold in between.
  std::vector<bool> slowed(vessels.size(), false);
  if (step_ % kGiveWayEvery != 0) {
    for (std::size_t i = 0; i < vessels.size(); ++i) {
      const auto it = give_way_caps_.find(*vessels[i].id);
      if (it == give_way_caps_.end()) continue;
      orders[i].speed_cap_mps = std::min(orders[i].speed_cap_mps, it->second);
      slowed[i] = true;
    }
    hold_short_at_crossings(vessels, index, orders, slowed);
    keep_order_at_merges(vessels, index, orders, slowed);
    counters_.give_way_steps += std::count(slowed.begin(), slowed.end(), true);
    return;
  }
  give_way_caps_.clear();
  give_way_pairs_.clear();
  // Each route's heading now, half-way and at the end of the look-ahead: two vessels whose
  // headings are all parallel or reciprocal (channels side by side) cannot cross.
  std::vector<std::array<double, 3>> headings(vessels.size());
  for (std::size_t i = 0; i < vessels.size(); ++i) {
    const double reach_m = std::max(free_speed_mps(vessels[i]), 0.5) * look_ahead_s;
    for (int k = 0; k < 3; ++k)
      headings[i][k] = vessels[i].path->heading_at_rad(vessels[i].along_m + 0.5 * k * reach_m);
  }
  auto may_cross = [&](std::size_t i, std::size_t j) {
    for (double ha : headings[i]) {
      for (double hb : headings[j]) {
        const double d = std::abs(core::wrap_pi(ha - hb));
        if (d >= min_crossing_rad && d <= M_PI - min_crossing_rad) return true;
      }
    }
    return false;
  };
  auto in_open_water = [&](const EncounterVessel& v) {
    return settings_.colreg_in_open_water &&
           on_open_water_lane(v, settings_.colreg.min_lane_width_m);
  };
  // The lanes each route runs onto next (those about_to_merge looks at), hashed: pairs without
  // a common hash cannot merge, and most pairs are told so without comparing edge names.
  std::vector<std::array<std::size_t, kMergeEdgesAhead>> next_lanes(vessels.size());
  for (std::size_t i = 0; i < vessels.size(); ++i) {
    const auto& route = *vessels[i].route_edges;
    for (std::size_t k = 0; k < kMergeEdgesAhead; ++k) {
      const std::size_t e = vessels[i].edge_index + 1 + k;
      next_lanes[i][k] = e < route.size() ? lane_hash(route[e]) : kNoLane;
    }
  }
  auto may_merge = [&](std::size_t i, std::size_t j) {
    for (const std::size_t ha : next_lanes[i]) {
      for (const std::size_t hb : next_lanes[j]) {
        if (ha == hb) return true;
      }
    }
    return false;
  };
  tracks_.start(vessels.size(), kSample_s, look_ahead_s);
  for_each_pair_within(vessels, kGiveWayRange_m, [&](std::size_t i, std::size_t j) {
    const auto& a = vessels[i];
    const auto& b = vessels[j];
    const bool merge = may_merge(i, j) && about_to_merge(a, b, kMergeEdgesAhead);
    if (a.external || b.external || (!merge && !may_cross(i, j))) return;
    if ((leaders[i] && leaders[i]->index == j) || (leaders[j] && leaders[j]->index == i)) return;
    if ((*a.route_edges)[a.edge_index] == (*b.route_edges)[b.edge_index]) return;  // same lane
    if (head_on_.count(std::minmax(*a.id, *b.id))) return;
    if (in_a_pass_together(*a.id, *b.id)) return;
    if (colreg_pairs_.count(std::minmax(*a.id, *b.id))) return;  // the open-water rules have it
    // Paths that cross: the yielder holds short of the crossing (judge_crossing); the sampled
    // prediction below is left for merges, for paths that come close without crossing, and for
    // open water, where the COLREG rules say who gives way and the tracks are only a guide.
    if (!merge && !(in_open_water(a) && in_open_water(b)) && judge_crossing(a, b)) return;
    // Routes running onto the same lane: one takes it after the other (judge_merge).
    if (merge && judge_merge(a, b)) return;
    const double va = std::max(free_speed_mps(a), 0.5), vb = std::max(free_speed_mps(b), 0.5);
    // Hulls converging at a shallow angle (a merge) touch end to end, crossing ones about
    // midships: at a merge the reach is both half lengths.
    const double reach_m = (merge ? 0.5 * (a.type->length_m + b.type->length_m)
                                  : 0.5 * std::max(a.type->length_m, b.type->length_m)) +
                           std::max(a.type->beam_m, b.type->beam_m);
    // Each vessel's samples found once a judgement (track_samples.h).
    const std::size_t a_count = tracks_.samples_of(i, *a.path, a.along_m, va);
    const std::size_t b_count = tracks_.samples_of(j, *b.path, b.along_m, vb);
    for (std::size_t n = 0; n < tracks_.times_s().size(); ++n) {
      if (n >= a_count || n >= b_count) return;  // past a route's end
      const double t = tracks_.times_s()[n];
      const auto& sa = tracks_.sample(i, n);
      const auto& sb = tracks_.sample(j, n);
      const double along_a = sa.along_m, along_b = sb.along_m;
      if (farther_than(sa.x_m - sb.x_m, sa.y_m - sb.y_m, reach_m)) continue;
      // Only crossing courses and merges: meeting (reciprocal) is the head-on logic's, the
      // same way spacing's; lanes of the two directions side by side are no conflict.
      const double crossing_rad = std::abs(
          core::wrap_pi(a.path->heading_at_rad(along_a) - b.path->heading_at_rad(along_b)));
      const bool merging_here =
          merge && a.path->edges()[a.path->edge_index_at(along_a)].edge_id ==
                       b.path->edges()[b.path->edge_index_at(along_b)].edge_id;
      // Converging onto the common lane counts at any angle, also inside the junction where
      // the two turns' lanes run together before the common lane begins.
      if (!merge && (crossing_rad < min_crossing_rad || crossing_rad > M_PI - min_crossing_rad)) {
        continue;
      }
      if (merge && !merging_here && crossing_rad > M_PI - min_crossing_rad) continue;  // meeting
      // Leaving its edge at (or just past) the conflict: out of a side arm, across a lane.
      const bool a_changes = a.path->edge_index_at(along_a + 2.0 * reach_m) != a.edge_index;
      const bool b_changes = b.path->edge_index_at(along_b + 2.0 * reach_m) != b.edge_index;
      // Both changing edges: at a merge the vessel that turns more onto the common lane (out
      // of the side arm) gives way to the one that keeps its course (the main waterway);
      // otherwise, and when they turn alike, the one farther from the conflict.
      const double a_turn = std::abs(
          core::wrap_pi(a.path->heading_at_rad(along_a) - a.path->heading_at_rad(a.along_m)));
      const double b_turn = std::abs(
          core::wrap_pi(b.path->heading_at_rad(along_b) - b.path->heading_at_rad(b.along_m)));
      const bool by_turn = merge && std::abs(a_turn - b_turn) > core::deg_to_rad(10.0);
      const bool a_gives_way = a_changes != b_changes ? a_changes
                               : by_turn              ? a_turn > b_turn
                                         : va * t > vb * t || (va * t == vb * t && *a.id > *b.id);
      const std::size_t k = a_gives_way ? i : j;
      const auto& yielder = vessels[k];
      const auto& other = a_gives_way ? b : a;
      const double v_other = a_gives_way ? vb : va;
      // Reach the conflict only when the other is a hull length (both hulls) past it; at a
      // merge also the gap the yielder will keep behind it on the common lane.
      const double v_yielder = a_gives_way ? va : vb;
      const double distance_m = v_yielder * t - yielder.type->length_m;
      const double merge_gap_m =
          merging_here ? desired_clearance_m(yielder.type->length_m, v_yielder, settings_.spacing)
                       : 0.0;
      const double other_clear_s =
          t + (yielder.type->length_m + other.type->length_m + merge_gap_m) / v_other;
      const double cap_mps = std::max(0.0, distance_m / other_clear_s);
      orders[k].speed_cap_mps = std::min(orders[k].speed_cap_mps, cap_mps);
      auto [it, fresh] = give_way_caps_.emplace(*yielder.id, cap_mps);
      if (!fresh) it->second = std::min(it->second, cap_mps);
      slowed[k] = true;
      give_way_pairs_.insert(std::minmax(*a.id, *b.id));
      return;
    }
  });
  // Engagements of vessels that drew apart without either getting through end here.
  for (auto it = crossings_.begin(); it != crossings_.end();)
    it = crossings_judged_.count(it->first) ? std::next(it) : crossings_.erase(it);
  crossings_judged_.clear();
  hold_short_at_crossings(vessels, index, orders, slowed);
  keep_order_at_merges(vessels, index, orders, slowed);
  counters_.give_way_steps += std::count(slowed.begin(), slowed.end(), true);
}

namespace {

constexpr double kMinCrossingDeg = 30.0;
constexpr double kOverlapSlack_s = 10.0;     // times in the zone closer than this count as overlap
constexpr double kMaxConvergence_m = 400.0;  // paths converging longer than this: parallel lanes

// Whether the vessel can still stop short of a line `distance_m` ahead of its bow.
bool can_stop_within(const EncounterVessel& v, double distance_m) {
  return distance_m > 0.0 && v.state->speed_mps <= stopping_speed_mps(*v.type, distance_m, 1.0);
}

HullAlong hull_along(const EncounterVessel& v) {
  return {v.along_m, v.type->length_m, v.type->beam_m};
}

// Hull clearance wanted at the crossing: more than the near-miss limit (the larger beam), with
// room for the pilots' cross-track error in the junction's turns (a pilot cuts a polyline
// corner by up to about 25 m; the offsets now move the crossing, conflict_zones).
double crossing_margin_m(const EncounterVessel& a, const EncounterVessel& b) {
  constexpr double kTrackAllowance_m = 15.0;
  return std::max(a.type->beam_m, b.type->beam_m) + kTrackAllowance_m;
}

// Each vessel's conflict zone on its path, for the crossing at `a_point_m` along a's path and
// `b_point_m` along b's, where the two sail now (their cross-track offsets move the crossing).
std::pair<ConflictZone, ConflictZone> conflict_zones(const EncounterVessel& a, double a_point_m,
                                                     const EncounterVessel& b, double b_point_m,
                                                     double angle_rad) {
  constexpr double kMaxShift_m = 100.0;
  const double margin_m = crossing_margin_m(a, b);
  const auto shift =
      offset_crossing_shift(a.path->heading_at_rad(a_point_m), b.path->heading_at_rad(b_point_m),
                            a.cross_track_m, b.cross_track_m);
  return {conflict_zone(hull_along(a), a_point_m, b.type->beam_m, angle_rad, margin_m,
                        std::clamp(shift.a_m, -kMaxShift_m, kMaxShift_m)),
          conflict_zone(hull_along(b), b_point_m, a.type->beam_m, angle_rad, margin_m,
                        std::clamp(shift.b_m, -kMaxShift_m, kMaxShift_m))};
}

// When the vessel would be in the zone: entering as early as it could (at its free or present
// speed, the faster) and leaving as late (the slower; a vessel held in a queue is slow).
std::pair<double, double> time_in_zone_s(const EncounterVessel& v, const ConflictZone& z) {
  const double now = std::max(v.state->speed_mps, 0.0), free = free_speed_mps(v);
  const double fast = std::max({now, free, 0.5}), slow = std::max(std::min(now, free), 0.5);
  return {std::max(z.bow_to_entry_m, 0.0) / fast, z.stern_to_exit_m / slow};
}

}  // namespace

bool TrafficBehaviours::judge_crossing(const EncounterVessel& a, const EncounterVessel& b) {
  const double look_ahead_s = settings_.crossing_look_ahead_s;
  auto reach_m = [&](const EncounterVessel& v) {
    return std::max(free_speed_mps(v), 0.5) * look_ahead_s + v.type->length_m;
  };
  const auto c = first_crossing(*a.path, a.along_m - a.type->length_m, a.along_m + reach_m(a),
                                *b.path, b.along_m - b.type->length_m, b.along_m + reach_m(b),
                                core::deg_to_rad(kMinCrossingDeg));
  if (!c) return false;
  const auto pair = std::minmax(*a.id, *b.id);
  const auto [za, zb] = conflict_zones(a, c->a_along_m, b, c->b_along_m, c->angle_rad);
  if (za.stern_to_exit_m <= 0.0 || zb.stern_to_exit_m <= 0.0) return true;  // one is through
  const bool a_first = *a.id == pair.first;
  auto engaged = crossings_.find(pair);
  if (engaged == crossings_.end()) {
    const auto [a_in_s, a_out_s] = time_in_zone_s(a, za);
    const auto [b_in_s, b_out_s] = time_in_zone_s(b, zb);
    if (std::min(a_in_s, b_in_s) > look_ahead_s || a_in_s > b_out_s + kOverlapSlack_s ||
        b_in_s > a_out_s + kOverlapSlack_s) {
      return true;  // one is through before the other comes
    }
    // Decided once for the encounter: a vessel that can still stop short gives way to one
    // that cannot; then the one leaving its edge at the crossing (out of a side arm, across
    // the lane) to the one that keeps to it; then the one that gets there later at its
    // present speed (a vessel held in a column comes later).
    auto changes_edge = [](const EncounterVessel& v, double point_m) {
      return v.path->edge_index_at(point_m + v.type->length_m) != v.edge_index;
    };
    auto arrival_s = [](const EncounterVessel& v, const ConflictZone& z) {
      return std::max(z.bow_to_entry_m, 0.0) / std::max(v.state->speed_mps, 0.3);
    };
    const bool a_stops = can_stop_within(a, za.bow_to_entry_m),
               b_stops = can_stop_within(b, zb.bow_to_entry_m);
    const bool a_changes = changes_edge(a, c->a_along_m), b_changes = changes_edge(b, c->b_along_m);
    const double a_arrival_s = arrival_s(a, za), b_arrival_s = arrival_s(b, zb);
    const bool a_gives_way = a_stops != b_stops           ? a_stops
                             : a_changes != b_changes     ? a_changes
                             : a_arrival_s != b_arrival_s ? a_arrival_s > b_arrival_s
                                                          : *a.id > *b.id;
    engaged = crossings_.emplace(pair, CrossingEngagement{a_gives_way == a_first}).first;
  }
  // The roles stay; the point is refreshed (the same crossing, found again from further on).
  engaged->second.first_point_m = a_first ? c->a_along_m : c->b_along_m;
  engaged->second.second_point_m = a_first ? c->b_along_m : c->a_along_m;
  engaged->second.angle_rad = c->angle_rad;
  crossings_judged_.insert(pair);
  return true;
}

void TrafficBehaviours::hold_short_at_crossings(const std::vector<EncounterVessel>& vessels,
                                                const VesselIndex& index,
                                                std::vector<TrafficOrder>& orders,
                                                std::vector<bool>& slowed) {
  for (auto it = crossings_.begin(); it != crossings_.end();) {
    const auto first = index.find(it->first.first), second = index.find(it->first.second);
    if (first == index.end() || second == index.end()) {
      it = crossings_.erase(it);
      continue;
    }
    auto& e = it->second;
    // The yielder's and the other's indices, swapped with the roles.
    std::size_t y = e.first_gives_way ? first->second : second->second;
    std::size_t o = e.first_gives_way ? second->second : first->second;
    auto zones = [&] {
      const double y_point_m = e.first_gives_way ? e.first_point_m : e.second_point_m;
      const double o_point_m = e.first_gives_way ? e.second_point_m : e.first_point_m;
      return conflict_zones(vessels[y], y_point_m, vessels[o], o_point_m, e.angle_rad);
    };
    auto [zy, zo] = zones();
    if (zy.stern_to_exit_m <= 0.0 || zo.stern_to_exit_m <= 0.0) {
      it = crossings_.erase(it);  // one is through: the encounter is over
      continue;
    }
    const bool yielder_past_margin =
        -zy.bow_to_entry_m > 0.5 * crossing_margin_m(vessels[y], vessels[o]);
    if (zy.bow_to_entry_m < std::min(zo.bow_to_entry_m, 0.0) &&
        (zo.bow_to_entry_m < 0.0 || yielder_past_margin ||
         can_stop_within(vessels[o], zo.bow_to_entry_m))) {
      // The yielder got into the zone first after all, or deeper (pushed on, the zone moved
      // with its track in a turn, or it could not stop): it goes through and the other holds
      // short instead. Not when its bow is only in the first half of the zone's margin and the
      // other could no longer stop: it stops there and the other passes clear (a tug held short
      // and set a metre into the zone by the current had the other, 49 m off at 3 m/s, told to
      // stop).
      e.first_gives_way = !e.first_gives_way;
      std::swap(y, o);
      std::tie(zy, zo) = zones();
    }
    ++it;
    // Both bows in the zone, the yielder the less deep: it stops where it is (cap 0), and the
    // zone's margin (beam + 15 m) leaves the deeper one room to pass. Letting both go on there
    // gave 2 collisions at -e4 x e0 in the 20-site scenario's first 600 s.
    const auto& yielder = vessels[y];
    // Stop short of the zone; no slower than what brings it there once the other is clear.
    const double stop_mps = std::max(
        0.0, stopping_speed_mps(*yielder.type, zy.bow_to_entry_m, kHoldShortStoppingSafety));
    const double clear_s = zo.stern_to_exit_m / std::max(vessels[o].state->speed_mps, 0.05);
    const double cap_mps = std::max(stop_mps, zy.bow_to_entry_m / (clear_s + kOverlapSlack_s));
    orders[y].speed_cap_mps = std::min(orders[y].speed_cap_mps, cap_mps);
    slowed[y] = true;
    give_way_pairs_.insert(std::minmax(*yielder.id, *vessels[o].id));
  }
}

bool TrafficBehaviours::judge_merge(const EncounterVessel& a, const EncounterVessel& b) {
  const auto pair = std::minmax(*a.id, *b.id);
  if (merges_.count(pair)) return true;  // the order stays
  const auto m = next_merge(a, b, kMergeEdgesAhead);
  if (!m) return false;
  const double width_m = 0.5 * (a.type->beam_m + b.type->beam_m) + crossing_margin_m(a, b);
  const double converging_m =
      convergence_m(*a.path, m->a_along_m, *b.path, m->b_along_m, width_m, kMaxConvergence_m);
  const double a_bow_m = bow_to_merge_m(a, m->a_along_m), b_bow_m = bow_to_merge_m(b, m->b_along_m);
  // Decided once: a vessel that can still stop short of where the paths converge lets one that
  // cannot go first; then the vessel keeping its course (the through lane) goes first unless the
  // one joining clears the merge, with the other's gap, before it gets there; then the one ahead.
  auto turn_rad = [](const EncounterVessel& v, double merge_m) {
    return std::abs(
        core::wrap_pi(v.path->heading_at_rad(merge_m + 1.0) - v.path->heading_at_rad(v.along_m)));
  };
  // Judged at free speed: both slowed in a column would make every vessel of the through
  // column go first, however far behind.
  auto through_first = [&](const EncounterVessel& through, double through_bow_m,
                           const EncounterVessel& joining, double joining_bow_m) {
    const double free_t = free_speed_mps(through), free_j = free_speed_mps(joining);
    const double arrives_s = std::max(through_bow_m, 0.0) / std::max(free_t, 0.5);
    const double gap_m = desired_clearance_m(through.type->length_m, free_t, settings_.spacing);
    const double clears_s =
        (joining_bow_m + joining.type->length_m + gap_m) / std::max(free_j, 0.5);
    return arrives_s < clears_s;
  };
  const bool a_stops = can_stop_within(a, a_bow_m - converging_m),
             b_stops = can_stop_within(b, b_bow_m - converging_m);
  const double a_turn = turn_rad(a, m->a_along_m), b_turn = turn_rad(b, m->b_along_m);
  bool a_leads = a_bow_m < b_bow_m || (a_bow_m == b_bow_m && *a.id < *b.id);
  if (a_stops != b_stops) {
    a_leads = !a_stops;
  } else if (std::abs(a_turn - b_turn) > core::deg_to_rad(10.0)) {
    a_leads = a_turn < b_turn ? through_first(a, a_bow_m, b, b_bow_m)
                              : !through_first(b, b_bow_m, a, a_bow_m);
  }
  const bool a_first = *a.id == pair.first;
  merges_.emplace(pair, MergeEngagement{a_leads == a_first, a_first ? m->a_edge : m->b_edge,
                                        a_first ? m->b_edge : m->a_edge, converging_m});
  return true;
}

void TrafficBehaviours::keep_order_at_merges(const std::vector<EncounterVessel>& vessels,
                                             const VesselIndex& index,
                                             std::vector<TrafficOrder>& orders,
                                             std::vector<bool>& slowed) {
  for (auto it = merges_.begin(); it != merges_.end();) {
    const auto first = index.find(it->first.first), second = index.find(it->first.second);
    if (first == index.end() || second == index.end()) {
      it = merges_.erase(it);
      continue;
    }
    const auto& e = it->second;
    const std::size_t f = e.first_leads ? second->second : first->second;
    const std::size_t l = e.first_leads ? first->second : second->second;
    const std::size_t f_edge = e.first_leads ? e.second_edge : e.first_edge;
    const std::size_t l_edge = e.first_leads ? e.first_edge : e.second_edge;
    const auto& follower = vessels[f];
    const auto& leader = vessels[l];
    // The follower on the common lane: keeping distance has it (find_leaders).
    if (follower.edge_index >= f_edge || f_edge >= follower.path->edges().size() ||
        l_edge >= leader.path->edges().size()) {
      it = merges_.erase(it);
      continue;
    }
    const MergePositions at = merge_positions(follower, follower.path->edges()[f_edge].start_m,
                                              leader, leader.path->edges()[l_edge].start_m);
    if (at.clearance_m() > kGiveWayRange_m) {
      it = merges_.erase(it);  // drawn apart
      continue;
    }
    ++it;
    const double cap_mps = merging_speed_mps(follower, at, e.convergence_m, leader.state->speed_mps,
                                             settings_.spacing);
    orders[f].speed_cap_mps = std::min(orders[f].speed_cap_mps, cap_mps);
    if (cap_mps < free_speed_mps(follower)) slowed[f] = true;
  }
}

namespace {

// How far ahead the route keeps within `within_rad` of its course now (at most `reach_m`).
double straight_ahead_m(const EncounterVessel& v, double reach_m, double within_rad) {
  constexpr double kStep_m = 100.0;
  const double course = v.path->heading_at_rad(v.along_m);
  double d = 0.0;
  while (d < reach_m && v.along_m + d < v.path->length_m()) {
    if (std::abs(core::wrap_pi(v.path->heading_at_rad(v.along_m + d + kStep_m) - course)) >
        within_rad) {
      break;
    }
    d += kStep_m;
  }
  return d;
}

// The vessels on lanes at least `min_lane_width_m` wide: the open-water rules pair only these,
// so the pair search leaves the others out (it is the costliest search: the widest range).
std::vector<char> on_open_water_lanes(const std::vector<EncounterVessel>& vessels,
                                      double min_lane_width_m) {
  std::vector<char> open(vessels.size());
  for (std::size_t i = 0; i < vessels.size(); ++i)
    open[i] = on_open_water_lane(vessels[i], min_lane_width_m);
  return open;
}

}  // namespace

void TrafficBehaviours::keep_clear_in_open_water(const std::vector<EncounterVessel>& vessels,
                                                 const std::vector<std::optional<Leader>>& leaders,
                                                 double dt_s, std::vector<TrafficOrder>& orders) {
  // COLREG 13-17 where both vessels sail straight courses over the time to their closest
  // approach (open water; in bends and junctions the along-route rules above decide). Judged
  // every kGiveWayEvery steps; the orders hold in between, the course alterations (the offsets
  // of open_water_manoeuvres.h) move on every step.
  const auto& s = settings_.colreg;
  auto apply = [&] {
    for (std::size_t i = 0; i < vessels.size(); ++i) {
      const auto it = colreg_orders_.find(*vessels[i].id);
      if (it == colreg_orders_.end()) continue;
      orders[i].track_offset_m = std::max(orders[i].track_offset_m, it->second.track_offset_m);
    }
    const auto [slowed, altering] = manoeuvres_.apply(vessels, dt_s, orders);
    counters_.colreg_give_way_steps += slowed;
    counters_.colreg_course_alteration_steps += altering;
  };
  if (step_ % kGiveWayEvery != 0) return apply();
  colreg_orders_.clear();
  colreg_pairs_.clear();
  const double within_rad = core::deg_to_rad(settings_.straight_within_deg);
  const auto open_water = on_open_water_lanes(vessels, s.min_lane_width_m);
  // Only the vessels the search pairs need it (on rivers and canals none does).
  std::vector<double> straight_m(vessels.size());
  for (std::size_t i = 0; i < vessels.size(); ++i) {
    if (!open_water[i]) continue;
    straight_m[i] = straight_ahead_m(
        vessels[i], std::max(free_speed_mps(vessels[i]), 0.5) * s.look_ahead_s, within_rad);
  }
  std::set<std::pair<std::string, std::string>> on_now;
  std::vector<std::vector<std::size_t>> neighbours(vessels.size());
  std::vector<KeepOutOfWay> duties;
  for_each_pair_within_among(vessels, open_water, s.range_m, [&](std::size_t i, std::size_t j) {
    const auto& a = vessels[i];
    const auto& b = vessels[j];
    if ((leaders[i] && leaders[i]->index == j) || (leaders[j] && leaders[j]->index == i)) return;
    if ((*a.route_edges)[a.edge_index] == (*b.route_edges)[b.edge_index]) return;  // same lane
    const auto pair = std::minmax(*a.id, *b.id);
    if (head_on_.count(pair) || in_a_pass_together(*a.id, *b.id)) return;
    if (about_to_merge(a, b, 3)) return;  // the along-route rule's (and then spacing's)
    if (a.path->edges()[a.edge_index].width_m < s.min_lane_width_m ||
        b.path->edges()[b.edge_index].width_m < s.min_lane_width_m) {
      return;
    }
    neighbours[i].push_back(j);
    neighbours[j].push_back(i);
    const SeenHull ha = seen_hull(a), hb = seen_hull(b);
    ColregEncounter e;
    const auto engaged = colreg_engaged_.find(pair);
    if (engaged != colreg_engaged_.end()) {
      // An encounter holds, with the roles it began with, until the two draw apart; a crossing
      // that has turned into overtaking is re-judged once (the overtaking vessel keeps clear).
      e.cpa = closest_approach(ha, hb);
      if (e.cpa.time_s <= 0.0) return;
      e.situation = engaged->second.situation;
      e.a_gives_way = engaged->second.first_gives_way == (*a.id == pair.first) ||
                      e.situation == Situation::head_on;
      e.b_gives_way = !e.a_gives_way || e.situation == Situation::head_on;
      e = rejudged_engagement(e, ha, hb, s);
      engaged->second = {e.situation, e.a_gives_way == (*a.id == pair.first)};
    } else {
      e = judge_encounter(ha, hb, s);
      if (e.situation == Situation::none) return;
      const double half_length_m = 0.5 * std::max(a.type->length_m, b.type->length_m);
      if (straight_m[i] < free_speed_mps(a) * e.cpa.time_s + half_length_m ||
          straight_m[j] < free_speed_mps(b) * e.cpa.time_s + half_length_m) {
        return;
      }
      colreg_engaged_[pair] = {e.situation, e.a_gives_way == (*a.id == pair.first)};
      ++counters_.colreg_encounters;
    }
    colreg_pairs_[pair] = e.situation;
    on_now.insert(pair);
    if (e.situation == Situation::head_on) {
      // Both alter to starboard: at once as far as the lane allows, and as the manoeuvres find.
      for (const auto& [own, other] : {std::pair{&a, &b}, std::pair{&b, &a}}) {
        const double offset = starboard_offset_m(own->type->beam_m, other->type->beam_m,
                                                 own->path->edges()[own->edge_index].width_m,
                                                 settings_.head_on_settings);
        auto& o = colreg_orders_[*own->id];
        o.track_offset_m = std::max(o.track_offset_m, offset);
      }
      duties.push_back({i, j, pair, e.cpa.time_s});
      duties.push_back({j, i, pair, e.cpa.time_s});
      return;
    }
    // Crossing and overtaking: the give-way vessel keeps out of the way (the stand-on vessel
    // acts only when that fails, open_water_manoeuvres.h). In restricted visibility nobody
    // stands on in a crossing, where each has the other forward of its beam: both act (rule
    // 19 d). The overtaken vessel has the overtaker abaft its beam: it keeps its course (rule
    // 19 d ii: no alteration towards it) and slows to the safe speed with everyone.
    const bool crossing = e.situation == Situation::crossing;
    if (restricted_ && crossing) {
      duties.push_back({i, j, pair, e.cpa.time_s, crossing});
      duties.push_back({j, i, pair, e.cpa.time_s, crossing});
    } else if (e.a_gives_way) {
      duties.push_back({i, j, pair, e.cpa.time_s, crossing});
    } else {
      duties.push_back({j, i, pair, e.cpa.time_s, crossing});
    }
  });
  for (auto it = colreg_engaged_.begin(); it != colreg_engaged_.end();)
    it = on_now.count(it->first) ? std::next(it) : colreg_engaged_.erase(it);
  std::vector<double> sea_room_m(vessels.size());
  for (std::size_t i = 0; i < vessels.size(); ++i) {
    const auto& v = vessels[i];
    // In a pass the two keep its offsets (to port, to starboard): speed alone.
    const bool passing = std::any_of(overtaking_.begin(), overtaking_.end(), [&](const auto& o) {
      return o.first == *v.id || o.second.leader == *v.id;
    });
    sea_room_m[i] =
        passing ? 0.0
                : max_offset_m(v.path->edges()[v.edge_index].width_m, v.type->beam_m,
                               settings_.overtaking_settings.bank_margin_m, settings_.alteration);
  }
  counters_.colreg_stand_on_acted +=
      manoeuvres_.judge(vessels, neighbours, duties, sea_room_m, on_now, s, s.look_ahead_s)
          .stand_on_acted;
  apply();
}

std::vector<std::optional<Leader>> TrafficBehaviours::leaders_past_passes(
    const std::vector<EncounterVessel>& vessels,
    const std::vector<std::optional<Leader>>& leaders) const {
  std::vector<std::optional<Leader>> kept = leaders;
  for (std::size_t i = 0; i < vessels.size(); ++i) {
    if (!leaders[i]) continue;
    const std::size_t j = leaders[i]->index;
    const auto& own = vessels[i];
    const auto& ahead = vessels[j];
    if (!in_a_pass_together(*own.id, *ahead.id)) continue;
    const double lateral_gap_m = std::abs(own.cross_track_m - ahead.cross_track_m) -
                                 0.5 * (own.type->beam_m + ahead.type->beam_m);
    if (lateral_gap_m < std::max(own.type->beam_m, ahead.type->beam_m)) continue;
    // Abeam of its partner with a clear gap: the vessel ahead of the partner is the one to
    // keep distance to, for the overtaker and the overtaken alike (otherwise both would sail
    // free, side by side, into it).
    kept[i] = std::nullopt;
    if (leaders[j] && leaders[j]->index != i) {
      kept[i] = Leader{leaders[j]->index,
                       leaders[i]->clearance_m + ahead.type->length_m + leaders[j]->clearance_m};
    }
  }
  return kept;
}

void TrafficBehaviours::keep_distance(const std::vector<EncounterVessel>& vessels,
                                      const std::vector<std::optional<Leader>>& leaders,
                                      const std::vector<bool>& in_chamber,
                                      std::vector<TrafficOrder>& orders) const {
  for (std::size_t i = 0; i < vessels.size(); ++i) {
    if (!leaders[i]) continue;
    const std::size_t j = leaders[i]->index;
    const auto& own = vessels[i];
    const auto& ahead = vessels[j];
    // In a lock chamber they close up nose to tail (the lock's stop lines space them).
    const SpacingSettings& spacing =
        in_chamber[i] && in_chamber[j] ? kChamberSpacing : settings_.spacing;
    orders[i].speed_cap_mps =
        std::min(orders[i].speed_cap_mps,
                 following_speed_mps(leaders[i]->clearance_m, ahead.state->speed_mps,
                                     own.type->length_m, own.state->speed_mps, spacing));
    // At a crawl, where the set moves the hulls more than their way does, too close in line
    // behind it: it backs off (in a pass the two keep their offsets instead).
    if (own.state->speed_mps < kCrawl_mps && !in_a_pass_together(*own.id, *ahead.id))
      orders[i].speed_cap_mps =
          std::min(orders[i].speed_cap_mps,
                   backing_off_speed_mps(leaders[i]->clearance_m, own.type->length_m, spacing));
  }
}

}  // namespace vw::traffic
