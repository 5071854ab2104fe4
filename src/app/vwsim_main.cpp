// vwsim: the Virtual Waterway simulator's command line.
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/demand_command.h"
#include "app/maneuver_command.h"
#include "app/report_command.h"
#include "app/score_command.h"
#include "app/stop_signals.h"
#include "app/sweep_command.h"
#include "app/view_command.h"
#include "app/web_run.h"
#include "core/config_error.h"
#include "core/strict_number.h"
#include "coupling/traffic_backend.h"
#include "scenario/scenario.h"
#include "scenario/simulation_run.h"

namespace {

const char* const kUsage =
    "usage: vwsim run [SCENARIO.json] [--out DIR] [--duration S] [--seed N] [--quiet]\n"
    "                 [--real-time [FACTOR]] [--traci-port P] [--traci-clients N]\n"
    "                 [--traci-wait S] [--traci-timeout S] [--gui]\n"
    "                 [--threads 1|2] [--web PORT]\n"
    "  Runs a scenario (the embedded default when none is given) and writes\n"
    "  DIR/truth.csv and DIR/summary.json (DIR defaults to vw-out/<scenario name>).\n"
    "  --real-time paces the run to the wall clock (FACTOR simulated s per wall s, default 1)\n"
    "  and stamps outputs with the real UTC.\n"
    "  --traci-port serves TraCI on port P to N external clients (default 1) that can take\n"
    "  the helm of any vessel (docs/traci.md), waiting S seconds for them (default 60);\n"
    "  --traci-timeout drops a client the run has waited S seconds for (default 60);\n"
    "  --gui shows the run in sumo-gui.\n"
    "  --threads 1 keeps the whole step on one thread; 2 always runs pilots, models and outputs\n"
    "  beside SUMO's calls (default: from 64 vessels under way on). Outputs are the same.\n"
    "  --web serves the live picture and an instructor's helm in the browser on\n"
    "  127.0.0.1:PORT (0: a free port), in real time unless --real-time says otherwise;\n"
    "  the URL with its token is printed (docs/web-station.md).\n"
    "  Outputs are written as NAME.partial and renamed when the run completes. SIGTERM, SIGINT\n"
    "  or SIGHUP end the run after its step (summary.json \"complete\": false). Exit status:\n"
    "  0 complete, 1 error or incomplete, 2 bad command line, 128+N stopped by signal N.\n"
    "usage: vwsim sweep SWEEP.json --out DIR [--jobs N] [--backend local|slurm] [--timeout S]\n"
    "                   [--quiet]\n"
    "  Runs every case of a sweep (docs/sweeps.md) as its own vwsim run, N at a time, resuming\n"
    "  finished runs, and writes DIR/summary.csv. Exit status 1 when some runs failed.\n"
    "usage: vwsim report DIR\n"
    "  Draws PNG plots of a run or a sweep directory into DIR/report/.\n"
    "usage: vwsim score RUN_DIR --tracks FILE... [--out DIR] [--scenario FILE] [--gate M]\n"
    "                   [--coverage auto|all|radar|ais|radar+ais] [--coverage-area GEOJSON]\n"
    "                   [--areas GEOJSON] [--own-ship VESSEL] [--no-plots] ...\n"
    "  Scores a tracker's tracks (CSV, NMEA TTM/TLL, ASTERIX CAT010/062 pcap) against the run's\n"
    "  truth into DIR/score.json and plots (default RUN_DIR/score/; docs/score.md).\n"
    "usage: vwsim view RUN_DIR [--web PORT] [--scenario FILE]\n"
    "  Replays a finished run in the browser station's page with a time slider, read-only,\n"
    "  on 127.0.0.1:PORT (default 0: a free port; docs/web-station.md).\n"
    "usage: vwsim demand OD.json --out ROUTES.rou.xml [--seed N]\n"
    "  Turns an origin-destination table (docs/demand.md) into SUMO routes with duarouter.\n"
    "usage: vwsim maneuver --vessel NAME | --vessel-file FILE [--test turn|zigzag|step] ...\n"
    "  Runs an IMO standard manoeuvre and prints a JSON summary (vwsim maneuver --help).\n";

int usage_error(const std::string& message) {
  std::fprintf(stderr, "vwsim: %s\n%s", message.c_str(), kUsage);
  return 2;
}

int run_command(const std::vector<std::string>& args) {
  std::string scenario_file;
  vw::scenario::RunOptions options;
  std::optional<int> traci_port;
  std::optional<int> traci_clients;
  std::optional<double> traci_wait_s;
  std::optional<double> traci_timeout_s;
  bool gui = false;
  std::optional<int> web_port;
  bool real_time_given = false;
  auto whole_number = [](const std::string& flag, double v, double low, double high) {
    if (v < low || v > high || v != static_cast<double>(static_cast<long long>(v))) {
      throw std::invalid_argument(flag + " must be a whole number from " +
                                  std::to_string(static_cast<long long>(low)) + " to " +
                                  std::to_string(static_cast<long long>(high)));
    }
    return static_cast<int>(v);
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw std::invalid_argument(a + " needs a value");
      return args[++i];
    };
    if (a == "--out") {
      options.out_dir = value();
    } else if (a == "--duration") {
      options.duration_s = vw::core::parse_cli_number(a, value());
      // The scenario's own bound (docs/scenario.md, time.duration_s): a year of simulated time.
      if (!(options.duration_s > 0 && options.duration_s <= 366.0 * 86400.0))
        throw std::invalid_argument("--duration must be > 0 and at most a year (31622400 s)");
    } else if (a == "--seed") {
      const double seed = vw::core::parse_cli_number(a, value());
      if (seed < 0 || seed != static_cast<double>(static_cast<long long>(seed))) {
        throw std::invalid_argument("--seed must be a non-negative whole number");
      }
      options.seed = static_cast<std::int64_t>(seed);
    } else if (a == "--quiet") {
      options.quiet = true;
    } else if (a == "--real-time") {
      real_time_given = true;
      options.real_time_factor = 1.0;
      if (i + 1 < args.size() && !args[i + 1].empty() &&
          (std::isdigit(static_cast<unsigned char>(args[i + 1][0])) || args[i + 1][0] == '.')) {
        options.real_time_factor = vw::core::parse_cli_number(a, args[++i]);
        if (!(options.real_time_factor > 0))
          throw std::invalid_argument("--real-time FACTOR must be > 0");
      }
    } else if (a == "--traci-port") {
      traci_port = whole_number(a, vw::core::parse_cli_number(a, value()), 1, 65535);
    } else if (a == "--traci-clients") {
      traci_clients = whole_number(a, vw::core::parse_cli_number(a, value()), 0, 64);
    } else if (a == "--traci-wait") {
      traci_wait_s = vw::core::parse_cli_number(a, value());
      if (!(*traci_wait_s > 0.0 && *traci_wait_s <= vw::scenario::kMaxTraciWaitS))
        throw std::invalid_argument("--traci-wait must be a number of seconds above 0, at most " +
                                    std::to_string(static_cast<int>(vw::scenario::kMaxTraciWaitS)));
    } else if (a == "--traci-timeout") {
      traci_timeout_s = vw::core::parse_cli_number(a, value());
      if (!(*traci_timeout_s >= vw::scenario::kMinTraciClientTimeoutS &&
            *traci_timeout_s <= vw::scenario::kMaxTraciClientTimeoutS))
        throw std::invalid_argument(
            "--traci-timeout must be a number of seconds from 0.5 to " +
            std::to_string(static_cast<int>(vw::scenario::kMaxTraciClientTimeoutS)));
    } else if (a == "--web") {
      web_port = whole_number(a, vw::core::parse_cli_number(a, value()), 0, 65535);
    } else if (a == "--gui") {
      gui = true;
    } else if (a == "--threads") {
      options.parallel_min_vessels =
          whole_number(a, vw::core::parse_cli_number(a, value()), 1, 2) == 1 ? SIZE_MAX : 1;
    } else if (a.rfind("--", 0) == 0) {
      throw std::invalid_argument("unknown option " + a);
    } else if (scenario_file.empty()) {
      scenario_file = a;
    } else {
      throw std::invalid_argument("more than one scenario given: " + scenario_file + ", " + a);
    }
  }
  vw::scenario::Scenario scenario = scenario_file.empty()
                                        ? vw::scenario::default_scenario()
                                        : vw::scenario::read_scenario_file(scenario_file);
  if (traci_port || traci_clients || traci_wait_s || traci_timeout_s) scenario.traci.enabled = true;
  if (traci_wait_s) scenario.traci.wait_for_client_s = *traci_wait_s;
  if (traci_timeout_s) scenario.traci.client_timeout_s = *traci_timeout_s;
  if (traci_port) scenario.traci.port = *traci_port;
  if (traci_clients) scenario.traci.clients = *traci_clients;
  if (gui) scenario.traci.gui = true;
  if (options.out_dir.empty()) options.out_dir = "vw-out/" + scenario.name;
  if (!options.quiet) {
    std::fprintf(stderr, "vwsim: running %s (%s) into %s\n", scenario.name.c_str(),
                 scenario.file.empty() ? "embedded default" : scenario.file.c_str(),
                 options.out_dir.c_str());
  }
  // A picture to watch goes at the pace of the wall clock unless asked otherwise.
  if (web_port && !real_time_given) options.real_time_factor = 1.0;
  std::unique_ptr<vw::web::WebStation> web_station;
  const bool out_dir_existed = std::filesystem::exists(options.out_dir);
  if (web_port) {
    web_station =
        vw::app::start_web_station(scenario, *web_port, options.out_dir, options.real_time_factor);
    options.web_station = web_station.get();
  }
  vw::app::install_stop_signals();
  options.stop_signal = &vw::app::stop_signal();
  vw::scenario::RunSummary summary;
  try {
    summary = vw::scenario::run_scenario(scenario, options);
  } catch (const vw::core::ConfigError&) {
    if (web_station) vw::app::remove_web_token(options.out_dir, !out_dir_existed);
    throw;
  }
  const auto out = std::filesystem::absolute(options.out_dir).string();
  if (!summary.complete) {
    std::fprintf(stderr, "vwsim: run %s: %s\n  partial results (NAME.partial) in %s\n",
                 summary.stop_signal ? "stopped" : "failed", summary.error.c_str(), out.c_str());
    return summary.stop_signal ? 128 + summary.stop_signal : 1;
  }
  std::printf(
      "vwsim: %s done: %.0f s simulated in %.2f s wall, %ld vessels departed, %ld arrived, "
      "max %ld under way, %ld warnings\n  results: %s/truth.csv, %s/summary.json\n",
      scenario.name.c_str(), summary.sim_time_s, summary.wall_time_s, summary.departed,
      summary.arrived, summary.max_under_way, summary.warnings, out.c_str(), out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  try {
    if (command == "run") return run_command(args);
    if (command == "sweep") return vw::app::sweep_command(args);
    if (command == "report") return vw::app::report_command(args);
    if (command == "score") return vw::app::score_command(args);
    if (command == "view") return vw::app::view_command(args);
    if (command == "maneuver") return vw::app::maneuver_command(args);
    if (command == "demand") return vw::app::demand_command(args);
    return usage_error("unknown command '" + command + "'");
  } catch (const vw::core::ConfigError& e) {
    std::fprintf(stderr, "vwsim: configuration error: %s\n", e.what());
    return 1;
  } catch (const vw::coupling::BackendError& e) {
    std::fprintf(stderr, "vwsim: SUMO/TraCI error: %s\n", e.what());
    return 1;
  } catch (const std::invalid_argument& e) {
    return usage_error(e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vwsim: error: %s\n", e.what());
    return 1;
  }
}
