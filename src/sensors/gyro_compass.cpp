#include "sensors/gyro_compass.h"

#include <cmath>

#include "core/angles.h"
#include "protocols/nmea0183.h"
#include "sensors/angular_gps.h"

namespace vw::sensors {
namespace nmea = protocols::nmea;

namespace {
constexpr double kEarthRateRadps = 7.2921150e-5;  // Ω, WGS-84
constexpr double kEarthRadiusM = 6378137.0;       // R, WGS-84 equatorial
}  // namespace

double gyro_steaming_error_deg(double ve, double vn, double lat_deg) {
  const double eastward =
      kEarthRateRadps * kEarthRadiusM * std::cos(core::deg_to_rad(lat_deg)) + ve;
  return core::rad_to_deg(std::atan2(vn, eastward));
}

const std::vector<std::string>& GyroCompass::channel_names() {
  static const std::vector<std::string> c{"heading_deg", "rot_deg_per_min"};
  return c;
}

void GyroCompass::update_latitude(const Truth& t, const SensorWorld& w) {
  if (t.t_s - latitude_t_s_ < 60.0) return;
  latitude_t_s_ = t.t_s;
  latitude_deg_ = w.view && w.view->georeference
                      ? w.view->georeference->to_geo({t.state.x_m, t.state.y_m}).lat_deg
                      : p_.latitude_deg;
}

void GyroCompass::truth_values(const Truth& t, const SensorWorld& w, double* v) {
  update_latitude(t, w);
  true_north_grid_rad_ = north_.true_north_grid_rad(w.view ? w.view->georeference : nullptr,
                                                    {t.state.x_m, t.state.y_m});
  v[0] = core::rad_to_deg(core::grid_to_true_rad(t.state.heading_rad, true_north_grid_rad_));
  v[1] = core::rad_to_deg(t.state.rot_radps) * 60.0;
}

double GyroCompass::sigma_factor(const Truth& t, const SensorWorld& w) {
  update_latitude(t, w);
  // IMO A.424(XI) states the gyro's accuracy × sec φ; capped near the poles.
  return 1.0 / std::max(0.17, std::cos(core::deg_to_rad(latitude_deg_)));
}

void GyroCompass::dynamic_errors(const Truth& t, double dt, double* v) {
  const core::EastNorth ground =
      core::grid_to_true({t.state.ground_east_mps, t.state.ground_north_mps}, true_north_grid_rad_);
  const double target = gyro_steaming_error_deg(ground.east, ground.north, latitude_deg_);
  if (!deflection_started_) {
    deflection_deg_ = target;  // the compass was settled when the run began
    deflection_started_ = true;
  } else {
    deflection_deg_ += (target - deflection_deg_) * (1.0 - std::exp(-dt / p_.settling_tau_s));
  }
  v[0] += p_.speed_correction ? deflection_deg_ - target : deflection_deg_;
}

void GyroCompass::encode(const Truth&, const SensorWorld&, const double* m, bool valid,
                         SampleSentences& out) {
  encode_heading(common().sentences, common().talker, m[0], valid, out);
  if (wants("ROT")) {
    out.emit(nmea::encode_rot({valid ? std::optional<double>(m[1]) : std::nullopt, valid},
                              out.buffer, common().talker));
  }
}

std::unique_ptr<Sensor> build_gyro_compass(core::ObjectReader& r, const SensorBuild& b) {
  if (b.shore) r.fail(r.at("type"), "a gyro compass belongs on a vessel");
  GyroParameters p;
  p.speed_correction = r.boolean("speed_correction", p.speed_correction);
  p.settling_tau_s = r.number("settling_tau_s", p.settling_tau_s);
  if (!(p.settling_tau_s > 0.0)) r.fail(r.at("settling_tau_s"), "must be > 0 s");
  p.latitude_deg = r.number("latitude_deg", p.latitude_deg);
  if (std::abs(p.latitude_deg) > 80.0)
    r.fail(r.at("latitude_deg"), "must be within ±80° (gyros fail near the poles)");
  const auto& ch = GyroCompass::channel_names();
  SensorCommon c = b.read_common(r, {10.0, "HE", {"HDT"}, {"HDT", "THS", "ROT"}}, ch);
  ChannelErrorConfig h;  // settle-point wander 0.1° (×sec φ), white 0.05°
  h.gm_sigma = 0.1;
  h.gm_tau_s = 1800.0;
  h.noise_sigma = 0.05;
  ChannelErrorConfig rot;
  rot.noise_sigma = 0.5;
  auto errors = b.read_errors(r, ch, {h, rot});
  return std::make_unique<GyroCompass>(std::move(c), std::move(errors), b.rng(), p);
}

}  // namespace vw::sensors
