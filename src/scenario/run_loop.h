#pragma once
// The run loop as its stages (docs/architecture.md, "One simulation step"). One object per run:
// the constructor prepares the run (checks, library, environment, outputs), run() steps it to
// the end and writes summary.json. Each stage is a method, called in step order by
// run_steps(); they share the run's state through the members below, not through lambdas.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/geodesy.h"
#include "coupling/hand_over_rule.h"
#include "coupling/traffic_backend.h"
#include "io/output_file.h"
#include "io/truth_csv_writer.h"
#include "pilot/helm_parameter_gate.h"
#include "pilot/route_turn_check.h"
#include "scenario/departure_check.h"
#include "scenario/grounding_check.h"
#include "scenario/real_time_pacer.h"
#include "scenario/real_time_priority.h"
#include "scenario/run_summary.h"
#include "scenario/run_warnings.h"
#include "scenario/scenario.h"
#include "scenario/scheduled_helm.h"
#include "scenario/simulation_run.h"
#include "scenario/step_worker.h"
#include "scenario/sumo_vessel_types.h"
#include "scenario/vessel.h"
#include "traffic/traffic_behaviours.h"
#include "traffic/traffic_encounters.h"
#include "vessel/traffic_view.h"
#include "vessel/vessel_library.h"
#include "web/instructor_desk.h"
#include "world/environment.h"

namespace vw::scenario {

class RunLoop {
 public:
  // Configuration errors (core::ConfigError) are thrown here, before the first step.
  RunLoop(const Scenario& scenario, const RunOptions& options, coupling::TrafficBackend& backend,
          pilot::HelmParameterGate* helm_gate);
  RunLoop(const RunLoop&) = delete;
  RunLoop& operator=(const RunLoop&) = delete;

  // Steps the run to its end; returns (and writes) its summary.
  RunSummary run();

 private:
  using Clock = std::chrono::steady_clock;

  // The truth of one vessel at the start of a step, copied so that the step's outputs can be
  // written on the worker while the main thread already hands the next positions to SUMO.
  struct VesselSnapshot {
    const Vessel* vessel;  // alive until the worker is waited for (erasing is deferred)
    vessel::VesselState state;
    double cross_track_m;
    std::size_t edge_index;
  };

  // Preparation, called by the constructor.
  void prepare();
  void load_vessel_library();
  void open_outputs();
  void remove_what_setup_created();
  void load_grounding_chart();
  void load_departure_check();

  // The steps, in the order run_steps() calls them.
  void run_steps();
  double step_sumo();       // 1. SUMO steps; the worker's last step is settled
  void admit_departures();  // 2. SUMO's departures become vessels
  void take_snapshot();     // 3. every vessel's state at t
  void publish_to_web(double t_s);
  bool run_is_over(double t_s) const;
  // Whether the next step_sumo() steps SUMO (SUMO steps once every sumo_step_multiple_ steps).
  bool sumo_steps_next() const;
  bool stop_requested();               // a signal asked the run to end after this step
  void decide_serially(double t_s);    // 4. events, client orders, helms, behaviours
  void take_web_requests(double t_s);  // the instructor's events and new vessels
  void add_event(ScenarioEvent event, const std::string& from);
  void add_vessel(const web::VesselRequest& request, double t_s);
  void apply_scheduled_helm_events(double t_s);
  void exchange_client_orders(double t_s);
  void choose_helms();
  void decide_traffic(double t_s);
  // The traffic decisions for `vessels` at t with the given behaviours' and counter's state.
  std::vector<traffic::TrafficOrder> decide_traffic_with(traffic::TrafficBehaviours& behaviours,
                                                         traffic::EncounterCounter& encounters,
                                                         const std::vector<Vessel*>& vessels,
                                                         double t_s) const;
  bool may_decide_ahead() const;
  void decide_ahead(double t_s);       // on the worker, while SUMO steps
  bool step_vessels(double t_s);       // 5. pilots, models and outputs (maybe on the worker)
  void hand_over_to_sumo(double t_s);  // 6. new positions into SUMO, arrivals out
  void settle_step();                  //    the worker's results: warnings, arrivals, times
  void finish();                       // 7. observers, counters, summary.json
  void close_outputs();

