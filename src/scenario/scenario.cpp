#include "scenario/scenario.h"

#include <arpa/inet.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/config_error.h"
#include "core/config_json.h"
#include "core/geodesy.h"
#include "core/json_object_reader.h"
#include "core/strict_number.h"
#include "core/true_north_plane.h"
#include "direction_finder/df_config.h"
#include "scenario/default_scenario_text.h"
#include "scenario/demand_vessel_ids.h"
#include "traffic/waterway_structures.h"

namespace vw::scenario {
namespace {

namespace fs = std::filesystem;
using core::ConfigError;

bool is_ip_literal(const std::string& text) {
  unsigned char address[16];
  return inet_pton(AF_INET, text.c_str(), address) == 1 ||
         inet_pton(AF_INET6, text.c_str(), address) == 1;
}
using core::ObjectReader;

// Uniform and gridded flows are given from true north: the plane of the net's convergence.
void set_true_north_of_flows(Scenario& s);
Scenario parse_scenario_checked(const std::string& json_text, const std::string& file,
                                const std::string& base);

// Bounds the work of one step: step_length_s / model_substep_s RK4 sub-steps per vessel.
constexpr int kMaxSubstepsPerStep = 10000;

// SUMO's --scale: a hundred times a route file's demand is far beyond any waterway's capacity.
constexpr double kMaxDemandScale = 100.0;

// Without throwing: a name too long for the file system is "no such file" here, and the error
// that follows names the JSON path.
bool is_file(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

std::string resolve(const std::string& base, const std::string& path) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(base) / path).lexically_normal().string();
}

std::string existing_file(ObjectReader& r, const std::string& key, const std::string& base) {
  const nlohmann::json& v = r.required(key);
  if (!v.is_string()) r.fail(r.at(key), "must be a file path (string)");
  const std::string path = resolve(base, v.get<std::string>());
  if (!is_file(path)) {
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
    if (!world->is_string() || !is_file(p)) {
      root.fail("/world", "world file '" + p + "' does not exist",
                "give enc2sumo's NAME.world.json (relative to the scenario file) or false");
    }
    return p;
  }
  const std::string net = net_file_of(s);
  const std::string suffix = ".net.xml";
  if (net.size() <= suffix.size() ||
      net.compare(net.size() - suffix.size(), suffix.size(), suffix) != 0)
    return "";
  const std::string sibling = net.substr(0, net.size() - suffix.size()) + ".world.json";
  return is_file(sibling) ? sibling : "";
}

// Sections that name a vessel (the AIS own ship, vessel radars) are checked against the demand of
// the route files when that demand is all SUMO gets; TraCI clients or SUMO options may add vessels,
// and then the id cannot be known before the run.
void check_named_vessels(const Scenario& s, const ObjectReader& root) {
  std::vector<std::pair<std::string, std::string>> named;  // JSON path, vessel id
  const nlohmann::json& ais = s.sections.ais;
  if (ais.is_object() && ais.contains("own_ship") && ais["own_ship"].is_object() &&
      ais["own_ship"].contains("vessel") && ais["own_ship"]["vessel"].is_string()) {
    named.emplace_back("/ais/own_ship/vessel", ais["own_ship"]["vessel"].get<std::string>());
  }
  const nlohmann::json& radar = s.sections.radar;
  if (radar.is_object() && radar.contains("vessels") && radar["vessels"].is_array()) {
    for (std::size_t i = 0; i < radar["vessels"].size(); ++i) {
      const nlohmann::json& r = radar["vessels"][i];
      if (r.is_object() && r.contains("vessel_id") && r["vessel_id"].is_string()) {
        named.emplace_back("/radar/vessels/" + std::to_string(i) + "/vessel_id",
                           r["vessel_id"].get<std::string>());
      }
    }
  }
  // Scheduled voice calls (docs/direction-finder.md): an array, or an object with "scheduled".
  const nlohmann::json& calls = s.sections.voice_calls;
  const bool calls_in_object = calls.is_object() && calls.contains("scheduled");
  const nlohmann::json& scheduled = calls_in_object ? calls["scheduled"] : calls;
  if (scheduled.is_array()) {
    const std::string base = calls_in_object ? "/voice_calls/scheduled/" : "/voice_calls/";
    for (std::size_t i = 0; i < scheduled.size(); ++i) {
      const nlohmann::json& c = scheduled[i];
      if (c.is_object() && c.contains("vessel") && c["vessel"].is_string())
        named.emplace_back(base + std::to_string(i) + "/vessel", c["vessel"].get<std::string>());
    }
  }
  if (named.empty() || s.traci.enabled) return;
  for (const auto& a : s.sumo.extra_args) {
    if (a == "-r" || a == "--route-files" || a == "-a" || a == "--additional-files" || a == "-c")
      return;
  }
  const std::vector<std::string> files =
      s.sumo.config_file.empty() ? s.sumo.route_files : route_files_of_config(s.sumo.config_file);
  const DemandVesselIds ids = read_demand_vessel_ids(files);
  if (files.empty() || !ids.unread_files.empty()) return;
  for (const auto& [path, id] : named) {
    if (ids.could_produce(id)) continue;
    std::string known;
    for (std::size_t i = 0; i < ids.vehicles.size() && i < 8; ++i)
      known += (known.empty() ? "" : ", ") + ids.vehicles[i];
    for (std::size_t i = 0; i < ids.flows.size() && i < 8; ++i)
      known += (known.empty() ? "" : ", ") + ids.flows[i] + ".<n>";
    std::string list;
    for (const auto& f : files) list += (list.empty() ? "" : ", ") + f;
    root.fail(
        path,
        "names vessel '" + id + "', which the demand never produces (route files: " + list + ")",
        "give a vehicle id or <flow id>.<n> of the route files" +
            (known.empty() ? "" : "; e.g. " + known));
  }
}

// SUMO's options that vwsim sets itself must not be given twice; --scale multiplies the demand,
// so its value is bounded like every other number (SUMO takes "nan" and 1e12 and then runs
// forever).
void check_extra_args(const ObjectReader& sumo, const std::vector<std::string>& args) {
  const std::string at = "/sumo/extra_args/";
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    for (const char* own : {"--step-length", "--seed", "--time-to-teleport", "--remote-port"}) {
      if (a == own) {
        sumo.fail(at + std::to_string(i), "'" + a + "' is set by vwsim",
                  "remove it: time.step_length_s, seed and traci.port set it");
      }
    }
    if (a != "--scale") continue;
    if (i + 1 >= args.size()) sumo.fail(at + std::to_string(i), "--scale needs a value");
    const auto scale = core::parse_strict_number(args[i + 1]);
    if (!scale || *scale < 0.0 || *scale > kMaxDemandScale) {
      sumo.fail(at + std::to_string(i + 1),
                "--scale '" + args[i + 1] + "' must be a number within 0…" +
                    ObjectReader::format_number(kMaxDemandScale),
                "SUMO's demand factor: 1 is the route files' demand");
    }
  }
}

}  // namespace

