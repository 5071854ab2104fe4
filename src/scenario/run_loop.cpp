#include "scenario/run_loop.h"

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <thread>
#include <utility>
#include <variant>

#include "core/angles.h"
#include "core/config_error.h"
#include "coupling/hand_over_rule.h"
#include "pilot/route_turn_check.h"
#include "scenario/added_events.h"
#include "scenario/run_summary_json.h"
#include "scenario/scheduled_weather.h"
#include "scenario/step_observers.h"
#include "scenario/traci_orders.h"
#include "scenario/web_link.h"
#include "scenario/web_sensor_link.h"
#include "traffic/waterway_structures.h"
#include "vessel/hull_reference.h"
#include "vessel/nomoto_model.h"
#include "world/chart_depth.h"
#include "world/flow_spec.h"

namespace vw::scenario {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::optional<core::NetGeoreference> georeference_of(const Scenario& s) {
  const std::string net = net_file_of(s);
  std::error_code ec;
  if (net.empty() || !fs::is_regular_file(net, ec)) return std::nullopt;
  const core::NetLocation location = core::read_net_location(net);
  if (!location.is_georeferenced()) return std::nullopt;
  return core::NetGeoreference(location);
}

// Overtaking, head-on encounters, locks and bridges (docs/traffic-behaviours.md); their
// structures are checked against the net before anything is written.
traffic::TrafficBehaviours traffic_behaviours_of(const Scenario& scenario,
                                                 const std::string& scenario_name,
                                                 coupling::TrafficBackend& backend) {
  if (scenario.sections.structures.is_null()) return traffic::TrafficBehaviours();
  auto structures = traffic::parse_structures(scenario.sections.structures, scenario_name);
  traffic::check_structures_on_net(structures, scenario_name, [&](const std::string& edge) {
    return backend.edge_length_m(edge);
  });
  return traffic::TrafficBehaviours(std::move(structures));
}

std::string signal_name(int signal_number) {
  switch (signal_number) {
    case SIGTERM:
      return "SIGTERM";
    case SIGINT:
      return "SIGINT";
    case SIGHUP:
      return "SIGHUP";
    default:
      return "signal " + std::to_string(signal_number);
  }
}

// The topmost folder of `dir` that does not exist yet ("" when `dir` exists).
std::string first_missing_folder(const fs::path& dir) {
  fs::path missing;
  for (fs::path p = fs::absolute(dir).lexically_normal(); !p.empty() && !fs::exists(p);
       p = p.parent_path()) {
    missing = p;
    if (p == p.parent_path()) break;
  }
  return missing.string();
}

}  // namespace

// ---- preparation ----------------------------------------------------------------------------

RunLoop::RunLoop(const Scenario& scenario, const RunOptions& options,
                 coupling::TrafficBackend& backend, pilot::HelmParameterGate* helm_gate)
    : scenario_(scenario),
      options_(options),
      backend_(backend),
      helm_gate_(helm_gate),
      wall_start_(Clock::now()),
      warnings_(options.quiet, summary_),
      scheduled_helm_(scenario.events) {
  summary_.scenario = scenario.file.empty() ? "<embedded default>" : scenario.file;
  summary_.seed = options.seed >= 0 ? static_cast<std::uint64_t>(options.seed) : scenario.seed;
  duration_s_ = options.duration_s > 0.0 ? options.duration_s : scenario.duration_s;
  // Everything that can be wrong with the scenario is found before the first output exists.
  try {
    prepare();
  } catch (const fs::filesystem_error& e) {
    throw core::ConfigError(summary_.scenario, "",
                            std::string("names a path the file system refuses: ") + e.what(),
                            "check the file paths of the scenario");
  }
}

void RunLoop::prepare() {
  // Over TraCI (clients, sumo-gui) reading where SUMO has a vessel is a round trip, dearer than
  // the move itself; and clients see every vessel where the model has it.
  hand_over_.tolerance_m =
      scenario_.traci.enabled || scenario_.traci.gui ? 0.0 : options_.hand_over_tolerance_m;
  geo_ = georeference_of(scenario_);
  check_step_observer_sections(scenario_, geo_ ? &*geo_ : nullptr);
  behaviours_ = traffic_behaviours_of(scenario_, summary_.scenario, backend_);

  load_vessel_library();

  // Gusts draw from their own stream of the run's seed.
  base_environment_ = world::build_environment(scenario_.current, scenario_.wind, summary_.seed);
  if (scenario_.visibility_m) {
    base_environment_.visibility =
        std::make_shared<world::VisibilitySchedule>(*scenario_.visibility_m);
  }
  environment_ = environment_with_weather(base_environment_, scenario_.events, summary_.seed);
  load_grounding_chart();
  load_departure_check();
  vessel_types_.emplace(library_, scenario_.mooring_dwell_s, summary_.scenario);
  vessel_types_->read_loaded(backend_);
  for (const auto& w : vessel_types_->take_warnings()) warnings_.add(w);
  sumo_step_multiple_ = sumo_step_multiple_of(scenario_);
  if (sumo_step_multiple_ < scenario_.sumo_step_multiple) {
    warnings_.add(
        "time.sumo_step_s is set aside: with TraCI clients or sumo-gui SUMO steps with "
        "the model, so that clients see every vessel where the model has it");
  }
  sumo_dt_s_ = backend_.step_length_s();
  model_dt_s_ = sumo_step_multiple_ == 1 ? sumo_dt_s_ : scenario_.step_length_s;
  if (std::abs(sumo_dt_s_ - sumo_step_multiple_ * model_dt_s_) > 1e-6) {
    throw core::ConfigError(summary_.scenario, "/time/sumo_step_s",
                            "SUMO steps " + std::to_string(sumo_dt_s_) + " s, not " +
                                std::to_string(sumo_step_multiple_) + " × step_length_s",
                            "leave SUMO's step to vwsim (no --step-length in /sumo)");
  }
  if (sumo_step_multiple_ > 1 && duration_s_ < sumo_dt_s_ - 1e-9) {
    throw core::ConfigError(summary_.scenario, "/time/sumo_step_s",
                            "is longer than the run (" + std::to_string(duration_s_) + " s)",
                            "make the run at least sumo_step_s long, or leave sumo_step_s out");
  }

  try {
    open_outputs();
  } catch (...) {
    remove_what_setup_created();  // a run that never started leaves nothing behind
    throw;
  }

  // Real time: paced to the wall clock, outputs stamped with the UTC of the wall clock;
  // SCHED_FIFO and locked memory for the paced thread (and the threads it starts later).
  if (options_.real_time_factor > 0.0) {
    pacer_.emplace(options_.real_time_factor);
    real_time_host_ = prepare_real_time_host();
    if (share_fifo_with(worker_.native_handle(), *real_time_host_))
      real_time_host_->note += ", step worker too";
  }
  next_progress_ = Clock::now() + std::chrono::seconds(2);
}

