#include "sensors/sensor_build.h"

#include <algorithm>
#include <cctype>

namespace vw::sensors {
namespace {

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

SensorCommon SensorBuild::read_common(core::ObjectReader& r, const SensorDefaults& d,
                                      const std::vector<std::string>& channels) const {
  SensorCommon c;
  c.name = r.name("id", r.value().value("type", std::string()));
  // A sensor slower than one sample in 1000 s gives nothing in a run; NMEA 0183 devices stay ≤ 100
  // Hz.
  c.rate_hz = r.in_range("rate_hz", d.rate_hz, 0.001, 100.0,
                         "samples per second, e.g. 1 for a GPS, 10 for a gyro");
  c.latency_s = r.non_negative("latency_s", 0.0);
  if (c.latency_s > 60.0) r.fail(r.at("latency_s"), "must be ≤ 60 s");
  c.talker = d.talker == "P" ? d.talker : r.text("talker", d.talker);  // proprietary: fixed
  const bool talker_ok =
      c.talker.size() == 2 && std::all_of(c.talker.begin(), c.talker.end(), [](char ch) {
        return std::isupper(static_cast<unsigned char>(ch)) ||
               std::isdigit(static_cast<unsigned char>(ch));
      });
  if (c.talker != "P" && !talker_ok) {
    r.fail(r.at("talker"), "must be two upper-case letters or digits, got '" + c.talker + "'",
           "e.g. GP, HE, TI");
  }
  c.sentences = d.sentences;
  if (const auto* s = r.optional("sentences")) {
    if (!s->is_array() || s->empty())
      r.fail(r.at("sentences"), "must be a non-empty array of formatters",
             "allowed: " + joined(d.allowed));
    c.sentences.clear();
    for (std::size_t i = 0; i < s->size(); ++i) {
      const auto& f = (*s)[i];
      const std::string p = r.at("sentences") + "/" + std::to_string(i);
      if (!f.is_string()) r.fail(p, "must be a string");
      const std::string name = f.get<std::string>();
      if (std::find(d.allowed.begin(), d.allowed.end(), name) == d.allowed.end()) {
        r.fail(p, "this sensor cannot write '" + name + "'", "allowed: " + joined(d.allowed));
      }
      c.sentences.push_back(name);
    }
  }
  if (const auto* f = r.optional("failures"))
    c.failures = read_failures(*f, r.file(), r.at("failures"), channels);
  return c;
}

std::vector<ChannelErrorConfig> SensorBuild::read_errors(
    core::ObjectReader& r, const std::vector<std::string>& channels,
    std::vector<ChannelErrorConfig> defaults) const {
  const auto* e = r.optional("errors");
  if (!e) return defaults;
  core::ObjectReader er(*e, r.file(), r.at("errors"));
  for (std::size_t c = 0; c < channels.size(); ++c) {
    if (!er.optional(channels[c])) continue;
    core::ObjectReader cr = er.child(channels[c]);
    defaults[c] = read_channel_error(cr, defaults[c]);
  }
  for (const auto& [key, value] : e->items()) {
    if (std::find(channels.begin(), channels.end(), key) == channels.end()) {
      er.fail(er.at(key), "unknown channel", "channels of this sensor: " + joined(channels));
    }
  }
  return defaults;
}

}  // namespace vw::sensors
