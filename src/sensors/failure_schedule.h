#pragma once
// Failure modes a scenario schedules for one sensor, each over [start_s, end_s) of simulation
// time (end_s absent: until the end of the run):
//   dropout        no sentences at all (cable, power)
//   frozen         sentences keep coming with the last good value (a stuck sensor)
//   step_offset    `offset` (channel units) added to the measured value(s)
//   total_failure  sentences flagged invalid with empty data fields (what equipment sends
//                  when it knows it has failed: GGA quality 0, RMC 'V', THS 'V', ROT 'V')
//   degraded       σ of noise and Gauss–Markov terms multiplied by `factor` (e.g. lost DGPS
//                  corrections, multipath)
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace vw::sensors {

enum class FailureMode { kDropout, kFrozen, kStepOffset, kTotalFailure, kDegraded };

struct Failure {
  FailureMode mode = FailureMode::kDropout;
  double start_s = 0.0;
  double end_s = std::numeric_limits<double>::infinity();
  double offset = 0.0;  // step_offset
  double factor = 1.0;  // degraded
  int channel = -1;     // step_offset / degraded: one channel, or -1 for all
};

// What is in force at one instant.
struct FailureState {
  bool dropout = false;
  bool frozen = false;
  bool invalid = false;
  double sigma_factor = 1.0;  // product of the degraded factors
  // Offset per channel is looked up with offset_of().
};

class FailureSchedule {
 public:
  FailureSchedule() = default;
  explicit FailureSchedule(std::vector<Failure> failures) : failures_(std::move(failures)) {}
  FailureState at(double t_s) const;
  double offset_of(double t_s, int channel) const;
  double sigma_factor_of(double t_s, int channel) const;
  void add(const Failure& f) { failures_.push_back(f); }  // scenario events add theirs
  bool empty() const { return failures_.empty(); }
  const std::vector<Failure>& failures() const { return failures_; }

 private:
  std::vector<Failure> failures_;
};

// Reads a "failures" array; `channels` are the sensor's channel names ("channel" key).
// Throws core::ConfigError naming file and path.
FailureSchedule read_failures(const nlohmann::json& j, const std::string& file,
                              const std::string& path, const std::vector<std::string>& channels);

}  // namespace vw::sensors
