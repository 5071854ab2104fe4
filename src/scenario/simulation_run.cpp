#include "scenario/simulation_run.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>
#include <utility>

#include "core/angles.h"
#include "core/config_error.h"
#include "core/geodesy.h"
#include "io/truth_csv_writer.h"
#include "pilot/external_helm.h"
#include "pilot/route_path.h"
#include "traffic/vessel_spacing.h"
#include "pilot/route_pilot.h"
#include "scenario/grounding_check.h"
#include "scenario/real_time_pacer.h"
#include "scenario/real_time_priority.h"
#include "scenario/scheduled_helm.h"
#include "scenario/scheduled_weather.h"
#include "scenario/step_observers.h"
#include "scenario/step_worker.h"
#include "traffic/traffic_behaviours.h"
#include "traffic/traffic_encounters.h"
#include "vessel/nomoto_model.h"
#include "vessel/vessel_library.h"
#include "world/chart_depth.h"

namespace vw::scenario {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Vessel {
  std::string id;
  std::shared_ptr<const vessel::VesselType> type;
  pilot::RoutePath path;
  pilot::RoutePilot pilot;
  vessel::VesselState state;
  pilot::PilotOutput last;
  double depart_s = 0.0;
  double waiting_s = 0.0;
  pilot::ExternalHelm helm;  // orders from an external TraCI client, when it took over
  std::vector<std::pair<std::string, int>> route_edges;  // (edge, lane) in route order
  std::vector<double> edge_lengths_m;
  double dwell_s = 0.0;                 // moored this long at the route's end before leaving
  std::optional<double> moored_at_s;    // when it made fast at the end of its route
  std::optional<GroundingAt> aground;   // this step (set by the model's thread)
  bool was_aground = false;             // last step (main thread): a grounding counts once
};

// A moored vessel is made fast: it stays where it is, engines stopped, rudder amidships.
void make_fast(vessel::VesselState& s) {
  s.speed_mps = s.rot_radps = s.rudder_rad = s.rpm_starboard = s.rpm_port = 0.0;
  s.ground_east_mps = s.ground_north_mps = 0.0;
}

// Mean and maximum of one per-trip figure, for summary.json.
nlohmann::ordered_json trip_statistics(const std::vector<Trip>& trips, double Trip::*field) {
  double sum = 0.0, max = 0.0;
  for (const auto& t : trips) {
    sum += t.*field;
    max = std::max(max, t.*field);
  }
  nlohmann::ordered_json j;
  j["count"] = trips.size();
  j["mean"] = trips.empty() ? 0.0 : sum / static_cast<double>(trips.size());
  j["max"] = max;
  return j;
}

class WarningLog {
 public:
  explicit WarningLog(bool quiet) : quiet_(quiet) {}
  void add(const std::string& message, RunSummary& summary) {
    ++summary.warnings;
    if (summary.warning_messages.size() < 50) summary.warning_messages.push_back(message);
    if (!quiet_ && summary.warnings <= 20) std::fprintf(stderr, "vwsim: warning: %s\n", message.c_str());
  }

