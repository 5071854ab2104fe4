#include "sensors/failure_schedule.h"

#include "core/json_object_reader.h"

namespace vw::sensors {
namespace {

bool active(const Failure& f, double t) { return t >= f.start_s && t < f.end_s; }

}  // namespace

FailureState FailureSchedule::at(double t) const {
  FailureState s;
  for (const auto& f : failures_) {
    if (!active(f, t)) continue;
    switch (f.mode) {
      case FailureMode::kDropout:
        s.dropout = true;
        break;
      case FailureMode::kFrozen:
        s.frozen = true;
        break;
      case FailureMode::kTotalFailure:
        s.invalid = true;
        break;
      case FailureMode::kDegraded:
        if (f.channel < 0) s.sigma_factor *= f.factor;
        break;
      case FailureMode::kStepOffset:
        break;
    }
  }
  return s;
}

double FailureSchedule::offset_of(double t, int channel) const {
  double o = 0.0;
  for (const auto& f : failures_) {
    if (f.mode == FailureMode::kStepOffset && active(f, t) &&
        (f.channel < 0 || f.channel == channel))
      o += f.offset;
  }
  return o;
}

double FailureSchedule::sigma_factor_of(double t, int channel) const {
  double k = 1.0;
  for (const auto& f : failures_) {
    if (f.mode == FailureMode::kDegraded && active(f, t) && (f.channel < 0 || f.channel == channel))
      k *= f.factor;
  }
  return k;
}

FailureSchedule read_failures(const nlohmann::json& j, const std::string& file,
                              const std::string& path, const std::vector<std::string>& channels) {
  if (!j.is_array()) throw core::ConfigError(file, path, "must be an array of failures");
  std::vector<Failure> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    core::ObjectReader r(j[i], file, path + "/" + std::to_string(i));
    Failure f;
    const std::string mode = r.text("mode", "");
    if (mode == "dropout")
      f.mode = FailureMode::kDropout;
    else if (mode == "frozen")
      f.mode = FailureMode::kFrozen;
    else if (mode == "step_offset")
      f.mode = FailureMode::kStepOffset;
    else if (mode == "total_failure")
      f.mode = FailureMode::kTotalFailure;
    else if (mode == "degraded")
      f.mode = FailureMode::kDegraded;
    else
      r.fail(r.at("mode"), "unknown failure mode '" + mode + "'",
             "one of dropout, frozen, step_offset, total_failure, degraded");
    // Times of simulation, up to a year (the longest run); offsets and factors as for the
    // scheduled failures of the scenario's events.
    constexpr double kYear_s = 366.0 * 86400.0;
    f.start_s = r.in_range("start_s", 0.0, 0.0, kYear_s, "seconds of simulated time");
    if (r.optional("end_s")) {
      f.end_s = r.in_range("end_s", 0.0, kYear_s, "seconds of simulated time");
      if (!(f.end_s > f.start_s)) r.fail(r.at("end_s"), "must be after start_s");
    }
    if (f.mode == FailureMode::kStepOffset) {
      f.offset = r.in_range("offset", -1e6, 1e6,
                            "in the channel's unit (m, °, m/s, …): a step, not a new world");
    }
    if (f.mode == FailureMode::kDegraded)
      f.factor = r.in_range("factor", 1.0, 1e6, "σ is multiplied by it (≥ 1)");
    if (f.mode == FailureMode::kStepOffset || f.mode == FailureMode::kDegraded) {
      const std::string ch = r.text("channel", "");
      if (!ch.empty()) {
        std::string known;
        for (std::size_t c = 0; c < channels.size(); ++c) {
          if (channels[c] == ch) f.channel = static_cast<int>(c);
          known += (known.empty() ? "" : ", ") + channels[c];
        }
        if (f.channel < 0)
          r.fail(r.at("channel"), "unknown channel '" + ch + "'",
                 "channels of this sensor: " + known);
      }
    }
    r.reject_unknown_keys();
    out.push_back(f);
  }
  return FailureSchedule(std::move(out));
}

}  // namespace vw::sensors
