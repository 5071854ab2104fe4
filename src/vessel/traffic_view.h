#pragma once
// What sensors, radars and other observers see of one simulation step: a const view of the true
// state of every vessel. Observers never change the truth.
#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/geodesy.h"
#include "vessel/vessel_state.h"
#include "vessel/vessel_type.h"
#include "world/environment.h"

namespace vw::vessel {

struct VesselView {
  const std::string& id;
  const VesselType& type;
  const VesselState& state;
};

struct TrafficView {
  double t_s = 0.0;     // simulation time
  double step_s = 1.0;  // simulation step length
  double utc_s = 0.0;   // UTC of t_s, seconds since the Unix epoch (what outputs stamp)
  // Real-time runs only (wall_factor > 0, simulated seconds per wall second): the steady-clock
  // instant t_s is due, for outputs that leave at their own time within the step (AIS slots).
  // 0 in runs that are not paced: their outputs must not depend on the clock.
  std::chrono::steady_clock::time_point wall_time{};
  double wall_factor = 0.0;
  const core::NetGeoreference* georeference = nullptr;  // null when the net has no projection
  const world::Environment* environment = nullptr;
  std::vector<VesselView> vessels;  // ordered by id: observers see a deterministic order
};

class StepObserver {
 public:
  virtual ~StepObserver() = default;
  // Called once per simulation step after the vessels reached time t_s.
  virtual void on_step(const TrafficView& view) = 0;
  // Called once at the end of the run (flush files, close sockets).
  virtual void finish() {}
  // Counters for summary.json (messages sent, drops, ...), under "observers"/name().
  virtual std::string name() const = 0;
  virtual nlohmann::json metrics() const { return nlohmann::json::object(); }
};

}  // namespace vw::vessel
