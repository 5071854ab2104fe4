#include "ais/ais_config.h"

#include <cmath>
#include <filesystem>
#include <set>

#include "core/json_object_reader.h"
#include "protocols/ais_bits.h"

namespace vw::ais {

std::string hint_of(const char* what);

namespace {

using core::ObjectReader;
using Json = nlohmann::json;

std::uint32_t mmsi_at(ObjectReader& r, const std::string& key, bool (*valid)(std::uint32_t),
                      const char* what) {
  const Json& v = r.required(key);
  if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > 999999999) {
    r.fail(r.at(key), "must be a whole number of up to 9 digits");
  }
  const auto mmsi = static_cast<std::uint32_t>(v.get<long long>());
  if (!valid(mmsi))
    r.fail(r.at(key), "is not a valid " + std::string(what) + " MMSI", hint_of(what));
  return mmsi;
}

std::string ais_text(ObjectReader& r, const std::string& key, std::size_t max_chars) {
  const std::string s = r.text(key, "");
  if (s.size() > max_chars) {
    r.fail(r.at(key), "is longer than " + std::to_string(max_chars) + " characters");
  }
  for (char c : s) {
    const char u = (c >= 'a' && c <= 'z') ? static_cast<char>(c - 32) : c;
    if (!protocols::ais::sixbit_text_code(u)) {
      r.fail(r.at(key), std::string("has a character AIS cannot send: '") + c + "'",
             "use A-Z, 0-9, space and !\"#$%&'()*+,-./:;<=>?@[\\]^_");
    }
  }
  return s;
}

double height_at(ObjectReader& r, const std::string& key, double fallback) {
  const double h = r.number(key, fallback);
  if (!(h > 0.0) || h > 2000.0) r.fail(r.at(key), "must be > 0 and ≤ 2000 m");
  return h;
}

core::GeoPoint position_at(ObjectReader& parent, const std::string& key) {
  ObjectReader p = parent.child(key);
  core::GeoPoint g{p.number("lat_deg"), p.number("lon_deg")};
  if (std::abs(g.lat_deg) > 90.0) p.fail(p.at("lat_deg"), "must be within ±90°");
  if (std::abs(g.lon_deg) > 180.0) p.fail(p.at("lon_deg"), "must be within ±180°");
  p.reject_unknown_keys();
  return g;
}

StaticDataOverride parse_override(ObjectReader r) {
  StaticDataOverride o;
  if (r.optional("class")) {
    const std::string c = r.text("class", "");
    if (c != "A" && c != "B-CS" && c != "B-SO" && c != "none") {
      r.fail(r.at("class"), "unknown transponder class '" + c + "'",
             "use \"A\", \"B-CS\", \"B-SO\" or \"none\"");
    }
    o.transponder_class = transponder_class_from(c);
  }
  if (r.optional("mmsi")) o.mmsi = mmsi_at(r, "mmsi", is_ship_mmsi, "ship");
  if (const Json* v = r.optional("imo")) {
    if (!v->is_number_integer() || v->get<long long>() < 0 || v->get<long long>() > 1073741823) {
      r.fail(r.at("imo"), "must be a whole number 0..1073741823");
    }
    o.imo = static_cast<std::uint32_t>(v->get<long long>());
  }
  if (r.optional("name")) o.name = ais_text(r, "name", 20);
  if (r.optional("call_sign")) o.callsign = ais_text(r, "call_sign", 7);
  if (r.optional("destination")) o.destination = ais_text(r, "destination", 20);
  if (const Json* v = r.optional("ship_type")) {
    if (!v->is_number_integer() || v->get<int>() < 0 || v->get<int>() > 99) {
      r.fail(r.at("ship_type"), "must be a whole number 0..99 (M.1371 Table 53)");
    }
    o.ship_type = v->get<int>();
  }
  if (r.optional("dimensions")) {
    ObjectReader d = r.child("dimensions");
    // M.1371 Table 50: bow and stern fields carry up to 511 m, port and starboard up to 63 m.
    const char* why = "metres from the AIS reference point, as message 5 and 24 can carry them";
    protocols::ais::ShipDimensions dim{
        d.in_range("to_bow_m", 0, 0, 511, why), d.in_range("to_stern_m", 0, 0, 511, why),
        d.in_range("to_port_m", 0, 0, 63, why), d.in_range("to_starboard_m", 0, 0, 63, why)};
    d.reject_unknown_keys();
    o.dimensions = dim;
  }
  if (r.optional("draught_m")) {
    const double d = r.number("draught_m");
    if (d < 0.0 || d > 25.5) r.fail(r.at("draught_m"), "must be 0..25.5 m");
    o.draught_m = d;
  }
  if (r.optional("antenna_height_m")) o.antenna_height_m = height_at(r, "antenna_height_m", 1.0);
  if (r.optional("extended_class_b")) o.extended_class_b = r.boolean("extended_class_b", false);
  r.reject_unknown_keys();
  return o;
}

AisOutputConfig parse_output(ObjectReader& parent, const std::string& key,
                             const std::string& default_log) {
  AisOutputConfig out;
  out.log_file = default_log;
  if (!parent.optional(key)) return out;
  ObjectReader r = parent.child(key);
  if (const Json* u = r.optional("udp")) {
    if (u->is_boolean() && !u->get<bool>()) {
      out.udp = false;
    } else {
      ObjectReader ur = r.child("udp");
      out.host = ur.text("host", out.host);
      const double port = ur.number("port", out.port);
      if (port < 1 || port > 65535 || port != std::floor(port))
        ur.fail(ur.at("port"), "must be a port 1..65535");
      out.port = static_cast<std::uint16_t>(port);
      out.bind_address = ur.text("bind_address", out.bind_address);
      out.udp_tag_block = ur.boolean("tag_block", false);
      ur.reject_unknown_keys();
    }
  }
  if (const Json* l = r.optional("log_file")) {
    if (l->is_boolean() && !l->get<bool>())
      out.log_file.clear();
    else
      out.log_file = r.output_file("log_file", default_log);  // "" would skip the log silently
  }
  r.reject_unknown_keys();
  return out;
}

// Other equipment a shore station may carry, parsed by its own subsystem.
const std::set<std::string>& other_equipment_keys() {
  static const std::set<std::string> keys{"radar", "sensors", "camera", "vhf", "description"};
  return keys;
}

}  // namespace

