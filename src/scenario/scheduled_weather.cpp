#include "scenario/scheduled_weather.h"

#include <algorithm>

namespace vw::scenario {

ScheduledFlowField::ScheduledFlowField(std::shared_ptr<const world::FlowField> initial,
                                       std::vector<Change> changes)
    : initial_(std::move(initial)), changes_(std::move(changes)) {}

world::FlowVector ScheduledFlowField::at(double x_m, double y_m, double t_s) const {
  // Start from the latest change whose ramp is over (or the initial field): nothing earlier
  // shows through any more; ramps that still run blend in on top, in order.
  std::size_t first = changes_.size();
  while (first > 0 && !(t_s >= changes_[first - 1].t_s + changes_[first - 1].ramp_s)) --first;
  world::FlowVector v =
      first == 0 ? initial_->at(x_m, y_m, t_s) : changes_[first - 1].field->at(x_m, y_m, t_s);
  for (std::size_t k = first; k < changes_.size() && t_s >= changes_[k].t_s; ++k) {
    const Change& c = changes_[k];
    const double a = c.ramp_s > 0.0 ? std::clamp((t_s - c.t_s) / c.ramp_s, 0.0, 1.0) : 1.0;
    const world::FlowVector w = c.field->at(x_m, y_m, t_s);
    v.east_mps += a * (w.east_mps - v.east_mps);
    v.north_mps += a * (w.north_mps - v.north_mps);
  }
  return v;
}

world::Environment environment_with_weather(world::Environment initial,
                                            const std::vector<ScenarioEvent>& events,
                                            std::uint64_t seed) {
  std::vector<ScheduledFlowField::Change> wind, current;
  auto sea_and_rain = std::make_shared<world::SeaAndRainSchedule>();
  bool sea_or_rain = false;
  std::shared_ptr<world::VisibilitySchedule> visibility;
  for (const auto& [event, weather] : events_of_kind<WeatherEvent>(events)) {
    world::SeaAndRain for_radar = weather->sea_and_rain;
    if (weather->wind) {
      wind.push_back(
          {event->t_s, weather->ramp_s,
           world::build_flow_field(*weather->wind, seed, event->json_path + "/wind.gusts")});
      for_radar.wind = wind.back().field;
    }
    if (for_radar.sea_state || for_radar.rain_cells || for_radar.wind) {
      sea_and_rain->add(event->t_s, std::move(for_radar));
      sea_or_rain = true;
    }
    if (weather->visibility_m) {
      if (!visibility) {
        visibility = std::make_shared<world::VisibilitySchedule>(
            initial.visibility ? initial.visibility->at(0.0) : world::kUnlimitedVisibility_m);
      }
      visibility->add(event->t_s, *weather->visibility_m);
    }
    if (weather->current) {
      current.push_back(
          {event->t_s, weather->ramp_s,
           world::build_flow_field(*weather->current, seed, event->json_path + "/current")});
    }
  }
  if (sea_or_rain) initial.sea_and_rain = std::move(sea_and_rain);
  if (visibility) initial.visibility = std::move(visibility);
  if (!wind.empty())
    initial.wind = std::make_shared<ScheduledFlowField>(initial.wind, std::move(wind));
  if (!current.empty()) {
    initial.current = std::make_shared<ScheduledFlowField>(initial.current, std::move(current));
  }
  return initial;
}

}  // namespace vw::scenario
