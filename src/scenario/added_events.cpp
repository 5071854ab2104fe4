#include "scenario/added_events.h"

#include <algorithm>

#include "radar/radar_system.h"
#include "sensors/navigation_observer.h"

namespace vw::scenario {

void add_event_to_observers(const ScenarioEvent& event,
                            std::vector<std::unique_ptr<vessel::StepObserver>>& observers) {
  const std::vector<ScenarioEvent> one{event};
  for (auto& o : observers) {
    if (std::holds_alternative<SensorFailureEvent>(event.what)) {
      if (auto* nav = dynamic_cast<sensors::NavigationSensors*>(o.get()))
        nav->add_extra_failures(scheduled_sensor_failures(one));
    }
    if (std::holds_alternative<RadarFailureEvent>(event.what)) {
      if (auto* radar = dynamic_cast<radar::RadarSystem*>(o.get()))
        radar->add_outages(scheduled_radar_outages(one));
    }
  }
}

std::vector<ScenarioEvent> all_events(const std::vector<ScenarioEvent>& scenario_events,
                                      const std::vector<ScenarioEvent>& added) {
  std::vector<ScenarioEvent> all = scenario_events;
  all.insert(all.end(), added.begin(), added.end());
  std::stable_sort(all.begin(), all.end(),
                   [](const ScenarioEvent& a, const ScenarioEvent& b) { return a.t_s < b.t_s; });
  return all;
}

}  // namespace vw::scenario