TransponderClass transponder_class_from(const std::string& text) {
  if (text == "A") return TransponderClass::kA;
  if (text == "B-CS") return TransponderClass::kBCs;
  if (text == "B-SO") return TransponderClass::kBSo;
  return TransponderClass::kNone;
}

const char* to_string(TransponderClass c) {
  switch (c) {
    case TransponderClass::kA:
      return "A";
    case TransponderClass::kBCs:
      return "B-CS";
    case TransponderClass::kBSo:
      return "B-SO";
    case TransponderClass::kNone:
      return "none";
  }
  return "none";
}

bool is_ship_mmsi(std::uint32_t mmsi) { return mmsi >= 201000000u && mmsi <= 775999999u; }
bool is_base_station_mmsi(std::uint32_t mmsi) { return mmsi >= 2010000u && mmsi <= 7759999u; }
bool is_aid_mmsi(std::uint32_t mmsi) { return mmsi >= 992010000u && mmsi <= 997759999u; }

std::string hint_of(const char* what) {
  const std::string w(what);
  if (w == "ship") return "a ship's MMSI has 9 digits MIDxxxxxx with MID 201..775, e.g. 211234560";
  if (w == "base station") return "a base station's MMSI is 00MIDxxxx, e.g. 2111234 (002111234)";
  return "an aid to navigation's MMSI is 99MIDxxxx, e.g. 992111234";
}

