#include "sensors/sensors_section.h"

#include <set>

#include "core/json_object_reader.h"
#include "sensors/chart_file.h"
#include "sensors/sensor_factory.h"
#include "world/world_file.h"

namespace vw::sensors {
namespace {

std::uint16_t read_port(core::ObjectReader& r, const std::string& key, double fallback) {
  const double p = r.number(key, fallback);
  if (p < 0 || p > 65535 || p != static_cast<double>(static_cast<int>(p))) {
    r.fail(r.at(key), "must be a port number 0..65535");
  }
  return static_cast<std::uint16_t>(p);
}

OutputConfig read_output(const nlohmann::json& j, const std::string& file,
                         const std::string& path) {
  core::ObjectReader r(j, file, path);
  OutputConfig o;
  o.json_path = path;
  const std::string type = r.text("type", "");
  if (type == "udp") {
    o.kind = OutputConfig::Kind::kUdp;
    o.host = r.text("host", o.host);
    o.port = read_port(r, "port", 10110);
    if (o.port == 0) r.fail(r.at("port"), "must be 1..65535");
    o.bind_address = r.text("bind_address", o.bind_address);
  } else if (type == "tcp") {
    o.kind = OutputConfig::Kind::kTcp;
    o.port = read_port(r, "port", 10110);
    o.bind_address = r.text("bind_address", o.bind_address);
    const double m = r.number("max_clients", o.max_clients);
    if (m < 1 || m > 1000) r.fail(r.at("max_clients"), "must be 1..1000");
    o.max_clients = static_cast<int>(m);
    const double b = r.number("client_buffer_bytes", static_cast<double>(o.client_buffer_bytes));
    if (b < 1024) r.fail(r.at("client_buffer_bytes"), "must be ≥ 1024");
    o.client_buffer_bytes = static_cast<std::size_t>(b);
  } else if (type == "iec61162_450") {
    o.kind = OutputConfig::Kind::kIec450;
    o.host = r.text("group", "239.192.0.4");  // IEC 61162-450 NAVD group
    o.port = read_port(r, "port", 60004);
    if (o.port == 0) r.fail(r.at("port"), "must be 1..65535");
    o.bind_address = r.text("bind_address", o.bind_address);
  } else if (type == "log") {
    o.kind = OutputConfig::Kind::kLog;
    if (!r.optional("file"))
      r.fail(r.at("file"), "is missing", "a file name, relative to the run's output directory");
    o.file = r.output_file("file", "");
    o.timestamps = r.boolean("timestamps", true);
  } else {
    r.fail(r.at("type"), "unknown output type '" + type + "'",
           "one of udp, tcp, iec61162_450, log");
  }
  if (const auto* s = r.optional("sources")) {
    if (!s->is_array()) r.fail(r.at("sources"), "must be an array of vessel or shore station ids");
    for (std::size_t i = 0; i < s->size(); ++i) {
      if (!(*s)[i].is_string())
        r.fail(r.at("sources") + "/" + std::to_string(i), "must be a string");
      o.sources.push_back((*s)[i].get<std::string>());
    }
  }
  r.reject_unknown_keys();
  return o;
}

// Builds each entry once (with a throw-away stream) so every error shows at load time.
void validate_equipment(const nlohmann::json& list, const std::string& file,
                        const std::string& path, bool georeferenced, bool shore) {
  if (!list.is_array()) throw core::ConfigError(file, path, "must be an array of sensor entries");
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string p = path + "/" + std::to_string(i);
    SensorBuild b{0, "validate", georeferenced, shore};
    const auto s = make_sensor(list[i], file, p, b);
    if (!names.insert(s->common().name).second) {
      throw core::ConfigError(file, p + "/id",
                              "two sensors of this platform are called '" + s->common().name + "'",
                              "give each an \"id\"");
    }
  }
}

// "magnetic_variation": degrees east (a number), {"chart": WORLD_FILE} (its MAGVAR features) or
// false (none, also when the scenario has a chart).
std::shared_ptr<const world::MagneticVariation> read_magnetic_variation(core::ObjectReader& r) {
  const std::string key = "magnetic_variation";
  const auto& v = r.required(key);
  if (v.is_boolean() && !v.get<bool>()) return nullptr;
  if (v.is_number()) {
    const double deg = r.in_range(key, 0.0, -180.0, 180.0, "degrees, east positive");
    return std::make_shared<world::MagneticVariation>(world::MagneticVariation::uniform(deg));
  }
  if (!v.is_object()) {
    r.fail(r.at(key), "must be degrees east (a number), {\"chart\": WORLD_FILE} or false");
  }
  core::ObjectReader chart(v, r.file(), r.at(key));
  const std::string world = chart_file_path(chart, r.file());
  std::shared_ptr<const world::MagneticVariation> out;
  try {
    out = std::make_shared<world::MagneticVariation>(
        world::MagneticVariation::from_world(world::read_world_file(world), world));
  } catch (const std::exception& e) {
    chart.fail(chart.at("chart"), e.what(),
               "give the NAME.world.json that enc2sumo writes beside NAME.net.xml");
  }
  if (!out->has_values()) {
    chart.fail(chart.at("chart"), world + " has no MAGVAR features",
               "give the variation in degrees east, or false");
  }
  chart.reject_unknown_keys();
  return out;
}

}  // namespace

