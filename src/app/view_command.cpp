#include "app/view_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>

#include "app/stop_signals.h"
#include "app/view_sensors.h"
#include "app/web_run.h"
#include "core/strict_number.h"
#include "io/output_file.h"
#include "scenario/scenario.h"
#include "web/run_replay.h"
#include "web/web_station.h"

namespace vw::app {
namespace {

namespace fs = std::filesystem;

// A run that did not finish is refused: its outputs are NAME.partial and its summary says why.
nlohmann::json finished_run_summary(const fs::path& run_dir) {
  const fs::path summary_file = run_dir / "summary.json";
  std::ifstream in(summary_file);
  if (!in) {
    throw std::invalid_argument(run_dir.string() +
                                ": no summary.json: not the output folder of a vwsim run");
  }
  const nlohmann::json summary = nlohmann::json::parse(in, nullptr, false);
  if (!summary.is_object())
    throw std::invalid_argument(summary_file.string() +
                                ": not JSON (the run is still writing it?)");
  if (summary.value("complete", false) != true) {
    throw std::invalid_argument(
        run_dir.string() + ": the run did not finish (summary.json complete: false" +
        (summary.contains("error") ? ", " + summary["error"].dump() : std::string()) +
        "); vwsim view replays finished runs only: run it again to its end");
  }
  for (const auto& entry : fs::directory_iterator(run_dir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > std::string(io::kPartialSuffix).size() &&
        name.compare(name.size() - std::string(io::kPartialSuffix).size(), std::string::npos,
                     io::kPartialSuffix) == 0) {
      throw std::invalid_argument(run_dir.string() + ": " + name +
                                  " is an unfinished output: another run is writing into this "
                                  "folder, or one was interrupted there; view a finished one");
    }
  }
  return summary;
}

// The run's scenario (its chart, net and vessel types): the one summary.json names, unless
// --scenario gives it (the run was made from another folder).
scenario::Scenario scenario_of_run(const nlohmann::json& summary, const std::string& given) {
  const std::string named = given.empty() ? summary.value("scenario", std::string()) : given;
  if (named == "<embedded default>") return scenario::default_scenario();
  if (named.empty() || !fs::exists(named)) {
    std::fprintf(stderr,
                 "vwsim view: warning: the run's scenario '%s' is not found from here: no chart "
                 "and the library's vessel sizes only (give it with --scenario FILE)\n",
                 named.c_str());
    scenario::Scenario none;  // no net, no world file, the library's types
    none.name = named;
    return none;
  }
  return scenario::read_scenario_file(named);
}

}  // namespace

int view_command(const std::vector<std::string>& args) {
  std::string run_dir, scenario_file;
  int port = 0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw std::invalid_argument(a + " needs a value");
      return args[++i];
    };
    if (a == "--web") {
      const double p = core::parse_cli_number(a, value());
      if (p < 0 || p > 65535 || p != static_cast<double>(static_cast<int>(p)))
        throw std::invalid_argument("--web must be a whole number from 0 to 65535");
      port = static_cast<int>(p);
    } else if (a == "--scenario") {
      scenario_file = value();
    } else if (a.rfind("--", 0) == 0) {
      throw std::invalid_argument("unknown option " + a);
    } else if (run_dir.empty()) {
      run_dir = a;
    } else {
      throw std::invalid_argument("more than one RUN_DIR given: " + run_dir + ", " + a);
    }
  }
  if (run_dir.empty()) throw std::invalid_argument("vwsim view needs RUN_DIR");
  const nlohmann::json summary = finished_run_summary(run_dir);
  const scenario::Scenario scenario = scenario_of_run(summary, scenario_file);

  const vessel::VesselLibrary library = scenario::vessel_library_of(scenario);
  double start_utc_s = scenario.start_utc_s;
  if (summary.contains("real_time")) start_utc_s = summary["real_time"].value("start_utc_s", 0.0);
  auto replay = std::make_shared<const web::RunReplay>(
      (fs::path(run_dir) / "truth.csv").string(),
      [&library](const std::string& name) { return library.find(name); }, start_utc_s);
  if (replay->times_s().empty())
    throw std::invalid_argument(run_dir + "/truth.csv: no rows: the run had no vessel to show");

  web::WebStationSettings settings;
  settings.address = scenario.web.bind_address;
  settings.port = port;
  add_chart_layers(scenario, settings);
  settings.scenario_name = scenario.name + " (replay of " + run_dir + ")";
  settings.replay = replay;
  settings.sensor_replay = sensor_replay_of(run_dir, scenario, *replay, start_utc_s);
  web::WebStation station(std::move(settings));
  const std::string url = station.url().substr(0, station.url().find('?'));
  std::fprintf(stderr,
               "vwsim view: %s: %zu truth rows, t = %.0f … %.0f s, read-only at %s (Ctrl-C ends)\n",
               run_dir.c_str(), replay->rows(), replay->times_s().front(), replay->times_s().back(),
               url.c_str());
  install_stop_signals();
  while (stop_signal().load() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  station.stop();
  return 0;
}

}  // namespace vw::app