 private:
  bool quiet_;
};

std::optional<core::NetGeoreference> georeference_of(const Scenario& s) {
  const std::string net = net_file_of(s);
  if (net.empty() || !fs::exists(net)) return std::nullopt;
  const core::NetLocation location = core::read_net_location(net);
  if (!location.is_georeferenced()) return std::nullopt;
  return core::NetGeoreference(location);
}

void write_summary(const std::string& path, const RunSummary& s) {
  nlohmann::ordered_json j;
  j["scenario"] = s.scenario;
  j["complete"] = s.complete;
  if (!s.error.empty()) j["error"] = s.error;
  j["seed"] = s.seed;
  j["steps"] = s.steps;
  j["sim_time_s"] = s.sim_time_s;
  j["wall_time_s"] = s.wall_time_s;
  j["vessels_departed"] = s.departed;
  j["vessels_arrived"] = s.arrived;
  j["vessels_under_way_at_end"] = s.under_way_at_end;
  j["vessels_under_way_max"] = s.max_under_way;
  j["truth_rows"] = s.truth_rows;
  j["vessels_moored_at_end"] = s.moored_at_end;
  j["groundings"] = s.groundings;
  j["grounding_chart"] = s.grounding_chart;
  j["grounding_events"] = s.grounding_events;
  j["near_misses"] = s.near_misses;
  j["collisions"] = s.collisions;
  if (s.min_hull_clearance_m < 1e299) j["min_hull_clearance_m"] = s.min_hull_clearance_m;
  j["encounters"] = s.encounters;
  j["behaviours"] = s.behaviours.is_null() ? nlohmann::json::object() : s.behaviours;
  j["structures"] = s.structures.is_null() ? nlohmann::json::array() : s.structures;
  j["warnings"] = s.warnings;
  j["warning_messages"] = s.warning_messages;
  j["travel_time_s"] = trip_statistics(s.trips, &Trip::travel_s);
  j["waiting_time_s"] = trip_statistics(s.trips, &Trip::waiting_s);
  j["trips"] = nlohmann::json::array();
  for (const auto& t : s.trips) {
    j["trips"].push_back({{"id", t.id}, {"type", t.type}, {"depart_s", t.depart_s},
                          {"travel_s", t.travel_s}, {"waiting_s", t.waiting_s}, {"dwell_s", t.dwell_s}});
  }
  if (s.real_time.factor > 0.0) {
    j["real_time"] = {{"factor", s.real_time.factor}, {"start_utc_s", s.real_time.start_utc_s},
                      {"max_lag_s", s.real_time.max_lag_s}, {"mean_lag_s", s.real_time.mean_lag_s},
                      {"late_steps", s.real_time.late_steps}, {"max_step_work_s", s.real_time.max_step_work_s},
                      {"host", s.real_time.host}};
  }
  j["events"] = {{"applied", s.events.applied}, {"waiting", s.events.waiting},
                 {"not_reached", s.events.not_reached}};
  j["observers"] = s.observer_metrics.is_null() ? nlohmann::json::object() : s.observer_metrics;
  const double n = static_cast<double>(std::max<long>(1, s.timing.vessel_steps));
  j["timing"] = {{"vessel_steps", s.timing.vessel_steps},
                 {"sumo_step_us_per_vessel_step", 1e6 * s.timing.sumo_step_s / n},
                 {"pilot_and_model_us_per_vessel_step", 1e6 * s.timing.vessels_s / n},
                 {"move_us_per_vessel_step", 1e6 * s.timing.move_s / n},
                 {"output_us_per_vessel_step", 1e6 * s.timing.output_s / n},
                 {"traci_us_per_vessel_step", 1e6 * s.timing.traci_s / n},
                 {"loop_wall_us_per_vessel_step", 1e6 * s.timing.loop_s / n}};
  j["traci"] = {{"take_overs", s.traci.take_overs},
                {"hand_backs", s.traci.hand_backs},
                {"timeouts", s.traci.timeouts},
                {"orders_applied", s.traci.orders_applied},
                {"orders_rejected", s.traci.orders_rejected}};
  std::ofstream out(path + ".partial");
  out << j.dump(2) << "\n";
  out.close();
  fs::rename(path + ".partial", path);
}

// The TraCI parameter protocol of docs/traci.md for one vessel and one step: control changes,
// orders (consumed: cleared once read, so a repeated order counts as a new one), the lease
// timeout, and the published state. Rejected orders are reported to the client in vw.error.
void exchange_external_orders(coupling::TrafficBackend& backend, const std::string& id, Vessel& v,
                              double t, RunSummary& summary) {
  namespace keys = pilot::helm_keys;
  const std::string control = backend.vessel_parameter(id, keys::kControl);
  if (control == "external" && !v.helm.external()) {
    v.helm.take_over(v.state, t);
    ++summary.traci.take_overs;
  } else if ((control == "pilot" || control.empty()) && v.helm.external()) {
    v.helm.hand_back();
    v.pilot.locate(v.path, v.state);
    ++summary.traci.hand_backs;
  } else if (!control.empty() && control != "external" && control != "pilot") {
    backend.set_vessel_parameter(id, keys::kError, "vw.control=" + control +
                                                       " rejected: must be external or pilot");
    backend.set_vessel_parameter(id, keys::kControl, v.helm.external() ? "external" : "pilot");
    ++summary.traci.orders_rejected;
  }
  if (!v.helm.external()) return;
  for (const char* key : keys::kOrderKeys) {
    const std::string value = backend.vessel_parameter(id, key);
    if (value.empty()) continue;
    backend.set_vessel_parameter(id, key, "");
    if (const auto error = v.helm.apply(key, value, t)) {
      backend.set_vessel_parameter(id, keys::kError, *error);
      ++summary.traci.orders_rejected;
    } else {
      ++summary.traci.orders_applied;
    }
  }
  if (v.helm.timed_out(t)) {
    v.helm.hand_back();
    v.pilot.locate(v.path, v.state);
    backend.set_vessel_parameter(id, keys::kControl, "pilot");
    backend.set_vessel_parameter(id, keys::kError, "control returned to the pilot: no order for " +
                                                       std::to_string(v.helm.timeout_s()) + " s");
    ++summary.traci.timeouts;
    return;
  }
  char buffer[32];
  auto publish = [&](const char* key, double value) {
    std::snprintf(buffer, sizeof buffer, "%.6f", value);
    backend.set_vessel_parameter(id, key, buffer);
  };
  publish(keys::kRotDegps, core::rad_to_deg(v.state.rot_radps));
  publish(keys::kStwMps, v.state.speed_mps);
  publish(keys::kRudderActualDeg, core::rad_to_deg(v.state.rudder_rad));
  publish(keys::kRpmStarboardActual, v.state.rpm_starboard);
  publish(keys::kRpmPortActual, v.state.rpm_port);
}

}  // namespace