// The library's types, the scenario's own, and (for TraCI clients that add vessels by type
// name, vehicle.add) every type made known to SUMO.
void RunLoop::load_vessel_library() {
  library_ = vessel_library_of(scenario_);
  if (scenario_.traci.enabled) {
    for (const auto& name : library_.names()) {
      const auto t = library_.find(name);
      backend_.ensure_vessel_type({name, t->length_m, t->beam_m, t->service_speed_mps});
    }
  }
}

// truth.csv and the observers' outputs (sensors, AIS, radar), written as NAME.partial.
void RunLoop::open_outputs() {
  created_out_dir_ = first_missing_folder(options_.out_dir);
  std::error_code ec;
  fs::create_directories(options_.out_dir, ec);
  if (ec) {
    throw io::OutputError(options_.out_dir + ": cannot create the output folder: " + ec.message());
  }
  summary_path_ = (fs::path(options_.out_dir) / "summary.json").string();
  reserve_summary_json(summary_path_);
  truth_.emplace((fs::path(options_.out_dir) / "truth.csv").string(), geo_.has_value());
  const ObserverContext observer_context{options_.out_dir, summary_.seed, geo_ ? &*geo_ : nullptr};
  observers_ = build_step_observers(scenario_, observer_context);
  if (options_.web_station)
    connect_sensors_to_web(observers_, *options_.web_station, geo_ ? &*geo_ : nullptr);
}

// The outputs' .partial files, and the folders setup created when they are empty now.
void RunLoop::remove_what_setup_created() {
  truth_.reset();
  observers_.clear();
  outputs_.discard();
  std::error_code ec;
  if (!summary_path_.empty()) fs::remove(summary_path_ + io::kPartialSuffix, ec);
  if (created_out_dir_.empty()) return;
  for (fs::path p = fs::absolute(options_.out_dir).lexically_normal(); !p.empty();
       p = p.parent_path()) {
    if (!fs::is_directory(p, ec) || !fs::is_empty(p, ec) || !fs::remove(p, ec)) break;
    if (p == fs::path(created_out_dir_)) break;
  }
}

// The chart's depth areas for the grounding check, when the scenario names a world file.
void RunLoop::load_grounding_chart() {
  if (scenario_.world_file.empty()) return;
  try {
    grounding_.emplace(std::make_shared<const world::ChartDepth>(scenario_.world_file));
  } catch (const std::runtime_error& e) {
    throw core::ConfigError(
        summary_.scenario, "/world", e.what(),
        "give enc2sumo's NAME.world.json, or \"world\": false for no grounding checks");
  }
  summary_.grounding_chart = scenario_.world_file;
}

// The net's recorded depths and clearances, which every departing vessel's route must allow.
void RunLoop::load_departure_check() {
  const std::string net = net_file_of(scenario_);
  std::error_code ec;
  if (!scenario_.departure_check || net.empty() || !fs::is_regular_file(net, ec)) return;
  try {
    departure_check_ = DepartureCheck(read_waterway_net(net));
  } catch (const std::runtime_error& e) {
    throw core::ConfigError(summary_.scenario, "/sumo", e.what(), "give a net netconvert wrote");
  }
}

// ---- the loop -------------------------------------------------------------------------------

RunSummary RunLoop::run() {
  try {
    run_steps();
  } catch (const core::ConfigError& e) {
    worker_.wait();
    // Found only once SUMO runs (e.g. a vType without a library type): report, then fail.
    summary_.error = e.what();
    close_outputs();
    summary_.wall_time_s = seconds_since(wall_start_);
    write_summary_json(summary_path_, summary_);
    throw;
  } catch (const std::exception& e) {
    // SUMO failed, or an output could not be written (disk full): the run ends here, its
    // summary says why and its outputs stay NAME.partial.
    summary_.error = e.what();
    try {
      worker_.wait();
    } catch (const std::exception& also) {
      warnings_.add(also.what());
    }
  }
  finish();
  return summary_;
}

void RunLoop::run_steps() {
  const auto loop_start = Clock::now();
  while (true) {
    const double t = step_sumo();
    admit_departures();
    take_snapshot();
    if (options_.web_station) publish_to_web(t);
    report_progress(t, false);
    if (run_is_over(t)) {
      write_outputs(t);
      break;
    }
    decide_serially(t);
    const bool on_worker = step_vessels(t);
    hand_over_to_sumo(t);
    if (!on_worker) settle_step();
    if (stop_requested()) break;
  }
  settle_step();
  summary_.timing.loop_s = seconds_since(loop_start);
}