AisConfig parse_ais_config(const Json& ais, const Json& shore_stations, const std::string& file,
                           const std::string& base_directory) {
  AisConfig config;
  std::set<std::uint32_t> mmsis;
  auto unique = [&](ObjectReader& r, const std::string& key, std::uint32_t mmsi) {
    if (!mmsis.insert(mmsi).second)
      r.fail(r.at(key), "MMSI " + std::to_string(mmsi) + " is used twice",
             "every station needs its own MMSI");
  };
  if (!ais.is_null()) {
    ObjectReader r(ais, file, "/ais");
    if (r.optional("vessel_types")) {
      ObjectReader types = r.child("vessel_types");
      for (const auto& [name, value] : types.value().items()) {
        config.by_type[name] = parse_override(types.child(name));
        if (config.by_type[name].mmsi)
          types.fail(types.at(name) + "/mmsi", "a vessel type cannot have one MMSI",
                     "give MMSIs per vessel under /ais/vessels");
      }
    }
    if (r.optional("vessels")) {
      ObjectReader vessels = r.child("vessels");
      for (const auto& [id, value] : vessels.value().items()) {
        ObjectReader v = vessels.child(id);
        config.by_vessel[id] = parse_override(v);
        if (config.by_vessel[id].mmsi) unique(vessels, id + "/mmsi", *config.by_vessel[id].mmsi);
      }
    }
    if (r.optional("own_ship")) {
      ObjectReader o = r.child("own_ship");
      OwnShipConfig own;
      own.vessel_id = o.name("vessel", "");
      if (own.vessel_id.empty())
        o.fail(o.at("vessel"), "is missing", "name the SUMO id of the own ship");
      own.output = parse_output(o, "output", "ais_own_ship.log");
      o.reject_unknown_keys();
      config.own_ship = own;
    }
    if (const Json* list = r.optional("aids_to_navigation")) {
      if (!list->is_array()) r.fail(r.at("aids_to_navigation"), "must be an array of aids");
      for (std::size_t i = 0; i < list->size(); ++i) {
        ObjectReader a((*list)[i], file, r.at("aids_to_navigation") + "/" + std::to_string(i));
        AidToNavigationConfig aid;
        aid.mmsi = mmsi_at(a, "mmsi", is_aid_mmsi, "aid to navigation");
        unique(a, "mmsi", aid.mmsi);
        aid.name = ais_text(a, "name", 34);
        aid.position = position_at(a, "position");
        const double type = a.number("aid_type", 0);
        if (type < 0 || type > 31 || type != std::floor(type))
          a.fail(a.at("aid_type"), "must be 0..31 (M.1371 Table 74)");
        aid.aid_type = static_cast<int>(type);
        aid.virtual_aid = a.boolean("virtual", false);
        aid.antenna_height_m = height_at(a, "antenna_height_m", 3.0);
        a.reject_unknown_keys();
        config.aids.push_back(aid);
      }
    }
    if (r.optional("chart_aids")) {
      ObjectReader c = r.child("chart_aids");
      std::string world = c.text("world_file", "");
      if (world.empty())
        c.fail(c.at("world_file"), "is missing", "give DIR/NAME.world.json written by enc2sumo");
      const std::filesystem::path p(world);
      config.chart_aids.world_file =
          p.is_absolute() ? world
                          : (std::filesystem::path(base_directory) / p).lexically_normal().string();
      if (!std::filesystem::exists(config.chart_aids.world_file)) {
        c.fail(c.at("world_file"), "file not found: " + config.chart_aids.world_file,
               "paths are relative to the scenario file");
      }
      config.chart_aids.antenna_height_m = height_at(c, "antenna_height_m", 3.0);
      if (c.optional("first_mmsi"))
        config.chart_aids.first_mmsi = mmsi_at(c, "first_mmsi", is_aid_mmsi, "aid to navigation");
      const double n = c.number("max_count", 500);
      if (n < 0 || n != std::floor(n)) c.fail(c.at("max_count"), "must be a whole number ≥ 0");
      config.chart_aids.max_count = static_cast<int>(n);
      c.reject_unknown_keys();
    }
    if (r.optional("vdl")) {
      ObjectReader v = r.child("vdl");
      if (const Json* cr = v.optional("capture_ratio_db")) {
        if (cr->is_null()) {
          config.vdl.capture_ratio_db.reset();
        } else {
          const double db = v.number("capture_ratio_db");
          if (db < 0.0 || db > 60.0)
            v.fail(v.at("capture_ratio_db"), "must be 0..60 dB, or null for no capture");
          config.vdl.capture_ratio_db = db;
        }
      }
      // VHF reaches past the horizon by tens of kilometres, not thousands.
      config.vdl.ship_max_range_km =
          v.in_range("ship_max_range_km", config.vdl.ship_max_range_km, 0.01, 1000.0,
                     "kilometres of VHF range between ships");
      v.reject_unknown_keys();
    }
    r.reject_unknown_keys();
  }
  if (shore_stations.is_array() && !shore_stations.empty()) {
    throw core::ConfigError(
        file, "/shore_stations", "must be an object of stations keyed by name",
        "e.g. \"shore_stations\": {\"vts_north\": {\"position\": {...}, \"ais\": {...}}}");
  }
  if (shore_stations.is_object()) {
    ObjectReader stations(shore_stations, file, "/shore_stations");
    for (const auto& [name, value] : shore_stations.items()) {
      ObjectReader s = stations.child(name);
      ShoreStationConfig st;
      st.name = name;
      if (name.empty() || name.size() > ObjectReader::kMaxNameLength ||
          name.find('/') != std::string::npos) {
        s.fail(stations.at(name),
               "a station name must be 1 to " + std::to_string(ObjectReader::kMaxNameLength) +
                   " characters without '/'",
               "it names the station's log file ais_<name>.log");
      }
      st.position = position_at(s, "position");
      st.antenna_height_m = height_at(s, "antenna_height_m", 30.0);
      for (const auto& k : other_equipment_keys()) s.optional(k);
      if (s.optional("ais")) {
        ObjectReader a = s.child("ais");
        st.has_ais = true;
        st.receiver = a.boolean("receiver", true);
        if (a.optional("base_station_mmsi")) {
          st.base_station_mmsi =
              mmsi_at(a, "base_station_mmsi", is_base_station_mmsi, "base station");
          unique(a, "base_station_mmsi", *st.base_station_mmsi);
        }
        st.max_range_km = a.in_range("max_range_km", st.max_range_km, 0.01, 1000.0,
                                     "kilometres of VHF range of the station");
        st.output = parse_output(a, "output", "ais_" + name + ".log");
        a.reject_unknown_keys();
      }
      s.reject_unknown_keys();
      if (st.has_ais) config.stations.push_back(st);
    }
  }
  return config;
}

}  // namespace vw::ais
