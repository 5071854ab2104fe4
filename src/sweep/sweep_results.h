#pragma once
// The results of a sweep: each run's folder DIR/runs/<id>/ holds scenario.json, the run's
// outputs, stdout.txt/stderr.txt and exit_status (written by whoever ran it: the local pool or
// the Slurm task script). This file reads them back into one summary.csv.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sweep/sweep_spec.h"

namespace vw::sweep {

enum class RunStatus { ok, failed, timeout };
const char* to_string(RunStatus status);

struct RunOutcome {
  RunStatus status = RunStatus::failed;
  std::string error;       // empty when ok
  nlohmann::json summary;  // the run's summary.json, null when there is none
};

// A run is finished (kept on resume) when its summary.json is complete and its scenario.json is
// the one the sweep would write now (a changed sweep file reruns the changed cases).
bool run_is_finished(const std::string& run_dir, const std::string& scenario_text);

// The exit status line every runner writes to RUN_DIR/exit_status: "exit N", "signal N" or
// "timeout".
void write_exit_status(const std::string& run_dir, const std::string& status);

RunOutcome read_run_outcome(const std::string& run_dir, double timeout_s);

// One row per case: run, the swept values, status, error, metrics. Only deterministic figures
// (no wall times), so equal runs give byte-identical summaries whatever ran them.
void write_summary_csv(const std::string& path, const SweepSpec& spec,
                       const std::vector<SweepCase>& cases,
                       const std::vector<RunOutcome>& outcomes);

}  // namespace vw::sweep
