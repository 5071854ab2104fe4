#include "app/score_sensor_coverage.h"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "core/geodesy.h"
#include "radar/radar_section.h"
#include "vessel/vessel_library.h"

namespace vw::app {

namespace {

std::optional<core::NetGeoreference> georeference_of(const scenario::Scenario& s) {
  const std::string net = scenario::net_file_of(s);
  if (net.empty()) return std::nullopt;
  const core::NetLocation location = core::read_net_location(net);
  if (!location.is_georeferenced()) return std::nullopt;
  return core::NetGeoreference(location);
}

std::string scenario_name(const scenario::Scenario& s) {
  return s.file.empty() ? "(the embedded scenario)" : s.file;
}

}  // namespace

std::vector<score::SensorChoice> radars_of_sources(const scenario::Scenario& s,
                                                   const std::set<std::pair<int, int>>& sources,
                                                   std::vector<std::pair<int, int>>& unmatched) {
  std::vector<score::SensorChoice> out;
  const nlohmann::json& radar = s.sections.radar;
  const nlohmann::json sites =
      radar.is_object() ? radar.value("sites", nlohmann::json::array()) : nlohmann::json::array();
  for (const auto& src : sources) {
    bool found = false;
    for (std::size_t k = 0; k < sites.size(); ++k) {
      const auto& site = sites[k];
      if (site.value("sac", 0) == src.first && site.value("sic", 1) == src.second) {
        out.push_back(
            {score::SensorChoice::Kind::kRadar, site.value("id", "site" + std::to_string(k + 1))});
        found = true;
      }
    }
    if (!found) unmatched.push_back(src);
  }
  return out;
}

std::shared_ptr<score::SensorCoverage> build_sensor_coverage(const scenario::Scenario& s,
                                                             const SensorCoverageRequest& request,
                                                             const score::TruthTable& truth) {
  score::SensorCoverageSetup setup;
  setup.ais_window_s = request.ais_window_s;
  setup.default_height_m = request.default_height_m;
  const bool any_radar =
      std::any_of(request.sensors.begin(), request.sensors.end(),
                  [](const auto& c) { return c.kind == score::SensorChoice::Kind::kRadar; });
  if (any_radar) {
    if (!s.sections.radar.is_object())
      throw std::runtime_error("--coverage: " + scenario_name(s) + " has no radar section");
    const std::optional<core::NetGeoreference> geo = georeference_of(s);
    const radar::RadarSectionConfig rc = radar::read_radar_section(
        s.sections.radar, s.file, s.base_directory, geo ? &*geo : nullptr);
    if (!rc.world_file.empty())
      setup.world = std::make_shared<const radar::StaticScene>(
          radar::load_radar_world(rc.world_file, rc.world));
    for (const score::SensorChoice& c : request.sensors) {
      if (c.kind != score::SensorChoice::Kind::kRadar) continue;
      bool found = false;
      for (const radar::RadarSiteConfig& site : rc.sites) {
        if (site.id != c.id) continue;
        setup.radars.push_back({site.id, "", site.x_m, site.y_m, site.parameters});
        found = true;
      }
      for (const radar::RadarSiteConfig& v : rc.vessel_radars) {
        if (v.id != c.id && v.vessel_id != c.id) continue;
        if (!v.vessel_id.empty()) {
          setup.radars.push_back({v.id, v.vessel_id, 0, 0, v.parameters});
        } else {  // every vessel of the type carries one
          for (const auto& tv : truth.vessels)
            if (tv.type == v.vessel_type) setup.radars.push_back({v.id, tv.id, 0, 0, v.parameters});
        }
        found = true;
      }
      if (!found)
        throw std::runtime_error("--coverage radar:" + c.id + ": " + scenario_name(s) +
                                 " has no radar site or ship radar with that id (/radar/sites/"
                                 "*/id, /radar/vessels/*/vessel_id)");
    }
    vessel::VesselLibrary library;
    library.add_directory(vessel::default_vessel_library_directory());
    for (const std::string& d : s.vessel_type_directories) library.add_directory(d);
    for (const std::string& f : s.vessel_type_files) library.add_file(f);
    for (const auto& tv : truth.vessels)
      if (library.contains(tv.type))
        setup.height_of_type_m[tv.type] = std::max(library.find(tv.type)->air_draft_m, 1.0);
  }
  for (const score::SensorChoice& c : request.sensors) {
    if (c.kind != score::SensorChoice::Kind::kAis) continue;
    const nlohmann::json& stations = s.sections.shore_stations;
    if (!stations.is_object() || !stations.contains(c.id) || !stations[c.id].is_object() ||
        !stations[c.id].contains("ais"))
      throw std::runtime_error("--coverage ais:" + c.id + ": " + scenario_name(s) +
                               " has no shore station '" + c.id +
                               "' with an AIS receiver (/shore_stations/" + c.id + "/ais)");
    const nlohmann::json& ais = stations[c.id]["ais"];
    std::string log = "ais_" + c.id + ".log";
    if (ais.contains("output") && ais["output"].is_object() && ais["output"].contains("log_file")) {
      const auto& l = ais["output"]["log_file"];
      if (!l.is_string())
        throw std::runtime_error("--coverage ais:" + c.id + ": " + scenario_name(s) +
                                 ": /shore_stations/" + c.id +
                                 "/ais/output/log_file is off, so the run has no record of "
                                 "what the station received (give it a log_file and run again)");
      log = l.get<std::string>();
    }
    setup.ais.push_back(
        score::read_ais_receptions((std::filesystem::path(request.run_dir) / log).string(), c.id,
                                   request.start_utc_s, truth, request.mmsi_of_vessel));
  }
  return std::make_shared<score::SensorCoverage>(std::move(setup), truth);
}

}  // namespace vw::app
