#include "direction_finder/df_config.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/json_object_reader.h"

namespace vw::direction_finder {
namespace {

using core::ObjectReader;
using Json = nlohmann::json;

// The id goes into an NMEA field and a file name: letters, digits, '_' and '-' only.
std::string station_id(ObjectReader& r) {
  const std::string id = r.name("id", "");
  const char* hint = "1 to 15 characters A-Z a-z 0-9 _ -, e.g. \"kent\"";
  if (id.empty()) r.fail(r.at("id"), "is missing", hint);
  if (id.size() > 15) r.fail(r.at("id"), "is longer than 15 characters", hint);
  for (char c : id) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    if (!ok) r.fail(r.at("id"), std::string("has the character '") + c + "'", hint);
  }
  return id;
}

core::GeoPoint position_at(ObjectReader& parent) {
  ObjectReader p = parent.child("position");
  const core::GeoPoint g{p.in_range("lat_deg", -90.0, 90.0, "degrees of latitude (WGS 84)"),
                         p.in_range("lon_deg", -180.0, 180.0, "degrees of longitude (WGS 84)")};
  p.reject_unknown_keys();
  return g;
}

std::optional<DfUdpConfig> udp_at(ObjectReader& r) {
  const Json* u = r.optional("udp");
  if (!u || (u->is_boolean() && !u->get<bool>())) return std::nullopt;
  DfUdpConfig out;
  if (u->is_boolean()) return out;  // true: the defaults
  ObjectReader ur = r.child("udp");
  out.host = ur.text("host", out.host);
  const double port = ur.in_range("port", out.port, 1, 65535, "a UDP port");
  if (port != std::floor(port)) ur.fail(ur.at("port"), "must be a whole port number");
  out.port = static_cast<std::uint16_t>(port);
  out.bind_address = ur.text("bind_address", out.bind_address);
  ur.reject_unknown_keys();
  return out;
}

DirectionFinderConfig parse_station(ObjectReader& r) {
  DirectionFinderConfig c;
  c.id = station_id(r);
  c.position = position_at(r);
  DfErrorModel& m = c.model;
  m.sigma_deg = r.in_range("sigma_deg", m.sigma_deg, 0.0, 30.0,
                           "degrees rms; VHF DFs of VTS centres reach 1–5°, 30° is a broken one");
  m.bias_deg =
      r.in_range("bias_deg", m.bias_deg, -30.0, 30.0,
                 "degrees of antenna misalignment; more than 30° is a mis-mounted antenna");
  m.max_range_m = r.in_range("range_m", m.max_range_m, 100.0, 200000.0,
                             "metres; VHF from a ship does not reach past 200 km");
  m.multipath_land_m = r.in_range("multipath_land_m", m.multipath_land_m, 0.0, 10000.0,
                                  "metres from the shore within which reflections count");
  m.multipath_sigma_deg = r.in_range("multipath_sigma_deg", m.multipath_sigma_deg, 0.0, 90.0,
                                     "degrees rms of the multipath error at the waterline");
  c.report_mmsi = r.boolean("report_mmsi", true);
  c.log_file = "df_" + c.id + ".log";
  if (const Json* l = r.optional("log_file")) {
    if (l->is_boolean() && !l->get<bool>())
      c.log_file.clear();
    else
      c.log_file = r.output_file("log_file", c.log_file);
  }
  c.log_timestamps = r.boolean("log_timestamps", true);
  c.udp = udp_at(r);
  r.reject_unknown_keys();
  return c;
}

ScheduledVoiceCall parse_call(ObjectReader& r) {
  ScheduledVoiceCall call;
  r.required("t_s");
  call.t_s = r.non_negative("t_s", 0.0);
  call.vessel = r.name("vessel", "");
  if (call.vessel.empty())
    r.fail(r.at("vessel"), "is missing", "name the SUMO id of the calling vessel");
  r.reject_unknown_keys();
  return call;
}

void parse_schedule(const Json& list, const std::string& file, const std::string& path,
                    VoiceCallConfig& out) {
  if (!list.is_array())
    throw core::ConfigError(file, path, "must be an array of calls",
                            "e.g. [{\"t_s\": 60, \"vessel\": \"tug.0\"}]");
  for (std::size_t i = 0; i < list.size(); ++i) {
    ObjectReader c(list[i], file, path + "/" + std::to_string(i));
    out.scheduled.push_back(parse_call(c));
  }
  std::stable_sort(out.scheduled.begin(), out.scheduled.end(),
                   [](const auto& a, const auto& b) { return a.t_s < b.t_s; });
}

}  // namespace

DirectionFinderSetup parse_direction_finders(const Json& direction_finders, const Json& voice_calls,
                                             const std::string& file) {
  DirectionFinderSetup setup;
  if (!direction_finders.is_null()) {
    if (!direction_finders.is_array())
      throw core::ConfigError(file, "/direction_finders", "must be an array of direction finders",
                              "e.g. [{\"id\": \"kent\", \"position\": {\"lat_deg\": 51.2, "
                              "\"lon_deg\": 6.7}}]");
    std::set<std::string> ids, logs;
    for (std::size_t i = 0; i < direction_finders.size(); ++i) {
      ObjectReader r(direction_finders[i], file, "/direction_finders/" + std::to_string(i));
      DirectionFinderConfig c = parse_station(r);
      if (!ids.insert(c.id).second)
        r.fail(r.at("id"), "'" + c.id + "' is used twice",
               "every direction finder needs its own id");
      if (!c.log_file.empty() && !logs.insert(c.log_file).second)
        r.fail(r.at("log_file"), "'" + c.log_file + "' is written by another direction finder",
               "give each its own log_file");
      setup.stations.push_back(std::move(c));
    }
  }
  if (voice_calls.is_array()) {
    parse_schedule(voice_calls, file, "/voice_calls", setup.voice_calls);
  } else if (!voice_calls.is_null()) {
    ObjectReader r(voice_calls, file, "/voice_calls");
    if (const Json* s = r.optional("scheduled"))
      parse_schedule(*s, file, "/voice_calls/scheduled", setup.voice_calls);
    setup.voice_calls.rate_per_vessel_h =
        r.in_range("rate_per_vessel_h", 0.0, 0.0, 360.0,
                   "calls per vessel per hour (360 = one every 10 s on average)");
    r.reject_unknown_keys();
  }
  return setup;
}

}  // namespace vw::direction_finder
