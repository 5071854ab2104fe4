#include "traffic/traffic_encounters.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <string_view>
#include <unordered_map>

#include "traffic/farther_than.h"
#include "vessel/hull_clearance.h"

namespace vw::traffic {

namespace {

// A lane of the net as the routes name it, a view of one vessel's route entry: for the per-step
// lane lists, without copying or comparing strings in order.
struct LaneKey {
  std::string_view edge;
  int lane = 0;
  bool operator==(const LaneKey&) const = default;
};

struct LaneKeyHash {
  std::size_t operator()(const LaneKey& k) const {
    return std::hash<std::string_view>{}(k.edge) * 31u + static_cast<std::size_t>(k.lane);
  }
};

LaneKey key_of(const std::pair<std::string, int>& route_edge) {
  return {route_edge.first, route_edge.second};
}

}  // namespace

std::vector<std::optional<Leader>> find_leaders(const std::vector<EncounterVessel>& vessels,
                                                std::size_t edges_ahead) {
  // Vessels on each (edge, lane), by distance along the edge (then index).
  using OnLane = std::vector<std::pair<double, std::size_t>>;
  std::unordered_map<LaneKey, OnLane, LaneKeyHash> on_lane;
  on_lane.reserve(vessels.size());
  for (std::size_t i = 0; i < vessels.size(); ++i) {
    const auto& v = vessels[i];
    on_lane[key_of((*v.route_edges)[v.edge_index])].emplace_back(v.along_edge_m, i);
  }
  for (auto& [lane, list] : on_lane) std::sort(list.begin(), list.end());

  std::vector<std::optional<Leader>> leaders(vessels.size());
  for (std::size_t i = 0; i < vessels.size(); ++i) {
    const auto& v = vessels[i];
    double offset = -v.along_edge_m;  // distance from own position to the start of the edge
    for (std::size_t k = v.edge_index; k < v.route_edges->size() && k <= v.edge_index + edges_ahead;
         ++k) {
      const auto it = on_lane.find(key_of((*v.route_edges)[k]));
      if (it != on_lane.end()) {
        // The first vessel past own position (on a later edge: past -1 m), other than own.
        const double own = k == v.edge_index ? v.along_edge_m : -1.0;
        const OnLane& list = it->second;
        auto ahead = std::upper_bound(list.begin(), list.end(), own,
                                      [](double a, const auto& e) { return a < e.first; });
        while (ahead != list.end() && ahead->second == i) ++ahead;
        if (ahead != list.end()) {
          const auto [along, j] = *ahead;
          const double centre_gap = offset + along;
          const double half_lengths = 0.5 * (v.type->length_m + vessels[j].type->length_m);
          leaders[i] = Leader{j, centre_gap - half_lengths};
        }
      }
      if (leaders[i]) break;
      offset += (*v.edge_lengths_m)[k];
    }
  }
  return leaders;
}

std::vector<double> midships_x_m(const std::vector<EncounterVessel>& vessels) {
  std::vector<double> x(vessels.size());
  for (std::size_t i = 0; i < vessels.size(); ++i) x[i] = vessels[i].state->x_m;
  return x;
}

std::vector<double> midships_y_m(const std::vector<EncounterVessel>& vessels) {
  std::vector<double> y(vessels.size());
  for (std::size_t i = 0; i < vessels.size(); ++i) y[i] = vessels[i].state->y_m;
  return y;
}

std::optional<double> along_offset_m(const EncounterVessel& a, const EncounterVessel& b,
                                     std::size_t edges_back, std::size_t edges_ahead) {
  const auto& lane_of_b = (*b.route_edges)[b.edge_index];
  const std::size_t first = a.edge_index >= edges_back ? a.edge_index - edges_back : 0;
  for (std::size_t k = first; k < a.route_edges->size() && k <= a.edge_index + edges_ahead; ++k) {
    if ((*a.route_edges)[k] == lane_of_b)
      return a.path->edges()[k].start_m + b.along_edge_m - a.along_m;
  }
  return std::nullopt;
}

double shared_route_ahead_m(const EncounterVessel& a, const EncounterVessel& b) {
  const auto& ra = *a.route_edges;
  const auto& rb = *b.route_edges;
  for (std::size_t k = a.edge_index; k < ra.size(); ++k) {
    if (ra[k] != rb[b.edge_index]) continue;
    std::size_t m = 0;
    while (k + m < ra.size() && b.edge_index + m < rb.size() && ra[k + m] == rb[b.edge_index + m])
      ++m;
    const double end_m = k + m < ra.size() ? a.path->edges()[k + m].start_m : a.path->length_m();
    return std::max(0.0, end_m - a.along_m);
  }
  return 0.0;
}

void EncounterCounter::update(const std::vector<EncounterVessel>& vessels, double t_s,
                              const ExplainPair& explain) {
  // Candidate pairs from a grid of cells as large as the largest vessel plus margin.
  double cell = 200.0;
  for (const auto& v : vessels) cell = std::max(cell, 2.0 * v.type->length_m);
  std::set<std::pair<std::string, std::string>> close_now, touching_now;
  std::map<std::string, std::size_t> index;
  auto event = [&](const std::pair<std::string, std::string>& p, bool collision) {
    EncounterEvent e{t_s, p.first, p.second, collision, explain ? explain(p.first, p.second) : "",
                     "",  ""};
    if (index.empty()) {
      for (std::size_t i = 0; i < vessels.size(); ++i) index.emplace(*vessels[i].id, i);
    }
    for (auto [id, edge] : {std::pair{&p.first, &e.a_edge}, std::pair{&p.second, &e.b_edge}}) {
      const auto& v = vessels[index.at(*id)];
      *edge = (*v.route_edges)[v.edge_index].first;
    }
    ++(collision ? collisions_by_behaviour_ : near_misses_by_behaviour_)[e.behaviour];
    if (events_.size() < 100) events_.push_back(std::move(e));
  };
  for_each_pair_within(vessels, cell, [&](std::size_t i, std::size_t j) {
    const auto& a = vessels[i];
    const auto& b = vessels[j];
    const double reach =
        0.5 * (a.type->length_m + b.type->length_m) + std::max(a.type->beam_m, b.type->beam_m);
    if (farther_than(a.state->x_m - b.state->x_m, a.state->y_m - b.state->y_m, reach)) return;
    const double c = vessel::hull_clearance_m(*a.type, *a.state, *b.type, *b.state);
    min_clearance_m_ = std::min(min_clearance_m_, c);
    const auto pair = std::minmax(*a.id, *b.id);
    if (c < std::max(a.type->beam_m, b.type->beam_m)) close_now.insert(pair);
    if (c <= 0.0) touching_now.insert(pair);
  });
  for (const auto& p : close_now) {
    if (close_.count(p)) continue;
    ++near_misses_;
    event(p, false);
  }
  for (const auto& p : touching_now) {
    if (touching_.count(p)) continue;
    ++collisions_;
    event(p, true);
  }
  close_ = std::move(close_now);
  touching_ = std::move(touching_now);
}

}  // namespace vw::traffic
