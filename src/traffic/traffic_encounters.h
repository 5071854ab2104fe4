#pragma once
// Encounters between vessels in one step: who follows whom on a lane (for keeping distance) and
// which pairs come closer than is safe (near misses) or touch (collisions), counted once per
// encounter.
#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "pilot/route_path.h"
#include "traffic/pair_grid.h"
#include "vessel/vessel_state.h"
#include "vessel/vessel_type.h"

namespace vw::traffic {

// One vessel as the encounter logic sees it.
struct EncounterVessel {
  const std::string* id = nullptr;
  const vessel::VesselType* type = nullptr;
  const vessel::VesselState* state = nullptr;
  // Where on its route: the edges ahead (ids and lane), its edge and the distance along it.
  const std::vector<std::pair<std::string, int>>* route_edges = nullptr;  // (edge id, lane)
  const std::vector<double>* edge_lengths_m = nullptr;
  std::size_t edge_index = 0;
  double along_edge_m = 0.0;
  // For the behaviours (traffic_behaviours.h): the route, where on it, the pilot's last
  // cross-track.
  const pilot::RoutePath* path = nullptr;
  double along_m = 0.0;
  double cross_track_m = 0.0;  // positive to starboard of the lane's centre line
  bool external = false;       // an external helm steers it: no orders from the behaviours
};

// What the behaviours ask of one vessel's pilot for the next step.
struct TrafficOrder {
  double speed_cap_mps = 1e9;
  double track_offset_m = 0.0;  // positive to starboard
};

// Where b's midships is along a's route, relative to a's midships (positive: ahead), when b is on
// one of a's route edges from `edges_back` behind to `edges_ahead` ahead of a's edge.
std::optional<double> along_offset_m(const EncounterVessel& a, const EncounterVessel& b,
                                     std::size_t edges_back = 1, std::size_t edges_ahead = 3);

// How far ahead of a (along a's route) b keeps to the same lanes as a; 0 when b is on none of them.
double shared_route_ahead_m(const EncounterVessel& a, const EncounterVessel& b);

// The vessels' midships positions (x, y), for the pair search.
std::vector<double> midships_x_m(const std::vector<EncounterVessel>& vessels);
std::vector<double> midships_y_m(const std::vector<EncounterVessel>& vessels);

// Calls f(i, j) once for every pair (i < j) of vessels whose midships are less than `range_m`
// apart (traffic/pair_grid.h).
template <class F>
void for_each_pair_within(const std::vector<EncounterVessel>& vessels, double range_m, F&& f) {
  PairGrid grid;
  grid.build(midships_x_m(vessels), midships_y_m(vessels), range_m);
  grid.for_each_pair(f);
}

// The same among the vessels flagged in `among` (one flag per vessel) only.
template <class F>
void for_each_pair_within_among(const std::vector<EncounterVessel>& vessels,
                                const std::vector<char>& among, double range_m, F&& f) {
  PairGrid grid;
  grid.build(midships_x_m(vessels), midships_y_m(vessels), range_m, &among);
  grid.for_each_pair(f);
}

struct Leader {
  std::size_t index = 0;     // into the vessels given
  double clearance_m = 0.0;  // stern of the leader to own bow, along the lanes
};

// For every vessel, the nearest vessel ahead on its lane within its next `edges_ahead` route
// edges, or none.
std::vector<std::optional<Leader>> find_leaders(const std::vector<EncounterVessel>& vessels,
                                                std::size_t edges_ahead = 2);

struct EncounterEvent {
  double t_s = 0.0;
  std::string a, b;
  bool collision = false;
  std::string behaviour;  // what had the pair in hand (TrafficBehaviours::explain)
  std::string a_edge, b_edge;
};

// Names the behaviour that had a pair in hand when it came too close.
using ExplainPair = std::function<std::string(const std::string&, const std::string&)>;

class EncounterCounter {
 public:
  // Near miss: hull clearance below the larger of the two beams.
  void update(const std::vector<EncounterVessel>& vessels, double t_s,
              const ExplainPair& explain = {});
  // The first encounters (at most 100), for the user to look at.
  const std::vector<EncounterEvent>& events() const { return events_; }
  long near_misses() const { return near_misses_; }
  long collisions() const { return collisions_; }
  double min_clearance_m() const { return min_clearance_m_; }
  // Near misses and collisions counted by the behaviour that had the pair in hand.
  const std::map<std::string, long>& near_misses_by_behaviour() const {
    return near_misses_by_behaviour_;
  }
  const std::map<std::string, long>& collisions_by_behaviour() const {
    return collisions_by_behaviour_;
  }

 private:
  std::set<std::pair<std::string, std::string>> close_;     // pairs now in a near miss
  std::set<std::pair<std::string, std::string>> touching_;  // pairs now in contact
  std::vector<EncounterEvent> events_;
  std::map<std::string, long> near_misses_by_behaviour_;
  std::map<std::string, long> collisions_by_behaviour_;
  long near_misses_ = 0;
  long collisions_ = 0;
  double min_clearance_m_ = 1e300;
};

}  // namespace vw::traffic