// 1. SUMO's step (with the moves queued last step); meanwhile the worker wrote last step's
// outputs. Then the clock of a real-time run. Between SUMO's steps (time.sumo_step_s) only the
// model's clock advances, in SUMO's millisecond time.
double RunLoop::step_sumo() {
  sumo_stepped_ = sumo_steps_next();
  double t = 0.0;
  if (sumo_stepped_) {
    const auto t0 = Clock::now();
    t = sumo_time_s_ = backend_.step();
    summary_.timing.sumo_step_s += seconds_since(t0);
    ++summary_.timing.sumo_steps;
  } else {
    const long into_sumo_step = summary_.steps % sumo_step_multiple_;
    t = std::round((sumo_time_s_ + static_cast<double>(into_sumo_step) * model_dt_s_) * 1000.0) /
        1000.0;
  }
  settle_step();
  if (pacer_ && summary_.steps == 0) pacer_->start(t);  // SUMO's start-up is no lag
  if (pacer_ && options_.web_station) follow_web_run_control(*options_.web_station, *pacer_, t);
  if (pacer_) pacer_->wait_for(t);
  ++summary_.steps;
  summary_.sim_time_s = t;
  return t;
}

// 2. Vessels SUMO ended (it should not: we end them) are dropped; departures are admitted.
// Both happen in SUMO's steps only.
void RunLoop::admit_departures() {
  if (!sumo_stepped_) return;
  for (const auto& id : backend_.arrived_ids()) {
    if (helm_gate_) helm_gate_->vessel_left(id);
    if (vessels_.erase(id)) {
      warnings_.add("vessel " + id + " was ended by SUMO, not by its pilot");
      ahead_.ready = false;  // decided for a fleet that no longer is
    }
  }
  const auto departed = backend_.departed_ids();
  if (!departed.empty()) ahead_.ready = false;
  for (const auto& id : departed) {
    try {
      admit(id);
    } catch (const coupling::BackendError& e) {
      warnings_.add(e.what());
    }
  }
  summary_.max_under_way =
      std::max<long>(summary_.max_under_way, static_cast<long>(vessels_.size()));
}

// 3.
void RunLoop::take_snapshot() {
  snapshots_.clear();
  order_.clear();
  for (auto& [id, v] : vessels_) {
    snapshots_.push_back({v.get(), v->state, v->last.cross_track_m, v->last.edge_index});
    order_.push_back(v.get());
  }
}

// The browser station's picture of t: the snapshot's states (nothing has moved yet).
void RunLoop::publish_to_web(double t_s) {
  const double utc_s = (pacer_ ? pacer_->start_utc_s() : scenario_.start_utc_s) + t_s;
  options_.web_station->publish(live_picture_of(vessels_, geo_ ? &*geo_ : nullptr, t_s, utc_s));
}

bool RunLoop::run_is_over(double t_s) const {
  return t_s >= duration_s_ - 1e-9 || (vessels_.empty() && backend_.expected_count() == 0);
}

bool RunLoop::sumo_steps_next() const { return summary_.steps % sumo_step_multiple_ == 0; }

bool RunLoop::stop_requested() {
  const int signal_number = options_.stop_signal ? options_.stop_signal->load() : 0;
  if (signal_number == 0) return false;
  summary_.stop_signal = signal_number;
  summary_.error = "stopped by " + signal_name(signal_number) +
                   " after the step at t = " + std::to_string(summary_.sim_time_s) + " s";
  return true;
}

// 4. The serial part: everything that changes helms or needs every vessel's state at t runs
// before the models move any of them.
void RunLoop::decide_serially(double t_s) {
  if (options_.web_station) take_web_requests(t_s);
  if (!scenario_.events.empty()) apply_scheduled_helm_events(t_s);
  if (options_.web_station) hand_web_orders_to_sumo(*options_.web_station, vessels_, backend_);
  if (scenario_.traci.enabled || options_.web_station) exchange_client_orders(t_s);
  choose_helms();
  decide_traffic(t_s);
}

// The instructor's events and vessels, checked by the web station when they were sent. An event
// acts from the next step on, t + dt, as the same event scheduled at t + dt would: the step from
// t to t + dt already samples the flow fields at its end (a later t_s stays as given).
void RunLoop::take_web_requests(double t_s) {
  web::WebStation& station = *options_.web_station;
  const EventContext context{scenario_.file, scenario_.base_directory, &scenario_.sections.sensors,
                             &scenario_.sections.radar};
  for (auto& request : station.take_events()) {
    nlohmann::json entry{{"json_path", request.json_path}};
    try {
      const double next_s = t_s + model_dt_s_;
      if (!request.event.contains("t_s") || !request.event["t_s"].is_number() ||
          request.event["t_s"].get<double>() < next_s)
        request.event["t_s"] = next_s;
      ScenarioEvent event = parse_event(request.event, request.json_path, context);
      orient_event_flows(scenario_, event);
      add_event(std::move(event), "web station");
      entry["t_s"] = request.event["t_s"];
      entry["status"] = "applied";
    } catch (const core::ConfigError& e) {
      entry["status"] = std::string("refused: ") + e.what();
      warnings_.add(std::string("web station event refused: ") + e.what());
    }
    station.report_instructor(std::move(entry));
  }
  for (const auto& request : station.take_vessel_requests()) add_vessel(request, t_s);
}

// One event more in the schedules the scenario's events were built into.
void RunLoop::add_event(ScenarioEvent event, const std::string& from) {
  added_events_.push_back(event);
  if (std::holds_alternative<WeatherEvent>(event.what)) {
    environment_ = environment_with_weather(
        base_environment_, all_events(scenario_.events, added_events_), summary_.seed);
  }
  add_event_to_observers(event, observers_);
  summary_.events.added.push_back({{"t_s", event.t_s},
                                   {"json_path", event.json_path},
                                   {"from", from},
                                   {"event", event.source}});
  if (!options_.quiet) {
    std::fprintf(stderr, "\nvwsim: event %s from the %s at t = %.1f s: %s\n",
                 event.json_path.c_str(), from.c_str(), event.t_s, event.source.dump().c_str());
  }
}

