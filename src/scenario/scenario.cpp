#include "scenario/scenario.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/config_error.h"
#include "core/geodesy.h"
#include "core/true_north_plane.h"
#include "core/json_object_reader.h"
#include "scenario/default_scenario_text.h"
#include "traffic/waterway_structures.h"

namespace vw::scenario {
namespace {

namespace fs = std::filesystem;
using core::ConfigError;
using core::ObjectReader;

// Uniform and gridded flows are given from true north: the plane of the net's convergence.
void set_true_north_of_flows(Scenario& s);

std::string resolve(const std::string& base, const std::string& path) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(base) / path).lexically_normal().string();
}

std::string existing_file(ObjectReader& r, const std::string& key, const std::string& base) {
  const nlohmann::json& v = r.required(key);
  if (!v.is_string()) r.fail(r.at(key), "must be a file path (string)");
  const std::string path = resolve(base, v.get<std::string>());
  if (!fs::is_regular_file(path)) {
    r.fail(r.at(key), "file '" + path + "' does not exist",
           "paths are relative to the scenario file");
  }
  return path;
}

std::vector<std::string> strings(ObjectReader& r, const std::string& key) {
  std::vector<std::string> out;
  const nlohmann::json* v = r.optional(key);
  if (!v) return out;
  if (!v->is_array()) r.fail(r.at(key), "must be an array of strings");
  for (std::size_t i = 0; i < v->size(); ++i) {
    if (!(*v)[i].is_string()) r.fail(r.at(key) + "/" + std::to_string(i), "must be a string");
    out.push_back((*v)[i].get<std::string>());
  }
  return out;
}

// Formats: docs/vessel-model.md §Environment (uniform, river, grid_file, gusts).
world::FlowSpec read_flow(ObjectReader& parent, const std::string& key, const std::string& base,
                          world::FlowKind kind) {
  const nlohmann::json* v = parent.optional(key);
  if (!v) return {};
  return world::parse_flow_spec(*v, parent.file(), parent.at(key), base, kind);
}

// "world": a world file, or false for no grounding checks; absent: the net's own world file
// (enc2sumo writes NAME.world.json beside NAME.net.xml), when it exists.
std::string world_file_of(ObjectReader& root, const Scenario& s, const std::string& base) {
  if (const nlohmann::json* world = root.optional("world")) {
    if (world->is_boolean() && !world->get<bool>()) return "";
    const std::string p = resolve(base, world->is_string() ? world->get<std::string>() : "");
    if (!world->is_string() || !fs::is_regular_file(p)) {
      root.fail("/world", "world file '" + p + "' does not exist",
                "give enc2sumo's NAME.world.json (relative to the scenario file) or false");
    }
    return p;
  }
  const std::string net = net_file_of(s);
  const std::string suffix = ".net.xml";
  if (net.size() <= suffix.size() || net.compare(net.size() - suffix.size(), suffix.size(), suffix) != 0) return "";
  const std::string sibling = net.substr(0, net.size() - suffix.size()) + ".world.json";
  return fs::is_regular_file(sibling) ? sibling : "";
}

}  // namespace