  // Pieces of the stages.
  void admit(const std::string& id);
  bool step_vessel(Vessel& v, double t_s);  // false: it reached its destination
  void run_models(double t_s);
  void write_outputs(double t_s);
  void log_truth(double t_s);
  void count_grounding(Vessel& v, double t_s);
  bool needs_hand_over(Vessel& v);
  bool near_route_ends_or_lane_edge(Vessel& v) const;
  bool near_departure(const Vessel& v) const;
  bool near_route_end_or_lane_edge(const Vessel& v) const;
  void move_in_sumo(Vessel& v);
  void end_trip(const Vessel& v, double t_s);
  void report_progress(double t_s, bool last);
  void count_events();
  void count_encounters();

  const Scenario& scenario_;
  const RunOptions& options_;
  coupling::TrafficBackend& backend_;
  pilot::HelmParameterGate* helm_gate_;  // may be null

  const Clock::time_point wall_start_;
  // Every output file of the run: NAME.partial until finish() renames them all (io/output_file.h).
  io::RunOutputs outputs_;
  std::string created_out_dir_;  // the topmost folder setup created ("" when --out existed)
  RunSummary summary_;
  RunWarnings warnings_;
  double duration_s_ = 0.0;
  double model_dt_s_ = 0.0;
  // SUMO's own step, a whole multiple of the model's (time.sumo_step_s): the hand-overs and
  // SUMO's departures happen once per SUMO step (docs/scenario.md, "time").
  int sumo_step_multiple_ = 1;
  double sumo_dt_s_ = 0.0;
  double sumo_time_s_ = 0.0;  // SUMO's time after its last step
  bool sumo_stepped_ = true;  // at the start of this step
  std::string summary_path_;

  // Prepared before the first step.
  traffic::TrafficBehaviours behaviours_;
  vessel::VesselLibrary library_;
  world::Environment base_environment_;  // before the events: added events rebuild from it
  world::Environment environment_;
  std::vector<ScenarioEvent> added_events_;  // from the web station, in the order added
  std::optional<core::NetGeoreference> geo_;
  std::optional<io::TruthCsvWriter> truth_;
  std::vector<std::unique_ptr<vessel::StepObserver>> observers_;
  std::optional<GroundingCheck> grounding_;
  DepartureCheck departure_check_;  // the net's depths and clearances against each route
  // Each route and type's turns, checked once a run (vessels share routes and types).
  pilot::TurnCheckMemo turn_check_;
  ScheduledHelm scheduled_helm_;
  std::optional<SumoVesselTypes> vessel_types_;
  traffic::EncounterCounter encounters_;
  std::optional<RealTimePacer> pacer_;
  std::optional<RealTimeHost> real_time_host_;

  // The vessels under way, ordered by id: deterministic outputs.
  std::map<std::string, std::unique_ptr<Vessel>> vessels_;

  // Per step.
  std::vector<VesselSnapshot> snapshots_;
  std::vector<Vessel*> order_;   // vessels of this step, in id order
  std::vector<char> under_way_;  // per vessel of order_: false once it arrived
  coupling::HandOverSettings hand_over_;
  std::atomic<std::size_t> stepped_{0};      // vessels of order_ the models are done with
  std::vector<std::string> finished_;        // erased once the worker no longer reads them
  std::vector<std::string> model_warnings_;  // from the worker, reported in vessel order

  // The next step's traffic decisions, taken on the worker after its models, while the main
  // thread hands over and SUMO steps: the decisions read only the vessels' states, pilot
  // outputs, routes and client helms and the visibility at t, which nothing changes between the
  // models and the next step unless SUMO adds or ends a vessel or a client gives orders. They are
  // taken on copies of the behaviours' and the counter's state, which decide_traffic takes up only
  // when the next step has the same vessels and time; otherwise it decides on the main thread as
  // before (docs/performance.md, "The traffic decisions ahead").
  struct DecisionsAhead {
    traffic::TrafficBehaviours behaviours;  // behaviours_ after the decisions
    traffic::EncounterCounter encounters;   // encounters_ after them
    std::vector<traffic::TrafficOrder> orders;
    std::vector<Vessel*> vessels;  // the vessels still under way, in id order
    double t_s = 0.0;              // the next step's time
    double took_s = 0.0;
    bool ready = false;  // written by the worker, read once it was waited for
  };
  DecisionsAhead ahead_;
  StepWorker worker_;  // declared after ahead_, which its jobs fill: joined before it goes
  double next_truth_t_s_ = 0.0;
  double output_s_ = 0.0;   // written by whichever thread runs write_outputs
  double vessels_s_ = 0.0;  // written by whichever thread runs the models

  Clock::time_point next_progress_;
  bool progress_shown_ = false;  // short runs print no progress line at all
};

}  // namespace vw::scenario
