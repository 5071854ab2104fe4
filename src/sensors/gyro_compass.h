#pragma once
// Gyro compass with its error dynamics (Bowditch, The American Practical Navigator, 2019,
// ch. 8; IMO A.424(XI)):
// - steaming (speed/latitude) error δ = atan(v_N / (Ω·R·cos φ + v_E)), the compass reading
//   high when steaming north. The compass settles to δ with a first-order lag of
//   `settling_tau_s` (a damped gyro's settling); a corrector using the ship's own speed and
//   latitude removes the *settled* value, so after a change of course or speed a transient
//   (ballistic-like) error remains that decays with settling_tau_s.
// - a slowly wandering settle-point error (Gauss–Markov) and white noise, both × sec φ.
// Headings are true (from true north at the ship, docs/sensors.md "Frames").
// Channels: heading_deg, rot_deg_per_min. Sentences: HDT, THS, ROT (talker HE).
#include <memory>

#include "core/true_north_cache.h"
#include "sensors/sensor.h"
#include "sensors/sensor_build.h"

namespace vw::sensors {

struct GyroParameters {
  bool speed_correction = true;   // the corrector is fed with speed and latitude
  double settling_tau_s = 600.0;  // how fast the gyro follows a change of the steaming error
  double latitude_deg = 50.0;     // used when the net is not geo-referenced
};

// The steaming error in degrees for a ground velocity at a latitude.
double gyro_steaming_error_deg(double v_east_mps, double v_north_mps, double latitude_deg);

class GyroCompass final : public Sensor {
 public:
  GyroCompass(SensorCommon common, std::vector<ChannelErrorConfig> errors, core::RandomStream rng,
              GyroParameters p)
      : Sensor(std::move(common), channel_names(), std::move(errors), rng), p_(p) {}
  std::string_view type() const override { return "gyro_compass"; }
  static const std::vector<std::string>& channel_names();
  double deflection_deg() const { return deflection_deg_; }

 protected:
  void truth_values(const Truth& truth, const SensorWorld& world, double* values) override;
  void dynamic_errors(const Truth& truth, double dt_s, double* values) override;
  double sigma_factor(const Truth& truth, const SensorWorld& world) override;
  void encode(const Truth& truth, const SensorWorld& world, const double* measured, bool valid,
              SampleSentences& out) override;

 private:
  void update_latitude(const Truth& truth, const SensorWorld& world);
  GyroParameters p_;
  double latitude_deg_ = 0.0;
  double latitude_t_s_ = -1e300;  // latitude is refreshed once a minute (a PROJ call)
  double deflection_deg_ = 0.0;   // the compass's settled north deflection
  bool deflection_started_ = false;
  core::TrueNorthCache north_;
  double true_north_grid_rad_ = 0.0;  // γ of the current sample
};

std::unique_ptr<Sensor> build_gyro_compass(core::ObjectReader& r, const SensorBuild& b);

}  // namespace vw::sensors
