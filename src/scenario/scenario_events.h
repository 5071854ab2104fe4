#pragma once
// The scenario's scheduled events (docs/scenario.md §"Scheduled events"): the top-level
// "events" array, each event a time t_s and exactly one of
//   "sensor_failure"  a failure of one named sensor of a vessel, vessel type or shore station
//   "weather"         new wind and/or current, optionally ramped over ramp_s; sea state,
//                     rain cells, visibility
//   "take_over"       a vessel steered by given orders instead of its pilot
//   "hand_back"       the vessel returned to its pilot
//   "radar_failure"   a radar sends nothing for a while
// The scenario's events are known before the run: sensor and radar failures become the
// sensors' and radars' schedules, weather changes become time-dependent flow fields, and only
// take-overs and hand-backs act in the step loop (ScheduledHelm). Events the web station adds
// while the run goes on (docs/web-station.md) are parsed by parse_event too and join the same
// schedules (RunLoop::add_event).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "radar/radar_outage.h"
#include "sensors/failure_schedule.h"
#include "sensors/navigation_observer.h"
#include "world/flow_spec.h"

namespace vw::scenario {

struct SensorFailureEvent {
  enum class Platform { kVessel, kVesselType, kShoreStation } platform = Platform::kVessel;
  std::string platform_id;   // SUMO vehicle id, vessel type name or shore station id
  std::string sensor;        // the sensor's id on that platform ("gps", "laser_bow")
  sensors::Failure failure;  // start_s = the event's t_s
};

struct WeatherEvent {
  std::optional<world::FlowSpec> wind;
  std::optional<world::FlowSpec> current;
  world::SeaAndRain sea_and_rain;      // for the radar: sea state, rain cells (at once, no ramp)
  double ramp_s = 0.0;                 // linear change from the old to the new flow; 0: at once
  std::optional<double> visibility_m;  // for the traffic (COLREG rule 19), at once
};

// A take-over (orders, none of them required) or a hand-back.
struct HelmEvent {
  std::string vessel;
  bool hand_back = false;
  std::optional<double> rudder_deg;
  std::optional<double> rpm;          // both screws
  std::optional<double> heading_deg;  // autopilot set points
  std::optional<double> speed_mps;
};

struct RadarFailureEvent {
  std::string radar;  // the id of a site or of a vessel radar in the "radar" section
  radar::RadarOutage outage;
};

struct ScenarioEvent {
  double t_s = 0.0;
  std::string json_path;  // "/events/3", for messages (and the stream of a new wind's gusts)
  std::variant<SensorFailureEvent, WeatherEvent, HelmEvent, RadarFailureEvent> what;
  nlohmann::json source;  // the event as written, for summary.json
};

// The sections an event is checked against (null: the scenario has none).
struct EventContext {
  std::string file;
  std::string base_directory;
  const nlohmann::json* sensors_section = nullptr;
  const nlohmann::json* radar_section = nullptr;
};

// Parses and validates one event object at `json_path` ("/events/3"). Throws core::ConfigError.
ScenarioEvent parse_event(const nlohmann::json& event, const std::string& json_path,
                          const EventContext& context);

// Parses and validates the "events" array (json_path "/events"). Sensor names are checked
// against the scenario's "sensors" section, radar ids against its "radar" section (null: none).
// Throws core::ConfigError.
std::vector<ScenarioEvent> parse_events(const nlohmann::json& events, const std::string& file,
                                        const std::string& base_directory,
                                        const nlohmann::json& sensors_section,
                                        const nlohmann::json& radar_section = nullptr);

// The sensor failures of the events, for the navigation sensors' schedules.
sensors::ExtraFailures scheduled_sensor_failures(const std::vector<ScenarioEvent>& events);
// The radar failures of the events, for the radars' schedules.
radar::RadarOutages scheduled_radar_outages(const std::vector<ScenarioEvent>& events);

// The events of one kind, in time order (stable: file order at equal times).
template <typename Kind>
std::vector<std::pair<const ScenarioEvent*, const Kind*>> events_of_kind(
    const std::vector<ScenarioEvent>& events) {
  std::vector<std::pair<const ScenarioEvent*, const Kind*>> out;
  for (const auto& e : events) {
    if (const auto* k = std::get_if<Kind>(&e.what)) out.emplace_back(&e, k);
  }
  return out;
}

}  // namespace vw::scenario
