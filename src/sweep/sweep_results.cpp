#include "sweep/sweep_results.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace vw::sweep {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return "";
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

json read_json(const fs::path& p) {
  const std::string text = slurp(p);
  if (text.empty()) return nullptr;
  try {
    return json::parse(text);
  } catch (const json::exception&) {
    return nullptr;
  }
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

std::string last_line(const std::string& text) {
  std::istringstream in(text);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!trim(line).empty()) last = trim(line);
  }
  return last;
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return q + "\"";
}

// Numeric leaves of the observers' metrics, as "observers.<name>.<key>".
void flatten(const json& j, const std::string& prefix, std::map<std::string, std::string>& out) {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) flatten(v, prefix + "." + k, out);
  } else if (j.is_number() || j.is_boolean()) {
    out[prefix] = j.dump();
  }
}

// The fixed metric columns: summary.json pointer → column.
const std::vector<std::pair<std::string, std::string>>& metric_columns() {
  static const std::vector<std::pair<std::string, std::string>> columns{
      {"/sim_time_s", "sim_time_s"},
      {"/steps", "steps"},
      {"/vessels_departed", "vessels_departed"},
      {"/vessels_arrived", "vessels_arrived"},
      {"/vessels_under_way_max", "vessels_under_way_max"},
      {"/vessels_under_way_at_end", "vessels_under_way_at_end"},
      {"/travel_time_s/mean", "travel_time_mean_s"},
      {"/travel_time_s/max", "travel_time_max_s"},
      {"/waiting_time_s/mean", "waiting_time_mean_s"},
      {"/waiting_time_s/max", "waiting_time_max_s"},
      {"/truth_rows", "truth_rows"},
      {"/warnings", "warnings"}};
  return columns;
}

}  // namespace

const char* to_string(RunStatus status) {
  switch (status) {
    case RunStatus::ok:
      return "ok";
    case RunStatus::timeout:
      return "timeout";
    case RunStatus::failed:
      break;
  }
  return "failed";
}

bool run_is_finished(const std::string& run_dir, const std::string& scenario_text) {
  const json summary = read_json(fs::path(run_dir) / "summary.json");
  if (!summary.is_object() || summary.value("complete", false) != true) return false;
  return slurp(fs::path(run_dir) / "scenario.json") == scenario_text;
}

void write_exit_status(const std::string& run_dir, const std::string& status) {
  std::ofstream(fs::path(run_dir) / "exit_status") << status << "\n";
}

RunOutcome read_run_outcome(const std::string& run_dir, double timeout_s) {
  RunOutcome o;
  const fs::path dir(run_dir);
  o.summary = read_json(dir / "summary.json");
  const std::string exit_status = trim(slurp(dir / "exit_status"));
  const bool complete = o.summary.is_object() && o.summary.value("complete", false) == true;
  if (complete && (exit_status == "exit 0" || exit_status.empty())) {
    o.status = RunStatus::ok;
    return o;
  }
  if (exit_status == "timeout") {
    o.status = RunStatus::timeout;
    std::ostringstream e;
    e << "timed out after " << timeout_s << " s wall time";
    o.error = e.str();
    return o;
  }
  o.status = RunStatus::failed;
  if (o.summary.is_object() && o.summary.contains("error")) {
    o.error = o.summary["error"].get<std::string>();
  } else if (const std::string line = last_line(slurp(dir / "stderr.txt")); !line.empty()) {
    o.error = line;
  }
  if (exit_status.rfind("signal ", 0) == 0) {
    o.error = "killed by " + exit_status + (o.error.empty() ? "" : ": " + o.error);
  } else if (exit_status.empty()) {
    o.error = o.error.empty() ? "no result: the run never finished" : o.error;
  } else if (o.error.empty()) {
    o.error = exit_status;
  }
  return o;
}

void write_summary_csv(const std::string& path, const SweepSpec& spec,
                       const std::vector<SweepCase>& cases,
                       const std::vector<RunOutcome>& outcomes) {
  std::vector<std::map<std::string, std::string>> observer_cells(outcomes.size());
  std::set<std::string> observer_columns;
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    if (outcomes[i].summary.is_object() && outcomes[i].summary.contains("observers")) {
      flatten(outcomes[i].summary["observers"], "observers", observer_cells[i]);
    }
    for (const auto& [k, v] : observer_cells[i]) observer_columns.insert(k);
  }
  std::ostringstream out;
  out << "run";
  for (const auto& p : spec.parameters) out << "," << csv_cell(p.name);
  out << ",status,error";
  for (const auto& [pointer, column] : metric_columns()) out << "," << column;
  for (const auto& c : observer_columns) out << "," << csv_cell(c);
  out << "\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const RunOutcome& o = outcomes[i];
    out << cases[i].id;
    for (const auto& v : cases[i].values) out << "," << csv_cell(sweep_value_text(v));
    out << "," << to_string(o.status) << "," << csv_cell(o.error);
    for (const auto& [pointer, column] : metric_columns()) {
      out << ",";
      const json::json_pointer p(pointer);
      if (o.status == RunStatus::ok && o.summary.contains(p)) out << o.summary.at(p).dump();
    }
    for (const auto& c : observer_columns) {
      out << ",";
      const auto it = observer_cells[i].find(c);
      if (o.status == RunStatus::ok && it != observer_cells[i].end()) out << it->second;
    }
    out << "\n";
  }
  std::ofstream(path + ".partial") << out.str();
  fs::rename(path + ".partial", path);
}

}  // namespace vw::sweep
