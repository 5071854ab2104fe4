#pragma once
// Speed log: speed through the water (electromagnetic or Doppler water track) and, for a
// Doppler log with bottom track, over ground; each longitudinal (ahead +) and transverse
// (starboard +). Water velocity = ground velocity − current at the vessel's position.
// Channels: water_longitudinal_kn, water_transverse_kn, ground_longitudinal_kn,
// ground_transverse_kn. Sentences: VBW, VHW (talker VD for Doppler, VW for electromagnetic).
#include <memory>

#include "sensors/sensor.h"
#include "sensors/sensor_build.h"

namespace vw::sensors {

enum class LogKind { kDoppler, kElectromagnetic };

// The four true components in knots: {water long, water trans, ground long, ground trans}.
void log_components_kn(const vessel::VesselState& s, double current_east_mps,
                       double current_north_mps, double out_kn[4]);

class SpeedLog final : public Sensor {
 public:
  SpeedLog(SensorCommon common, std::vector<ChannelErrorConfig> errors, core::RandomStream rng,
           LogKind kind)
      : Sensor(std::move(common), channel_names(), std::move(errors), rng), kind_(kind) {}
  std::string_view type() const override { return "speed_log"; }
  static const std::vector<std::string>& channel_names();

 protected:
  void truth_values(const Truth& truth, const SensorWorld& world, double* values) override;
  void encode(const Truth& truth, const SensorWorld& world, const double* measured, bool valid,
              SampleSentences& out) override;

 private:
  LogKind kind_;
};

std::unique_ptr<Sensor> build_speed_log(core::ObjectReader& r, const SensorBuild& b);

}  // namespace vw::sensors
