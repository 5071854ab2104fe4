#include "sensors/rate_gyro.h"

#include "core/angles.h"
#include "protocols/nmea0183.h"

namespace vw::sensors {

const std::vector<std::string>& RateGyro::channel_names() {
  static const std::vector<std::string> c{"rot_deg_per_min"};
  return c;
}

void RateGyro::truth_values(const Truth& t, const SensorWorld&, double* v) {
  v[0] = core::rad_to_deg(t.state.rot_radps) * 60.0;
}

void RateGyro::encode(const Truth&, const SensorWorld&, const double* m, bool valid,
                      SampleSentences& out) {
  out.emit(protocols::nmea::encode_rot({valid ? std::optional<double>(m[0]) : std::nullopt, valid},
                                       out.buffer, common().talker));
}

std::unique_ptr<Sensor> build_rate_gyro(core::ObjectReader& r, const SensorBuild& b) {
  if (b.shore) r.fail(r.at("type"), "a rate gyro belongs on a vessel");
  const auto& ch = RateGyro::channel_names();
  SensorCommon c = b.read_common(r, {5.0, "TI", {"ROT"}, {"ROT"}}, ch);
  ChannelErrorConfig e;  // bias instability 0.3 °/min over 300 s, white 0.5 °/min
  e.gm_sigma = 0.3;
  e.gm_tau_s = 300.0;
  e.noise_sigma = 0.5;
  auto errors = b.read_errors(r, ch, {e});
  return std::make_unique<RateGyro>(std::move(c), std::move(errors), b.rng());
}

}  // namespace vw::sensors