Scenario parse_scenario(const std::string& json_text, const std::string& file,
                        const std::string& base) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(file, "", std::string("is not valid JSON: ") + e.what());
  }
  ObjectReader root(j, file, "");
  Scenario s;
  s.file = file;
  s.base_directory = base;
  s.name = root.text("name", "scenario");

  ObjectReader sumo = root.child("sumo");
  if (sumo.value().contains("config")) {
    s.sumo.config_file = existing_file(sumo, "config", base);
  } else if (sumo.value().contains("net")) {
    s.sumo.net_file = existing_file(sumo, "net", base);
    const nlohmann::json& routes = sumo.required("routes");
    if (!routes.is_array() || routes.empty()) sumo.fail("/sumo/routes", "must be a non-empty array of route files");
    for (std::size_t i = 0; i < routes.size(); ++i) {
      const std::string p = resolve(base, routes[i].is_string() ? routes[i].get<std::string>() : "");
      if (!fs::is_regular_file(p)) {
        sumo.fail("/sumo/routes/" + std::to_string(i), "route file '" + p + "' does not exist",
                  "paths are relative to the scenario file");
      }
      s.sumo.route_files.push_back(p);
    }
  } else {
    sumo.fail("/sumo", "needs either \"config\" (a .sumocfg) or \"net\" and \"routes\"");
  }
  sumo.optional("net");
  sumo.optional("routes");
  sumo.optional("config");
  s.sumo.extra_args = strings(sumo, "extra_args");
  sumo.reject_unknown_keys();

  if (const nlohmann::json* time = root.optional("time")) {
    ObjectReader t(*time, file, "/time");
    s.step_length_s = t.number("step_length_s", 1.0);
    s.duration_s = t.number("duration_s", 3600.0);
    s.model_substep_s = t.number("model_substep_s", 0.1);
    t.reject_unknown_keys();
    if (!(s.step_length_s > 0.0)) t.fail("/time/step_length_s", "must be > 0");
    if (!(s.duration_s > 0.0)) t.fail("/time/duration_s", "must be > 0");
    if (!(s.model_substep_s > 0.0) || s.model_substep_s > s.step_length_s) {
      t.fail("/time/model_substep_s", "must be > 0 and at most step_length_s");
    }
  }
  const double seed = root.number("seed", 1.0);
  if (seed < 0.0 || seed != static_cast<double>(static_cast<std::uint64_t>(seed))) {
    root.fail("/seed", "must be a non-negative whole number");
  }
  s.seed = static_cast<std::uint64_t>(seed);

  if (const nlohmann::json* types = root.optional("vessel_types")) {
    ObjectReader t(*types, file, "/vessel_types");
    for (const auto& d : strings(t, "directories")) s.vessel_type_directories.push_back(resolve(base, d));
    for (const auto& f : strings(t, "files")) s.vessel_type_files.push_back(resolve(base, f));
    t.reject_unknown_keys();
  }
  if (const nlohmann::json* env = root.optional("environment")) {
    ObjectReader e(*env, file, "/environment");
    s.current = read_flow(e, "current", base, world::FlowKind::current);
    s.wind = read_flow(e, "wind", base, world::FlowKind::wind);
    e.reject_unknown_keys();
  }
  if (const nlohmann::json* out = root.optional("outputs")) {
    ObjectReader o(*out, file, "/outputs");
    s.truth_interval_s = o.number("truth_interval_s", 1.0);
    if (!(s.truth_interval_s > 0.0)) o.fail("/outputs/truth_interval_s", "must be > 0");
    o.reject_unknown_keys();
  }
  if (const nlohmann::json* start = root.optional("start_utc")) {
    try {
      s.start_utc_s = parse_utc_iso8601(start->is_string() ? start->get<std::string>() : "");
    } catch (const std::invalid_argument&) {
      root.fail("/start_utc", "must be a UTC time like \"2026-06-10T08:00:00Z\"");
    }
  }
  if (const nlohmann::json* traci = root.optional("traci")) {
    ObjectReader t(*traci, file, "/traci");
    s.traci.enabled = true;
    const double port = t.number("port", 8813.0);
    const double clients = t.number("clients", 1.0);
    s.traci.gui = t.boolean("gui", false);
    t.reject_unknown_keys();
    if (port < 1.0 || port > 65535.0 || port != std::floor(port)) t.fail("/traci/port", "must be a TCP port 1..65535");
    if (clients < 0.0 || clients > 64.0 || clients != std::floor(clients)) {
      t.fail("/traci/clients", "must be a whole number of clients from 0 to 64");
    }
    s.traci.port = static_cast<int>(port);
    s.traci.clients = static_cast<int>(clients);
  }
  for (const auto& [key, target] : {std::pair{"sensors", &s.sections.sensors},
                                    std::pair{"ais", &s.sections.ais},
                                    std::pair{"radar", &s.sections.radar},
                                    std::pair{"shore_stations", &s.sections.shore_stations},
                                    std::pair{"structures", &s.sections.structures}}) {
    if (const nlohmann::json* section = root.optional(key)) *target = *section;
  }
  if (const nlohmann::json* mooring = root.optional("mooring")) {
    ObjectReader m(*mooring, file, "/mooring");
    s.mooring_dwell_s = m.non_negative("dwell_s", 0.0);
    m.reject_unknown_keys();
  }
  s.world_file = world_file_of(root, s, base);
  if (const nlohmann::json* events = root.optional("events")) {
    s.events = parse_events(*events, file, base, s.sections.sensors);
  }
  if (!s.sections.structures.is_null()) parse_structures(s.sections.structures, file);  // errors now
  root.reject_unknown_keys();
  set_true_north_of_flows(s);
  return s;
}

