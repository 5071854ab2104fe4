#include "scenario/simulation_run.h"

#include <memory>
#include <string>

#include "core/config_error.h"
#include "scenario/run_loop.h"

namespace vw::scenario {

std::vector<std::string> sumo_arguments(const Scenario& s, std::uint64_t seed) {
  std::vector<std::string> args;
  if (!s.sumo.config_file.empty()) {
    args = {"-c", s.sumo.config_file};
  } else {
    std::string routes;
    for (const auto& r : s.sumo.route_files) routes += (routes.empty() ? "" : ",") + r;
    args = {"--net-file", s.sumo.net_file, "--route-files", routes};
  }
  // SUMO's own step: the model's, or a whole multiple of it (time.sumo_step_s).
  const int multiple = sumo_step_multiple_of(s);
  const double sumo_step_s = multiple == 1 ? s.step_length_s : multiple * s.step_length_s;
  const std::vector<std::string> fixed{
      "--step-length", std::to_string(sumo_step_s), "--seed", std::to_string(seed),
      // Ships must never be teleported: our model, not SUMO, moves them.
      "--time-to-teleport", "-1", "--no-step-log", "true", "--no-warnings", "true",
      "--collision.action", "none"};
  args.insert(args.end(), fixed.begin(), fixed.end());
  args.insert(args.end(), s.sumo.extra_args.begin(), s.sumo.extra_args.end());
  return args;
}

RunSummary run_on_backend(const Scenario& scenario, const RunOptions& options,
                          coupling::TrafficBackend& backend, pilot::HelmParameterGate* helm_gate) {
  RunLoop run(scenario, options, backend, helm_gate);
  return run.run();
}

RunSummary run_scenario(const Scenario& scenario, const RunOptions& options) {
  const std::uint64_t seed =
      options.seed >= 0 ? static_cast<std::uint64_t>(options.seed) : scenario.seed;
  const TraciSettings& traci = scenario.traci;
  // The TraCI port answers a bad vw.* order with a TraCI error, checked against the vessel's type.
  auto helm_gate = std::make_shared<pilot::HelmParameterGate>();
  auto check = [helm_gate](const std::string& id, const std::string& key,
                           const std::string& value) { return helm_gate->check(id, key, value); };
  std::unique_ptr<coupling::TrafficBackend> backend;
  try {
    backend = traci.enabled || traci.gui
                  ? coupling::start_traci_server(
                        sumo_arguments(scenario, seed),
                        {traci.port, traci.enabled ? traci.clients : 0, traci.gui, check,
                         traci.wait_for_client_s, traci.client_timeout_s})
                  : coupling::start_libsumo(sumo_arguments(scenario, seed));
  } catch (const coupling::NoClientError&) {
    throw;  // the clients' fault, not the scenario's: its message says what to do
  } catch (const coupling::BackendError& e) {
    // SUMO's own message names its option or file, not where the scenario gave it.
    throw core::ConfigError(
        scenario.file.empty() ? "<embedded default>" : scenario.file, "/sumo",
        std::string("SUMO did not start: ") + e.what(),
        "check the files /sumo names and SUMO's options in /sumo/extra_args" +
            std::string(traci.enabled ? " (and that /traci/port is free)" : ""));
  }
  RunSummary summary = run_on_backend(scenario, options, *backend, helm_gate.get());
  backend->close();
  return summary;
}

}  // namespace vw::scenario