// A vessel of a library type on a route, inserted by SUMO (it departs at SUMO's next step and is
// admitted as any departure).
void RunLoop::add_vessel(const web::VesselRequest& r, double t_s) {
  nlohmann::json entry{{"t_s", t_s}, {"id", r.id}, {"type", r.type}};
  if (r.route.empty()) {
    entry["from"] = r.from;
    entry["to"] = r.to;
  } else {
    entry["route"] = r.route;
  }
  try {
    const auto type = library_.find(r.type);
    if (!type) throw coupling::BackendError("unknown vessel type '" + r.type + "'");
    backend_.ensure_vessel_type({r.type, type->length_m, type->beam_m, type->service_speed_mps});
    backend_.add_vessel(r.id, r.type, r.route, r.from, r.to);
    entry["status"] = "inserted";
  } catch (const coupling::BackendError& e) {
    entry["status"] = std::string("refused: ") + e.what();
  }
  if (!options_.quiet) {
    std::fprintf(stderr, "\nvwsim: vessel %s from the web station at t = %.1f s: %s\n",
                 r.id.c_str(), t_s, entry["status"].get<std::string>().c_str());
  }
  summary_.vessels_added.push_back(entry);
  options_.web_station->report_instructor(std::move(entry));
}

// The events' take-overs and hand-backs due at t.
void RunLoop::apply_scheduled_helm_events(double t_s) {
  const auto result = scheduled_helm_.update(t_s, [&](const std::string& id) {
    const auto it = vessels_.find(id);
    if (it == vessels_.end()) return ScheduledHelm::VesselAccess{};
    return ScheduledHelm::VesselAccess{it->second->type.get(), &it->second->state};
  });
  for (const auto& id : result.handed_back) vessels_.at(id)->return_to_pilot();
  for (const auto& m : result.messages) warnings_.add(m);
}

void RunLoop::exchange_client_orders(double t_s) {
  const auto t0 = Clock::now();
  for (auto& [id, v] : vessels_) {
    try {
      exchange_traci_orders(backend_, *v, geo_ ? &*geo_ : nullptr, t_s, summary_.traci);
    } catch (const coupling::BackendError& e) {
      warnings_.add(e.what());
    }
  }
  summary_.timing.traci_s += seconds_since(t0);
}

// One order path: each vessel obeys one helm this step. A scheduled take-over wins over an
// external client's; without either, its pilot steers (null).
void RunLoop::choose_helms() {
  for (Vessel* v : order_) {
    const pilot::ExternalHelm* scheduled = scheduled_helm_.helm(v->id);
    v->helm_in_command = scheduled                   ? scheduled
                         : v->client_helm.external() ? &v->client_helm
                                                     : nullptr;
  }
}

// Keep distance to the vessel ahead, overtake, keep to starboard, wait at locks and bridges;
// count near misses and collisions. The worker may have decided them already (decide_ahead): for
// the same vessels at the same time on the same state the decisions are the same, bit for bit.
void RunLoop::decide_traffic(double t_s) {
  const bool take_ahead = ahead_.ready && ahead_.t_s == t_s && ahead_.vessels == order_;
  ahead_.ready = false;
  std::vector<traffic::TrafficOrder> traffic;
  double traffic_s = 0.0;
  if (take_ahead) {
    std::swap(behaviours_, ahead_.behaviours);
    std::swap(encounters_, ahead_.encounters);
    traffic.swap(ahead_.orders);
    traffic_s = ahead_.took_s;
    ++summary_.timing.traffic_steps_ahead;
  } else {
    const auto t0 = Clock::now();
    traffic = decide_traffic_with(behaviours_, encounters_, order_, t_s);
    traffic_s = seconds_since(t0);
  }
  for (std::size_t i = 0; i < order_.size(); ++i) {
    order_[i]->pilot.limit_speed(traffic[i].speed_cap_mps);
    order_[i]->pilot.set_track_offset_m(traffic[i].track_offset_m);
  }
  summary_.timing.vessels_s += traffic_s;
  summary_.timing.traffic_s += traffic_s;
  summary_.timing.vessel_steps += static_cast<long>(order_.size());
}

std::vector<traffic::TrafficOrder> RunLoop::decide_traffic_with(
    traffic::TrafficBehaviours& behaviours, traffic::EncounterCounter& encounters,
    const std::vector<Vessel*>& vessels, double t_s) const {
  std::vector<traffic::EncounterVessel> seen;
  seen.reserve(vessels.size());
  for (Vessel* v : vessels) {
    const std::size_t e = v->last.edge_index;
    seen.push_back({&v->id, v->type.get(), &v->state, &v->route_edges, &v->edge_lengths_m, e,
                    v->last.along_m - v->path.edges()[e].start_m, &v->path, v->last.along_m,
                    v->last.cross_track_m, v->client_helm.external()});
  }
  encounters.update(seen, t_s, [&behaviours](const std::string& a, const std::string& b) {
    return behaviours.explain(a, b);
  });
  behaviours.set_visibility_m(environment_.visibility ? environment_.visibility->at(t_s)
                                                      : world::kUnlimitedVisibility_m);
  return behaviours.decide(seen, t_s, model_dt_s_);
}

// Between the worker's models and the next step's decisions only SUMO's departures and ends
// (admit_departures then drops what was decided ahead) and client orders (TraCI, the web
// station: client helms, added events) change what the decisions read; runs with clients decide
// on the main thread.
bool RunLoop::may_decide_ahead() const { return !options_.web_station && !scenario_.traci.enabled; }