namespace {
void set_true_north_of_flows(Scenario& s) {
  const std::string net = net_file_of(s);
  if (net.empty() || !fs::exists(net)) return;
  const core::NetLocation location = core::read_net_location(net);
  if (!location.is_georeferenced()) return;
  const auto plane = std::make_shared<const core::TrueNorthPlane>(
      core::TrueNorthPlane::around(core::NetGeoreference(location), location.centre));
  s.current.true_north = plane;
  s.wind.true_north = plane;
  for (auto& e : s.events) {
    if (auto* w = std::get_if<WeatherEvent>(&e.what)) {
      if (w->wind) w->wind->true_north = plane;
      if (w->current) w->current->true_north = plane;
    }
  }
}
}  // namespace

std::string net_file_of(const Scenario& s) {
  if (!s.sumo.net_file.empty()) return s.sumo.net_file;
  // A .sumocfg names its net: <net-file value="..."/>, relative to the config file.
  std::ifstream in(s.sumo.config_file);
  std::string line;
  while (std::getline(in, line)) {
    const auto k = line.find("<net-file");
    if (k == std::string::npos) continue;
    const auto v = line.find("value=\"", k);
    if (v == std::string::npos) break;
    const auto e = line.find('"', v + 7);
    const std::string name = line.substr(v + 7, e - v - 7);
    return (fs::path(s.sumo.config_file).parent_path() / name).lexically_normal().string();
  }
  return "";
}

double parse_utc_iso8601(const std::string& text) {
  int year = 0, month = 0, day = 0, hour = 0, minute = 0;
  double second = 0.0;
  char zulu = 0;
  if (std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%lf%c", &year, &month, &day, &hour, &minute,
                  &second, &zulu) != 7 ||
      zulu != 'Z' || month < 1 || month > 12 || day < 1 || day > 31 || hour > 23 || minute > 59 ||
      second < 0.0 || second >= 61.0) {
    throw std::invalid_argument("not an ISO 8601 UTC time: " + text);
  }
  // Days from the civil date (proleptic Gregorian), independent of the time zone of the host.
  const int y = year - (month <= 2 ? 1 : 0);
  const int era = (y >= 0 ? y : y - 399) / 400;
  const int yoe = y - era * 400;
  const int doy = (153 * (month + (month > 2 ? -3 : 9)) + 2) / 5 + day - 1;
  const int doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  const long days = static_cast<long>(era) * 146097 + doe - 719468;
  return static_cast<double>(days) * 86400.0 + hour * 3600.0 + minute * 60.0 + second;
}

Scenario read_scenario_file(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file, "", "cannot open the scenario file", "check the path");
  std::stringstream text;
  text << in.rdbuf();
  const std::string base = fs::absolute(file).parent_path().string();
  return parse_scenario(text.str(), file, base);
}

Scenario default_scenario() {
  return parse_scenario(kDefaultScenarioJson, "", kDefaultScenarioDirectory);
}

}  // namespace vw::scenario
