#include "app/sweep_command.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/strict_number.h"
#include "sweep/sweep_local.h"
#include "sweep/sweep_results.h"
#include "sweep/sweep_slurm.h"
#include "sweep/sweep_spec.h"

namespace vw::app {
namespace {

namespace fs = std::filesystem;
using namespace vw::sweep;

// What `vwsim report` needs to know about the sweep: which columns are parameters.
void write_sweep_description(const fs::path& path, const SweepSpec& spec, std::size_t runs) {
  nlohmann::ordered_json j;
  j["sweep_file"] = fs::absolute(spec.file).string();
  j["base_scenario"] = spec.base_scenario;
  j["runs"] = runs;
  j["parameters"] = nlohmann::json::array();
  for (const auto& p : spec.parameters) {
    j["parameters"].push_back({{"name", p.name}, {"pointer", p.pointer}, {"values", p.values}});
  }
  std::ofstream(path) << j.dump(2) << "\n";
}

}  // namespace

int sweep_command(const std::vector<std::string>& args) {
  std::string sweep_file, out_dir, backend = "local";
  BackendOptions options;
  double timeout_s = -1.0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw std::invalid_argument(a + " needs a value");
      return args[++i];
    };
    if (a == "--out") {
      out_dir = value();
    } else if (a == "--jobs") {
      const double n = vw::core::parse_cli_number(a, value());
      if (n < 1 || n != static_cast<double>(static_cast<int>(n)))
        throw std::invalid_argument("--jobs must be a whole number >= 1");
      options.jobs = static_cast<int>(n);
    } else if (a == "--backend") {
      backend = value();
      if (backend != "local" && backend != "slurm")
        throw std::invalid_argument("--backend must be local or slurm");
    } else if (a == "--timeout") {
      timeout_s = vw::core::parse_cli_number(a, value());
      if (!(timeout_s > 0)) throw std::invalid_argument("--timeout must be > 0");
    } else if (a == "--quiet") {
      options.quiet = true;
    } else if (a.rfind("--", 0) == 0) {
      throw std::invalid_argument("unknown option " + a);
    } else if (sweep_file.empty()) {
      sweep_file = a;
    } else {
      throw std::invalid_argument("more than one sweep file given: " + sweep_file + ", " + a);
    }
  }
  if (sweep_file.empty()) throw std::invalid_argument("vwsim sweep needs a sweep file");
  if (out_dir.empty()) throw std::invalid_argument("vwsim sweep needs --out DIR");

  const SweepSpec spec = read_sweep_file(sweep_file);
  const std::vector<SweepCase> cases = expand_sweep(spec);
  options.timeout_s = timeout_s > 0 ? timeout_s : spec.timeout_s;
  options.vwsim = fs::read_symlink("/proc/self/exe").string();
  fs::create_directories(fs::path(out_dir) / "runs");
  write_sweep_description(fs::path(out_dir) / "sweep.json", spec, cases.size());
  install_sweep_interrupt_handlers();

  bool completed = true;
  if (backend == "slurm") {
    // A job of an interrupted earlier call is collected rather than submitted twice.
    if (const std::string job = active_slurm_job(out_dir); !job.empty()) {
      if (!options.quiet)
        std::fprintf(stderr, "vwsim: waiting for the earlier Slurm job %s\n", job.c_str());
      SweepProgress earlier(cases.size(), 0, options.quiet);
      completed = wait_for_slurm_job(job, out_dir, spec.slurm, earlier);
    }
  }

  std::vector<PendingRun> pending;
  std::size_t kept = 0;
  for (const auto& c : cases) {
    const fs::path dir = fs::path(out_dir) / "runs" / c.id;
    const std::string text = c.scenario.dump(2) + "\n";
    if (run_is_finished(dir.string(), text)) {
      ++kept;
      continue;
    }
    fs::create_directories(dir);
    fs::remove(dir / "summary.json");
    fs::remove(dir / "exit_status");
    std::ofstream(dir / "scenario.json") << text;
    pending.push_back(
        {c.id, fs::absolute(dir).string(), fs::absolute(dir / "scenario.json").string()});
  }
  if (!options.quiet) {
    std::fprintf(
        stderr, "vwsim: sweep %s: %zu runs, %zu kept from before, %zu to run (%s, %d at a time)\n",
        sweep_file.c_str(), cases.size(), kept, pending.size(), backend.c_str(), options.jobs);
  }
  if (completed) {
    SweepProgress progress(cases.size(), kept, options.quiet);
    completed = backend == "slurm"
                    ? run_sweep_on_slurm(pending, out_dir, options, spec.slurm, progress)
                    : run_sweep_locally(pending, options, progress);
  }

  std::vector<RunOutcome> outcomes;
  std::size_t ok = 0, failed = 0, timed_out = 0;
  for (const auto& c : cases) {
    outcomes.push_back(
        read_run_outcome((fs::path(out_dir) / "runs" / c.id).string(), options.timeout_s));
    const RunStatus s = outcomes.back().status;
    (s == RunStatus::ok ? ok : s == RunStatus::timeout ? timed_out : failed) += 1;
  }
  const std::string csv = (fs::path(out_dir) / "summary.csv").string();
  write_summary_csv(csv, spec, cases, outcomes);
  std::printf("vwsim: sweep %s: %zu runs: %zu ok, %zu failed, %zu timed out%s\n  summary: %s\n",
              completed ? "done" : "interrupted", cases.size(), ok, failed, timed_out,
              completed ? "" : " (run the same command again to resume)", csv.c_str());
  if (!completed) return 130;
  return ok == cases.size() ? 0 : 1;
}

}  // namespace vw::app