// On the worker, after the models and outputs of t: the decisions at the next step's time for
// the vessels still under way, on copies of the behaviours' and the counter's state. A failure
// is left to the main thread, which decides again and reports it where it always did.
void RunLoop::decide_ahead(double t_s) {
  const auto t0 = Clock::now();
  ahead_.vessels.clear();
  for (std::size_t i = 0; i < order_.size(); ++i)
    if (under_way_[i]) ahead_.vessels.push_back(order_[i]);
  // step_sumo's time of the next step: SUMO's milliseconds, as SUMO's own clock or between its
  // steps (a different time is found by decide_traffic, which then decides again).
  ahead_.t_s = std::round((t_s + model_dt_s_) * 1000.0) / 1000.0;
  try {
    ahead_.behaviours = behaviours_;
    ahead_.encounters = encounters_;
    ahead_.orders =
        decide_traffic_with(ahead_.behaviours, ahead_.encounters, ahead_.vessels, ahead_.t_s);
    ahead_.ready = true;
  } catch (const std::exception&) {
    ahead_.ready = false;
  }
  ahead_.took_s = seconds_since(t0);
}

// 5. Pilots and models vessel by vessel in id order, and the outputs of t. From
// parallel_min_vessels on they run on the worker, so that the main thread can hand each vessel
// to SUMO as soon as it is ready and step SUMO while the worker writes the outputs; small runs
// stay on one thread (a hand-over costs more than their work). Returns whether the worker runs.
bool RunLoop::step_vessels(double t_s) {
  under_way_.assign(order_.size(), 1);
  stepped_.store(0, std::memory_order_relaxed);
  const bool on_worker = order_.size() >= options_.parallel_min_vessels;
  if (on_worker) {
    const bool ahead = may_decide_ahead();
    worker_.start([this, t_s, ahead] {
      run_models(t_s);
      write_outputs(t_s);
      if (ahead) decide_ahead(t_s);
    });
  } else {
    write_outputs(t_s);
    run_models(t_s);
  }
  return on_worker;
}

void RunLoop::run_models(double t_s) {
  const auto start = Clock::now();
  for (std::size_t i = 0; i < order_.size(); ++i) {
    under_way_[i] = step_vessel(*order_[i], t_s);
    stepped_.store(i + 1, std::memory_order_release);
  }
  vessels_s_ += seconds_since(start);
}

// Helm and model of one vessel: state at t → state at t + dt. Touches only this vessel, so it
// may run on the worker thread.
bool RunLoop::step_vessel(Vessel& v, double t_s) {
  if (v.moored_at_s)
    return t_s + 1e-9 < *v.moored_at_s + v.dwell_s;  // leaves when the dwell is over
  v.last = v.pilot.steer(v.path, v.state);           // also where on its route the vessel is
  if (v.helm_in_command) {
    const double gamma_rad =
        v.true_north.true_north_grid_rad(geo_ ? &*geo_ : nullptr, {v.state.x_m, v.state.y_m});
    v.last.orders = v.helm_in_command->orders(v.pilot, v.state, gamma_rad);
    v.last.arrived = false;  // an external helm decides where the vessel goes
  }
  if (v.last.arrived) {
    if (v.dwell_s <= 0.0) return false;
    v.moored_at_s = t_s;
    make_fast(v.state);
    return true;
  }
  if (std::hypot(v.state.ground_east_mps, v.state.ground_north_mps) < 0.2)
    v.waiting_s += model_dt_s_;
  if (!vessel::advance_vessel(*v.type, v.last.orders, environment_, t_s, model_dt_s_,
                              scenario_.model_substep_s, v.state)) {
    model_warnings_.push_back("vessel " + v.id + ": the model step gave a non-finite state at t=" +
                              std::to_string(t_s) + " s; held in its last valid state");
  }
  if (grounding_) v.aground = grounding_->touches(*v.type, v.state);
  return true;
}

// Outputs of the step at t from the snapshots: truth log and observers (sensors, AIS, radar).
void RunLoop::write_outputs(double t_s) {
  const auto start = Clock::now();
  if (t_s + 1e-9 >= next_truth_t_s_) {
    log_truth(t_s);
    while (next_truth_t_s_ <= t_s + 1e-9) next_truth_t_s_ += scenario_.truth_interval_s;
  }
  if (!observers_.empty()) {
    vessel::TrafficView view;
    view.t_s = t_s;
    view.step_s = model_dt_s_;
    view.utc_s = (pacer_ ? pacer_->start_utc_s() : scenario_.start_utc_s) + t_s;
    if (pacer_) {  // AIS sends each slot at its time within the step
      view.wall_time = pacer_->wall_time_of(t_s);
      view.wall_factor = pacer_->factor();
    }
    view.georeference = geo_ ? &*geo_ : nullptr;
    view.environment = &environment_;
    view.vessels.reserve(snapshots_.size());
    for (const auto& snap : snapshots_)
      view.vessels.push_back({snap.vessel->id, *snap.vessel->type, snap.state});
    for (auto& o : observers_) o->on_step(view);
  }
  output_s_ += seconds_since(start);
}

