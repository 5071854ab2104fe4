#include "web/ais_replay.h"

#include <algorithm>

namespace vw::web {
namespace {

std::uint32_t mmsi_of(const std::vector<std::uint8_t>& bits) {
  std::uint32_t v = 0;
  for (std::size_t i = 8; i < 38 && i < bits.size(); ++i) v = (v << 1) | (bits[i] & 1u);
  return v;
}

}  // namespace

AisReplay::AisReplay(std::vector<AisStationPlace> stations, std::vector<AisLog> logs,
                     std::map<std::uint32_t, std::string> vessel_of_mmsi)
    : places_(std::move(stations)) {
  for (const AisStationPlace& p : places_) stations_[p.name];  // a station that logged nothing
  for (AisLog& log : logs) {
    if (std::none_of(places_.begin(), places_.end(),
                     [&](const AisStationPlace& p) { return p.name == log.station; }))
      places_.push_back({log.station, 0.0, 0.0});
    Station& s = stations_[log.station];
    for (LoggedAisMessage& m : log.messages) {
      if (m.own) continue;
      const auto it = vessel_of_mmsi.find(mmsi_of(m.bits));
      s.messages.push_back(
          {m.rx_utc_s, std::move(m.bits), it == vessel_of_mmsi.end() ? std::string() : it->second});
      ++messages_;
    }
    // c: is whole seconds in slot order: already in time order; kept stable if not.
    std::stable_sort(s.messages.begin(), s.messages.end(),
                     [](const Message& a, const Message& b) { return a.rx_utc_s < b.rx_utc_s; });
  }
}

std::optional<std::string> AisReplay::json(const std::optional<std::string>& station,
                                           double utc_s) {
  std::lock_guard lock(mutex_);
  if (!station) {
    AisPicture list;
    list.set_stations(places_);
    return list.json(std::nullopt, utc_s);
  }
  const auto it = stations_.find(*station);
  if (it == stations_.end()) return std::nullopt;
  Station& s = it->second;
  if (!s.picture || utc_s < s.fed_to_utc_s) {
    s.picture = std::make_unique<AisPicture>();
    s.picture->set_stations(places_);
    s.fed = 0;
  }
  while (s.fed < s.messages.size() && s.messages[s.fed].rx_utc_s <= utc_s + 1e-6) {
    const Message& m = s.messages[s.fed++];
    s.picture->receive(*station, m.rx_utc_s, m.bits, m.vessel_id);
  }
  s.fed_to_utc_s = utc_s;
  return s.picture->json(station, utc_s);
}

}  // namespace vw::web
