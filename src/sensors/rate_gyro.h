#pragma once
// Rate gyro (rate-of-turn indicator, IMO A.526(13)): rate of turn with a wandering bias
// (bias instability as Gauss–Markov), white noise and an optional scale error.
// Channel: rot_deg_per_min. Sentence: ROT (talker TI).
#include <memory>

#include "sensors/sensor.h"
#include "sensors/sensor_build.h"

namespace vw::sensors {

class RateGyro final : public Sensor {
 public:
  RateGyro(SensorCommon common, std::vector<ChannelErrorConfig> errors, core::RandomStream rng)
      : Sensor(std::move(common), channel_names(), std::move(errors), rng) {}
  std::string_view type() const override { return "rate_gyro"; }
  static const std::vector<std::string>& channel_names();

 protected:
  void truth_values(const Truth& truth, const SensorWorld& world, double* values) override;
  void encode(const Truth& truth, const SensorWorld& world, const double* measured, bool valid,
              SampleSentences& out) override;
};

std::unique_ptr<Sensor> build_rate_gyro(core::ObjectReader& r, const SensorBuild& b);

}  // namespace vw::sensors
