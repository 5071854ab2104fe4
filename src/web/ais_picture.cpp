#include "web/ais_picture.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "core/angles.h"

namespace vw::web {
namespace {

nlohmann::json optional_number(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

const char* kind_of(const AisTarget& target) {
  if (target.message_type == 4) return "base_station";
  if (target.message_type == 21) return "aid";
  return "vessel";
}

}  // namespace

double nominal_report_interval_s(const AisTarget& target) {
  if (target.message_type == 4) return 10.0;
  if (target.message_type == 21) return 180.0;
  const double sog_kn = target.sog_kn.value_or(0.0);
  if (target.transponder_class == 'B') return sog_kn > 2.0 ? 30.0 : 180.0;
  const bool at_rest = target.nav_status == 1 || target.nav_status == 5;
  if (at_rest && sog_kn <= 3.0) return 180.0;
  if (sog_kn > 23.0) return 2.0;
  if (sog_kn > 14.0) return 6.0;
  return 10.0;
}

void AisPicture::set_stations(std::vector<AisStationPlace> stations) {
  std::lock_guard lock(mutex_);
  stations_ = std::move(stations);
  for (const auto& s : stations_) targets_[s.name];
}

void AisPicture::receive(const std::string& station, double rx_utc_s,
                         const std::vector<std::uint8_t>& bits, const std::string& vessel_id) {
  const auto report = decode_ais_report(bits);
  if (!report) return;
  std::lock_guard lock(mutex_);
  ++messages_;
  AisTarget& t = targets_[station][report->mmsi];
  t.mmsi = report->mmsi;
  t.vessel_id = vessel_id;
  t.transponder_class = report->transponder_class;
  if (report->name && !report->name->empty()) t.name = *report->name;
  if (!report->lat_deg) return;  // static data, or a position "not available"
  t.message_type = report->message_type;
  t.nav_status = report->nav_status;
  t.aid_type = report->aid_type;
  t.virtual_aid = report->virtual_aid;
  t.lat_deg = *report->lat_deg;
  t.lon_deg = *report->lon_deg;
  t.sog_kn = report->sog_kn;
  t.cog_deg = report->cog_deg;
  t.heading_deg = report->heading_deg;
  t.report_utc_s = rx_utc_s;
  ++t.reports;
}

long AisPicture::messages() const {
  std::lock_guard lock(mutex_);
  return messages_;
}

std::optional<std::string> AisPicture::json(const std::optional<std::string>& station,
                                            double now_utc_s) const {
  std::vector<AisTarget> copy;
  {
    std::lock_guard lock(mutex_);
    if (!station) {
      nlohmann::json list = nlohmann::json::array();
      for (const auto& s : stations_)
        list.push_back({{"name", s.name}, {"lat_deg", s.lat_deg}, {"lon_deg", s.lon_deg}});
      return nlohmann::json{{"stations", list}}.dump();
    }
    const auto it = targets_.find(*station);
    if (it == targets_.end()) return std::nullopt;
    copy.reserve(it->second.size());
    for (const auto& [mmsi, t] : it->second) {
      if (t.reports > 0) copy.push_back(t);
    }
  }
  nlohmann::json targets = nlohmann::json::array();
  for (const AisTarget& t : copy) {
    const double age_s = std::max(0.0, now_utc_s - t.report_utc_s);
    targets.push_back({{"mmsi", t.mmsi},
                       {"vessel_id", t.vessel_id},
                       {"name", t.name},
                       {"class", std::string(1, t.transponder_class)},
                       {"kind", kind_of(t)},
                       {"message_type", t.message_type},
                       {"aid_type", t.aid_type},
                       {"virtual", t.virtual_aid},
                       {"lat_deg", t.lat_deg},
                       {"lon_deg", t.lon_deg},
                       {"sog_mps", t.sog_kn ? nlohmann::json(core::kn_to_mps(*t.sog_kn))
                                            : nlohmann::json(nullptr)},
                       {"cog_deg", optional_number(t.cog_deg)},
                       {"heading_deg", optional_number(t.heading_deg)},
                       {"report_utc_s", t.report_utc_s},
                       {"age_s", age_s},
                       {"lost", age_s > kLostAfterIntervals * nominal_report_interval_s(t)},
                       {"reports", t.reports}});
  }
  return nlohmann::json{{"station", *station}, {"utc_s", now_utc_s}, {"targets", targets}}.dump();
}

}  // namespace vw::web
