#pragma once
// The AIS picture of each shore station as the web station shows it (docs/web-station.md): the
// targets the station's receiver decoded (the run's own reception model: collisions, range and
// failures already took what it lost), each with its last report and the age of that report.
// Fed from the step that judges reception (any thread), read by the web thread; the lock is
// held only to copy a target, never while encoding.
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "web/ais_report_decoder.h"

namespace vw::web {

struct AisStationPlace {
  std::string name;
  double lat_deg = 0.0, lon_deg = 0.0;
};

struct AisTarget {
  std::uint32_t mmsi = 0;
  std::string vessel_id;  // the truth's vessel that sent it (empty: a base station or aid)
  std::string name;       // from its static messages, once received
  char transponder_class = 'A';
  int message_type = 0;  // of the last position report
  int nav_status = 15;
  int aid_type = 0;  // aids to navigation (type 21)
  bool virtual_aid = false;
  double lat_deg = 0.0, lon_deg = 0.0;
  std::optional<double> sog_kn, cog_deg, heading_deg;
  double report_utc_s = 0.0;  // reception of the last position report
  long reports = 0;
};

// When a target counts as lost: its last report is older than this many of the reporting
// intervals its class and speed call for (M.1371-5 Annex 1 Table 1; a class A moored or at
// anchor below 3 kn reports every 3 min, class B CS every 30 s above 2 kn, else 3 min; a base
// station every 10 s, an aid to navigation every 3 min, as the run's send them).
constexpr double kLostAfterIntervals = 3.5;
double nominal_report_interval_s(const AisTarget& target);

class AisPicture {
 public:
  void set_stations(std::vector<AisStationPlace> stations);
  // One message the station decoded at rx_utc_s (the run's UTC) from vessel_id's transponder.
  void receive(const std::string& station, double rx_utc_s, const std::vector<std::uint8_t>& bits,
               const std::string& vessel_id);
  // {"stations": [...]} without a station; else that station's targets at now_utc_s (the
  // latest step): {"station", "utc_s", "targets": [{"mmsi", "vessel_id", "name", "class",
  // "kind" (vessel, base_station, aid), "message_type", "aid_type", "virtual", "lat_deg",
  // "lon_deg", "sog_mps", "cog_deg", "heading_deg", "report_utc_s", "age_s", "lost",
  // "reports"}]}. nullopt: no such station.
  std::optional<std::string> json(const std::optional<std::string>& station,
                                  double now_utc_s) const;
  long messages() const;

 private:
  mutable std::mutex mutex_;
  std::vector<AisStationPlace> stations_;
  std::map<std::string, std::map<std::uint32_t, AisTarget>> targets_;  // station → MMSI → target
  long messages_ = 0;
};

}  // namespace vw::web
