#pragma once
// The SUMO backend, written once for both of SUMO's C++ APIs: included by libsumo_backend.cpp
// (in-process) and libtraci_backend.cpp (TraCI client), which define SUMO_API first. Each
// includes it in its own translation unit; the class lives in an unnamed namespace there.
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <unordered_map>

#include "coupling/lane_position.h"
#include "coupling/traffic_backend.h"

#ifndef SUMO_API
#error "define SUMO_API (libsumo or libtraci) before including sumo_backend_impl.h"
#endif

namespace vw::coupling {
namespace {

Shape to_shape(const libsumo::TraCIPositionVector& v) {
  Shape s;
  s.reserve(v.value.size());
  for (const auto& p : v.value) s.emplace_back(p.x, p.y);
  return s;
}

class SumoBackend final : public TrafficBackend {
 public:
  // `start` loads or launches SUMO; errors become BackendError with SUMO's message.
  template <typename StartFunction>
  explicit SumoBackend(StartFunction start) {
    try {
      start();
    } catch (const libsumo::TraCIException& e) {
      throw BackendError(std::string("SUMO could not load the scenario: ") + e.what());
    } catch (const std::exception& e) {
      throw BackendError(std::string("SUMO could not load the scenario: ") + e.what());
    }
    step_length_s_ = SUMO_API::Simulation::getDeltaT();
  }
  ~SumoBackend() override { close(); }
  // Something that must live as long as the connection to SUMO (the TraCI port in front of it);
  // released after SUMO is closed.
  // `counters` reads the TraCI port's counters.
  void keep_alive(std::shared_ptr<void> companion, std::function<TraciPortCounters()> counters) {
    companion_ = std::move(companion);
    port_counters_ = std::move(counters);
  }
  TraciPortCounters traci_port_counters() const override {
    return port_counters_ ? port_counters_() : TraciPortCounters{};
  }

  double step() override {
    try {
      SUMO_API::Simulation::step();
    } catch (const libsumo::TraCIException& e) {
      throw BackendError(std::string("SUMO step failed: ") + e.what());
    }
    return time_s();
  }
  double time_s() const override { return SUMO_API::Simulation::getTime(); }
  double step_length_s() const override { return step_length_s_; }
  std::vector<std::string> departed_ids() override {
    return SUMO_API::Simulation::getDepartedIDList();
  }
  std::vector<std::string> arrived_ids() override {
    return SUMO_API::Simulation::getArrivedIDList();
  }
  int expected_count() override { return SUMO_API::Simulation::getMinExpectedNumber(); }

  std::vector<RouteLane> route_lanes(const std::string& id) override {
    try {
      const auto edges = SUMO_API::Vehicle::getRoute(id);
      const int lane_index = SUMO_API::Vehicle::getLaneIndex(id);
      std::vector<RouteLane> lanes;
      for (std::size_t i = 0; i < edges.size(); ++i) {
        const std::string lane_id = lane_on(edges[i], lane_index);
        lanes.push_back(lane(edges[i], lane_id));
        if (i + 1 == edges.size()) break;
        // The junction lane that joins this lane to the next route edge, when SUMO has one.
        for (const auto& link : links(lane_id)) {
          if (link.approachedLane.rfind(edges[i + 1] + "_", 0) == 0 &&
              !link.approachedInternal.empty()) {
            lanes.push_back(lane("", link.approachedInternal));
            break;
          }
        }
      }
      return lanes;
    } catch (const libsumo::TraCIException& e) {
      throw BackendError("vessel " + id + ": cannot read its route: " + e.what());
    }
  }

  Placement placement(const std::string& id) override {
    try {
      const auto p = SUMO_API::Vehicle::getPosition(id);
      return Placement{p.x, p.y, SUMO_API::Vehicle::getAngle(id), SUMO_API::Vehicle::getSpeed(id)};
    } catch (const libsumo::TraCIException& e) {
      throw BackendError("vessel " + id + ": cannot read its position: " + e.what());
    }
  }

  std::string type_id(const std::string& id) override {
    try {
      return SUMO_API::Vehicle::getTypeID(id);
    } catch (const libsumo::TraCIException& e) {
      throw BackendError("vessel " + id + ": cannot read its type: " + e.what());
    }
  }

  std::string type_parameter(const std::string& type, const std::string& key) override {
    try {
      return SUMO_API::VehicleType::getParameter(type, key);
    } catch (const libsumo::TraCIException&) {
      return "";
    }
  }

  std::vector<std::string> type_ids() override {
    try {
      return SUMO_API::VehicleType::getIDList();
    } catch (const libsumo::TraCIException&) {
      return {};
    }
  }