void RunLoop::log_truth(double t_s) {
  for (const auto& snap : snapshots_) {
    const Vessel& v = *snap.vessel;
    const auto& s = snap.state;
    io::TruthRow row;
    row.t_s = t_s;
    row.id = v.id;
    row.type = v.type->name;
    row.x_m = s.x_m;
    row.y_m = s.y_m;
    if (geo_) {
      const core::GeoPoint g = geo_->to_geo({s.x_m, s.y_m});
      row.lat_deg = g.lat_deg;
      row.lon_deg = g.lon_deg;
    }
    // Heading and course from true north at the vessel (the model integrates in the grid).
    const double gamma = core::true_north_grid_rad(geo_ ? &*geo_ : nullptr, {s.x_m, s.y_m});
    row.heading_deg = core::rad_to_deg(core::grid_to_true_rad(s.heading_rad, gamma));
    row.speed_mps = s.speed_mps;
    row.sog_mps = std::hypot(s.ground_east_mps, s.ground_north_mps);
    row.cog_deg =
        core::rad_to_deg(core::true_course_rad({s.ground_east_mps, s.ground_north_mps}, gamma));
    row.rot_degps = core::rad_to_deg(s.rot_radps);
    row.rudder_deg = core::rad_to_deg(s.rudder_rad);
    row.rpm = 0.5 * (s.rpm_starboard + s.rpm_port);
    row.cross_track_m = snap.cross_track_m;
    if (!v.path.edges().empty()) row.edge = v.path.edges()[snap.edge_index].edge_id;
    truth_->write(row);
  }
}

// 6. Each vessel's new position into SUMO as soon as its model is done, unless SUMO's own step
// carries it to within the tolerance (coupling/hand_over_rule.h); vessels at the end of their
// trip leave SUMO. Positions go to SUMO only before its own step: SUMO has every vessel where
// the model has it at SUMO's steps, the only times SUMO decides anything.
void RunLoop::hand_over_to_sumo(double t_s) {
  const auto t0 = Clock::now();
  const bool sumo_steps = sumo_steps_next();
  for (std::size_t i = 0; i < order_.size(); ++i) {
    while (stepped_.load(std::memory_order_acquire) <= i) std::this_thread::yield();
    if (!under_way_[i]) continue;
    Vessel& v = *order_[i];
    count_grounding(v, t_s);
    if (sumo_steps && needs_hand_over(v)) {
      move_in_sumo(v);
      ++summary_.timing.hand_overs;
    }
  }
  for (std::size_t i = 0; i < order_.size(); ++i) {
    if (!under_way_[i]) end_trip(*order_[i], t_s);
  }
  summary_.timing.move_s += seconds_since(t0);
}

// Whether the vessel's new position goes to SUMO this step. A tolerance of 0 hands every
// vessel over at every step.
bool RunLoop::needs_hand_over(Vessel& v) {
  if (hand_over_.tolerance_m <= 0.0) return true;
  const core::NetPoint bow = vessel::bow_position(*v.type, v.state);
  coupling::HandOverCase c;
  c.bow_x_m = bow.x_m;
  c.bow_y_m = bow.y_m;
  c.step_s = sumo_dt_s_;  // SUMO's next step carries it this long
  c.exact_required =
      v.helm_in_command || v.moored_at_s || !v.handed_on_lane || near_route_ends_or_lane_edge(v);
  if (!c.exact_required) {
    try {
      c.sumo = backend_.placement(v.id);
    } catch (const coupling::BackendError&) {
      c.exact_required = true;  // moveToXY reports what is wrong
    }
  }
  return coupling::needs_hand_over(c, hand_over_);
}

// SUMO ends a trip it carries to the route's end, and no longer carries a vessel moved off its
// lane; near the route's start it inserts the vessels departing behind: such vessels are handed
// over at every step. The margins cover a few steps' sailing.
bool RunLoop::near_route_ends_or_lane_edge(Vessel& v) const {
  return near_route_end_or_lane_edge(v) || near_departure(v);
}

// Near where it departed, where the next vessels of its flow depart: SUMO inserts them only
// where it sees room, so it sees this one where the model has it.
bool RunLoop::near_departure(const Vessel& v) const {
  return v.last.along_m < 300.0 + 2.0 * v.type->length_m;
}

bool RunLoop::near_route_end_or_lane_edge(const Vessel& v) const {
  const auto& path = v.path;
  const double half_m = 0.5 * v.type->length_m;
  const double bow_along_m = v.last.along_m + half_m;
  const double speed_mps = std::max(std::abs(v.state.speed_mps), 1.0);
  if (path.length_m() - bow_along_m < 100.0 + v.type->length_m + 5.0 * speed_mps * sumo_dt_s_)
    return true;
  const double width_m = path.edge_at(std::min(bow_along_m, path.length_m())).width_m;
  const double yaw_rad = v.state.heading_rad - path.heading_at_rad(v.last.along_m);
  const double bow_off_m = std::abs(v.last.cross_track_m) + half_m * std::abs(std::sin(yaw_rad));
  return width_m <= 0.0 || bow_off_m + 0.5 * v.type->beam_m + 2.0 > 0.5 * width_m;
}

// A grounding counts once, when the vessel first touches.
void RunLoop::count_grounding(Vessel& v, double t_s) {
  const bool first_touch = v.aground && !v.was_aground;
  v.was_aground = v.aground.has_value();
  if (first_touch) {
    ++summary_.groundings;
    if (summary_.grounding_events.size() < 100) {
      nlohmann::json e{{"t_s", t_s + model_dt_s_},
                       {"id", v.id},
                       {"x_m", v.aground->where.x_m},
                       {"y_m", v.aground->where.y_m},
                       {"draft_m", v.type->draft_m}};
      e["depth_m"] =
          v.aground->depth_m ? nlohmann::json(*v.aground->depth_m) : nlohmann::json("land");
      summary_.grounding_events.push_back(e);
    }
  }
}

