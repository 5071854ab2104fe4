#pragma once
// Weather events as time-dependent flow fields: the wind or current in force changes at each
// event's time, linearly over its ramp_s (the vessel model samples the field at every RK4
// sub-step, so a ramp is smooth). All changes are known before the run.
#include <cstdint>
#include <memory>
#include <vector>

#include "scenario/scenario_events.h"
#include "world/environment.h"

namespace vw::scenario {

class ScheduledFlowField final : public world::FlowField {
 public:
  struct Change {
    double t_s = 0.0;
    double ramp_s = 0.0;
    std::shared_ptr<const world::FlowField> field;
  };
  // `changes` in time order.
  ScheduledFlowField(std::shared_ptr<const world::FlowField> initial, std::vector<Change> changes);
  world::FlowVector at(double x_m, double y_m, double t_s) const override;

 private:
  std::shared_ptr<const world::FlowField> initial_;
  std::vector<Change> changes_;
};

// `initial` with the weather events of `events` applied. A new wind with gusts draws them from
// its own stream of the run's seed ("events/<index>/wind.gusts"). Without weather events the
// fields are returned as they are.
world::Environment environment_with_weather(world::Environment initial,
                                            const std::vector<ScenarioEvent>& events,
                                            std::uint64_t seed);

}  // namespace vw::scenario