  std::optional<std::pair<double, double>> type_length_width_m(const std::string& type) override {
    try {
      return std::make_pair(SUMO_API::VehicleType::getLength(type),
                            SUMO_API::VehicleType::getWidth(type));
    } catch (const libsumo::TraCIException&) {
      return std::nullopt;
    }
  }

  void set_type_length_width_m(const std::string& type, double length_m, double width_m) override {
    try {
      SUMO_API::VehicleType::setLength(type, length_m);
      SUMO_API::VehicleType::setWidth(type, width_m);
    } catch (const libsumo::TraCIException& e) {
      throw BackendError("cannot set the length and width of vType " + type + ": " + e.what());
    }
  }

  void move(const std::string& id, const std::string& edge, int lane_index, double x, double y,
            double angle_deg) override {
    try {
      restore_speed_checks(id);
      SUMO_API::Vehicle::moveToXY(id, edge, lane_index, x, y, angle_deg, 3);
    } catch (const libsumo::TraCIException& e) {
      throw BackendError("vessel " + id + ": moveToXY failed: " + e.what());
    }
  }

  bool move_along_lane(const std::string& id, const std::string& edge, int lane_index, double x,
                       double y, double speed_mps, double max_offset_m) override {
    const LaneGeometry& lane = geometry_of(edge, lane_index);
    const auto foot = offset_along_lane(lane.shape, x, y);
    if (!foot) return false;
    // moveTo keeps SUMO's lateral position on the lane SUMO has the vessel on now, and puts it
    // on the centre line of another: where SUMO will have it across the lane. On the same lane
    // it only sets the position: the hull must lie wholly on the lane before and after, or
    // SUMO's record of the lanes the stern still occupies would go stale.
    double sumo_left_m = 0.0;
    double hull_m = 0.0;
    // SUMO's step carries it at most at the lane's speed for the vessel (its safe speed): above
    // that the moveTo would leave the bow short of the model's. Capped on the lane SUMO has it
    // on only; onto another lane the bow may still end short by the excess.
    double speed = std::max(speed_mps, 0.0);
    try {
      restore_speed_checks(id);
      if (SUMO_API::Vehicle::getLaneID(id) == lane.lane_id) {
        hull_m = SUMO_API::Vehicle::getLength(id);
        if (SUMO_API::Vehicle::getLanePosition(id) < hull_m) return false;
        sumo_left_m = SUMO_API::Vehicle::getLateralLanePosition(id);
        speed = std::min(speed, SUMO_API::Vehicle::getAllowedSpeed(id));
      }
    } catch (const libsumo::TraCIException& e) {
      throw BackendError("vessel " + id + ": cannot read its lane: " + e.what());
    }
    if (std::abs(foot->left_m - sumo_left_m) > max_offset_m) return false;
    const double bow_pos_m = foot->along_m * lane.length_per_shape_m;
    const double start_pos_m = bow_pos_m - speed * step_length_s_;
    if (start_pos_m < hull_m || bow_pos_m > lane.length_m) return false;
    try {
      SUMO_API::Vehicle::moveTo(id, lane.lane_id, start_pos_m);
      // Its speed now and the one SUMO keeps: its next step carries it exactly speed × step.
      SUMO_API::Vehicle::setPreviousSpeed(id, speed);
      SUMO_API::Vehicle::setSpeed(id, speed);
    } catch (const libsumo::TraCIException& e) {
      throw BackendError("vessel " + id + ": moveTo failed: " + e.what());
    }
    return true;
  }

