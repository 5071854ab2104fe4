#include "sweep/sweep_spec.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/config_error.h"
#include "core/config_json.h"
#include "core/json_object_reader.h"
#include "core/random_stream.h"
#include "scenario/scenario.h"

namespace vw::sweep {
namespace {

namespace fs = std::filesystem;
using core::ConfigError;
using core::ObjectReader;
using nlohmann::json;

// Grid and random values are rounded to 12 significant digits: 0.1·3 is written as 0.3.
double tidy(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.12g", v);
  return std::stod(text);
}

json number_value(double v) {
  if (v == std::floor(v) && std::fabs(v) < 9e15) return json(static_cast<std::int64_t>(v));
  return json(v);
}

// Relative file paths resolve against the base scenario's folder; a case scenario lives in its
// run folder, so they are made absolute: the known path fields of docs/scenario.md, and any
// other string (sensor, AIS, radar sections) that names an existing file or folder there.
void make_paths_absolute(json& j, const fs::path& base_dir, bool known_path) {
  if (j.is_object() || j.is_array()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      const bool path_key = j.is_object() && (it.key() == "config" || it.key() == "net" ||
                                              it.key() == "routes" || it.key() == "directories" ||
                                              it.key() == "files" || it.key() == "grid_file");
      make_paths_absolute(*it, base_dir, known_path || path_key);
    }
    return;
  }
  if (!j.is_string()) return;
  const std::string text = j.get<std::string>();
  if (text.empty() || text.find('\n') != std::string::npos || !fs::path(text).is_relative()) return;
  std::error_code ec;
  const bool looks_like_path =
      text.find_first_of("/.") != std::string::npos && fs::exists(base_dir / text, ec);
  if (known_path || looks_like_path) j = (base_dir / text).lexically_normal().string();
}

json::json_pointer pointer_of(const ObjectReader& r, const std::string& path,
                              const std::string& text) {
  try {
    return json::json_pointer(text);
  } catch (const json::exception& e) {
    r.fail(path, "'" + text + "' is not a JSON pointer (" + e.what() + ")",
           "write it like \"/environment/wind/speed_mps\" or \"/sumo/extra_args/1\"");
  }
}

// Writes value at pointer, which must already exist in the base scenario. A number written
// where the base holds a string becomes its decimal text (SUMO arguments are strings).
void assign(json& scenario, const json::json_pointer& p, const json& value) {
  json& target = scenario.at(p);
  if (target.is_string() && value.is_number()) {
    target = sweep_value_text(value);
  } else {
    target = value;
  }
}

std::vector<json> read_values(ObjectReader& r) {
  const int kinds = (r.value().contains("values") ? 1 : 0) + (r.value().contains("grid") ? 1 : 0) +
                    (r.value().contains("random") ? 1 : 0);
  if (kinds != 1) r.fail(r.at("values"), "give exactly one of \"values\", \"grid\", \"random\"");
  std::vector<json> out;
  if (const json* list = r.optional("values")) {
    if (!list->is_array() || list->empty()) {
      r.fail(r.at("values"), "must be a non-empty array", "an empty list would give no runs");
    }
    for (const auto& v : *list) out.push_back(v);
  }
  if (const json* grid = r.optional("grid")) {
    ObjectReader g(*grid, r.file(), r.at("grid"));
    const double from = g.number("from");
    const double to = g.number("to");
    const double step = g.number("step");
    g.reject_unknown_keys();
    if (!(step > 0.0)) g.fail(g.at("step"), "must be > 0");
    if (to < from) g.fail(g.at("to"), "is below \"from\": the grid is empty", "use from <= to");
    const auto n = static_cast<std::int64_t>(std::floor((to - from) / step + 1e-9)) + 1;
    if (n > 100000) g.fail(g.at("step"), "gives more than 100000 values", "use a larger step");
    for (std::int64_t i = 0; i < n; ++i)
      out.push_back(number_value(tidy(from + static_cast<double>(i) * step)));
  }
  if (const json* random = r.optional("random")) {
    ObjectReader g(*random, r.file(), r.at("random"));
    const double low = g.number("min");
    const double high = g.number("max");
    const double count = g.number("count");
    const double seed = g.number("seed", 1.0);
    const bool integer = g.boolean("integer", false);
    g.reject_unknown_keys();
    if (high < low) g.fail(g.at("max"), "is below \"min\"");
    if (count < 1 || count != std::floor(count) || count > 100000) {
      g.fail(g.at("count"), "must be a whole number from 1 to 100000",
             "zero samples would give no runs");
    }
    if (seed < 0 || seed != std::floor(seed))
      g.fail(g.at("seed"), "must be a non-negative whole number");
    core::RandomStream stream(static_cast<std::uint64_t>(seed), "sweep.random");
    for (int i = 0; i < static_cast<int>(count); ++i) {
      if (integer) {
        const double v = std::floor(stream.uniform(std::ceil(low), std::floor(high) + 1.0));
        out.push_back(number_value(v));
      } else {
        out.push_back(number_value(tidy(stream.uniform(low, high))));
      }
    }
  }
  return out;
}

}  // namespace

std::string sweep_value_text(const json& value) {
  if (value.is_string()) return value.get<std::string>();
  return value.dump();
}

