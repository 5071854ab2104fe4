#include "traffic/waterway_structures.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/config_error.h"
#include "core/json_object_reader.h"
#include "traffic/vessel_spacing.h"

namespace vw::traffic {
namespace {

using core::ObjectReader;

constexpr double kApproachRange_m = 3000.0;  // structures farther ahead are not yet looked at
constexpr double kAdmitRange_m = 1000.0;     // a lock waits for vessels this close to its doors
constexpr double kChamberGap_m = 10.0;       // between vessels and to the doors in a chamber
constexpr double kStoppedSpeed_mps = 0.5;    // slower than this while held: waiting
constexpr double kClearingShare = 0.7;       // a bridge clears vessels that pass in this share of
                                             // the time it stays open (queues start slowly)

const char* kind_name(StructureSpec::Kind k) {
  return k == StructureSpec::Kind::lock ? "lock" : "bridge";
}

StructureSpec parse_one(const nlohmann::json& j, const std::string& file, std::size_t index) {
  const std::string path = "/structures/" + std::to_string(index);
  ObjectReader r(j, file, path);
  StructureSpec s;
  s.json_path = path;
  const std::string kind = r.text("kind", "");
  if (kind == "lock") {
    s.kind = StructureSpec::Kind::lock;
  } else if (kind == "bridge") {
    s.kind = StructureSpec::Kind::bridge;
  } else {
    r.fail(r.at("kind"), kind.empty() ? "is missing" : "unknown kind '" + kind + "'",
           "\"lock\" or \"bridge\"");
  }
  s.name = r.text("name", kind + "_" + std::to_string(index));
  s.edge = r.text("edge", "");
  if (s.edge.empty()) r.fail(r.at("edge"), "must name a SUMO edge of the net (a non-empty string)");
  s.position_m = r.non_negative("position_m", -1.0);
  if (!r.value().contains("position_m"))
    r.fail(r.at("position_m"), "is missing", "metres along the edge");
  if (s.kind == StructureSpec::Kind::lock) {
    const double capacity = r.number("capacity", 1.0);
    if (capacity < 1.0 || capacity > 100.0 || capacity != std::floor(capacity)) {
      r.fail(r.at("capacity"), "must be a whole number of vessels from 1 to 100");
    }
    s.capacity = static_cast<int>(capacity);
    s.cycle_s = r.positive("cycle_s");
    s.doors_s = r.non_negative("doors_s", s.doors_s);
    s.chamber_length_m = r.number("chamber_length_m", s.chamber_length_m);
    if (!(s.chamber_length_m > 0.0)) r.fail(r.at("chamber_length_m"), "must be > 0");
  } else {
    ObjectReader schedule = r.child("schedule");
    s.period_s = schedule.positive("period_s");
    s.open_s = schedule.positive("open_s");
    s.offset_s = schedule.non_negative("offset_s", 0.0);
    schedule.reject_unknown_keys();
    if (s.open_s > s.period_s) schedule.fail(schedule.at("open_s"), "must be at most period_s");
    s.clearance_m = r.non_negative("clearance_m", 0.0);
  }
  r.reject_unknown_keys();
  return s;
}

}  // namespace

bool StructureSpec::is_open_at(double t_s) const {
  double phase = std::fmod(t_s - offset_s, period_s);
  if (phase < 0.0) phase += period_s;
  return phase < open_s;
}

std::vector<StructureSpec> parse_structures(const nlohmann::json& section,
                                            const std::string& file) {
  if (!section.is_array()) {
    throw core::ConfigError(file, "/structures", "must be an array of locks and bridges",
                            "see docs/traffic-behaviours.md");
  }
  std::vector<StructureSpec> out;
  std::set<std::string> names;
  for (std::size_t i = 0; i < section.size(); ++i) {
    out.push_back(parse_one(section[i], file, i));
    if (!names.insert(out.back().name).second) {
      throw core::ConfigError(file, out.back().json_path + "/name",
                              "name '" + out.back().name + "' is used twice",
                              "give each structure its own name");
    }
  }
  return out;
}

void check_structures_on_net(const std::vector<StructureSpec>& structures, const std::string& file,
                             const std::function<double(const std::string&)>& edge_length_m) {
  for (const auto& s : structures) {
    const double length = edge_length_m(s.edge);
    if (length < 0.0) {
      throw core::ConfigError(file, s.json_path + "/edge",
                              "edge '" + s.edge + "' is not in the net",
                              "use the id of a normal edge of the SUMO net");
    }
    if (s.position_m > length) {
      throw core::ConfigError(
          file, s.json_path + "/position_m",
          "lies beyond the end of edge '" + s.edge + "' (" + std::to_string(length) + " m long)");
    }
    if (s.kind == StructureSpec::Kind::lock && s.position_m < s.chamber_length_m) {
      throw core::ConfigError(
          file, s.json_path + "/position_m",
          "the chamber (chamber_length_m before position_m) must lie on the edge",
          "position_m at least chamber_length_m");
    }
  }
}

WaterwayStructures::WaterwayStructures(std::vector<StructureSpec> specs) {
  for (auto& s : specs) {
    Runtime r;
    r.spec = std::move(s);
    structures_.push_back(std::move(r));
  }
}

void WaterwayStructures::hold(const vessel::VesselType& type, double stop_distance_m,
                              TrafficOrder& order) const {
  order.speed_cap_mps = std::min(order.speed_cap_mps, stopping_speed_mps(type, stop_distance_m));
}

void WaterwayStructures::update(const std::vector<EncounterVessel>& vessels, double t_s,
                                double dt_s, std::vector<TrafficOrder>& orders,
                                std::vector<bool>& in_chamber) {
  dt_s_ = dt_s;
  for (auto& r : structures_) {
    // Vessels with the structure ahead on their route, nearest first; those whose stern has
    // passed it count as passed.
    std::vector<Approach> ahead;
    for (std::size_t i = 0; i < vessels.size(); ++i) {
      const auto& v = vessels[i];
      const auto& edges = v.path->edges();
      for (std::size_t k = v.edge_index; k < edges.size(); ++k) {
        if (edges[k].edge_id != r.spec.edge) continue;
        const double end_m = k + 1 < edges.size() ? edges[k + 1].start_m : v.path->length_m();
        const double at_m = std::min(edges[k].start_m + r.spec.position_m, end_m);
        const double bow_to_m = at_m - (v.along_m + 0.5 * v.type->length_m);
        if (bow_to_m + v.type->length_m < 0.0) {  // stern past
          const auto it = r.waiting.find(*v.id);
          if (it != r.waiting.end()) {
            r.waits_s.push_back(it->second.wait_s);
            if (it->second.admitted && r.phase == LockPhase::leaving) ++r.passed_this_cycle;
            r.waiting.erase(it);
          }
        } else if (bow_to_m < kApproachRange_m) {
          ahead.push_back({i, bow_to_m});
        }
        break;
      }
    }
    std::sort(ahead.begin(), ahead.end(), [](const Approach& a, const Approach& b) {
      return a.bow_to_structure_m < b.bow_to_structure_m;
    });
    if (r.spec.kind == StructureSpec::Kind::bridge) {
      update_bridge(r, vessels, ahead, t_s, orders);
    } else {
      update_lock(r, vessels, ahead, t_s, orders, in_chamber);
    }
  }
}

void WaterwayStructures::update_bridge(Runtime& r, const std::vector<EncounterVessel>& vessels,
                                       const std::vector<Approach>& ahead, double t_s,
                                       std::vector<TrafficOrder>& orders) {
  const bool open = r.spec.is_open_at(t_s);
  double open_left_s = 0.0;
  if (open) {
    double phase = std::fmod(t_s - r.spec.offset_s, r.spec.period_s);
    if (phase < 0.0) phase += r.spec.period_s;
    open_left_s = r.spec.open_s - phase;
  }
  for (const auto& a : ahead) {
    const auto& v = vessels[a.vessel];
    // An air draught known to be below the closed bridge's clearance: no need to wait.
    if (v.type->air_draft_m > 0.0 && v.type->air_draft_m < r.spec.clearance_m) continue;
    Waiting& w = r.waiting[*v.id];
    const double stop_m = a.bow_to_structure_m - stop_margin_m;
    // Cleared while open: goes on, unless the bridge closed and it can still stop before it.
    if (w.admitted && (open || stop_m < stopping_distance_m(*v.type, v.state->speed_mps))) continue;
    w.admitted = false;
    const double speed = std::max(v.state->speed_mps, 0.5 * v.type->service_speed_mps);
    // Pass when the stern clears the bridge before it closes (or the bow is under it already).
    const double clear_s = (a.bow_to_structure_m + v.type->length_m) / speed;
    if (a.bow_to_structure_m < 0.0 || (open && clear_s <= kClearingShare * open_left_s)) {
      w.admitted = true;
      continue;
    }
    hold(*v.type, stop_m, orders[a.vessel]);
    if (v.state->speed_mps < kStoppedSpeed_mps) w.wait_s += dt_s_;
  }
}

void WaterwayStructures::update_lock(Runtime& r, const std::vector<EncounterVessel>& vessels,
                                     const std::vector<Approach>& ahead, double t_s,
                                     std::vector<TrafficOrder>& orders,
                                     std::vector<bool>& in_chamber) {
  const double chamber_m = r.spec.chamber_length_m;
  // Already admitted vessels take their room first; then the queue goes in, in order, while
  // there is room (capacity and chamber length), nobody jumping it.
  int in_count = 0;
  double in_length_m = 0.0;
  for (const auto& a : ahead) {
    const auto it = r.waiting.find(*vessels[a.vessel].id);
    if (it == r.waiting.end() || !it->second.admitted) continue;
    ++in_count;
    in_length_m += vessels[a.vessel].type->length_m + kChamberGap_m;
  }
  bool queue_stopped = r.phase != LockPhase::loading;
  double occupied_m = 0.0;  // admitted hulls ahead of the one looked at, front first
  bool all_in = true;       // every admitted vessel inside and stopped
  int admitted = 0;
  for (const auto& a : ahead) {
    const auto& v = vessels[a.vessel];
    Waiting& w = r.waiting[*v.id];
    const double stern_to_lower_m = a.bow_to_structure_m + v.type->length_m - chamber_m;
    if (!w.admitted && !queue_stopped) {
      const bool fits =
          in_count == 0 || in_length_m + v.type->length_m + kChamberGap_m <= chamber_m;
      const bool near = a.bow_to_structure_m - chamber_m < kAdmitRange_m;
      if (in_count < r.spec.capacity && fits && near) {
        w.admitted = true;
        ++in_count;
        in_length_m += v.type->length_m + kChamberGap_m;
      } else {
        queue_stopped = true;
      }
    }
    if (w.admitted) {
      const bool moving_out = r.phase == LockPhase::leaving;
      if (!moving_out) {
        // Stop behind the vessels ahead of it in the chamber.
        hold(*v.type, a.bow_to_structure_m - kChamberGap_m - occupied_m, orders[a.vessel]);
        in_chamber[a.vessel] = true;
        if (v.state->speed_mps < kStoppedSpeed_mps) w.wait_s += dt_s_;
      }
      all_in = all_in && stern_to_lower_m < 0.0 && v.state->speed_mps < 0.3;
      occupied_m += v.type->length_m + kChamberGap_m;
      ++admitted;
    } else {
      hold(*v.type, a.bow_to_structure_m - chamber_m - stop_margin_m, orders[a.vessel]);
      if (v.state->speed_mps < kStoppedSpeed_mps) w.wait_s += dt_s_;
    }
  }
  switch (r.phase) {
    case LockPhase::loading: {
      // Close once the admitted vessels are in and stopped and nobody else is admitted.
      if (admitted > 0 && all_in) {
        r.phase = LockPhase::closing;
        r.phase_until_s = t_s + r.spec.doors_s;
        r.passed_this_cycle = 0;
      }
      break;
    }
    case LockPhase::closing:
      if (t_s >= r.phase_until_s) {
        r.phase = LockPhase::levelling;
        r.phase_until_s = t_s + r.spec.cycle_s;
      }
      break;
    case LockPhase::levelling:
      if (t_s >= r.phase_until_s) {
        r.phase = LockPhase::opening;
        r.phase_until_s = t_s + r.spec.doors_s;
      }
      break;
    case LockPhase::opening:
      if (t_s >= r.phase_until_s) r.phase = LockPhase::leaving;
      break;
    case LockPhase::leaving:
      if (admitted == 0) {  // all out: level back empty for the next vessels
        ++r.cycles;
        r.max_per_cycle = std::max(r.max_per_cycle, r.passed_this_cycle);
        r.phase = LockPhase::returning;
        r.phase_until_s = t_s + 2.0 * r.spec.doors_s + r.spec.cycle_s;
      }
      break;
    case LockPhase::returning:
      if (t_s >= r.phase_until_s) r.phase = LockPhase::loading;
      break;
  }
}

nlohmann::ordered_json WaterwayStructures::summary() const {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& r : structures_) {
    double sum = 0.0, max = 0.0;
    for (double w : r.waits_s) {
      sum += w;
      max = std::max(max, w);
    }
    nlohmann::ordered_json j;
    j["name"] = r.spec.name;
    j["kind"] = kind_name(r.spec.kind);
    j["edge"] = r.spec.edge;
    j["position_m"] = r.spec.position_m;
    j["vessels_passed"] = r.waits_s.size();
    j["wait_s"] = {{"mean", r.waits_s.empty() ? 0.0 : sum / static_cast<double>(r.waits_s.size())},
                   {"max", max}};
    j["vessels_waiting_at_end"] = r.waiting.size();
    if (r.spec.kind == StructureSpec::Kind::lock) {
      j["lock_cycles"] = r.cycles;
      j["max_vessels_per_cycle"] = r.max_per_cycle;
    }
    out.push_back(j);
  }
  return out;
}

}  // namespace vw::traffic
