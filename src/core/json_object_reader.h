#pragma once
// Strict reading of one JSON object of a configuration file: every error names the file and the
// JSON path, and keys nobody asked for are reported (a typo must not pass silently).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "core/config_error.h"

namespace vw::core {

// Walks one JSON object, remembering which keys were read so unknown keys can be reported.
class ObjectReader {
 public:
  ObjectReader(const nlohmann::json& j, std::string file, std::string path)
      : j_(j), file_(std::move(file)), path_(std::move(path)) {
    if (!j_.is_object()) fail(path_, "must be a JSON object");
  }

  const nlohmann::json& required(const std::string& key) {
    seen_.insert(key);
    if (!j_.contains(key)) fail(at(key), "is missing");
    return j_.at(key);
  }
  const nlohmann::json* optional(const std::string& key) {
    seen_.insert(key);
    return j_.contains(key) ? &j_.at(key) : nullptr;
  }

  double number(const std::string& key) {
    const nlohmann::json& v = required(key);
    if (!v.is_number()) fail(at(key), "must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(at(key), "must be finite");
    return d;
  }
  double number(const std::string& key, double fallback) {
    seen_.insert(key);
    return j_.contains(key) ? number(key) : fallback;
  }
  double positive(const std::string& key) {
    const double d = number(key);
    if (!(d > 0.0)) fail(at(key), "must be > 0, got " + std::to_string(d));
    return d;
  }
  double non_negative(const std::string& key, double fallback) {
    const double d = number(key, fallback);
    if (d < 0.0) fail(at(key), "must be ≥ 0, got " + std::to_string(d));
    return d;
  }
  // A value with its physical range [min, max]; `why` says where the bounds come from, so the error
  // tells the user what a sensible value is.
  double in_range(const std::string& key, double fallback, double min, double max,
                  const std::string& why) {
    const double d = number(key, fallback);
    check_range(at(key), d, min, max, why);
    return d;
  }
  double in_range(const std::string& key, double min, double max, const std::string& why) {
    const double d = number(key);
    check_range(at(key), d, min, max, why);
    return d;
  }
  void check_range(const std::string& path, double value, double min, double max,
                   const std::string& why) const {
    if (!(value >= min && value <= max)) {
      fail(path,
           "must be within " + format_number(min) + "…" + format_number(max) + ", got " +
               format_number(value),
           why);
    }
  }
  static std::string format_number(double d) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", d);
    return buf;
  }

  std::string text(const std::string& key, const std::string& fallback) {
    const nlohmann::json* v = optional(key);
    if (!v) return fallback;
    if (!v->is_string()) fail(at(key), "must be a string");
    return v->get<std::string>();
  }
  bool boolean(const std::string& key, bool fallback) {
    const nlohmann::json* v = optional(key);
    if (!v) return fallback;
    if (!v->is_boolean()) fail(at(key), "must be true or false");
    return v->get<bool>();
  }
  // A name (an id, a scenario name): non-empty when given, at most kMaxNameLength characters.
  std::string name(const std::string& key, const std::string& fallback) {
    const std::string n = text(key, fallback);
    if (optional(key) && n.empty()) fail(at(key), "is empty", "give a name, or leave the key out");
    if (n.size() > kMaxNameLength) {
      fail(at(key), "is " + std::to_string(n.size()) + " characters long",
           "at most " + std::to_string(kMaxNameLength) +
               ": names become parts of file names and messages");
    }
    return n;
  }
  static constexpr std::size_t kMaxNameLength = 100;

  // A file the run writes: relative to the run's output folder and never climbing out of it with
  // "..", or an absolute path given on purpose (never a folder or a device). Never empty, so an
  // output is never skipped silently.
  std::string output_file(const std::string& key, const std::string& fallback) {
    const std::string f = text(key, fallback);
    check_output_file(at(key), f);
    return f;
  }
  void check_output_file(const std::string& path, const std::string& f) const {
    const std::string hint =
        "a file name relative to the run's output folder (--out), e.g. \"ais.log\", or an "
        "absolute path of a file";
    if (f.empty()) fail(path, "is an empty file name: the output would be silently skipped", hint);
    if (f.find('\0') != std::string::npos) fail(path, "contains a NUL character", hint);
    const std::filesystem::path p(f);
    for (const auto& part : p) {
      if (part == "..") fail(path, "'" + f + "' climbs out of the output folder with '..'", hint);
      if (part.string().size() > 255)
        fail(path, "has a path component longer than 255 bytes", hint);
    }
    const std::string leaf = p.filename().string();
    if (leaf.empty() || leaf == ".") fail(path, "'" + f + "' names a folder, not a file", hint);
    std::error_code ec;
    const auto status = std::filesystem::status(p, ec);
    if (p.is_absolute() && std::filesystem::exists(status) &&
        !std::filesystem::is_regular_file(status)) {
      fail(path, "'" + f + "' exists and is not a regular file (a folder or a device)", hint);
    }
  }

  std::vector<double> numbers(const std::string& key) {
    const nlohmann::json& v = required(key);
    if (!v.is_array() || v.empty()) fail(at(key), "must be a non-empty array of numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!v[i].is_number()) fail(at(key) + "/" + std::to_string(i), "must be a number");
      out.push_back(v[i].get<double>());
    }
    return out;
  }
  ObjectReader child(const std::string& key) { return ObjectReader(required(key), file_, at(key)); }
  const nlohmann::json& value() const { return j_; }

  // Throws on any key that was never asked for (a typo must not pass silently).
  void reject_unknown_keys() const {
    for (const auto& [key, value] : j_.items()) {
      if (!seen_.count(key)) {
        std::string known;
        for (const auto& k : seen_) known += (known.empty() ? "" : ", ") + k;
        fail(at(key), "unknown field", "known fields here: " + known);
      }
    }
  }

  std::string at(const std::string& key) const { return path_ + "/" + key; }
  [[noreturn]] void fail(const std::string& path, const std::string& problem,
                         const std::string& hint = {}) const {
    throw ConfigError(file_, path, problem, hint);
  }
  const std::string& file() const { return file_; }

 private:
  const nlohmann::json& j_;
  std::string file_;
  std::string path_;
  std::set<std::string> seen_;
};

}  // namespace vw::core