void RunLoop::move_in_sumo(Vessel& v) {
  const auto& edge = v.path.edges()[v.last.edge_index];
  try {
    const core::NetPoint bow = vessel::bow_position(*v.type, v.state);
    // A vessel SUMO may carry next sails on at the model's speed along its lane, not at the
    // speed SUMO's kinematics would choose (coupling/hand_over_rule.h).
    const bool off_lane_or_at_end = near_route_end_or_lane_edge(v);
    v.handed_on_lane = !off_lane_or_at_end && !near_departure(v);
    // Runs with a tolerance (no TraCI client or GUI) may hand a vessel on its lane over by lane
    // position instead of moveToXY's search of the route.
    const bool may_go_along_lane =
        hand_over_.tolerance_m > 0.0 && !off_lane_or_at_end && !v.helm_in_command && !v.moored_at_s;
    const bool carried_next = may_go_along_lane && v.handed_on_lane;
    const double lane_rad = v.path.heading_at_rad(v.last.along_m);
    const double lane_speed_mps = v.state.ground_east_mps * std::sin(lane_rad) +
                                  v.state.ground_north_mps * std::cos(lane_rad);
    // Such a vessel within half the tolerance of where SUMO has it across the lane goes onto the
    // lane the model names: SUMO's next step carries it to abreast of the model's bow; near its
    // departure SUMO must have it where moveToXY would, exactly so along its lane
    // (coupling/traffic_backend.h, move_along_lane and move_along_lane_as_move).
    const double max_offset_m = 0.5 * hand_over_.tolerance_m;
    if (may_go_along_lane &&
        (v.handed_on_lane ? backend_.move_along_lane(v.id, edge.edge_id, edge.lane_index, bow.x_m,
                                                     bow.y_m, lane_speed_mps, max_offset_m)
                          : backend_.move_along_lane_as_move(v.id, edge.edge_id, edge.lane_index,
                                                             bow.x_m, bow.y_m, max_offset_m))) {
      ++summary_.timing.hand_overs_along_lane;
      return;
    }
    backend_.move(v.id, edge.edge_id, edge.lane_index, bow.x_m, bow.y_m,
                  core::rad_to_deg(v.state.heading_rad));
    if (carried_next) backend_.hold_speed(v.id, lane_speed_mps);
  } catch (const coupling::BackendError& e) {
    warnings_.add(e.what());
  }
}

// moveToXY never makes a vessel arrive: we remove it, and erase it once the worker is done.
void RunLoop::end_trip(const Vessel& v, double t_s) {
  try {
    backend_.remove(v.id);
  } catch (const coupling::BackendError& e) {
    warnings_.add(e.what());
  }
  const double arrived_s = v.moored_at_s.value_or(t_s);
  summary_.trips.push_back(
      {v.id, v.type->name, v.depart_s, arrived_s - v.depart_s, v.waiting_s, t_s - arrived_s});
  finished_.push_back(v.id);
  ++summary_.arrived;
}

// Waits for the worker, then settles what it left: warnings, arrived vessels, timings.
void RunLoop::settle_step() {
  worker_.wait();
  for (const auto& w : model_warnings_) warnings_.add(w);
  model_warnings_.clear();
  for (const auto& id : finished_) {
    if (helm_gate_) helm_gate_->vessel_left(id);
    vessels_.erase(id);
  }
  finished_.clear();
  summary_.timing.vessels_s += std::exchange(vessels_s_, 0.0);
  summary_.timing.output_s += std::exchange(output_s_, 0.0);
}

// A departed vessel: its route's lanes become its path, its state starts where SUMO put it.
void RunLoop::admit(const std::string& id) {
  const SumoVesselType& info = vessel_types_->of(backend_, backend_.type_id(id));
  for (const auto& w : vessel_types_->take_warnings()) warnings_.add(w);
  const auto type = info.type;
  const std::vector<coupling::RouteLane> lanes = backend_.route_lanes(id);
  std::vector<std::string> route_edges;
  for (const auto& lane : lanes)
    if (!lane.edge_id.empty()) route_edges.push_back(lane.edge_id);
  if (const auto why = departure_check_.refusal(id, *type, route_edges)) {
    backend_.remove(id);
    warnings_.add(*why);
    ++summary_.refused;
    return;
  }
  auto v = std::make_unique<Vessel>(id, type, summary_.sim_time_s);
  for (const auto& lane : lanes) {
    if (lane.edge_id.empty()) {
      v->path.append_connector(lane.shape);
    } else {
      v->path.append_lane(lane.edge_id, lane.lane_index, lane.speed_limit_mps, lane.shape,
                          lane.width_m);
    }
  }
  // A route with a turn tighter than the hull can make is refused, not left to sweep across
  // the other lanes (docs/traffic-behaviours.md, "Turns a hull cannot make").
  if (scenario_.departure_check) {
    if (const auto turn = turn_check_.tightest_unsailable_turn(v->path, *type)) {
      backend_.remove(id);
      char text[400];
      std::snprintf(text, sizeof text,
                    "vessel %s (%s) refused at departure: its route turns at a radius of %.0f m "
                    "on %s (%.0f m along it, over one hull length), tighter than the %.0f m the "
                    "type can turn; give it a route without that turn or a net with wider turns",
                    id.c_str(), type->name.c_str(), turn->radius_m, turn->edge_id.c_str(),
                    turn->along_m, turn->hull_radius_m);
      warnings_.add(text);
      ++summary_.refused;
      return;
    }
  }
  const coupling::Placement p = backend_.placement(id);
  v->state.heading_rad = core::wrap_two_pi(core::deg_to_rad(p.angle_deg));
  const core::NetPoint midships =
      vessel::midships_position(*type, {p.x_m, p.y_m}, v->state.heading_rad);
  v->state.x_m = midships.x_m;
  v->state.y_m = midships.y_m;
  v->state.speed_mps = std::max(0.0, p.speed_mps);
  v->pilot.locate(v->path, v->state);
  v->last = v->pilot.steer(v->path, v->state);  // where on the route it starts
  const auto& edges = v->path.edges();
  for (std::size_t k = 0; k < edges.size(); ++k) {
    v->route_edges.emplace_back(edges[k].edge_id, edges[k].lane_index);
    const double end = k + 1 < edges.size() ? edges[k + 1].start_m : v->path.length_m();
    v->edge_lengths_m.push_back(end - edges[k].start_m);
  }
  v->dwell_s = info.dwell_s;
  const double rpm = v->type->steady_speed_mps_by_rpm.inverse(v->state.speed_mps);
  v->state.rpm_starboard = v->state.rpm_port = rpm;
  v->state.ground_east_mps = v->state.speed_mps * std::sin(v->state.heading_rad);
  v->state.ground_north_mps = v->state.speed_mps * std::cos(v->state.heading_rad);
  if (helm_gate_) helm_gate_->vessel_entered(id, type);
  vessels_.emplace(id, std::move(v));
  ++summary_.departed;
}

