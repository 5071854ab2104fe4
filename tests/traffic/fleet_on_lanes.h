#pragma once
// Test helper: vessels of library types on hand-made lanes, moved by their pilots and the Nomoto
// model with the traffic behaviours deciding every step, as the run loop does (without SUMO).
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "pilot/route_path.h"
#include "pilot/route_pilot.h"
#include "traffic/traffic_behaviours.h"
#include "vessel/nomoto_model.h"
#include "vessel/vessel_library.h"

namespace vw::fleet_test {

inline std::shared_ptr<const vessel::VesselType> library_type(const std::string& name) {
  static vessel::VesselLibrary library = [] {
    vessel::VesselLibrary l;
    l.add_directory(vessel::default_vessel_library_directory());
    return l;
  }();
  return library.find(name);
}

struct FleetVessel {
  std::string id;
  std::shared_ptr<const vessel::VesselType> type;
  pilot::RoutePath path;
  pilot::RoutePilot pilot;
  vessel::VesselState state;
  pilot::PilotOutput last;
  std::vector<std::pair<std::string, int>> route_edges;
  std::vector<double> edge_lengths_m;
  bool arrived = false;
};

class Fleet {
 public:
  // Places a vessel with its midships `along_m` along its path, on the track, at `speed_mps`.
  FleetVessel& add(const std::string& id, const std::string& type_name, pilot::RoutePath path,
                   double along_m, double speed_mps) {
    const auto type = library_type(type_name);
    auto v = std::make_unique<FleetVessel>(
        FleetVessel{id, type, std::move(path), pilot::RoutePilot(*type), {}, {}, {}, {}});
    const auto [x, y] = v->path.point_at(along_m);
    v->state.x_m = x;
    v->state.y_m = y;
    v->state.heading_rad = v->path.heading_at_rad(along_m);
    v->state.speed_mps = speed_mps;
    v->state.rpm_starboard = v->state.rpm_port = type->steady_speed_mps_by_rpm.inverse(speed_mps);
    v->state.ground_east_mps = speed_mps * std::sin(v->state.heading_rad);
    v->state.ground_north_mps = speed_mps * std::cos(v->state.heading_rad);
    v->pilot.locate(v->path, v->state);
    v->last = v->pilot.steer(v->path, v->state);
    const auto& edges = v->path.edges();
    for (std::size_t k = 0; k < edges.size(); ++k) {
      v->route_edges.emplace_back(edges[k].edge_id, edges[k].lane_index);
      const double end = k + 1 < edges.size() ? edges[k + 1].start_m : v->path.length_m();
      v->edge_lengths_m.push_back(end - edges[k].start_m);
    }
    vessels_.push_back(std::move(v));
    return *vessels_.back();
  }

  std::vector<traffic::EncounterVessel> seen() const {
    std::vector<traffic::EncounterVessel> out;
    for (const auto& v : vessels_) {
      if (v->arrived) continue;
      const std::size_t e = v->last.edge_index;
      out.push_back({&v->id, v->type.get(), &v->state, &v->route_edges, &v->edge_lengths_m, e,
                     v->last.along_m - v->path.edges()[e].start_m, &v->path, v->last.along_m,
                     v->last.cross_track_m, false});
    }
    return out;
  }

  // One step of dt: behaviours (serial), then pilot and model for every vessel.
  void step(traffic::TrafficBehaviours& behaviours, double t_s, double dt_s) {
    const auto orders = behaviours.decide(seen(), t_s, dt_s);
    std::size_t i = 0;
    for (auto& v : vessels_) {
      if (v->arrived) continue;
      v->pilot.limit_speed(orders[i].speed_cap_mps);
      v->pilot.set_track_offset_m(orders[i].track_offset_m);
      ++i;
      v->last = v->pilot.steer(v->path, v->state);
      if (v->last.arrived) {
        v->arrived = true;
        continue;
      }
      vessel::advance_vessel(*v->type, v->last.orders, environment_, t_s, dt_s, 0.1, v->state);
    }
  }

  const FleetVessel& at(std::size_t i) const { return *vessels_[i]; }
  std::size_t size() const { return vessels_.size(); }

 private:
  std::vector<std::unique_ptr<FleetVessel>> vessels_;
  world::Environment environment_;
};

// A straight lane northwards from (x, 0), `length_m` long.
inline pilot::RoutePath straight_north(const std::string& edge, double x_m, double length_m,
                                       double width_m, double speed_limit_mps = 10.0) {
  pilot::RoutePath p;
  p.append_lane(edge, 0, speed_limit_mps, {{x_m, 0.0}, {x_m, length_m}}, width_m);
  return p;
}

// Two coastal feeders at 9.5 m/s on 300 m lanes crossing at right angles: "a" northwards from
// the origin, "b" westwards along y = 3000 m from x = 3000 m ("a" has "b" on its starboard side).
inline void add_feeders_crossing(Fleet& fleet) {
  fleet.add("a", "coastal_feeder", straight_north("north", 0.0, 8000.0, 300.0), 300.0, 9.5);
  pilot::RoutePath west;
  west.append_lane("west", 0, 10.0, {{3000.0, 3000.0}, {-5000.0, 3000.0}}, 300.0);
  fleet.add("b", "coastal_feeder", west, 300.0, 9.5);
}

}  // namespace vw::fleet_test
