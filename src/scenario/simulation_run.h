#pragma once
// One run of a scenario: SUMO steps the traffic, every vessel is moved by its pilot and the
// Nomoto model, and the truth is logged (docs/architecture.md, "One simulation step").
#include <cstddef>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "coupling/traffic_backend.h"
#include "pilot/helm_parameter_gate.h"
#include "scenario/scenario.h"

namespace vw::scenario {

struct RunOptions {
  std::string out_dir;
  double duration_s = -1.0;  // < 0: the scenario's
  std::int64_t seed = -1;    // < 0: the scenario's
  bool quiet = false;
  double real_time_factor = 0.0;  // > 0: paced to the wall clock (RealTimePacer), real UTC stamps
  // From this many vessels under way on, pilots, models and outputs run on a second thread
  // beside SUMO's calls (the outputs are the same either way; tests compare both).
  std::size_t parallel_min_vessels = 64;
};

// One vessel that reached the end of its route.
struct Trip {
  std::string id;
  std::string type;
  double depart_s = 0.0;
  double travel_s = 0.0;
  double waiting_s = 0.0;  // time spent nearly stopped (speed over ground < 0.2 m/s)
  double dwell_s = 0.0;    // moored at the destination before leaving (after travel_s)
};

// Pacing figures of a real-time run.
struct RealTimeFigures {
  double factor = 0.0;  // 0: not real-time
  double start_utc_s = 0.0;
  double max_lag_s = 0.0;
  double mean_lag_s = 0.0;
  long late_steps = 0;
  double max_step_work_s = 0.0;  // longest simulation work between two releases
  std::string host;  // what the host granted: SCHED_FIFO, locked memory (RealTimeHost::note)
};

// The scenario's scheduled events (docs/scenario.md §"Scheduled events").
struct EventCounters {
  long applied = 0;
  long waiting = 0;      // due take-overs / hand-backs whose vessel was not under way
  long not_reached = 0;  // t_s after the end of the run
};

struct StepTiming {
  double sumo_step_s = 0.0;   // SUMO's own step (with the queued moves)
  double vessels_s = 0.0;     // pilot + model
  double move_s = 0.0;        // handing positions to SUMO (moveToXY calls)
  double output_s = 0.0;      // truth log
  double traci_s = 0.0;       // external control exchange over TraCI
  double loop_s = 0.0;        // wall time of the step loop: less than the sum of the parts
                              // above when the worker thread overlaps them with SUMO's calls
  long vessel_steps = 0;
};

struct TraciCounters {
  long take_overs = 0;
  long hand_backs = 0;
  long timeouts = 0;
  long orders_applied = 0;
  long orders_rejected = 0;
};

struct RunSummary {
  std::string scenario;
  bool complete = false;
  std::string error;
  long steps = 0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  long departed = 0;
  long arrived = 0;
  long under_way_at_end = 0;
  long moored_at_end = 0;  // made fast at their destination, dwell not over
  long groundings = 0;     // a vessel touching bottom or land, counted once per grounding
  std::string grounding_chart;  // the world file checked; "" when no chart is loaded
  nlohmann::json grounding_events = nlohmann::json::array();  // the first 100
  long max_under_way = 0;
  long warnings = 0;
  long near_misses = 0;  // encounters with hull clearance below the larger beam
  long collisions = 0;   // encounters with hulls touching
  double min_hull_clearance_m = 1e300;
  nlohmann::json encounters = nlohmann::json::array();  // the first near misses and collisions
  nlohmann::json behaviours;  // overtakings and head-on encounters (traffic_behaviours.h)
  nlohmann::json structures;  // per lock and bridge: vessels passed, waits
  std::vector<std::string> warning_messages;  // the first ones, for the user
  long truth_rows = 0;
  std::uint64_t seed = 0;
  StepTiming timing;
  TraciCounters traci;
  nlohmann::json observer_metrics;  // name → counters of each sensor / radar observer
  std::vector<Trip> trips;          // in order of arrival
  RealTimeFigures real_time;
  EventCounters events;
};

// Runs with SUMO in-process (libsumo). Writes OUT/truth.csv and OUT/summary.json.
// Configuration errors throw core::ConfigError before anything is written.
RunSummary run_scenario(const Scenario& scenario, const RunOptions& options);

// The SUMO command line a scenario asks for (without the program name).
std::vector<std::string> sumo_arguments(const Scenario& scenario, std::uint64_t seed);

// The run itself on a started backend (tests use a fake).
// `helm_gate`, when given, learns every vessel's type as it enters (the TraCI port checks
// orders against it) and forgets it when it leaves.
RunSummary run_on_backend(const Scenario& scenario, const RunOptions& options,
                          coupling::TrafficBackend& backend, pilot::HelmParameterGate* helm_gate = nullptr);

}  // namespace vw::scenario