std::vector<std::string> sumo_arguments(const Scenario& s, std::uint64_t seed) {
  std::vector<std::string> args;
  if (!s.sumo.config_file.empty()) {
    args = {"-c", s.sumo.config_file};
  } else {
    std::string routes;
    for (const auto& r : s.sumo.route_files) routes += (routes.empty() ? "" : ",") + r;
    args = {"--net-file", s.sumo.net_file, "--route-files", routes};
  }
  const std::vector<std::string> fixed{
      "--step-length", std::to_string(s.step_length_s), "--seed", std::to_string(seed),
      // Ships must never be teleported: our model, not SUMO, moves them.
      "--time-to-teleport", "-1", "--no-step-log", "true", "--no-warnings", "true",
      "--collision.action", "none"};
  args.insert(args.end(), fixed.begin(), fixed.end());
  args.insert(args.end(), s.sumo.extra_args.begin(), s.sumo.extra_args.end());
  return args;
}

RunSummary run_on_backend(const Scenario& scenario, const RunOptions& options,
                          coupling::TrafficBackend& backend, pilot::HelmParameterGate* helm_gate) {
  const auto wall_start = Clock::now();
  RunSummary summary;
  summary.scenario = scenario.file.empty() ? "<embedded default>" : scenario.file;
  summary.seed = options.seed >= 0 ? static_cast<std::uint64_t>(options.seed) : scenario.seed;
  const double duration = options.duration_s > 0.0 ? options.duration_s : scenario.duration_s;
  WarningLog warnings(options.quiet);
  // Overtaking, head-on encounters, locks and bridges (docs/traffic-behaviours.md); their
  // structures are checked against the net before anything is written.
  TrafficBehaviours behaviours = [&] {
    if (scenario.sections.structures.is_null()) return TrafficBehaviours();
    auto structures = parse_structures(scenario.sections.structures, summary.scenario);
    check_structures_on_net(structures, summary.scenario,
                            [&](const std::string& edge) { return backend.edge_length_m(edge); });
    return TrafficBehaviours(std::move(structures));
  }();

  vessel::VesselLibrary library;
  library.add_directory(vessel::default_vessel_library_directory());
  for (const auto& d : scenario.vessel_type_directories) library.add_directory(d);
  for (const auto& f : scenario.vessel_type_files) library.add_file(f);
  // External clients add vessels of library types by name (vehicle.add): SUMO must know them.
  if (scenario.traci.enabled) {
    for (const auto& name : library.names()) {
      const auto t = library.find(name);
      backend.ensure_vessel_type({name, t->length_m, t->beam_m, t->service_speed_mps});
    }
  }

  // Gusts draw from their own stream of the run's seed.
  world::Environment environment = environment_with_weather(
      world::build_environment(scenario.current, scenario.wind, summary.seed), scenario.events, summary.seed);

  const auto geo = georeference_of(scenario);
  fs::create_directories(options.out_dir);
  io::TruthCsvWriter truth((fs::path(options.out_dir) / "truth.csv").string(), geo.has_value());
  const std::string summary_path = (fs::path(options.out_dir) / "summary.json").string();

  ObserverContext observer_context{options.out_dir, summary.seed, geo ? &*geo : nullptr};
  auto observers = build_step_observers(scenario, observer_context);

  std::optional<GroundingCheck> grounding;
  if (!scenario.world_file.empty()) {
    try {
      grounding.emplace(std::make_shared<const world::ChartDepth>(scenario.world_file));
    } catch (const std::runtime_error& e) {
      throw core::ConfigError(summary.scenario, "/world", e.what(),
                              "give enc2sumo's NAME.world.json, or \"world\": false for no grounding checks");
    }
    summary.grounding_chart = scenario.world_file;
  }

  std::map<std::string, std::unique_ptr<Vessel>> vessels;  // ordered: deterministic outputs
  // The events' take-overs and hand-backs due at t, before the pilots steer (main thread).
  ScheduledHelm scheduled_helm(scenario.events);
  auto apply_helm_events = [&](double t) {
    const auto result = scheduled_helm.update(t, [&](const std::string& id) {
      const auto it = vessels.find(id);
      if (it == vessels.end()) return ScheduledHelm::VesselAccess{};
      return ScheduledHelm::VesselAccess{it->second->type.get(), &it->second->state};
    });
    for (const auto& id : result.handed_back) {
      Vessel& v = *vessels.at(id);
      v.pilot.locate(v.path, v.state);
    }
    for (const auto& m : result.messages) warnings.add(m, summary);
  };
  // What a SUMO vType stands for: read from SUMO once per vType (a round trip each over TraCI).
  struct VTypeInfo {
    std::shared_ptr<const vessel::VesselType> type;
    double dwell_s = 0.0;  // mooring at the destination: the vType's vw.dwell_s or the scenario's
  };
  std::map<std::string, VTypeInfo> vtypes;
  const double dt = backend.step_length_s();
  double next_truth_t = 0.0;

  auto vtype_info = [&](const std::string& vtype) -> const VTypeInfo& {
    auto it = vtypes.find(vtype);
    if (it != vtypes.end()) return it->second;
    std::string name = backend.type_parameter(vtype, "vw.type");
    if (name.empty()) name = vtype;
    if (!library.contains(name)) {
      throw core::ConfigError(summary.scenario, "/sumo",
                              "SUMO vType '" + vtype + "' names no vessel type of the library ('" +
                                  name + "')",
                              "give the vType the id of a library type or <param key=\"vw.type\" "
                              "value=\"NAME\"/>; known: " +
                                  [&] {
                                    std::string k;
                                    for (const auto& n : library.names()) k += (k.empty() ? "" : ", ") + n;
                                    return k;
                                  }());
    }
    VTypeInfo info{library.find(name), scenario.mooring_dwell_s};
    const std::string dwell = backend.type_parameter(vtype, "vw.dwell_s");
    if (!dwell.empty()) {
      char* end = nullptr;
      const double d = std::strtod(dwell.c_str(), &end);
      if (end == dwell.c_str() || *end != '\0' || !(d >= 0.0)) {
        throw core::ConfigError(summary.scenario, "/sumo",
                                "vType '" + vtype + "': vw.dwell_s='" + dwell + "' is not a duration",
                                "give the mooring time in seconds, ≥ 0");
      }
      info.dwell_s = d;
    }
    return vtypes.emplace(vtype, std::move(info)).first->second;
  };

  auto admit = [&](const std::string& id) {
    const VTypeInfo& info = vtype_info(backend.type_id(id));
    const auto type = info.type;
    auto v = std::make_unique<Vessel>(
        Vessel{id, type, {}, pilot::RoutePilot(*type), {}, {}, summary.sim_time_s, 0.0,
               pilot::ExternalHelm(*type)});
    for (const auto& lane : backend.route_lanes(id)) {
      if (lane.edge_id.empty()) {
        v->path.append_connector(lane.shape);
      } else {
        v->path.append_lane(lane.edge_id, lane.lane_index, lane.speed_limit_mps, lane.shape, lane.width_m);
      }
    }
    const coupling::Placement p = backend.placement(id);
    // SUMO's position is the bow; the model's reference point is midships.
    v->state.heading_rad = core::wrap_two_pi(core::deg_to_rad(p.angle_deg));
    v->state.x_m = p.x_m - 0.5 * type->length_m * std::sin(v->state.heading_rad);
    v->state.y_m = p.y_m - 0.5 * type->length_m * std::cos(v->state.heading_rad);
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
    if (helm_gate) helm_gate->vessel_entered(id, type);
    vessels.emplace(id, std::move(v));
    ++summary.departed;
  };

  EncounterCounter encounters;

  // Real time: paced to the wall clock, outputs stamped with the UTC of the wall clock.
  std::optional<RealTimePacer> pacer;
  if (options.real_time_factor > 0.0) pacer.emplace(options.real_time_factor);
  // SCHED_FIFO and locked memory for the paced thread (and the threads it starts later).
  std::optional<RealTimeHost> real_time_host;
  if (pacer) real_time_host = prepare_real_time_host();

  // The truth of every vessel at the start of a step, copied so that the step's outputs can be
  // written on the worker while the main thread already hands the next positions to SUMO.
  struct VesselSnapshot {
    const Vessel* vessel;  // alive until the worker is waited for (erasing is deferred)
    vessel::VesselState state;
    double cross_track_m;
    std::size_t edge_index;
  };
  std::vector<VesselSnapshot> snapshots;

  auto log_truth = [&](double t) {
    for (const auto& snap : snapshots) {
      const Vessel& v = *snap.vessel;
      const auto& s = snap.state;
      io::TruthRow row;
      row.t_s = t;
      row.id = v.id;
      row.type = v.type->name;
      row.x_m = s.x_m;
      row.y_m = s.y_m;
      if (geo) {
        const core::GeoPoint g = geo->to_geo({s.x_m, s.y_m});
        row.lat_deg = g.lat_deg;
        row.lon_deg = g.lon_deg;
      }
      // Heading and course from true north at the vessel (the model integrates in the grid).
      const double gamma = core::true_north_grid_rad(geo ? &*geo : nullptr, {s.x_m, s.y_m});
      row.heading_deg = core::rad_to_deg(core::grid_to_true_rad(s.heading_rad, gamma));
      row.speed_mps = s.speed_mps;
      row.sog_mps = std::hypot(s.ground_east_mps, s.ground_north_mps);
      row.cog_deg = core::rad_to_deg(core::true_course_rad({s.ground_east_mps, s.ground_north_mps}, gamma));
      row.rot_degps = core::rad_to_deg(s.rot_radps);
      row.rudder_deg = core::rad_to_deg(s.rudder_rad);
      row.rpm = 0.5 * (s.rpm_starboard + s.rpm_port);
      row.cross_track_m = snap.cross_track_m;
      row.edge = v.path.edges().empty() ? "" : v.path.edges()[snap.edge_index].edge_id;
      truth.write(row);
    }
  };

  // Outputs of the step at t from the snapshots: truth log and observers (sensors, AIS, radar).
  double output_s = 0.0;  // written by whichever thread runs write_outputs
  auto write_outputs = [&](double t) {
    const auto start = Clock::now();
    if (t + 1e-9 >= next_truth_t) {
      log_truth(t);
      while (next_truth_t <= t + 1e-9) next_truth_t += scenario.truth_interval_s;
    }
    if (!observers.empty()) {
      vessel::TrafficView view;
      view.t_s = t;
      view.step_s = dt;
      view.utc_s = (pacer ? pacer->start_utc_s() : scenario.start_utc_s) + t;
      view.georeference = geo ? &*geo : nullptr;
      view.environment = &environment;
      view.vessels.reserve(snapshots.size());
      for (const auto& snap : snapshots) view.vessels.push_back({snap.vessel->id, *snap.vessel->type, snap.state});
      for (auto& o : observers) o->on_step(view);
    }
    output_s += seconds_since(start);
  };

  // Pilot and model of one vessel: state at t → state at t + dt. Touches only this vessel, so
  // it may run on the worker thread. Returns false when the vessel reached its destination.
  auto step_vessel = [&](Vessel& v, double t, std::vector<std::string>& model_warnings) {
    if (v.moored_at_s) return t + 1e-9 < *v.moored_at_s + v.dwell_s;  // leaves when the dwell is over
    v.last = v.pilot.steer(v.path, v.state);
    if (v.helm.external()) {
      v.last.orders = v.helm.orders(v.pilot, v.state);
      v.last.arrived = false;  // an external helm decides where the vessel goes
    }
    // A scheduled take-over (read-only here: the helms change only before the step's models).
    if (const pilot::ExternalHelm* scheduled = scheduled_helm.helm(v.id)) {
      v.last.orders = scheduled->orders(v.pilot, v.state);  // wins over TraCI orders
      v.last.arrived = false;
    }
    if (v.last.arrived) {
      if (v.dwell_s <= 0.0) return false;
      v.moored_at_s = t;
      make_fast(v.state);
      return true;
    }
    if (std::hypot(v.state.ground_east_mps, v.state.ground_north_mps) < 0.2) v.waiting_s += dt;
    if (!vessel::advance_vessel(*v.type, v.last.orders, environment, t, dt, scenario.model_substep_s,
                                v.state)) {
      model_warnings.push_back("vessel " + v.id + ": the model step gave a non-finite state at t=" +
                               std::to_string(t) + " s; held in its last valid state");
    }
    if (grounding) v.aground = grounding->touches(*v.type, v.state);
    return true;
  };

  auto next_progress = Clock::now() + std::chrono::seconds(2);
  bool progress_shown = false;  // short runs print no progress line at all
  auto report_progress = [&](double t, bool last) {
    if (options.quiet || (last ? !progress_shown : Clock::now() < next_progress)) return;
    next_progress = Clock::now() + std::chrono::seconds(2);
    progress_shown = true;
    const double wall = seconds_since(wall_start);
    std::fprintf(stderr, "\rvwsim: t = %.0f / %.0f s simulated, %.1fx real time, %zu vessels under way%s",
                 t, duration, wall > 0 ? t / wall : 0.0, vessels.size(), last ? "\n" : "   ");
  };

  StepWorker worker;
  std::vector<std::string> model_warnings;  // from the worker, reported in vessel order
  std::vector<Vessel*> order;               // vessels of this step, in id order
  std::vector<char> under_way;              // per vessel of `order`: false once it arrived
  std::vector<std::string> finished;        // erased once the worker no longer reads them
  double vessels_s = 0.0;
  // Waits for the worker, then settles what it left: warnings, arrived vessels, timings.
  auto join_worker = [&] {
    worker.wait();
    for (const auto& w : model_warnings) warnings.add(w, summary);
    model_warnings.clear();
    for (const auto& id : finished) {
      if (helm_gate) helm_gate->vessel_left(id);
      vessels.erase(id);
    }
    finished.clear();
    summary.timing.vessels_s += std::exchange(vessels_s, 0.0);
    summary.timing.output_s += std::exchange(output_s, 0.0);
  };

  const auto loop_start = Clock::now();
  try {
    while (true) {
      auto t0 = Clock::now();
      const double t = backend.step();
      summary.timing.sumo_step_s += seconds_since(t0);
      join_worker();
      if (pacer && summary.steps == 0) pacer->start(t);  // SUMO's start-up is no lag
      if (pacer) pacer->wait_for(t);
      ++summary.steps;
      summary.sim_time_s = t;

      for (const auto& id : backend.arrived_ids()) {
        // SUMO should never end a vessel we move; if it does, we stop tracking it.
        if (helm_gate) helm_gate->vessel_left(id);
        if (vessels.erase(id)) warnings.add("vessel " + id + " was ended by SUMO, not by its pilot", summary);
      }
      for (const auto& id : backend.departed_ids()) {
        try {
          admit(id);
        } catch (const coupling::BackendError& e) {
          warnings.add(e.what(), summary);
        }
      }
      summary.max_under_way = std::max<long>(summary.max_under_way, static_cast<long>(vessels.size()));

      snapshots.clear();
      order.clear();
      for (auto& [id, v] : vessels) {
        snapshots.push_back({v.get(), v->state, v->last.cross_track_m, v->last.edge_index});
        order.push_back(v.get());
      }

      report_progress(t, false);
      if (t >= duration - 1e-9 || (vessels.empty() && backend.expected_count() == 0)) {
        write_outputs(t);
        break;
      }

      if (!scenario.events.empty()) apply_helm_events(t);
      if (scenario.traci.enabled) {
        t0 = Clock::now();
        for (auto& [id, v] : vessels) {
          try {
            exchange_external_orders(backend, id, *v, t, summary);
          } catch (const coupling::BackendError& e) {
            warnings.add(e.what(), summary);
          }
        }
        summary.timing.traci_s += seconds_since(t0);
      }

      t0 = Clock::now();
      {
        // Keep distance to the vessel ahead; count near misses and collisions. Needs every
        // vessel's state at t, so it runs before the models move any of them.
        std::vector<EncounterVessel> seen;
        seen.reserve(order.size());
        for (Vessel* v : order) {
          const std::size_t e = v->last.edge_index;
          seen.push_back({&v->id, v->type.get(), &v->state, &v->route_edges, &v->edge_lengths_m, e,
                          v->last.along_m - v->path.edges()[e].start_m, &v->path, v->last.along_m,
                          v->last.cross_track_m, v->helm.external()});
        }
        encounters.update(seen, t);
        const auto traffic = behaviours.decide(seen, t, dt);
        for (std::size_t i = 0; i < order.size(); ++i) {
          order[i]->pilot.limit_speed(traffic[i].speed_cap_mps);
          order[i]->pilot.set_track_offset_m(traffic[i].track_offset_m);
        }
      }
      summary.timing.vessels_s += seconds_since(t0);
      summary.timing.vessel_steps += static_cast<long>(order.size());

      // Pilots and models on the worker, vessel by vessel in id order; the main thread hands
      // each vessel's new position to SUMO as soon as it is ready, then steps SUMO while the
      // worker writes this step's outputs. Small runs stay on one thread (a hand-over costs
      // more than their work).
      under_way.assign(order.size(), 1);
      std::atomic<std::size_t> stepped{0};
      auto run_models = [&] {
        const auto start = Clock::now();
        for (std::size_t i = 0; i < order.size(); ++i) {
          under_way[i] = step_vessel(*order[i], t, model_warnings);
          stepped.store(i + 1, std::memory_order_release);
        }
        vessels_s += seconds_since(start);
      };
      const bool parallel = order.size() >= options.parallel_min_vessels;
      if (parallel) {
        worker.start([&, t] {
          run_models();
          write_outputs(t);
        });
      } else {
        write_outputs(t);
        run_models();
      }

      t0 = Clock::now();
      for (std::size_t i = 0; i < order.size(); ++i) {
        while (stepped.load(std::memory_order_acquire) <= i) std::this_thread::yield();
        if (!under_way[i]) continue;
        Vessel& v = *order[i];
        if (v.aground && !v.was_aground) {
          ++summary.groundings;
          if (summary.grounding_events.size() < 100) {
            nlohmann::json e{{"t_s", t + dt}, {"id", v.id}, {"x_m", v.aground->where.x_m},
                                     {"y_m", v.aground->where.y_m}, {"draft_m", v.type->draft_m}};
            e["depth_m"] = v.aground->depth_m ? nlohmann::json(*v.aground->depth_m) : nlohmann::json("land");
            summary.grounding_events.push_back(e);
          }
        }
        v.was_aground = v.aground.has_value();
        const auto& edge = v.path.edges()[v.last.edge_index];
        try {
          const double bow = 0.5 * v.type->length_m;  // SUMO places vessels by the bow
          backend.move(v.id, edge.edge_id, edge.lane_index,
                       v.state.x_m + bow * std::sin(v.state.heading_rad),
                       v.state.y_m + bow * std::cos(v.state.heading_rad),
                       core::rad_to_deg(v.state.heading_rad));
        } catch (const coupling::BackendError& e) {
          warnings.add(e.what(), summary);
        }
      }
      for (std::size_t i = 0; i < order.size(); ++i) {
        if (under_way[i]) continue;
        const Vessel& v = *order[i];
        try {
          backend.remove(v.id);
        } catch (const coupling::BackendError& e) {
          warnings.add(e.what(), summary);
        }
        const double arrived_s = v.moored_at_s.value_or(t);
        summary.trips.push_back({v.id, v.type->name, v.depart_s, arrived_s - v.depart_s, v.waiting_s,
                                 t - arrived_s});
        finished.push_back(v.id);
        ++summary.arrived;
      }
      summary.timing.move_s += seconds_since(t0);
      if (!parallel) join_worker();
    }
    join_worker();
    summary.timing.loop_s = seconds_since(loop_start);
  } catch (const coupling::BackendError& e) {
    summary.error = e.what();
    worker.wait();
  } catch (const core::ConfigError& e) {
    worker.wait();
    // Found only once SUMO runs (e.g. a vType without a library type): report, then fail.
    summary.error = e.what();
    summary.wall_time_s = seconds_since(wall_start);
    write_summary(summary_path, summary);
    throw;
  }
  for (auto& o : observers) {
    o->finish();
    summary.observer_metrics[o->name()] = o->metrics();
  }
  if (summary.steps > 0) report_progress(summary.sim_time_s, true);
  if (pacer) {
    summary.real_time = {pacer->factor(), pacer->start_utc_s(), pacer->max_lag_s(), pacer->mean_lag_s(),
                         static_cast<long>(pacer->late_steps()), pacer->max_work_s(), real_time_host->note};
    release_real_time_host(*real_time_host);
  }
  summary.behaviours = behaviours.counters_json();
  summary.structures = behaviours.structures_json();
  for (const auto& e : scenario.events) {
    const bool reached = e.t_s <= summary.sim_time_s + 1e-9;
    if (!reached) ++summary.events.not_reached;
    // Failures and weather are in force once reached; take-overs count when they applied.
    if (reached && !std::holds_alternative<HelmEvent>(e.what)) ++summary.events.applied;
  }
  summary.events.applied += scheduled_helm.applied();
  summary.events.waiting = scheduled_helm.waiting(summary.sim_time_s);
  for (const auto& m : scheduled_helm.never_applied(summary.sim_time_s)) warnings.add(m, summary);
  if (helm_gate) summary.traci.orders_rejected += helm_gate->refused();  // refused at the TraCI port
  summary.near_misses = encounters.near_misses();
  summary.collisions = encounters.collisions();
  summary.min_hull_clearance_m = encounters.min_clearance_m();
  for (const auto& e : encounters.events()) {
    summary.encounters.push_back({{"t_s", e.t_s}, {"a", e.a}, {"b", e.b},
                                  {"kind", e.collision ? "collision" : "near_miss"}});
  }
  summary.under_way_at_end = 0;
  for (const auto& [id, v] : vessels) ++(v->moored_at_s ? summary.moored_at_end : summary.under_way_at_end);
  summary.truth_rows = truth.rows();
  summary.wall_time_s = seconds_since(wall_start);
  if (summary.error.empty()) {
    truth.finish();
    summary.complete = true;
  }
  write_summary(summary_path, summary);
  return summary;
}

RunSummary run_scenario(const Scenario& scenario, const RunOptions& options) {
  const std::uint64_t seed = options.seed >= 0 ? static_cast<std::uint64_t>(options.seed) : scenario.seed;
  const TraciSettings& traci = scenario.traci;
  // The TraCI port answers a bad vw.* order with a TraCI error, checked against the vessel's type.
  auto helm_gate = std::make_shared<pilot::HelmParameterGate>();
  auto check = [helm_gate](const std::string& id, const std::string& key, const std::string& value) {
    return helm_gate->check(id, key, value);
  };
  std::unique_ptr<coupling::TrafficBackend> backend =
      traci.enabled || traci.gui
          ? coupling::start_traci_server(sumo_arguments(scenario, seed),
                                         {traci.port, traci.enabled ? traci.clients : 0, traci.gui, check})
          : coupling::start_libsumo(sumo_arguments(scenario, seed));
  RunSummary summary = run_on_backend(scenario, options, *backend, helm_gate.get());
  backend->close();
  return summary;
}

}  // namespace vw::scenario
