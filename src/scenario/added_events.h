#pragma once
// Events added while the run goes on (the web station's instructor, docs/web-station.md): they
// join the schedules the scenario's events were built into before the run, through the same
// conversions (scheduled_sensor_failures, scheduled_radar_outages, environment_with_weather),
// so that an added event acts exactly as the same event written in the scenario would.
#include <memory>
#include <vector>

#include "scenario/scenario_events.h"
#include "vessel/traffic_view.h"

namespace vw::scenario {

// Sensor and radar failures into the observers that carry those sensors and radars.
void add_event_to_observers(const ScenarioEvent& event,
                            std::vector<std::unique_ptr<vessel::StepObserver>>& observers);

// The scenario's events and the added ones, in time order (file order, then order of adding, at
// equal times), as parse_events orders the scenario's.
std::vector<ScenarioEvent> all_events(const std::vector<ScenarioEvent>& scenario_events,
                                      const std::vector<ScenarioEvent>& added);

}  // namespace vw::scenario
