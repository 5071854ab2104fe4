#include "app/view_sensors.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

#include "ais/ais_config.h"
#include "ais/ais_static_data.h"
#include "core/geodesy.h"
#include "core/strict_number.h"
#include "radar/radar_section.h"
#include "score/track_file_reader.h"
#include "web/ais_log_reader.h"

namespace vw::app {
namespace {

namespace fs = std::filesystem;

void warn(const std::string& what) {
  std::fprintf(stderr, "vwsim view: warning: %s\n", what.c_str());
}

std::vector<fs::path> files_ending(const fs::path& dir, const std::string& extension) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().extension() == extension) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::optional<core::NetGeoreference> georeference_of(const scenario::Scenario& scenario) {
  const std::string net = scenario::net_file_of(scenario);
  if (net.empty() || !fs::exists(net)) return std::nullopt;
  const core::NetLocation location = core::read_net_location(net);
  if (!location.is_georeferenced()) return std::nullopt;
  return core::NetGeoreference(location);
}

// The MMSI the run gave each vessel of the truth: the same rule as the AIS system's
// (ais_system.cpp): fixed stations and configured MMSIs first, then each vessel as it appeared,
// a clash taking the next free number.
std::map<std::uint32_t, std::string> vessels_by_mmsi(const ais::AisConfig& config,
                                                     const web::RunReplay& truth) {
  std::set<std::uint32_t> taken;
  for (const auto& s : config.stations)
    if (s.base_station_mmsi) taken.insert(*s.base_station_mmsi);
  for (const auto& a : config.aids) taken.insert(a.mmsi);
  for (const auto& [id, o] : config.by_vessel)
    if (o.mmsi) taken.insert(*o.mmsi);
  std::map<std::uint32_t, std::string> out;
  for (const web::LiveVessel& v : truth.first_appearances()) {
    if (!v.type) continue;
    ais::AisStaticData data = ais::static_data_for(v.id, *v.type, config);
    if (data.transponder_class == ais::TransponderClass::kNone) continue;
    const bool configured = config.by_vessel.count(v.id) && config.by_vessel.at(v.id).mmsi;
    if (!configured) {
      while (taken.count(data.mmsi)) data.mmsi = ais::next_ship_mmsi(data.mmsi);
    }
    taken.insert(data.mmsi);
    out[data.mmsi] = v.id;
  }
  return out;
}

std::unique_ptr<web::AisReplay> ais_replay_of(const fs::path& run_dir,
                                              const scenario::Scenario& scenario,
                                              const web::RunReplay& truth) {
  std::vector<web::AisLog> logs;
  for (const fs::path& f : files_ending(run_dir, ".log")) {
    if (web::looks_like_ais_log(f.string())) logs.push_back(web::read_ais_log(f.string()));
  }
  if (logs.empty()) return nullptr;
  std::vector<web::AisStationPlace> places;
  std::map<std::uint32_t, std::string> vessels;
  try {
    const ais::AisConfig config =
        ais::parse_ais_config(scenario.sections.ais, scenario.sections.shore_stations,
                              scenario.file, scenario.base_directory);
    for (const auto& s : config.stations)
      places.push_back({s.name, s.position.lat_deg, s.position.lon_deg});
    vessels = vessels_by_mmsi(config, truth);
  } catch (const std::exception& e) {
    warn(std::string("the scenario's AIS section: ") + e.what() +
         ": the AIS targets are shown without the truth's vessel ids");
  }
  long messages = 0;
  for (const auto& log : logs) messages += static_cast<long>(log.messages.size());
  std::fprintf(stderr, "vwsim view: AIS: %zu station logs, %ld messages\n", logs.size(), messages);
  return std::make_unique<web::AisReplay>(std::move(places), std::move(logs), std::move(vessels));
}

// The number of a tracks file's track id ("17", or "cat10:1/1:17" from a CAT010 pcap).
int track_number(const std::string& track_id) {
  const std::size_t colon = track_id.rfind(':');
  const auto n =
      core::parse_strict_number(colon == std::string::npos ? track_id : track_id.substr(colon + 1));
  return n ? static_cast<int>(*n) : 0;
}

// NAME.EXT of a ship's radar: NAME.VESSEL.EXT (docs/radar.md §6).
std::string for_vessel(const std::string& file, const std::string& vessel_id) {
  if (vessel_id.empty()) return file;
  const fs::path p(file);
  return (p.parent_path() / (p.stem().string() + "." + vessel_id + p.extension().string()))
      .string();
}

std::vector<web::ReplayTrackReport> tracks_of(const fs::path& run_dir,
                                              const radar::RadarSiteConfig& site,
                                              const std::string& vessel_id, double start_utc_s) {
  const auto& o = site.processing.output;
  for (const std::string& name : {o.tracks_csv, o.pcap_file}) {
    if (name.empty()) continue;
    const fs::path file = run_dir / for_vessel(name, vessel_id);
    if (!fs::exists(file)) continue;
    score::TrackReadContext context;
    context.start_utc_s = start_utc_s;
    const score::TrackFile read = score::read_track_file(file.string(), context);
    if (read.partial) warn(read.partial->file + ": cut short at " + read.partial->where);
    std::vector<web::ReplayTrackReport> out;
    for (const auto& s : read.samples) {
      if (!s.geographic) continue;
      out.push_back({s.t_s, track_number(s.track_id), s.lat_deg, s.lon_deg, s.sog_mps, s.cog_deg});
    }
    return out;
  }
  return {};
}

std::vector<web::RadarReplaySource> radars_of(const fs::path& run_dir,
                                              const scenario::Scenario& scenario,
                                              const web::RunReplay& truth, double start_utc_s) {
  std::map<std::string, std::shared_ptr<const web::Cat240PcapIndex>> video;
  for (const fs::path& f : files_ending(run_dir, ".pcap")) {
    try {
      auto index = std::make_shared<const web::Cat240PcapIndex>(f.string());
      if (index->warning()) warn(*index->warning());
      video[index->geometry().radar_id] = index;
    } catch (const std::exception& e) {
      // A CAT010 pcap (plots and tracks) has no video: read below with its radar.
      if (std::string(e.what()).find("no CAT240 video") == std::string::npos) warn(e.what());
    }
  }
  std::optional<radar::RadarSectionConfig> section;
  const std::optional<core::NetGeoreference> geo = georeference_of(scenario);
  if (!scenario.sections.radar.is_null() && geo) {
    try {
      section = radar::read_radar_section(scenario.sections.radar, scenario.file,
                                          scenario.base_directory, &*geo);
    } catch (const std::exception& e) {
      warn(std::string("the scenario's radar section: ") + e.what() +
           ": the radars cannot be placed");
    }
  }
  std::vector<web::RadarReplaySource> out;
  std::set<std::string> placed;
  auto add = [&](const radar::RadarSiteConfig& site, const std::string& id,
                 const std::string& vessel_id) {
    web::RadarReplaySource s;
    s.id = id;
    const auto found = video.find(id);
    if (found != video.end()) s.video = found->second;
    s.tracks = tracks_of(run_dir, site, vessel_id, start_utc_s);
    if (!s.video && s.tracks.empty() && site.processing.mode == radar::ProcessingMode::kNone)
      return;
    s.max_range_m = site.parameters.max_range_m;
    s.rotation_period_s = site.parameters.rotation_period_s;
    if (vessel_id.empty()) {
      const core::GeoPoint g = geo->to_geo({site.x_m, site.y_m});
      s.antenna_at = [g](double) { return web::AntennaPlace{g.lat_deg, g.lon_deg}; };
    } else {
      s.antenna_at = [&truth, vessel_id](double t_s) -> std::optional<web::AntennaPlace> {
        const auto v = truth.vessel_at(vessel_id, t_s);
        if (!v) return std::nullopt;
        return web::AntennaPlace{v->lat_deg, v->lon_deg};
      };
    }
    placed.insert(id);
    out.push_back(std::move(s));
  };
  if (section) {
    for (const auto& site : section->sites) add(site, site.id, "");
    for (const auto& site : section->vessel_radars) {
      for (const web::LiveVessel& v : truth.first_appearances()) {
        const bool radar_of_vessel = site.vessel_id.empty()
                                         ? v.type && v.type->name == site.vessel_type
                                         : v.id == site.vessel_id;
        if (radar_of_vessel) add(site, site.id + "." + v.id, v.id);
      }
    }
  }
  for (const auto& [id, index] : video) {
    if (!placed.count(id))
      warn(index->path() + ": radar " + id + " is not in the scenario's radar section: not shown");
  }
  if (!out.empty()) {
    std::size_t revolutions = 0;
    for (const auto& s : out) revolutions += s.video ? s.video->revolutions().size() : 0;
    std::fprintf(stderr, "vwsim view: radar: %zu radars, %zu revolutions of video\n", out.size(),
                 revolutions);
  }
  return out;
}

}  // namespace

std::shared_ptr<web::SensorReplay> sensor_replay_of(const fs::path& run_dir,
                                                    const scenario::Scenario& scenario,
                                                    const web::RunReplay& truth,
                                                    double start_utc_s) {
  auto ais = ais_replay_of(run_dir, scenario, truth);
  auto radars = radars_of(run_dir, scenario, truth, start_utc_s);
  if (!ais && radars.empty()) return nullptr;
  return std::make_shared<web::SensorReplay>(std::move(ais), std::move(radars), start_utc_s,
                                             truth.times_s().front());
}

}  // namespace vw::app