SweepSpec parse_sweep(const std::string& json_text, const std::string& file) {
  // The strict reader: repeated keys and overflowing numbers refused.
  const json j = core::parse_config_json(json_text, file);
  ObjectReader root(j, file, "");
  SweepSpec spec;
  spec.file = file;
  const fs::path sweep_dir = fs::absolute(file).parent_path();

  const json& base = root.required("base");
  if (!base.is_string()) root.fail("/base", "must be the path of the base scenario file");
  spec.base_scenario = (sweep_dir / base.get<std::string>()).lexically_normal().string();
  if (fs::path(base.get<std::string>()).is_absolute()) spec.base_scenario = base.get<std::string>();
  if (!fs::is_regular_file(spec.base_scenario)) {
    root.fail("/base", "file '" + spec.base_scenario + "' does not exist",
              "paths are relative to the sweep file");
  }
  spec.base =
      core::parse_config_json(core::read_config_file(spec.base_scenario), spec.base_scenario);
  make_paths_absolute(spec.base, fs::path(spec.base_scenario).parent_path(), false);

  if (const json* set = root.optional("set")) {
    if (!set->is_object()) root.fail("/set", "must be an object of JSON pointer → value");
    for (const auto& [text, value] : set->items()) {
      std::string escaped;  // the key as one JSON pointer token (RFC 6901: ~ → ~0, / → ~1)
      for (char c : text) escaped += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
      const std::string path = "/set/" + escaped;
      const auto p = pointer_of(root, path, text);
      if (!spec.base.contains(p)) {
        root.fail(path, "points nowhere in the base scenario " + spec.base_scenario,
                  "every pointer must name a value that the base scenario has; add it there");
      }
      assign(spec.base, p, value);
    }
  }

  const json& params = root.required("parameters");
  if (!params.is_array() || params.empty()) {
    root.fail("/parameters", "must be a non-empty array of parameters");
  }
  for (std::size_t i = 0; i < params.size(); ++i) {
    const std::string path = "/parameters/" + std::to_string(i);
    ObjectReader r(params[i], file, path);
    SweepParameter p;
    const json& pointer = r.required("pointer");
    if (!pointer.is_string()) r.fail(r.at("pointer"), "must be a JSON pointer (string)");
    p.pointer = pointer.get<std::string>();
    const auto ptr = pointer_of(r, r.at("pointer"), p.pointer);
    if (p.pointer.empty() || !spec.base.contains(ptr)) {
      r.fail(r.at("pointer"),
             "'" + p.pointer + "' points nowhere in the base scenario " + spec.base_scenario,
             "every pointer must name a value that the base scenario has; add it there");
    }
    p.name = r.text("name", p.pointer);
    p.values = read_values(r);
    r.reject_unknown_keys();
    for (const auto& other : spec.parameters) {
      if (other.name == p.name) r.fail(r.at("name"), "'" + p.name + "' is used by two parameters");
    }
    spec.parameters.push_back(std::move(p));
  }

  spec.timeout_s = root.number("timeout_s", spec.timeout_s);
  if (!(spec.timeout_s > 0.0)) root.fail("/timeout_s", "must be > 0");
  if (const json* slurm = root.optional("slurm")) {
    ObjectReader s(*slurm, file, "/slurm");
    spec.slurm.partition = s.text("partition", "");
    if (const json* args = s.optional("sbatch_args")) {
      if (!args->is_array()) s.fail(s.at("sbatch_args"), "must be an array of strings");
      for (const auto& a : *args) {
        if (!a.is_string()) s.fail(s.at("sbatch_args"), "must be an array of strings");
        spec.slurm.sbatch_args.push_back(a.get<std::string>());
      }
    }
    spec.slurm.poll_interval_s = s.number("poll_interval_s", spec.slurm.poll_interval_s);
    if (!(spec.slurm.poll_interval_s > 0.0)) s.fail(s.at("poll_interval_s"), "must be > 0");
    s.reject_unknown_keys();
  }
  root.reject_unknown_keys();

  std::size_t total = 1;
  for (const auto& p : spec.parameters) total *= p.values.size();
  if (total > 1000000) root.fail("/parameters", "give more than a million runs");
  return spec;
}

SweepSpec read_sweep_file(const std::string& file) {
  return parse_sweep(core::read_config_file(file), file);
}

std::vector<SweepCase> expand_sweep(const SweepSpec& spec) {
  std::size_t total = 1;
  for (const auto& p : spec.parameters) total *= p.values.size();
  const int width = std::max<int>(4, static_cast<int>(std::to_string(total - 1).size()));
  const std::string base_dir = fs::path(spec.base_scenario).parent_path().string();
  std::vector<SweepCase> cases;
  cases.reserve(total);
  for (std::size_t index = 0; index < total; ++index) {
    SweepCase c;
    c.index = index;
    std::string digits = std::to_string(index);
    c.id = "run_" +
           std::string(
               static_cast<std::size_t>(std::max<int>(0, width - static_cast<int>(digits.size()))),
               '0') +
           digits;
    c.scenario = spec.base;
    // Mixed radix, the last parameter varying fastest.
    std::size_t rest = index;
    std::vector<std::size_t> digit(spec.parameters.size());
    for (std::size_t k = spec.parameters.size(); k-- > 0;) {
      digit[k] = rest % spec.parameters[k].values.size();
      rest /= spec.parameters[k].values.size();
    }
    for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
      const json& v = spec.parameters[k].values[digit[k]];
      c.values.push_back(v);
      assign(c.scenario, json::json_pointer(spec.parameters[k].pointer), v);
    }
    // Every case must be a valid scenario before any run starts.
    try {
      (void)scenario::parse_scenario(c.scenario.dump(), spec.base_scenario, base_dir);
    } catch (const ConfigError& e) {
      throw ConfigError(spec.file, "/parameters",
                        "case " + c.id + " is not a valid scenario: " + e.what(),
                        "check the swept values against docs/scenario.md");
    }
    cases.push_back(std::move(c));
  }
  return cases;
}

}  // namespace vw::sweep
