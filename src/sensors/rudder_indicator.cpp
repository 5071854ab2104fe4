#include "sensors/rudder_indicator.h"

#include "core/angles.h"
#include "protocols/nmea0183.h"

namespace vw::sensors {

const std::vector<std::string>& RudderIndicator::channel_names() {
  static const std::vector<std::string> c{"rudder_deg"};
  return c;
}

void RudderIndicator::truth_values(const Truth& t, const SensorWorld&, double* v) {
  v[0] = core::rad_to_deg(t.state.rudder_rad);
}

void RudderIndicator::encode(const Truth&, const SensorWorld&, const double* m, bool valid,
                             SampleSentences& out) {
  // RSA carries its validity per rudder as A/V in the encoder; an invalid reading is an empty
  // field.
  out.emit(protocols::nmea::encode_rsa(
      {valid ? std::optional<double>(m[0]) : std::nullopt, std::nullopt}, out.buffer,
      common().talker));
}

std::unique_ptr<Sensor> build_rudder_indicator(core::ObjectReader& r, const SensorBuild& b) {
  if (b.shore) r.fail(r.at("type"), "a rudder indicator belongs on a vessel");
  const auto& ch = RudderIndicator::channel_names();
  SensorCommon c = b.read_common(r, {5.0, "AG", {"RSA"}, {"RSA"}}, ch);
  ChannelErrorConfig e;
  e.noise_sigma = 0.2;
  auto errors = b.read_errors(r, ch, {e});
  return std::make_unique<RudderIndicator>(std::move(c), std::move(errors), b.rng());
}

}  // namespace vw::sensors
