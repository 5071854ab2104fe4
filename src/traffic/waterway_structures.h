#pragma once
// Locks and movable bridges: static objects on a route edge with their own behaviour
// descriptions (docs/traffic-behaviours.md). Vessels stop before a closed bridge or a lock that
// does not admit them, wait, and go on when the structure lets them through. A lock serves the
// direction of its edge: it admits up to `capacity` vessels into its chamber, closes its doors,
// levels, opens the upper doors, lets them out and levels back empty.
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "traffic/traffic_encounters.h"

namespace vw::traffic {

struct StructureSpec {
  enum class Kind { lock, bridge };
  Kind kind = Kind::bridge;
  std::string name;
  std::string edge;
  double position_m = 0.0;  // along the edge: the bridge, or the lock's upper doors
  std::string json_path;    // where in the scenario it was given, for later errors
  // Lock.
  int capacity = 1;
  double cycle_s = 600.0;           // filling or emptying the chamber
  double doors_s = 60.0;            // closing or opening one pair of doors
  double chamber_length_m = 270.0;  // the chamber lies before position_m
  // Bridge: open for open_s at the start of every period (shifted by offset_s).
  double period_s = 1800.0;
  double open_s = 300.0;
  double offset_s = 0.0;
  double clearance_m = 0.0;  // closed; vessels of a known, lower air draught pass at any time
  bool is_open_at(double t_s) const;
};

// The "structures" section (an array); throws core::ConfigError naming "/structures/<i>/...".
std::vector<StructureSpec> parse_structures(const nlohmann::json& section, const std::string& file);

// Checks each structure against the net: `edge_length_m(edge)` gives the edge's length, negative
// when the net has no such edge. Throws core::ConfigError.
void check_structures_on_net(const std::vector<StructureSpec>& structures, const std::string& file,
                             const std::function<double(const std::string&)>& edge_length_m);

class WaterwayStructures {
 public:
  explicit WaterwayStructures(std::vector<StructureSpec> specs = {});
  bool empty() const { return structures_.empty(); }
  // Holds vessels that may not pass (speed caps in `orders`, one per vessel) and advances the
  // locks; `in_chamber[i]` is set for vessels inside a lock (they close up, spacing aside).
  void update(const std::vector<EncounterVessel>& vessels, double t_s, double dt_s,
              std::vector<TrafficOrder>& orders, std::vector<bool>& in_chamber);
  // Per structure: kind, name, vessels passed, mean and max wait, lock cycles.
  nlohmann::ordered_json summary() const;

  double stop_margin_m = 30.0;  // bow this far before a closed bridge or lock door

 private:
  enum class LockPhase { loading, closing, levelling, opening, leaving, returning };
  struct Waiting {
    double wait_s = 0.0;
    bool admitted = false;  // into the lock chamber
  };
  struct Approach {
    std::size_t vessel = 0;
    double bow_to_structure_m = 0.0;  // along its route (negative: bow past)
  };
  struct Runtime {
    StructureSpec spec;
    std::map<std::string, Waiting> waiting;  // vessels approaching, by id
    std::vector<double> waits_s;             // of the vessels passed
    LockPhase phase = LockPhase::loading;
    double phase_until_s = 0.0;
    long cycles = 0;
    int max_per_cycle = 0;
    int passed_this_cycle = 0;
  };
  void update_bridge(Runtime& r, const std::vector<EncounterVessel>& vessels,
                     const std::vector<Approach>& ahead, double t_s,
                     std::vector<TrafficOrder>& orders);
  void update_lock(Runtime& r, const std::vector<EncounterVessel>& vessels,
                   const std::vector<Approach>& ahead, double t_s,
                   std::vector<TrafficOrder>& orders, std::vector<bool>& in_chamber);
  void hold(const vessel::VesselType& type, double stop_distance_m, TrafficOrder& order) const;
  std::vector<Runtime> structures_;
  double dt_s_ = 1.0;
};

}  // namespace vw::traffic