  bool move_along_lane_as_move(const std::string& id, const std::string& edge, int lane_index,
                               double x, double y, double max_offset_m) override {
    const LaneGeometry& lane = geometry_of(edge, lane_index);
    const auto foot = offset_along_lane(lane.shape, x, y);
    if (!foot) return false;
    try {
      if (SUMO_API::Vehicle::getLaneID(id) != lane.lane_id) return false;
      const double hull_m = SUMO_API::Vehicle::getLength(id);
      const double pos_m = SUMO_API::Vehicle::getLanePosition(id);
      if (pos_m < hull_m) return false;
      if (std::abs(foot->left_m - SUMO_API::Vehicle::getLateralLanePosition(id)) > max_offset_m)
        return false;
      const double bow_pos_m = foot->along_m * lane.length_per_shape_m;
      const double dt_s = step_length_s_;
      // moveToXY's implied speed: the distance along the lane over the step, at most the lane's
      // speed for the vessel, at least what SUMO's emergency braking leaves of its speed now.
      const double implied_mps = (bow_pos_m - pos_m) / dt_s;
      const double least_mps =
          SUMO_API::Vehicle::getSpeed(id) - SUMO_API::Vehicle::getEmergencyDecel(id) * dt_s;
      if (implied_mps < 0.0 || implied_mps < least_mps) return false;
      const double speed = std::min(implied_mps, SUMO_API::Vehicle::getAllowedSpeed(id));
      const double start_pos_m = bow_pos_m - speed * dt_s;
      if (start_pos_m < hull_m || bow_pos_m > lane.length_m) return false;
      if (free_speed_.find(id) == free_speed_.end())  // its own mode, read once
        free_speed_.emplace(id, SUMO_API::Vehicle::getSpeedMode(id));
      SUMO_API::Vehicle::setSpeedMode(id, 0);  // the step carries it exactly speed × step
      SUMO_API::Vehicle::moveTo(id, lane.lane_id, start_pos_m);
      SUMO_API::Vehicle::setSpeed(id, speed);
    } catch (const libsumo::TraCIException& e) {
      throw BackendError("vessel " + id + ": moveTo failed: " + e.what());
    }
    return true;
  }

  void hold_speed(const std::string& id, double speed_mps) override {
    try {
      restore_speed_checks(id);
      // A negative speed would hand the vessel back to SUMO's own speed choice.
      SUMO_API::Vehicle::setSpeed(id, std::max(speed_mps, 0.0));
    } catch (const libsumo::TraCIException& e) {
      throw BackendError("vessel " + id + ": setSpeed failed: " + e.what());
    }
  }

  void remove(const std::string& id) override {
    try {
      free_speed_.erase(id);
      SUMO_API::Vehicle::remove(id, libsumo::REMOVE_ARRIVED);
    } catch (const libsumo::TraCIException& e) {
      throw BackendError("vessel " + id + ": remove failed: " + e.what());
    }
  }

  std::string vessel_parameter(const std::string& id, const std::string& key) override {
    try {
      return SUMO_API::Vehicle::getParameter(id, key);
    } catch (const libsumo::TraCIException& e) {
      throw BackendError("vessel " + id + ": cannot read parameter " + key + ": " + e.what());
    }
  }

  void set_vessel_parameter(const std::string& id, const std::string& key,
                            const std::string& value) override {
    try {
      SUMO_API::Vehicle::setParameter(id, key, value);
    } catch (const libsumo::TraCIException& e) {
      throw BackendError("vessel " + id + ": cannot set parameter " + key + ": " + e.what());
    }
  }

  void ensure_vessel_type(const VesselTypeSpec& spec) override {
    try {
      if (known_types_.empty()) {
        for (const auto& t : SUMO_API::VehicleType::getIDList()) known_types_.insert(t);
      }
      if (known_types_.count(spec.name)) return;
      SUMO_API::VehicleType::copy("DEFAULT_VEHTYPE", spec.name);
      SUMO_API::VehicleType::setVehicleClass(spec.name, "ship");
      SUMO_API::VehicleType::setLength(spec.name, spec.length_m);
      SUMO_API::VehicleType::setWidth(spec.name, spec.beam_m);
      SUMO_API::VehicleType::setMaxSpeed(spec.name, spec.max_speed_mps);
      SUMO_API::VehicleType::setParameter(spec.name, "vw.type", spec.name);
      known_types_.insert(spec.name);
    } catch (const libsumo::TraCIException& e) {
      throw BackendError("cannot define vType " + spec.name + ": " + e.what());
    }
  }

  void add_vessel(const std::string& id, const std::string& type,
                  const std::vector<std::string>& edges, const std::string& from,
                  const std::string& to) override {
    std::vector<std::string> route = edges;
    try {
      if (route.empty()) route = SUMO_API::Simulation::findRoute(from, to, type).edges;
    } catch (const libsumo::TraCIException& e) {
      throw BackendError("vessel " + id + ": no route from " + from + " to " + to + ": " +
                         e.what());
    }
    if (route.empty()) {
      throw BackendError("vessel " + id + ": no route from " + from + " to " + to + " for a " +
                         type);
    }
    try {
      const std::string route_id = "vw.route." + id;
      SUMO_API::Route::add(route_id, route);
      SUMO_API::Vehicle::add(id, route_id, type, "now", "best", "base", "max");
    } catch (const libsumo::TraCIException& e) {
      throw BackendError("vessel " + id + ": SUMO refused it: " + e.what());
    }
  }

