#include "score/sensor_coverage.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "radar/radar_viewshed.h"
#include "score/csv_line.h"
#include "score/scorer.h"

namespace vw::score {

std::vector<SensorChoice> parse_sensor_choices(const std::string& list) {
  std::vector<SensorChoice> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t end = std::min(list.find(',', start), list.size());
    const std::string item = list.substr(start, end - start);
    const std::size_t colon = item.find(':');
    const std::string kind = item.substr(0, colon);
    if (colon == std::string::npos || colon + 1 >= item.size() ||
        (kind != "radar" && kind != "ais"))
      throw std::invalid_argument("--coverage: '" + item +
                                  "' is not radar:ID or ais:STATION (a comma-separated list)");
    out.push_back({kind == "radar" ? SensorChoice::Kind::kRadar : SensorChoice::Kind::kAis,
                   item.substr(colon + 1)});
    start = end + 1;
  }
  return out;
}

SensorCoverage::SensorCoverage(SensorCoverageSetup setup, const TruthTable& truth)
    : s_(std::move(setup)), truth_(truth) {
  height_of_vessel_m_.resize(truth.vessels.size(), s_.default_height_m);
  std::vector<std::string> unknown_types;
  for (std::size_t v = 0; v < truth.vessels.size(); ++v) {
    const auto it = s_.height_of_type_m.find(truth.vessels[v].type);
    if (it != s_.height_of_type_m.end()) {
      height_of_vessel_m_[v] = it->second;
    } else if (std::find(unknown_types.begin(), unknown_types.end(), truth.vessels[v].type) ==
               unknown_types.end()) {
      unknown_types.push_back(truth.vessels[v].type);
    }
  }
  if (!s_.radars.empty() && !unknown_types.empty())
    warnings_.push_back("coverage: vessel type '" + unknown_types.front() + "' (and " +
                        std::to_string(unknown_types.size() - 1) +
                        " more) not in the vessel library: its radar viewshed assumes a " +
                        std::to_string(s_.default_height_m) + " m high target");
  for (const CoverageRadar& r : s_.radars) {
    std::vector<int> carrier;
    if (!r.vessel_id.empty()) {
      int vessel = -1;
      for (std::size_t v = 0; v < truth.vessels.size(); ++v)
        if (truth.vessels[v].id == r.vessel_id) vessel = static_cast<int>(v);
      if (vessel < 0)
        warnings_.push_back("coverage: the ship radar's vessel '" + r.vessel_id +
                            "' is not in the truth; that radar covers nothing");
      carrier.assign(truth.steps.size(), -1);
      for (std::size_t k = 0; k < truth.steps.size() && vessel >= 0; ++k) {
        const auto& pts = truth.steps[k].points;
        for (std::size_t i = 0; i < pts.size(); ++i)
          if (pts[i].vessel == vessel) carrier[k] = static_cast<int>(i);
      }
    }
    carrier_point_.push_back(std::move(carrier));
  }
  radar_seen_.assign(s_.radars.size(), 0);
  ais_seen_.assign(s_.ais.size(), 0);
}

bool SensorCoverage::radar_covers(std::size_t r, const TruthStep& st, std::size_t i) {
  const CoverageRadar& radar = s_.radars[r];
  const TruthPoint& p = st.points[i];
  double ax = radar.x_m, ay = radar.y_m;
  if (!radar.vessel_id.empty()) {
    const int at = carrier_point_[r][static_cast<std::size_t>(&st - truth_.steps.data())];
    if (at < 0 || static_cast<std::size_t>(at) == i) return false;  // not there, or its own hull
    ax = st.points[static_cast<std::size_t>(at)].net_x_m;
    ay = st.points[static_cast<std::size_t>(at)].net_y_m;
  }
  const double dx = p.net_x_m - ax, dy = p.net_y_m - ay;
  const double range = std::hypot(dx, dy);
  if (range > radar.parameters.max_range_m) return false;
  return radar::in_viewshed(s_.world.get(), radar.parameters, ax, ay, std::atan2(dx, dy), range,
                            height_of_vessel_m_[static_cast<std::size_t>(p.vessel)], hits_);
}

bool SensorCoverage::ais_covers(std::size_t a, const TruthStep& st, const TruthPoint& p) const {
  const auto it = s_.ais[a].times_s.find(p.vessel);
  if (it == s_.ais[a].times_s.end()) return false;
  // A reception within [t − window, t]: the latest at or before t (1 ms slack).
  const auto after = std::upper_bound(it->second.begin(), it->second.end(), st.t_s + 1e-3);
  return after != it->second.begin() && *(after - 1) >= st.t_s - s_.ais_window_s;
}

