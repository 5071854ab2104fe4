#include "sensors/speed_log.h"

#include <cmath>

#include "core/angles.h"
#include "protocols/nmea0183.h"

namespace vw::sensors {
namespace nmea = protocols::nmea;

const std::vector<std::string>& SpeedLog::channel_names() {
  static const std::vector<std::string> c{"water_longitudinal_kn", "water_transverse_kn",
                                          "ground_longitudinal_kn", "ground_transverse_kn"};
  return c;
}

void log_components_kn(const vessel::VesselState& s, double ce, double cn, double out[4]) {
  const double sn = std::sin(s.heading_rad), cs = std::cos(s.heading_rad);
  const double ge = s.ground_east_mps, gn = s.ground_north_mps;
  const double we = ge - ce, wn = gn - cn;
  out[0] = core::mps_to_kn(we * sn + wn * cs);
  out[1] = core::mps_to_kn(we * cs - wn * sn);
  out[2] = core::mps_to_kn(ge * sn + gn * cs);
  out[3] = core::mps_to_kn(ge * cs - gn * sn);
}

void SpeedLog::truth_values(const Truth& t, const SensorWorld& w, double* v) {
  world::FlowVector c{};
  if (w.view && w.view->environment && w.view->environment->current) {
    c = w.view->environment->current->at(t.state.x_m, t.state.y_m, t.t_s);
  }
  log_components_kn(t.state, c.east_mps, c.north_mps, v);
}

void SpeedLog::encode(const Truth&, const SensorWorld&, const double* m, bool valid,
                      SampleSentences& out) {
  const bool ground = kind_ == LogKind::kDoppler && valid;
  auto opt = [&](bool ok, double x) { return ok ? std::optional<double>(x) : std::nullopt; };
  for (const auto& f : common().sentences) {
    if (f == "VBW") {
      nmea::VbwData d;
      d.water_longitudinal_kn = opt(valid, m[0]);
      d.water_transverse_kn = opt(valid, m[1]);
      d.water_valid = valid;
      d.ground_longitudinal_kn = opt(ground, m[2]);
      d.ground_transverse_kn = opt(ground, m[3]);
      d.ground_valid = ground;
      out.emit(nmea::encode_vbw(d, out.buffer, common().talker));
    } else if (f == "VHW") {
      out.emit(nmea::encode_vhw({std::nullopt, std::nullopt, opt(valid, m[0])}, out.buffer,
                                common().talker));
    }
  }
}

std::unique_ptr<Sensor> build_speed_log(core::ObjectReader& r, const SensorBuild& b) {
  if (b.shore) r.fail(r.at("type"), "a speed log belongs on a vessel");
  const std::string kind = r.text("kind", "doppler");
  LogKind k;
  if (kind == "doppler")
    k = LogKind::kDoppler;
  else if (kind == "electromagnetic")
    k = LogKind::kElectromagnetic;
  else
    r.fail(r.at("kind"), "unknown log kind '" + kind + "'", "doppler or electromagnetic");
  const auto& ch = SpeedLog::channel_names();
  SensorCommon c = b.read_common(
      r, {1.0, k == LogKind::kDoppler ? "VD" : "VW", {"VBW", "VHW"}, {"VBW", "VHW"}}, ch);
  ChannelErrorConfig e;  // white 0.05 kn + slow 0.05 kn wander over 120 s
  e.noise_sigma = 0.05;
  e.gm_sigma = 0.05;
  e.gm_tau_s = 120.0;
  auto errors = b.read_errors(r, ch, {e, e, e, e});
  return std::make_unique<SpeedLog>(std::move(c), std::move(errors), b.rng(), k);
}

}  // namespace vw::sensors
