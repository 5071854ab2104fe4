#pragma once
// A navigation sensor: samples the true state of its platform (a vessel or a shore station) at
// its own rate, with latency, its channel errors and scheduled failures, and encodes NMEA 0183
// sentences. Between simulation steps the truth is extrapolated back from the step's state with
// constant velocity and rate of turn (a 10 Hz gyro on a 1 s step sees ten distinct headings).
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/random_stream.h"
#include "protocols/nmea0183.h"
#include "sensors/error_model.h"
#include "sensors/failure_schedule.h"
#include "vessel/traffic_view.h"

namespace vw::world {
class MagneticVariation;
}

namespace vw::sensors {

class DepthLookup;
class RayWorld;

// What every sensor may read besides its own platform, shared by all sensors of a step.
struct SensorWorld {
  const vessel::TrafficView* view = nullptr;
  const DepthLookup* depth = nullptr;                            // null: no depth known
  const RayWorld* rays = nullptr;                                // null: nothing to range against
  const world::MagneticVariation* magnetic_variation = nullptr;  // null: magnetic fields empty
};

// The platform a sensor is mounted on. Shore stations have no type and a fixed pose.
struct Platform {
  std::string_view id;
  const vessel::VesselType* type = nullptr;  // null for a shore station
  const vessel::VesselState* state = nullptr;
};

// The truth at one sample instant.
struct Truth {
  double t_s = 0.0;    // simulation time of validity
  double utc_s = 0.0;  // UTC of validity
  std::string_view platform_id;
  const vessel::VesselType* type = nullptr;
  vessel::VesselState state;  // extrapolated to t_s
};

// One sentence leaving a sensor. The views are valid during SentenceSink::emit only: a sink
// copies what it keeps (the text lives in the sensor's reusable buffer).
struct Sentence {
  std::string_view platform_id;
  std::string_view source;  // IEC 61162-450 system function id, e.g. "GP0001"
  double utc_s = 0.0;       // when it leaves the sensor
  std::string_view text;    // with checksum and CR LF
};

class SentenceSink {
 public:
  virtual ~SentenceSink() = default;
  virtual void emit(const Sentence& sentence) = 0;
};

// Where a sensor's encode() writes the sentences of one sample: the encoders fill `buffer`,
// emit() hands each finished sentence straight to the sink (no copy, no allocation).
class SampleSentences {
 public:
  SampleSentences(SentenceSink& sink, const Sentence& meta) : sink_(sink), meta_(meta) {}
  protocols::nmea::SentenceBuffer buffer;
  void emit(std::string_view text) {
    meta_.text = text;
    sink_.emit(meta_);
    ++count_;
  }
  std::uint64_t count() const { return count_; }

 private:
  SentenceSink& sink_;
  Sentence meta_;
  std::uint64_t count_ = 0;
};

// What every sensor entry of the scenario shares.
struct SensorCommon {
  std::string name;                    // id within its platform ("gps1"); unique per platform
  double rate_hz = 1.0;                // samples per second
  double latency_s = 0.0;              // age of the truth a sample reports
  std::string talker;                  // NMEA talker id
  std::vector<std::string> sentences;  // formatters to write per sample
  FailureSchedule failures;
  std::string source;  // IEC 61162-450 SFI, set by the observer
};

class Sensor {
 public:
  // `channels` name the measured quantities (with units); `errors` gives one config each.
  Sensor(SensorCommon common, std::vector<std::string> channels,
         std::vector<ChannelErrorConfig> errors, core::RandomStream rng);
  virtual ~Sensor() = default;
  Sensor(const Sensor&) = delete;
  Sensor& operator=(const Sensor&) = delete;

  // Takes every sample due in (t − step, t] of the view and emits its sentences.
  void on_step(const Platform& platform, const SensorWorld& world, SentenceSink& out);

  virtual std::string_view type() const = 0;
  const SensorCommon& common() const { return common_; }
  void set_source(std::string sfi) { common_.source = std::move(sfi); }
  void add_failure(const Failure& f) { common_.failures.add(f); }
  const std::vector<std::string>& channels() const { return channels_; }
  std::uint64_t samples() const { return samples_; }
  // The measured channel values of the latest sample (errors and failures applied).
  const std::vector<double>& last_measured() const { return measured_; }
  std::uint64_t sentences() const { return sentences_; }

 protected:
  // The true values of the channels at the sample (NaN: nothing to measure, e.g. no echo).
  virtual void truth_values(const Truth& truth, const SensorWorld& world, double* values) = 0;
  // Errors with their own dynamics (gyro ballistic deflection), added after the channel errors.
  virtual void dynamic_errors(const Truth&, double /*dt_s*/, double* /*values*/) {}
  // σ multiplier that depends on the truth (gyro: secant of latitude).
  virtual double sigma_factor(const Truth&, const SensorWorld&) { return 1.0; }
  // Writes the sentences of one sample. valid = false under total failure.
  virtual void encode(const Truth& truth, const SensorWorld& world, const double* measured,
                      bool valid, SampleSentences& out) = 0;
  bool wants(std::string_view formatter) const;

 private:
  SensorCommon common_;
  std::vector<std::string> channels_;
  std::vector<ChannelError> errors_;
  core::RandomStream rng_;
  std::vector<double> truth_, measured_, last_good_;
  bool have_good_ = false;
  bool started_ = false;
  std::int64_t next_sample_ = 0;
  std::uint64_t samples_ = 0;
  std::uint64_t sentences_ = 0;
};

// The platform's state extrapolated dt_back_s into the past (constant ground velocity and rate).
vessel::VesselState extrapolate_back(const vessel::VesselState& s, double dt_back_s);

// A point fixed on the platform, `forward_m` ahead of and `starboard_m` to starboard of the
// reference point, in the network frame.
core::NetPoint mount_point(const vessel::VesselState& s, double forward_m, double starboard_m);

}  // namespace vw::sensors
