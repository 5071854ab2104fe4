#include "sensors/angular_gps.h"

#include <cmath>

#include "core/angles.h"
#include "protocols/nmea0183.h"

namespace vw::sensors {
namespace nmea = protocols::nmea;

const std::vector<std::string>& AngularGps::channel_names() {
  static const std::vector<std::string> c{"heading_deg"};
  return c;
}

double AngularGps::heading_sigma_deg(const AngularGpsParameters& p) {
  return core::rad_to_deg(std::atan2(p.baseline_sigma_m, p.baseline_m));
}

void AngularGps::truth_values(const Truth& t, const SensorWorld& w, double* v) {
  const double gamma = north_.true_north_grid_rad(w.view ? w.view->georeference : nullptr,
                                                  {t.state.x_m, t.state.y_m});
  v[0] = core::rad_to_deg(core::grid_to_true_rad(t.state.heading_rad, gamma));
}

void encode_heading(const std::vector<std::string>& sentences, const std::string& talker,
                    double heading_deg, bool valid, SampleSentences& out) {
  const double h = core::wrap_360(heading_deg);
  for (const auto& f : sentences) {
    if (f == "HDT" && valid) {
      out.emit(nmea::encode_hdt({h}, out.buffer, talker));  // HDT has no status: silent when failed
    } else if (f == "THS") {
      out.emit(
          nmea::encode_ths({valid ? std::optional<double>(h) : std::nullopt, valid ? 'A' : 'V'},
                           out.buffer, talker));
    }
  }
}

void AngularGps::encode(const Truth&, const SensorWorld&, const double* m, bool valid,
                        SampleSentences& out) {
  encode_heading(common().sentences, common().talker, m[0], valid, out);
}

std::unique_ptr<Sensor> build_angular_gps(core::ObjectReader& r, const SensorBuild& b) {
  if (b.shore) r.fail(r.at("type"), "an angular GPS belongs on a vessel");
  AngularGpsParameters p;
  p.baseline_m = r.number("baseline_m", p.baseline_m);
  if (!(p.baseline_m >= 0.1 && p.baseline_m <= 100.0))
    r.fail(r.at("baseline_m"), "must be 0.1..100 m");
  p.baseline_sigma_m = r.non_negative("baseline_sigma_m", p.baseline_sigma_m);
  p.gm_tau_s = r.number("heading_tau_s", p.gm_tau_s);
  if (!(p.gm_tau_s > 0.0)) r.fail(r.at("heading_tau_s"), "must be > 0 s");
  const auto& ch = AngularGps::channel_names();
  SensorCommon c = b.read_common(r, {10.0, "GP", {"HDT", "THS"}, {"HDT", "THS"}}, ch);
  ChannelErrorConfig e;
  e.gm_sigma = AngularGps::heading_sigma_deg(p);
  e.gm_tau_s = p.gm_tau_s;
  e.noise_sigma = 0.5 * e.gm_sigma;
  auto errors = b.read_errors(r, ch, {e});
  return std::make_unique<AngularGps>(std::move(c), std::move(errors), b.rng());
}

}  // namespace vw::sensors
