#pragma once
// Water current and wind acting on vessels. Velocities are (east, north) in m/s in the network
// frame; wind is the velocity of the air (the direction it blows towards), not the meteorological
// "from" direction.
#include <memory>
#include <optional>
#include <vector>

#include "world/visibility.h"

namespace vw::world {

struct FlowVector {
  double east_mps = 0.0;
  double north_mps = 0.0;
};

class FlowField {
 public:
  virtual ~FlowField() = default;
  virtual FlowVector at(double x_m, double y_m, double t_s) const = 0;
};

class UniformFlowField final : public FlowField {
 public:
  explicit UniformFlowField(FlowVector v) : v_(v) {}
  FlowVector at(double, double, double) const override { return v_; }

 private:
  FlowVector v_;
};

// Building a uniform flow from a speed and the nautical direction it flows towards.
FlowVector flow_towards(double speed_mps, double towards_deg);

// A rain cell for the radar (docs/radar.md): a disc of uniform rain rate.
struct RainCell {
  double x_m = 0.0, y_m = 0.0, radius_m = 0.0, rate_mm_h = 0.0;
};

// Sea state and rain set by weather events (docs/scenario.md): what is in force at time t. A
// kind no event has set yet is absent: the radar keeps its own configuration then.
struct SeaAndRain {
  std::optional<double> sea_state;  // Douglas 0–6
  std::optional<std::vector<RainCell>> rain_cells;
  // A new wind (radars whose sea state follows the wind take it from this one, at the event's
  // time; the ramp is the vessels' matter).
  std::shared_ptr<const FlowField> wind;
};

class SeaAndRainSchedule {
 public:
  // Changes in time order; each sets the kinds it carries.
  void add(double t_s, SeaAndRain change) { changes_.push_back({t_s, std::move(change)}); }
  // How many changes are in force at t (changes when the weather does).
  std::size_t changes_at(double t_s) const;
  SeaAndRain at(double t_s) const;

 private:
  std::vector<std::pair<double, SeaAndRain>> changes_;
};

struct Environment {
  std::shared_ptr<const FlowField> current = std::make_shared<UniformFlowField>(FlowVector{});
  std::shared_ptr<const FlowField> wind = std::make_shared<UniformFlowField>(FlowVector{});
  std::shared_ptr<const SeaAndRainSchedule> sea_and_rain;  // null: no weather event sets them
  std::shared_ptr<const VisibilitySchedule> visibility;    // null: unlimited all the run
};

}  // namespace vw::world
