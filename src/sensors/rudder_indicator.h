#pragma once
// Rudder position indicator (rudder angle feedback unit): the actual rudder angle with a
// mounting bias and white noise. Channel: rudder_deg. Sentence: RSA (talker AG).
#include <memory>

#include "sensors/sensor.h"
#include "sensors/sensor_build.h"

namespace vw::sensors {

class RudderIndicator final : public Sensor {
 public:
  RudderIndicator(SensorCommon common, std::vector<ChannelErrorConfig> errors,
                  core::RandomStream rng)
      : Sensor(std::move(common), channel_names(), std::move(errors), rng) {}
  std::string_view type() const override { return "rudder_indicator"; }
  static const std::vector<std::string>& channel_names();

 protected:
  void truth_values(const Truth& truth, const SensorWorld& world, double* values) override;
  void encode(const Truth& truth, const SensorWorld& world, const double* measured, bool valid,
              SampleSentences& out) override;
};

std::unique_ptr<Sensor> build_rudder_indicator(core::ObjectReader& r, const SensorBuild& b);

}  // namespace vw::sensors