Scenario parse_scenario(const std::string& json_text, const std::string& file,
                        const std::string& base) {
  try {
    return parse_scenario_checked(json_text, file, base);
  } catch (const fs::filesystem_error& e) {
    // A path the file system refuses (too long, a loop of links) in a section read elsewhere.
    throw ConfigError(file, "", std::string("names a path the file system refuses: ") + e.what(),
                      "check the file paths of the scenario");
  }
}

namespace {
Scenario parse_scenario_checked(const std::string& json_text, const std::string& file,
                                const std::string& base) {
  const nlohmann::json j = core::parse_config_json(json_text, file);
  ObjectReader root(j, file, "");
  Scenario s;
  s.file = file;
  s.base_directory = base;
  // The name becomes the output folder vw-out/<name>: one plain folder name.
  s.name = root.name("name", "scenario");
  root.check_output_file("/name", s.name);
  if (s.name.find('/') != std::string::npos || s.name == ".") {
    root.fail("/name", "'" + s.name + "' is not a plain name",
              "the output folder is vw-out/<name>: no '/'");
  }

  ObjectReader sumo = root.child("sumo");
  if (sumo.value().contains("config") &&
      (sumo.value().contains("net") || sumo.value().contains("routes"))) {
    sumo.fail(sumo.value().contains("net") ? "/sumo/net" : "/sumo/routes",
              "is given together with /sumo/config, which names its own net and routes",
              "give either \"config\" or \"net\" and \"routes\", not both");
  }
  if (sumo.value().contains("config")) {
    s.sumo.config_file = existing_file(sumo, "config", base);
  } else if (sumo.value().contains("net")) {
    s.sumo.net_file = existing_file(sumo, "net", base);
    const nlohmann::json& routes = sumo.required("routes");
    if (!routes.is_array() || routes.empty())
      sumo.fail("/sumo/routes", "must be a non-empty array of route files");
    for (std::size_t i = 0; i < routes.size(); ++i) {
      const std::string p =
          resolve(base, routes[i].is_string() ? routes[i].get<std::string>() : "");
      if (!is_file(p)) {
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
  check_extra_args(sumo, s.sumo.extra_args);
  sumo.reject_unknown_keys();

  if (const nlohmann::json* time = root.optional("time")) {
    ObjectReader t(*time, file, "/time");
    // SUMO counts time in milliseconds; beyond a minute ships jump hundreds of metres between the
    // steps that pilots, sensors and outputs see.
    s.step_length_s =
        t.in_range("step_length_s", 1.0, 0.001, 60.0, "SUMO's step: 1 ms (its resolution) to 60 s");
    // A year of simulated time is far beyond any study; it also bounds the step count.
    s.duration_s = t.in_range("duration_s", 3600.0, 0.001, 366.0 * 86400.0,
                              "seconds of simulated time, up to a year");
    // The Nomoto model's time constants are seconds: 1 ms resolves them many times over.
    s.model_substep_s =
        t.in_range("model_substep_s", 0.1, 0.001, 60.0, "RK4 sub-step of the vessel model");
    // SUMO may step at a whole multiple of the model's step (docs/scenario.md, "time").
    const double sumo_step_s = t.in_range("sumo_step_s", s.step_length_s, 0.001, 60.0,
                                          "SUMO's own step: 1 ms to 60 s, as step_length_s");
    t.reject_unknown_keys();
    const double multiple = std::round(sumo_step_s / s.step_length_s);
    if (multiple < 1.0 || std::abs(sumo_step_s - multiple * s.step_length_s) > 1e-9 * sumo_step_s) {
      t.fail("/time/sumo_step_s",
             "must be a whole multiple of step_length_s (" +
                 ObjectReader::format_number(s.step_length_s) + " s), got " +
                 ObjectReader::format_number(sumo_step_s) + " s",
             "give step_length_s times 1, 2, 3, ...");
    }
    s.sumo_step_multiple = static_cast<int>(multiple);
    const auto whole_ms = [](double step_s) {
      return std::abs(step_s * 1000.0 - std::round(step_s * 1000.0)) < 1e-6;
    };
    if (s.sumo_step_multiple > 1 && !(whole_ms(s.step_length_s) && whole_ms(sumo_step_s))) {
      t.fail("/time/sumo_step_s",
             "needs step_length_s and sumo_step_s in whole milliseconds (SUMO's time "
             "resolution), got " +
                 ObjectReader::format_number(s.step_length_s) + " s and " +
                 ObjectReader::format_number(sumo_step_s) + " s",
             "round both to milliseconds, or leave sumo_step_s out");
    }
    if (s.duration_s < s.step_length_s) {
      t.fail("/time/duration_s",
             "is shorter than one step (step_length_s " +
                 ObjectReader::format_number(s.step_length_s) + " s)",
             "make duration_s at least step_length_s");
    }
    if (s.model_substep_s > s.step_length_s) {
      t.fail("/time/model_substep_s", "must be > 0 and at most step_length_s");
    }
    if (s.step_length_s / s.model_substep_s > kMaxSubstepsPerStep) {
      t.fail("/time/model_substep_s",
             "gives " + ObjectReader::format_number(s.step_length_s / s.model_substep_s) +
                 " model sub-steps per step",
             "at most " + std::to_string(kMaxSubstepsPerStep) +
                 ": make model_substep_s at least step_length_s / " +
                 std::to_string(kMaxSubstepsPerStep));
    }
  }
  const double seed = root.number("seed", 1.0);
  if (seed < 0.0 || seed != static_cast<double>(static_cast<std::uint64_t>(seed))) {
    root.fail("/seed", "must be a non-negative whole number");
  }
  s.seed = static_cast<std::uint64_t>(seed);

  if (const nlohmann::json* types = root.optional("vessel_types")) {
    ObjectReader t(*types, file, "/vessel_types");
    for (const auto& d : strings(t, "directories"))
      s.vessel_type_directories.push_back(resolve(base, d));
    for (const auto& f : strings(t, "files")) s.vessel_type_files.push_back(resolve(base, f));
    t.reject_unknown_keys();
  }
  if (const nlohmann::json* env = root.optional("environment")) {
    ObjectReader e(*env, file, "/environment");
    s.current = read_flow(e, "current", base, world::FlowKind::current);
    s.wind = read_flow(e, "wind", base, world::FlowKind::wind);
    if (e.optional("visibility_m")) {
      s.visibility_m = e.in_range("visibility_m", world::kMinVisibility_m, world::kMaxVisibility_m,
                                  world::kVisibilityRange);
    }
    e.reject_unknown_keys();
  }
  if (const nlohmann::json* out = root.optional("outputs")) {
    ObjectReader o(*out, file, "/outputs");
    // At most 100 rows per vessel and simulated second; at least one row a day.
    s.truth_interval_s =
        o.in_range("truth_interval_s", 1.0, 0.01, 86400.0, "seconds between truth.csv rows");
    o.reject_unknown_keys();
  }
  if (const nlohmann::json* start = root.optional("start_utc")) {
    try {
      s.start_utc_s = parse_utc_iso8601(start->is_string() ? start->get<std::string>() : "");
    } catch (const std::invalid_argument& e) {
      root.fail("/start_utc", e.what(),
                "a UTC time like \"2026-06-10T08:00:00Z\", years 1980…2105");
    }
  }
  if (const nlohmann::json* traci = root.optional("traci")) {
    ObjectReader t(*traci, file, "/traci");
    s.traci.enabled = true;
    const double port = t.number("port", 8813.0);
    const double clients = t.number("clients", 1.0);
    s.traci.gui = t.boolean("gui", false);
    const double wait_s = t.number("wait_for_client_s", 60.0);
    const double timeout_s = t.number("client_timeout_s", 60.0);
    t.reject_unknown_keys();
    if (!(wait_s > 0.0 && wait_s <= kMaxTraciWaitS))
      t.fail("/traci/wait_for_client_s", "must be a number of seconds above 0, at most 86400");
    s.traci.wait_for_client_s = wait_s;
    if (!(timeout_s >= kMinTraciClientTimeoutS && timeout_s <= kMaxTraciClientTimeoutS))
      t.fail("/traci/client_timeout_s", "must be a number of seconds from 0.5 to 86400");
    s.traci.client_timeout_s = timeout_s;
    if (port < 1.0 || port > 65535.0 || port != std::floor(port))
      t.fail("/traci/port", "must be a TCP port 1..65535");
    if (clients < 0.0 || clients > 64.0 || clients != std::floor(clients)) {
      t.fail("/traci/clients", "must be a whole number of clients from 0 to 64");
    }
    s.traci.port = static_cast<int>(port);
    s.traci.clients = static_cast<int>(clients);
  }
  for (const auto& [key, target] :
       {std::pair{"sensors", &s.sections.sensors}, std::pair{"ais", &s.sections.ais},
        std::pair{"radar", &s.sections.radar},
        std::pair{"shore_stations", &s.sections.shore_stations},
        std::pair{"structures", &s.sections.structures},
        std::pair{"direction_finders", &s.sections.direction_finders},
        std::pair{"voice_calls", &s.sections.voice_calls}}) {
    if (const nlohmann::json* section = root.optional(key)) *target = *section;
  }
  if (const nlohmann::json* web = root.optional("web")) {
    ObjectReader w(*web, file, "/web");
    s.web.bind_address = w.text("bind_address", s.web.bind_address);
    w.reject_unknown_keys();
    if (!is_ip_literal(s.web.bind_address)) {
      w.fail(w.at("bind_address"), "'" + s.web.bind_address + "' is not an IP address",
             "an IPv4 or IPv6 literal such as 127.0.0.1 (loopback only, the default), ::1 or "
             "0.0.0.0 (every interface: anyone who can reach it sees the run)");
    }
  }
  if (const nlohmann::json* mooring = root.optional("mooring")) {
    ObjectReader m(*mooring, file, "/mooring");
    s.mooring_dwell_s = m.non_negative("dwell_s", 0.0);
    m.reject_unknown_keys();
  }
  s.world_file = world_file_of(root, s, base);
  s.departure_check = root.boolean("departure_check", true);
  if (const nlohmann::json* events = root.optional("events")) {
    s.events = parse_events(*events, file, base, s.sections.sensors, s.sections.radar);
  }
  if (!s.sections.structures.is_null())
    traffic::parse_structures(s.sections.structures, file);  // errors now
  direction_finder::parse_direction_finders(s.sections.direction_finders, s.sections.voice_calls,
                                            file);  // errors now, before any output exists
  check_named_vessels(s, root);
  root.reject_unknown_keys();
  set_true_north_of_flows(s);
  return s;
}
}  // namespace

namespace {
void set_true_north_of_flows(Scenario& s) {
  const std::string net = net_file_of(s);
  if (net.empty() || !is_file(net)) return;
  const core::NetLocation location = core::read_net_location(net);
  if (!location.is_georeferenced()) return;
  const auto plane = std::make_shared<const core::TrueNorthPlane>(
      core::TrueNorthPlane::around(core::NetGeoreference(location), location.centre));
  s.current.true_north = plane;
  s.wind.true_north = plane;
  s.flows_true_north = plane;
  for (auto& e : s.events) orient_event_flows(s, e);
}
}  // namespace

void orient_event_flows(const Scenario& s, ScenarioEvent& e) {
  if (auto* w = std::get_if<WeatherEvent>(&e.what)) {
    if (w->wind) w->wind->true_north = s.flows_true_north;
    if (w->current) w->current->true_north = s.flows_true_north;
  }
}

int sumo_step_multiple_of(const Scenario& s) {
  return s.traci.enabled || s.traci.gui ? 1 : s.sumo_step_multiple;
}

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
  // The exact shape: YYYY-MM-DDThh:mm:ss, an optional fraction, Z; nothing before or after.
  const std::string shape = "dddd-dd-ddTdd:dd:dd";
  bool shape_ok = text.size() >= shape.size() + 1 && text.back() == 'Z';
  for (std::size_t i = 0; shape_ok && i < shape.size(); ++i) {
    shape_ok = shape[i] == 'd' ? std::isdigit(static_cast<unsigned char>(text[i])) != 0
                               : text[i] == shape[i];
  }
  const std::string fraction =
      shape_ok ? text.substr(shape.size(), text.size() - shape.size() - 1) : "";
  if (shape_ok && !fraction.empty()) {
    shape_ok = fraction.size() >= 2 && fraction[0] == '.' &&
               std::all_of(fraction.begin() + 1, fraction.end(),
                           [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
  }
  if (!shape_ok)
    throw std::invalid_argument("'" + text + "' is not of the form YYYY-MM-DDThh:mm:ss[.fff]Z");
  const int year = std::stoi(text.substr(0, 4)), month = std::stoi(text.substr(5, 2));
  const int day = std::stoi(text.substr(8, 2)), hour = std::stoi(text.substr(11, 2));
  const int minute = std::stoi(text.substr(14, 2));
  const double second = std::stod(text.substr(17, 2) + (fraction.empty() ? "" : fraction));
  // GPS time begins in 1980; pcap time stamps are unsigned 32-bit seconds, which end in 2106.
  if (year < 1980 || year > 2105)
    throw std::invalid_argument("year " + std::to_string(year) + " is outside 1980…2105");
  if (month < 1 || month > 12)
    throw std::invalid_argument("month " + std::to_string(month) + " does not exist");
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  const int days_in_month[] = {31, leap ? 29 : 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (day < 1 || day > days_in_month[month - 1]) {
    throw std::invalid_argument("day " + std::to_string(day) + " does not exist in " +
                                text.substr(0, 7) + " (" +
                                std::to_string(days_in_month[month - 1]) + " days)");
  }
  if (hour > 23 || minute > 59 || second >= 61.0)
    throw std::invalid_argument("'" + text + "' has no such time of day");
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
  if (!std::ifstream(file))
    throw ConfigError(file, "", "cannot open the scenario file", "check the path");
  const std::string text = core::read_config_file(file);
  const std::string base = fs::absolute(file).parent_path().string();
  return parse_scenario(text, file, base);
}

Scenario default_scenario() {
  return parse_scenario(kDefaultScenarioJson, "", kDefaultScenarioDirectory);
}

vessel::VesselLibrary vessel_library_of(const Scenario& scenario) {
  vessel::VesselLibrary library;
  library.add_directory(vessel::default_vessel_library_directory());
  for (const auto& d : scenario.vessel_type_directories) library.add_directory(d);
  for (const auto& f : scenario.vessel_type_files) library.add_file(f);
  return library;
}

}  // namespace vw::scenario
