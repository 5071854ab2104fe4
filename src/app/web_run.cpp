#include "app/web_run.h"

#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>

#include "core/config_error.h"
#include "core/geodesy.h"
#include "web/chart_layers.h"

namespace vw::app {

namespace fs = std::filesystem;

namespace {

// The instructor's events are checked by the scenario's own parser, against its sections; new
// vessels against the vessel library and the net's edges.
web::InstructorChecks instructor_checks(const scenario::Scenario& scenario,
                                        const std::string& net_geojson) {
  web::InstructorChecks checks;
  checks.scenario_event_count = static_cast<int>(scenario.events.size());
  const scenario::EventContext context{scenario.file, scenario.base_directory,
                                       &scenario.sections.sensors, &scenario.sections.radar};
  checks.check_event = [context](const nlohmann::json& event,
                                 const std::string& json_path) -> std::optional<std::string> {
    try {
      scenario::parse_event(event, json_path, context);
      return std::nullopt;
    } catch (const core::ConfigError& e) {
      return std::string(e.what());
    }
  };
  for (const auto& name : scenario::vessel_library_of(scenario).names())
    checks.vessel_types.insert(name);
  const nlohmann::json net = nlohmann::json::parse(net_geojson, nullptr, false);
  if (net.is_object() && net.contains("features")) {
    for (const auto& f : net["features"]) {
      if (f.contains("properties") && f["properties"].contains("edge"))
        checks.edges.insert(f["properties"]["edge"].get<std::string>());
    }
  }
  return checks;
}

}  // namespace

void add_chart_layers(const scenario::Scenario& scenario, web::WebStationSettings& settings) {
  settings.scenario_name = scenario.name;
  settings.chart_geojson = settings.net_geojson = web::empty_geojson();
  const std::string net = scenario::net_file_of(scenario);
  std::optional<core::NetGeoreference> geo;
  if (!net.empty() && fs::exists(net)) {
    const core::NetLocation location = core::read_net_location(net);
    if (location.is_georeferenced()) geo.emplace(location);
  }
  if (geo) {
    settings.net_geojson = web::net_geojson(net, *geo);
    if (!scenario.world_file.empty())
      settings.chart_geojson = web::world_geojson(scenario.world_file, *geo);
  } else {
    std::fprintf(stderr,
                 "vwsim: warning: the SUMO net has no georeference: the web station cannot place "
                 "the vessels on a chart\n");
  }
}

std::unique_ptr<web::WebStation> start_web_station(const scenario::Scenario& scenario, int port,
                                                   const std::string& out_dir, double factor) {
  web::WebStationSettings settings;
  settings.address = scenario.web.bind_address;
  settings.port = port;
  settings.factor = factor;
  settings.scenario_name = scenario.name;
  add_chart_layers(scenario, settings);
  settings.instructor = instructor_checks(scenario, settings.net_geojson);
  auto station = std::make_unique<web::WebStation>(std::move(settings));

  // The token, readable by the user only: whoever has it may steer the run's vessels.
  fs::create_directories(out_dir);
  const fs::path token_file = fs::path(out_dir) / "web_token";
  {
    std::ofstream out(token_file, std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + token_file.string());
    out << station->token() << "\n";
  }
  ::chmod(token_file.c_str(), 0600);
  std::fprintf(stderr, "vwsim: web station at %s\n", station->url().c_str());
  return station;
}

void remove_web_token(const std::string& out_dir, bool remove_out_dir) {
  std::error_code ec;
  fs::remove(fs::path(out_dir) / "web_token", ec);
  if (remove_out_dir && fs::is_empty(out_dir, ec)) fs::remove(out_dir, ec);
}

}  // namespace vw::app