  double edge_length_m(const std::string& edge_id) override {
    try {
      if (!edge_ids_) {
        edge_ids_.emplace();
        for (const auto& e : SUMO_API::Edge::getIDList()) edge_ids_->insert(e);
      }
      if (!edge_ids_->count(edge_id)) return -1.0;
      return SUMO_API::Lane::getLength(edge_id + "_0");
    } catch (const libsumo::TraCIException& e) {
      throw BackendError("edge " + edge_id + ": cannot read its length: " + e.what());
    }
  }

  void close() override {
    if (closed_) return;
    closed_ = true;
    try {
      SUMO_API::Simulation::close();
    } catch (const std::exception&) {
      // Closing an already closed SUMO is not an error worth reporting.
    }
  }

 private:
  // A vessel move_along_lane_as_move left without SUMO's speed checks gets them back (and its
  // speed back to SUMO's choice) at its next other hand-over.
  void restore_speed_checks(const std::string& id) {
    if (free_speed_.empty()) return;
    const auto it = free_speed_.find(id);
    if (it == free_speed_.end()) return;
    SUMO_API::Vehicle::setSpeedMode(id, it->second);
    SUMO_API::Vehicle::setSpeed(id, -1.0);
    free_speed_.erase(it);
  }

  std::string lane_on(const std::string& edge, int lane_index) {
    const int lanes = lane_count(edge);
    const int index = std::min(std::max(lane_index, 0), lanes - 1);
    return edge + "_" + std::to_string(index);
  }
  int lane_count(const std::string& edge) {
    auto it = lane_counts_.find(edge);
    if (it == lane_counts_.end()) {
      it = lane_counts_.emplace(edge, SUMO_API::Edge::getLaneNumber(edge)).first;
    }
    return it->second;
  }
  const std::vector<libsumo::TraCIConnection>& links(const std::string& lane_id) {
    auto it = links_.find(lane_id);
    if (it == links_.end()) it = links_.emplace(lane_id, SUMO_API::Lane::getLinks(lane_id)).first;
    return it->second;
  }
  RouteLane lane(const std::string& edge, const std::string& lane_id) {
    auto it = lanes_.find(lane_id);
    if (it == lanes_.end()) {
      RouteLane l;
      l.edge_id = edge;
      l.lane_id = lane_id;
      const auto sep = lane_id.rfind('_');
      l.lane_index = std::stoi(lane_id.substr(sep + 1));
      l.speed_limit_mps = SUMO_API::Lane::getMaxSpeed(lane_id);
      l.shape = to_shape(SUMO_API::Lane::getShape(lane_id));
      l.width_m = SUMO_API::Lane::getWidth(lane_id);
      it = lanes_.emplace(lane_id, std::move(l)).first;
    }
    return it->second;
  }

  // A lane's centre line and how SUMO's positions along it scale from the shape's (moveTo).
  struct LaneGeometry {
    std::string lane_id;
    Shape shape;
    double length_m = 0.0;
    double length_per_shape_m = 1.0;
  };
  const LaneGeometry& geometry_of(const std::string& edge, int lane_index) {
    auto key = std::make_pair(edge, lane_index);
    auto it = geometries_.find(key);
    if (it == geometries_.end()) {
      LaneGeometry g;
      try {
        g.lane_id = edge + "_" + std::to_string(lane_index);
        g.shape = lane(edge, g.lane_id).shape;  // read once with the route's lanes
        g.length_m = SUMO_API::Lane::getLength(g.lane_id);
      } catch (const libsumo::TraCIException& e) {
        throw BackendError("lane " + g.lane_id + ": cannot read its shape: " + e.what());
      }
      const double shape_m = shape_length_m(g.shape);
      g.length_per_shape_m = shape_m > 0.0 ? g.length_m / shape_m : 1.0;
      it = geometries_.emplace(std::move(key), std::move(g)).first;
    }
    return it->second;
  }

  double step_length_s_ = 1.0;
  bool closed_ = false;
  // Lane data never changes during a run: cache it, many vessels share the same lanes.
  std::map<std::string, RouteLane> lanes_;
  std::map<std::string, int> lane_counts_;
  std::map<std::string, std::vector<libsumo::TraCIConnection>> links_;
  std::map<std::pair<std::string, int>, LaneGeometry> geometries_;
  std::set<std::string> known_types_;
  // Vessels whose speed checks move_along_lane_as_move turned off: their speed mode before.
  std::unordered_map<std::string, int> free_speed_;
  std::optional<std::set<std::string>> edge_ids_;
  std::shared_ptr<void> companion_;
  std::function<TraciPortCounters()> port_counters_;
};

}  // namespace
}  // namespace vw::coupling
