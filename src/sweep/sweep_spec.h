#pragma once
// A sweep file (format: docs/sweeps.md): a base scenario plus parameters addressed by JSON
// pointer, each a list, a grid or seeded random samples. The cases are the Cartesian product of
// the parameters (the first one varies slowest); each case is one scenario JSON.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace vw::sweep {

struct SweepParameter {
  std::string name;     // column in summary.csv (defaults to the pointer)
  std::string pointer;  // RFC 6901 JSON pointer into the base scenario
  std::vector<nlohmann::json> values;
};

struct SlurmSettings {
  std::string partition;                 // empty: the cluster's default
  std::vector<std::string> sbatch_args;  // passed to sbatch as they are
  double poll_interval_s = 1.0;
};

struct SweepSpec {
  std::string file;           // the sweep file
  std::string base_scenario;  // the base scenario file (absolute)
  // The base scenario with the fixed "set" overrides applied and its file paths made absolute,
  // so that a case scenario written anywhere still finds its network and vessel types.
  nlohmann::json base;
  std::vector<SweepParameter> parameters;
  double timeout_s = 3600.0;  // wall time allowed per run
  SlurmSettings slurm;
};

struct SweepCase {
  std::size_t index = 0;
  std::string id;                      // "run_0007": its folder under DIR/runs/
  std::vector<nlohmann::json> values;  // one per parameter
  nlohmann::json scenario;             // the case's scenario
};

// Throws core::ConfigError naming the sweep file, the JSON path and the fix: unknown keys, a
// pointer that points nowhere in the base scenario, an empty list or grid, a case that is not a
// valid scenario.
SweepSpec read_sweep_file(const std::string& file);
SweepSpec parse_sweep(const std::string& json_text, const std::string& file);

std::vector<SweepCase> expand_sweep(const SweepSpec& spec);

// A swept value as it appears in summary.csv ("0.5", "3", "text").
std::string sweep_value_text(const nlohmann::json& value);

}  // namespace vw::sweep
