#include "scenario/scenario_events.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <set>
#include <utility>

#include "core/config_error.h"
#include "core/json_object_reader.h"
#include "sensors/sensor_factory.h"

namespace vw::scenario {
namespace {

// The longest run (time.duration_s): events later than that can never happen.
constexpr double kYear_s = 366.0 * 86400.0;

using core::ObjectReader;

constexpr std::array<const char*, 5> kKinds{"sensor_failure", "weather", "take_over", "hand_back",
                                            "radar_failure"};

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

// The id a sensor entry has on its platform (the navigation sensors' rule: "id", else "type").
std::string sensor_id(const nlohmann::json& entry) {
  return entry.is_object() ? entry.value("id", entry.value("type", std::string())) : std::string();
}

// The equipment lists an event's platform may carry, with their JSON paths and what to call
// the platform in a message. A vessel without equipment of its own carries its type's.
struct Candidates {
  std::vector<std::pair<const nlohmann::json*, std::string>> lists;
  std::string platform_name;
  bool shore = false;
};

Candidates candidates_for(const SensorFailureEvent& e, const nlohmann::json& sensors,
                          ObjectReader& r, const std::string& key) {
  using P = SensorFailureEvent::Platform;
  Candidates c;
  auto known_keys = [](const nlohmann::json* object) {
    std::vector<std::string> out;
    if (object && object->is_object()) {
      for (const auto& [k, v] : object->items()) out.push_back(k);
    }
    return out;
  };
  const nlohmann::json* vessels = sensors.contains("vessels") ? &sensors["vessels"] : nullptr;
  const nlohmann::json* types =
      sensors.contains("vessel_types") ? &sensors["vessel_types"] : nullptr;
  if (e.platform == P::kShoreStation) {
    c.platform_name = "shore station '" + e.platform_id + "'";
    c.shore = true;
    std::vector<std::string> ids;
    const nlohmann::json* stations =
        sensors.contains("shore_stations") ? &sensors["shore_stations"] : nullptr;
    for (std::size_t i = 0; stations && stations->is_array() && i < stations->size(); ++i) {
      const auto& st = (*stations)[i];
      if (!st.is_object()) continue;
      ids.push_back(st.value("id", std::string()));
      if (ids.back() == e.platform_id && st.contains("equipment")) {
        c.lists.emplace_back(&st["equipment"],
                             "/sensors/shore_stations/" + std::to_string(i) + "/equipment");
      }
    }
    if (c.lists.empty()) {
      r.fail(r.at(key), "unknown shore station '" + e.platform_id + "' in /sensors/shore_stations",
             "known: " + joined(ids));
    }
  } else if (e.platform == P::kVesselType) {
    c.platform_name = "vessel type '" + e.platform_id + "'";
    if (!types || !types->contains(e.platform_id)) {
      r.fail(r.at(key),
             "vessel type '" + e.platform_id + "' carries no sensors in /sensors/vessel_types",
             "known: " + joined(known_keys(types)));
    }
    c.lists.emplace_back(&(*types)[e.platform_id], "/sensors/vessel_types/" + e.platform_id);
  } else if (vessels && vessels->contains(e.platform_id)) {
    c.platform_name = "vessel '" + e.platform_id + "'";
    c.lists.emplace_back(&(*vessels)[e.platform_id], "/sensors/vessels/" + e.platform_id);
  } else {
    // Equipped by its type, which SUMO only tells when it departs: any type's sensor may do.
    c.platform_name =
        "vessel '" + e.platform_id + "' (not in /sensors/vessels: the sensors of its type)";
    if (types && types->is_object()) {
      for (const auto& [name, list] : types->items())
        c.lists.emplace_back(&list, "/sensors/vessel_types/" + name);
    }
  }
  return c;
}

sensors::FailureMode failure_mode(ObjectReader& r) {
  static const std::array<std::pair<const char*, sensors::FailureMode>, 5> kModes{{
      {"dropout", sensors::FailureMode::kDropout},
      {"frozen", sensors::FailureMode::kFrozen},
      {"step_offset", sensors::FailureMode::kStepOffset},
      {"total_failure", sensors::FailureMode::kTotalFailure},
      {"degraded", sensors::FailureMode::kDegraded},
  }};
  const std::string mode = r.text("mode", "");
  for (const auto& [name, value] : kModes) {
    if (mode == name) return value;
  }
  r.fail(r.at("mode"), mode.empty() ? "is missing" : "unknown failure mode '" + mode + "'",
         "one of dropout, frozen, step_offset, total_failure, degraded (docs/sensors.md)");
}

SensorFailureEvent read_sensor_failure(ObjectReader& r, double t_s, const std::string& file,
                                       const nlohmann::json& sensors) {
  using P = SensorFailureEvent::Platform;
  SensorFailureEvent e;
  std::string platform_key;
  for (const auto& [key, platform] :
       {std::pair{"vessel", P::kVessel}, std::pair{"vessel_type", P::kVesselType},
        std::pair{"shore_station", P::kShoreStation}}) {
    const nlohmann::json* v = r.optional(key);
    if (!v) continue;
    if (!platform_key.empty())
      r.fail(r.at(key), "give only one of vessel, vessel_type, shore_station");
    if (!v->is_string() || v->get<std::string>().empty())
      r.fail(r.at(key), "must be a non-empty id (string)");
    platform_key = key;
    e.platform = platform;
    e.platform_id = v->get<std::string>();
  }
  if (platform_key.empty()) {
    r.fail(r.at("vessel"), "is missing",
           "name the platform: \"vessel\" (SUMO id), \"vessel_type\" or \"shore_station\"");
  }
  e.sensor = r.text("sensor", "");
  if (e.sensor.empty())
    r.fail(r.at("sensor"), "is missing", "the sensor's id on its platform, e.g. \"gps\"");
  e.failure.mode = failure_mode(r);
  e.failure.start_s = t_s;
  if (r.optional("duration_s"))
    e.failure.end_s = t_s + r.in_range("duration_s", 0.001, kYear_s, "seconds, up to a year");
  using M = sensors::FailureMode;
  if (e.failure.mode == M::kStepOffset) {
    e.failure.offset = r.in_range("offset", -1e6, 1e6,
                                  "in the channel's unit (m, °, m/s, …): a step, not a new world");
  }
  if (e.failure.mode == M::kDegraded) {
    e.failure.factor =
        r.in_range("factor", 1.0, 1e6, "σ of noise and drift is multiplied by it (≥ 1)");
  }
  const bool per_channel = e.failure.mode == M::kStepOffset || e.failure.mode == M::kDegraded;
  const std::string channel = per_channel ? r.text("channel", "") : "";
  r.reject_unknown_keys();

  if (sensors.is_null()) {
    r.fail(r.at("sensor"), "the scenario has no \"sensors\" section",
           "equip the platform in /sensors first");
  }
  const Candidates c = candidates_for(e, sensors, r, platform_key);
  std::vector<std::string> known;
  for (const auto& [list, path] : c.lists) {
    for (std::size_t i = 0; list->is_array() && i < list->size(); ++i) {
      const nlohmann::json& entry = (*list)[i];
      known.push_back(sensor_id(entry));
      if (known.back() != e.sensor) continue;
      if (channel.empty()) return e;
      // The sensor's own channel names (built once with a throw-away stream).
      const sensors::SensorBuild build{0, "validate", true, c.shore};
      const auto sensor = sensors::make_sensor(entry, file, path + "/" + std::to_string(i), build);
      const auto& channels = sensor->channels();
      const auto found = std::find(channels.begin(), channels.end(), channel);
      if (found == channels.end()) {
        r.fail(r.at("channel"), "unknown channel '" + channel + "' of sensor '" + e.sensor + "'",
               "channels of this sensor: " + joined(channels));
      }
      e.failure.channel = static_cast<int>(found - channels.begin());
      return e;
    }
  }
  std::sort(known.begin(), known.end());
  known.erase(std::unique(known.begin(), known.end()), known.end());
  r.fail(r.at("sensor"), "unknown sensor '" + e.sensor + "' on " + c.platform_name,
         "known: " + joined(known));
}

WeatherEvent read_weather(ObjectReader& r, const std::string& file, const std::string& base) {
  WeatherEvent e;
  if (const nlohmann::json* w = r.optional("wind")) {
    e.wind = world::parse_flow_spec(*w, file, r.at("wind"), base, world::FlowKind::wind);
  }
  if (const nlohmann::json* c = r.optional("current")) {
    e.current = world::parse_flow_spec(*c, file, r.at("current"), base, world::FlowKind::current);
  }
  if (r.optional("sea_state")) {
    const double sea_state = r.number("sea_state");
    if (sea_state < 0.0 || sea_state > 6.0)
      r.fail(r.at("sea_state"), "must be within 0…6 (Douglas)");
    e.sea_and_rain.sea_state = sea_state;
  }
  if (const nlohmann::json* rain = r.optional("rain_cells")) {
    if (!rain->is_array()) r.fail(r.at("rain_cells"), "must be an array (empty: the rain stops)");
    std::vector<world::RainCell> cells;
    for (std::size_t i = 0; i < rain->size(); ++i) {
      ObjectReader c((*rain)[i], file, r.at("rain_cells") + "/" + std::to_string(i));
      const char* const net_m = "metres in the net's coordinates";
      world::RainCell cell{
          c.in_range("x_m", -1e7, 1e7, net_m), c.in_range("y_m", -1e7, 1e7, net_m),
          c.in_range("radius_m", 1.0, 1e5, "a rain cell is up to 100 km across"),
          c.in_range("rate_mm_h", 0.001, 300.0, "mm/h: cloudbursts reach about 300 mm/h")};
      c.reject_unknown_keys();
      cells.push_back(cell);
    }
    e.sea_and_rain.rain_cells = std::move(cells);
  }
  if (r.optional("visibility_m")) {
    e.visibility_m = r.in_range("visibility_m", world::kMinVisibility_m, world::kMaxVisibility_m,
                                world::kVisibilityRange);
  }
  e.ramp_s = r.in_range("ramp_s", 0.0, 0.0, 86400.0, "seconds of the change, up to a day");
  r.reject_unknown_keys();
  if (!e.wind && !e.current && !e.sea_and_rain.sea_state && !e.sea_and_rain.rain_cells &&
      !e.visibility_m) {
    r.fail(r.at("wind"), "is missing",
           "a weather event changes \"wind\", \"current\", \"sea_state\", \"rain_cells\" or "
           "\"visibility_m\"");
  }
  return e;
}

HelmEvent read_take_over(ObjectReader& r) {
  HelmEvent e;
  e.vessel = r.text("vessel", "");
  if (e.vessel.empty()) r.fail(r.at("vessel"), "is missing", "the SUMO id of the vessel");
  auto order = [&](const char* key, double low, double high,
                   const char* unit) -> std::optional<double> {
    if (!r.optional(key)) return std::nullopt;
    const double v = r.number(key);
    if (v < low || v > high) {
      char range[96];
      std::snprintf(range, sizeof range, "must be from %g to %g %s", low, high, unit);
      r.fail(r.at(key), range, "the vessel type's own limits are checked when the order is given");
    }
    return v;
  };
  e.rudder_deg = order("rudder_deg", -90.0, 90.0, "deg");
  e.rpm = order("rpm", -10000.0, 10000.0, "rpm");
  e.heading_deg = order("heading_deg", 0.0, 360.0, "deg");
  e.speed_mps = order("speed_mps", 0.0, 50.0, "m/s");
  if (e.heading_deg && *e.heading_deg >= 360.0) r.fail(r.at("heading_deg"), "must be below 360");
  if (e.rudder_deg && e.heading_deg) {
    r.fail(r.at("heading_deg"), "cannot be given with rudder_deg",
           "the autopilot's heading steers the rudder");
  }
  if (e.rpm && e.speed_mps)
    r.fail(r.at("speed_mps"), "cannot be given with rpm", "the autopilot's speed sets the rpm");
  r.reject_unknown_keys();
  return e;
}

HelmEvent read_hand_back(ObjectReader& r) {
  HelmEvent e;
  e.hand_back = true;
  e.vessel = r.text("vessel", "");
  if (e.vessel.empty())
    r.fail(r.at("vessel"), "is missing", "the SUMO id of the vessel taken over");
  r.reject_unknown_keys();
  return e;
}

RadarFailureEvent read_radar_failure(ObjectReader& r, double t_s, const nlohmann::json& radar) {
  RadarFailureEvent e;
  e.radar = r.text("radar", "");
  if (e.radar.empty())
    r.fail(r.at("radar"), "is missing", "the id of a radar site or vessel radar in /radar");
  e.outage.start_s = t_s;
  if (r.optional("duration_s"))
    e.outage.end_s = t_s + r.in_range("duration_s", 0.001, kYear_s, "seconds, up to a year");
  r.reject_unknown_keys();
  if (radar.is_null())
    r.fail(r.at("radar"), "the scenario has no \"radar\" section", "configure the radar first");
  std::vector<std::string> ids;
  for (const char* list : {"sites", "vessels"}) {
    if (!radar.contains(list) || !radar[list].is_array()) continue;
    for (const auto& entry : radar[list]) {
      if (entry.is_object() && entry.contains("id") && entry["id"].is_string())
        ids.push_back(entry["id"].get<std::string>());
    }
  }
  if (std::find(ids.begin(), ids.end(), e.radar) == ids.end())
    r.fail(r.at("radar"), "unknown radar '" + e.radar + "' in /radar", "known: " + joined(ids));
  return e;
}

}  // namespace

ScenarioEvent parse_event(const nlohmann::json& event, const std::string& json_path,
                          const EventContext& context) {
  const std::string& file = context.file;
  const nlohmann::json none;
  const nlohmann::json& sensors = context.sensors_section ? *context.sensors_section : none;
  const nlohmann::json& radar = context.radar_section ? *context.radar_section : none;
  ScenarioEvent e;
  e.json_path = json_path;
  e.source = event;
  ObjectReader r(event, file, e.json_path);
  if (!r.optional("t_s"))
    r.fail(r.at("t_s"), "is missing", "the simulation time of the event, in seconds");
  e.t_s = r.in_range("t_s", 0.0, 0.0, kYear_s, "seconds of simulated time, up to a year");
  std::string kind;
  for (const char* k : kKinds) {
    if (!r.optional(k)) continue;
    if (!kind.empty())
      r.fail(r.at(k), "an event has exactly one kind, this one also has " + kind,
             "split it into two events");
    kind = k;
  }
  r.reject_unknown_keys();
  if (kind.empty()) {
    r.fail(e.json_path, "has no kind",
           "give one of sensor_failure, weather, take_over, hand_back, radar_failure");
  }
  ObjectReader k(r.required(kind), file, r.at(kind));
  if (kind == "sensor_failure")
    e.what = read_sensor_failure(k, e.t_s, file, sensors);
  else if (kind == "weather")
    e.what = read_weather(k, file, context.base_directory);
  else if (kind == "take_over")
    e.what = read_take_over(k);
  else if (kind == "hand_back")
    e.what = read_hand_back(k);
  else
    e.what = read_radar_failure(k, e.t_s, radar);
  return e;
}

std::vector<ScenarioEvent> parse_events(const nlohmann::json& events, const std::string& file,
                                        const std::string& base, const nlohmann::json& sensors,
                                        const nlohmann::json& radar) {
  if (!events.is_array()) {
    throw core::ConfigError(file, "/events", "must be an array of events",
                            "each {\"t_s\": ..., plus one of sensor_failure, weather, take_over, "
                            "hand_back, radar_failure}");
  }
  const EventContext context{file, base, &sensors, &radar};
  std::vector<ScenarioEvent> out;
  for (std::size_t i = 0; i < events.size(); ++i)
    out.push_back(parse_event(events[i], "/events/" + std::to_string(i), context));
  std::stable_sort(out.begin(), out.end(),
                   [](const ScenarioEvent& a, const ScenarioEvent& b) { return a.t_s < b.t_s; });
  // A hand-back needs an earlier take-over of the same vessel.
  std::set<std::string> taken_over;
  for (const auto& [event, helm] : events_of_kind<HelmEvent>(out)) {
    if (!helm->hand_back) {
      taken_over.insert(helm->vessel);
    } else if (!taken_over.count(helm->vessel)) {
      throw core::ConfigError(file, event->json_path + "/hand_back/vessel",
                              "vessel '" + helm->vessel + "' is not taken over before t_s = " +
                                  std::to_string(event->t_s) + " s",
                              "schedule a take_over of it first");
    }
  }
  return out;
}

sensors::ExtraFailures scheduled_sensor_failures(const std::vector<ScenarioEvent>& events) {
  using P = SensorFailureEvent::Platform;
  sensors::ExtraFailures out;
  for (const auto& [event, f] : events_of_kind<SensorFailureEvent>(events)) {
    auto& by_platform = f->platform == P::kVessel       ? out.vessels
                        : f->platform == P::kVesselType ? out.vessel_types
                                                        : out.shore_stations;
    by_platform[f->platform_id][f->sensor].push_back(f->failure);
  }
  return out;
}

radar::RadarOutages scheduled_radar_outages(const std::vector<ScenarioEvent>& events) {
  radar::RadarOutages out;
  for (const auto& [event, f] : events_of_kind<RadarFailureEvent>(events))
    out[f->radar].push_back(f->outage);
  return out;
}

}  // namespace vw::scenario