void RunLoop::report_progress(double t_s, bool last) {
  if (options_.quiet || (last ? !progress_shown_ : Clock::now() < next_progress_)) return;
  next_progress_ = Clock::now() + std::chrono::seconds(2);
  progress_shown_ = true;
  const double wall = seconds_since(wall_start_);
  std::fprintf(stderr,
               "\rvwsim: t = %.0f / %.0f s simulated, %.1fx real time, %zu vessels under way%s",
               t_s, duration_s_, wall > 0 ? t_s / wall : 0.0, vessels_.size(), last ? "\n" : "   ");
}

// ---- the end --------------------------------------------------------------------------------

// 7. What the run counted goes into the summary; the outputs are renamed only when complete.
void RunLoop::finish() {
  close_outputs();  // observers send what they still hold, then close their files
  for (auto& o : observers_) summary_.observer_metrics[o->name()] = o->metrics();
  if (summary_.steps > 0) report_progress(summary_.sim_time_s, true);
  if (pacer_) {
    summary_.real_time = {pacer_->factor(),
                          pacer_->start_utc_s(),
                          pacer_->max_lag_s(),
                          pacer_->mean_lag_s(),
                          static_cast<long>(pacer_->late_steps()),
                          pacer_->max_work_s(),
                          real_time_host_->note};
    release_real_time_host(*real_time_host_);
  }
  summary_.behaviours = behaviours_.counters_json();
  summary_.structures = behaviours_.structures_json();
  count_events();
  if (helm_gate_)
    summary_.traci.orders_rejected += helm_gate_->refused();  // refused at the TraCI port
  const coupling::TraciPortCounters port = backend_.traci_port_counters();
  summary_.traci.clients_lost = port.clients_lost;
  summary_.traci.connections_refused = port.connections_refused;
  summary_.traci.clients_timed_out = port.clients_timed_out;
  summary_.traci.commands_refused = port.commands_refused;
  count_encounters();
  if (options_.web_station) summary_.web = options_.web_station->counters_json();
  summary_.under_way_at_end = 0;
  for (const auto& [id, v] : vessels_)
    ++(v->moored_at_s ? summary_.moored_at_end : summary_.under_way_at_end);
  summary_.truth_rows = truth_->rows();
  if (summary_.error.empty()) {
    try {
      outputs_.commit();  // the one place where NAME.partial becomes NAME
      summary_.complete = true;
    } catch (const io::OutputError& e) {
      summary_.error = e.what();
    }
  }
  summary_.wall_time_s = seconds_since(wall_start_);
  write_summary_json(summary_path_, summary_);
}

// Flushes and closes every output file (observers first: they send what they still hold). A file
// that cannot be written makes the run incomplete; its name is in the error.
void RunLoop::close_outputs() {
  auto attempt = [this](auto&& close) {
    try {
      close();
    } catch (const std::exception& e) {
      if (summary_.error.empty()) {
        summary_.error = e.what();
      } else {
        warnings_.add(e.what());
      }
    }
  };
  for (auto& o : observers_) attempt([&] { o->finish(); });
  attempt([&] { truth_->finish(); });
}

void RunLoop::count_events() {
  for (const auto& e : scenario_.events) {
    const bool reached = e.t_s <= summary_.sim_time_s + 1e-9;
    if (!reached) ++summary_.events.not_reached;
    // Failures and weather are in force once reached; take-overs count when they applied.
    if (reached && !std::holds_alternative<HelmEvent>(e.what)) ++summary_.events.applied;
  }
  for (const auto& e : added_events_) {
    ++(e.t_s <= summary_.sim_time_s + 1e-9 ? summary_.events.applied : summary_.events.not_reached);
  }
  summary_.events.applied += scheduled_helm_.applied();
  summary_.events.waiting = scheduled_helm_.waiting(summary_.sim_time_s);
  for (const auto& m : scheduled_helm_.never_applied(summary_.sim_time_s)) warnings_.add(m);
}

void RunLoop::count_encounters() {
  summary_.near_misses = encounters_.near_misses();
  summary_.collisions = encounters_.collisions();
  summary_.min_hull_clearance_m = encounters_.min_clearance_m();
  for (const auto& e : encounters_.events()) {
    summary_.encounters.push_back({{"t_s", e.t_s},
                                   {"a", e.a},
                                   {"b", e.b},
                                   {"kind", e.collision ? "collision" : "near_miss"},
                                   {"behaviour", e.behaviour},
                                   {"edges", {e.a_edge, e.b_edge}}});
  }
  // Which behaviour had the pairs in hand ("none": no behaviour saw them coming).
  if (summary_.behaviours.is_object()) {
    summary_.behaviours["near_misses_by_behaviour"] = encounters_.near_misses_by_behaviour();
    summary_.behaviours["collisions_by_behaviour"] = encounters_.collisions_by_behaviour();
  }
}

}  // namespace vw::scenario
