#pragma once
// What a run counted: the figures run_on_backend returns and writes as summary.json
// (run_summary_json.h writes them; docs/scenario.md lists the keys).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace vw::scenario {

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
  // Events added while the run went on (the web station): {"t_s", "json_path", "from", "event"},
  // "event" as the scenario's "events" array would hold it.
  nlohmann::json added = nlohmann::json::array();
};

struct StepTiming {
  double sumo_step_s = 0.0;  // SUMO's own step (with the queued moves)
  double vessels_s = 0.0;    // pilot + model
  double traffic_s = 0.0;    // of it, the serial traffic decisions (decide_traffic)
  double move_s = 0.0;       // handing positions to SUMO (moveToXY, moveTo)
  double output_s = 0.0;     // truth log
  double traci_s = 0.0;      // external control exchange over TraCI
  double loop_s = 0.0;       // wall time of the step loop: less than the sum of the parts
                             // above when the worker thread overlaps them with SUMO's calls
  long vessel_steps = 0;
  long hand_overs = 0;  // moveToXY or moveTo calls; the other vessel-steps SUMO carried itself
  long hand_overs_along_lane = 0;  // of them, onto a named lane by moveTo (no route search)
  long traffic_steps_ahead = 0;    // steps whose traffic decisions the worker took ahead
  long sumo_steps = 0;  // SUMO's own steps: one per model step, or fewer (time.sumo_step_s)
};

struct TraciCounters {
  long take_overs = 0;
  long hand_backs = 0;
  long timeouts = 0;
  long orders_applied = 0;
  long orders_rejected = 0;
  long clients_lost = 0;         // TraCI clients gone without close() (the run went on)
  long connections_refused = 0;  // connections to the TraCI port that were not TraCI clients
  long clients_timed_out = 0;    // dropped: the run waited for them beyond traci.client_timeout_s
  long commands_refused = 0;     // malformed TraCI commands answered with an error, not sent on
};

struct RunSummary {
  std::string scenario;
  bool complete = false;
  std::string error;    // why the run is incomplete
  int stop_signal = 0;  // the signal that stopped the run (SIGTERM, SIGINT, SIGHUP), or 0
  long steps = 0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  long departed = 0;
  long refused = 0;  // refused at departure: no route for their draught or air draught
  long arrived = 0;
  long under_way_at_end = 0;
  long moored_at_end = 0;       // made fast at their destination, dwell not over
  long groundings = 0;          // a vessel touching bottom or land, counted once per grounding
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
  nlohmann::json web;  // the browser station's counters (--web), null without one
  // Vessels added while the run went on (the web station): {"t_s", "id", "type", "route"|"from"
  // and "to", "status"}.
  nlohmann::json vessels_added = nlohmann::json::array();
};

}  // namespace vw::scenario
