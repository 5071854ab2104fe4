#pragma once
// A scenario file (format: docs/scenario.md): network and demand, timing, seed, vessel types,
// environment and outputs. Paths are resolved relative to the scenario file.
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/scenario_events.h"
#include "vessel/vessel_library.h"
#include "world/environment.h"
#include "world/flow_spec.h"

namespace vw::scenario {

struct SumoSettings {
  std::string config_file;  // .sumocfg, or ...
  std::string net_file;     // ... net + routes
  std::vector<std::string> route_files;
  std::vector<std::string> extra_args;  // passed to SUMO as they are
};

// Sections that their own subsystems parse and validate (JSON path prefix: "/<key>").
struct SubsystemSections {
  nlohmann::json sensors;  // null when absent
  nlohmann::json ais;
  nlohmann::json radar;
  nlohmann::json shore_stations;
  nlohmann::json structures;         // locks and bridges (waterway_structures.h)
  nlohmann::json direction_finders;  // VHF DFs (docs/direction-finder.md)
  nlohmann::json voice_calls;
};

// External control over TraCI (docs/traci.md): SUMO runs as its own process serving `port`.
struct TraciSettings {
  bool enabled = false;
  int port = 8813;
  int clients = 1;   // external clients besides vwsim; SUMO waits for all before the first step
  bool gui = false;  // run sumo-gui instead of sumo (also without external clients)
  double wait_for_client_s = 60.0;  // then the run ends with an error (docs/traci.md)
  double client_timeout_s = 60.0;   // a client the run waits for this long is dropped
};
// The longest wait for TraCI clients: a day (someone starts a client by hand, not a week later).
inline constexpr double kMaxTraciWaitS = 86400.0;
// The client timeout (docs/traci.md, "Faults"): below half a second a healthy client's pause (a
// garbage collection, a busy machine) would drop it; above a day an exercise would stand still.
inline constexpr double kMinTraciClientTimeoutS = 0.5;
inline constexpr double kMaxTraciClientTimeoutS = 86400.0;

// The browser station of `vwsim run --web PORT` (docs/web-station.md).
struct WebSettings {
  std::string bind_address = "127.0.0.1";  // an IP literal; loopback unless the scenario says
};

struct Scenario {
  std::string file;            // where it was read from ("" for the embedded default)
  std::string base_directory;  // relative paths in the file resolve against this
  std::string name;
  SumoSettings sumo;
  double step_length_s = 1.0;
  // SUMO steps once every this many steps of the vessel model (time.sumo_step_s /
  // step_length_s): its own step and the hand-overs cost per SUMO step, not per model step.
  // Runs with TraCI clients or sumo-gui step SUMO at every step (sumo_step_multiple_of).
  int sumo_step_multiple = 1;
  double duration_s = 3600.0;
  double model_substep_s = 0.1;
  std::uint64_t seed = 1;
  std::vector<std::string> vessel_type_directories;  // besides the shipped library
  std::vector<std::string> vessel_type_files;
  // Water current and wind: uniform, a river profile (current), a grid file, gusts (wind).
  world::FlowSpec current;
  world::FlowSpec wind;
  std::optional<double> visibility_m;  // none: unlimited (COLREG rule 19 in traffic behaviours)
  double truth_interval_s = 1.0;
  // UTC of simulation time 0, seconds since the Unix epoch: outputs carry real time stamps.
  double start_utc_s = 1781078400.0;  // 2026-06-10T08:00:00Z
  SubsystemSections sections;
  TraciSettings traci;
  WebSettings web;
  // The plane of the net's convergence that turns flows given from true north into the grid
  // (null: the net has no georeference).
  std::shared_ptr<const core::TrueNorthPlane> flows_true_north;
  std::vector<ScenarioEvent> events;  // in time order
  // The chart's world geometry (enc2sumo's NAME.world.json) for grounding checks; "" for none.
  // Default: the world file beside the net (NAME.net.xml → NAME.world.json) when there is one.
  std::string world_file;
  // Refuse departures whose route the vessel cannot sail (docs/demand.md, "Depth and clearance");
  // "departure_check": false keeps scenarios whose routes ignore depth running as they were.
  bool departure_check = true;
  // How long a vessel stays moored at the end of its route before it leaves the simulation
  // (a vType's <param key="vw.dwell_s"> overrides it).
  double mooring_dwell_s = 0.0;
};

// How many model steps one SUMO step spans in a run of the scenario: its sumo_step_multiple,
// but 1 with TraCI clients or sumo-gui, whose reads see SUMO at every model step.
int sumo_step_multiple_of(const Scenario& scenario);

// The network file of a scenario: its net, or the one its .sumocfg names; "" when unknown.
std::string net_file_of(const Scenario& scenario);

// A weather event's flows are given from true north, as the scenario's: the scenario's plane
// turns them into the grid (also for events added while the run goes on).
void orient_event_flows(const Scenario& scenario, ScenarioEvent& event);

// The vessel types a run of the scenario knows: the library's, then the scenario's own
// directories and files. Throws core::ConfigError for a bad type file.
vessel::VesselLibrary vessel_library_of(const Scenario& scenario);

// Parses "YYYY-MM-DDThh:mm:ss[.fff]Z"; throws std::invalid_argument otherwise.
double parse_utc_iso8601(const std::string& text);

// Throws core::ConfigError with the JSON path and a hint.
Scenario read_scenario_file(const std::string& file);
Scenario parse_scenario(const std::string& json_text, const std::string& file,
                        const std::string& base_directory);
// The embedded default scenario (scenarios/default.json, compiled in).
Scenario default_scenario();

}  // namespace vw::scenario