SensorsConfig read_sensors_section(const nlohmann::json& section, const std::string& file,
                                   bool georeferenced) {
  const std::string root = "/sensors";
  core::ObjectReader r(section, file, root);
  SensorsConfig c;
  c.file = file;
  if (const auto* outs = r.optional("outputs")) {
    if (!outs->is_array()) r.fail(r.at("outputs"), "must be an array of outputs");
    for (std::size_t i = 0; i < outs->size(); ++i)
      c.outputs.push_back(read_output((*outs)[i], file, r.at("outputs") + "/" + std::to_string(i)));
  } else {
    c.outputs.push_back(OutputConfig{});  // UDP 127.0.0.1:10110, the NMEA-over-UDP convention
    c.outputs.back().json_path = r.at("outputs");
  }
  if (const auto* d = r.optional("depth")) c.depth = read_depth_lookup(*d, file, r.at("depth"));
  if (r.optional("magnetic_variation")) {
    c.magnetic_variation = read_magnetic_variation(r);
    c.magnetic_variation_given = true;
  }
  if (const auto* w = r.optional("world_segments")) {
    std::vector<Segment> segs;
    if (w->is_object()) {
      // {"chart": world file}: the chart's shore lines, quays and land edges
      // (world::shore_segments).
      core::ObjectReader chart(*w, file, r.at("world_segments"));
      const std::string world = chart_file_path(chart, file);
      try {
        for (const auto& [a, b] : world::shore_segments(world::read_world_file(world)))
          segs.push_back({a, b});
      } catch (const std::exception& e) {
        chart.fail(chart.at("chart"), e.what(),
                   "give the NAME.world.json that enc2sumo writes beside NAME.net.xml");
      }
      chart.reject_unknown_keys();
    } else if (!w->is_array()) {
      r.fail(r.at("world_segments"),
             "must be an array of [x1_m, y1_m, x2_m, y2_m] or {\"chart\": WORLD_FILE}");
    }
    for (std::size_t i = 0; w->is_array() && i < w->size(); ++i) {
      const auto& s = (*w)[i];
      if (!s.is_array() || s.size() != 4 || !s[0].is_number() || !s[1].is_number() ||
          !s[2].is_number() || !s[3].is_number()) {
        r.fail(r.at("world_segments") + "/" + std::to_string(i),
               "must be [x1_m, y1_m, x2_m, y2_m]");
      }
      for (std::size_t k = 0; k < 4; ++k) {
        // Net coordinates: a projected net spans at most a few thousand km.
        r.check_range(r.at("world_segments") + "/" + std::to_string(i) + "/" + std::to_string(k),
                      s[k].get<double>(), -1e7, 1e7, "metres in the net's coordinates");
      }
      segs.push_back(
          {{s[0].get<double>(), s[1].get<double>()}, {s[2].get<double>(), s[3].get<double>()}});
    }
    c.segments = std::make_shared<SegmentGrid>(std::move(segs));
  }
  auto read_map = [&](const char* key,
                      std::map<std::string, std::pair<nlohmann::json, std::string>>& out) {
    const auto* m = r.optional(key);
    if (!m) return;
    if (!m->is_object()) r.fail(r.at(key), "must be an object: id → array of sensor entries");
    for (const auto& [id, list] : m->items()) {
      const std::string p = r.at(key) + "/" + id;
      validate_equipment(list, file, p, georeferenced, false);
      out[id] = {list, p};
    }
  };
  read_map("vessel_types", c.by_type);
  read_map("vessels", c.by_vessel);
  if (const auto* st = r.optional("shore_stations")) {
    if (!st->is_array()) r.fail(r.at("shore_stations"), "must be an array of stations");
    std::set<std::string> ids;
    for (std::size_t i = 0; i < st->size(); ++i) {
      const std::string p = r.at("shore_stations") + "/" + std::to_string(i);
      core::ObjectReader sr((*st)[i], file, p);
      ShoreStationConfig s;
      s.json_path = p;
      s.id = sr.name("id", "");
      if (s.id.empty()) sr.fail(sr.at("id"), "is missing");
      if (!ids.insert(s.id).second) sr.fail(sr.at("id"), "'" + s.id + "' is used twice");
      s.x_m = sr.number("x_m");
      s.y_m = sr.number("y_m");
      s.heading_deg =
          sr.in_range("heading_deg", 0.0, -360.0, 360.0, "degrees clockwise from north");
      s.equipment = sr.required("equipment");
      validate_equipment(s.equipment, file, sr.at("equipment"), georeferenced, true);
      sr.reject_unknown_keys();
      c.shore_stations.push_back(std::move(s));
    }
  }
  r.reject_unknown_keys();
  return c;
}

}  // namespace vw::sensors
