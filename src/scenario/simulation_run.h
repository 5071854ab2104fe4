#pragma once
// One run of a scenario: SUMO steps the traffic, every vessel is moved by its pilot and the
// Nomoto model, and the truth is logged (docs/architecture.md, "One simulation step").
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "coupling/traffic_backend.h"
#include "pilot/helm_parameter_gate.h"
#include "scenario/run_summary.h"
#include "scenario/scenario.h"

namespace vw::web {
class WebStation;
}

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
  // The browser station of --web (src/web): shown every step's picture, its helm orders applied
  // as TraCI's are. Null: none.
  web::WebStation* web_station = nullptr;
  // When it becomes non-zero (a signal handler stores the signal's number), the run ends after its
  // current step: outputs flushed but left as NAME.partial, summary.json "complete": false.
  const std::atomic<int>* stop_signal = nullptr;
  // SUMO's own step may carry a vessel while its position stays within this of the model's
  // (coupling/hand_over_rule.h); 0: every vessel is handed over at every step.
  double hand_over_tolerance_m = 2.0;
};

// Runs with SUMO in-process (libsumo). Writes OUT/truth.csv and OUT/summary.json.
// Configuration errors throw core::ConfigError before anything is written; SUMO refusing its
// files or options is reported as a ConfigError on /sumo.
RunSummary run_scenario(const Scenario& scenario, const RunOptions& options);

// The SUMO command line a scenario asks for (without the program name).
std::vector<std::string> sumo_arguments(const Scenario& scenario, std::uint64_t seed);

// The run itself on a started backend (tests use a fake).
// `helm_gate`, when given, learns every vessel's type as it enters (the TraCI port checks
// orders against it) and forgets it when it leaves.
RunSummary run_on_backend(const Scenario& scenario, const RunOptions& options,
                          coupling::TrafficBackend& backend,
                          pilot::HelmParameterGate* helm_gate = nullptr);

}  // namespace vw::scenario