// Sensors not yet known to cover anything are all asked (so silent_sensors() is exact); the
// others only until one covers the truth.
bool SensorCoverage::covers(std::size_t step, std::size_t i) {
  const TruthStep& st = truth_.steps[step];
  const TruthPoint& p = st.points[i];
  bool covered = false;
  for (std::size_t r = 0; r < s_.radars.size(); ++r)
    if (!radar_seen_[r] && radar_covers(r, st, i)) {
      radar_seen_[r] = 1;
      covered = true;
    }
  for (std::size_t a = 0; a < s_.ais.size(); ++a)
    if (!ais_seen_[a] && ais_covers(a, st, p)) {
      ais_seen_[a] = 1;
      covered = true;
    }
  for (std::size_t r = 0; r < s_.radars.size() && !covered; ++r)
    covered = radar_seen_[r] && radar_covers(r, st, i);
  for (std::size_t a = 0; a < s_.ais.size() && !covered; ++a)
    covered = ais_seen_[a] && ais_covers(a, st, p);
  return covered;
}

std::vector<std::string> SensorCoverage::silent_sensors() const {
  std::vector<std::string> out;
  for (std::size_t r = 0; r < s_.radars.size(); ++r)
    if (!radar_seen_[r])
      out.push_back("coverage: radar:" + s_.radars[r].id +
                    (s_.radars[r].vessel_id.empty() ? "" : " (on " + s_.radars[r].vessel_id + ")") +
                    " covers no truth at any step (every vessel beyond max_range_m, below the "
                    "horizon or shadowed): it adds nothing to the score");
  for (std::size_t a = 0; a < s_.ais.size(); ++a)
    if (!ais_seen_[a])
      out.push_back("coverage: ais:" + s_.ais[a].station +
                    " received no message from a vessel "
                    "of the truth (" +
                    std::to_string(s_.ais[a].messages) +
                    " messages in its log): it adds nothing to the score");
  return out;
}

namespace {

// The MMSI in bits 8…37 of an AIS payload (6-bit ASCII armouring, ITU-R M.1371 / IEC 61162-1).
bool payload_mmsi(std::string_view payload, std::uint32_t& mmsi) {
  if (payload.size() < 7) return false;
  std::uint64_t bits = 0;
  for (std::size_t k = 0; k < 7; ++k) {
    int v = static_cast<unsigned char>(payload[k]) - 48;
    if (v > 40) v -= 8;
    if (v < 0 || v > 63) return false;
    bits = (bits << 6) | static_cast<std::uint64_t>(v);
  }
  // 42 bits read: type (6), repeat (2), MMSI (30), 4 more.
  mmsi = static_cast<std::uint32_t>((bits >> 4) & 0x3FFFFFFFu);
  return true;
}

}  // namespace

AisReceptions read_ais_receptions(const std::string& log_file, const std::string& station,
                                  double start_utc_s, const TruthTable& truth,
                                  const std::map<std::string, std::uint32_t>& mmsi_of_vessel) {
  std::ifstream in(log_file);
  if (!in)
    throw std::runtime_error(log_file + ": cannot read the AIS log of station '" + station +
                             "' (ais:" + station + " needs the station's log_file in the run)");
  std::map<std::uint32_t, int> vessel_of_mmsi;
  for (std::size_t v = 0; v < truth.vessels.size(); ++v) {
    const auto it = mmsi_of_vessel.find(truth.vessels[v].id);
    vessel_of_mmsi[it != mmsi_of_vessel.end() ? it->second : default_mmsi(truth.vessels[v].id)] =
        static_cast<int>(v);
  }
  AisReceptions out;
  out.station = station;
  std::string line;
  std::vector<std::string_view> f;
  while (std::getline(in, line)) {
    const std::size_t c = line.find("c:"), vdm = line.find("!AIVDM,");
    if (c == std::string::npos || vdm == std::string::npos) continue;
    double unix_s = 0;
    const std::size_t c_end = line.find_first_of(",*\\", c + 2);
    if (!read_number(std::string_view(line).substr(c + 2, c_end - (c + 2)), unix_s)) continue;
    split_csv_line(std::string_view(line).substr(vdm), f);
    if (f.size() < 6 || f[2] != "1") continue;  // the first fragment carries the MMSI
    std::uint32_t mmsi = 0;
    if (!payload_mmsi(f[5], mmsi)) continue;
    ++out.messages;
    const auto it = vessel_of_mmsi.find(mmsi);
    if (it == vessel_of_mmsi.end()) {
      ++out.unknown_senders;  // a base station, an aid to navigation, a vessel not in the truth
      continue;
    }
    out.times_s[it->second].push_back(unix_s - start_utc_s);
  }
  for (auto& [vessel, times] : out.times_s) std::sort(times.begin(), times.end());
  return out;
}

}  // namespace vw::score
