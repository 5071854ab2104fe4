#pragma once
// Angular GPS (GNSS compass): heading from the carrier-phase baseline between two antennas.
// The heading error is a Gauss–Markov process with σ = atan(σ_baseline / baseline) plus white
// noise of half that σ: a longer baseline gives a better heading (docs/sensors.md).
// Channel: heading_deg. Sentences: HDT, THS (talker GP).
#include <memory>

#include "core/true_north_cache.h"
#include "sensors/sensor.h"
#include "sensors/sensor_build.h"

namespace vw::sensors {

struct AngularGpsParameters {
  double baseline_m = 1.0;          // antenna separation
  double baseline_sigma_m = 0.005;  // σ of the relative antenna position across the baseline
  double gm_tau_s = 60.0;           // correlation time of the heading error (multipath)
};

class AngularGps final : public Sensor {
 public:
  AngularGps(SensorCommon common, std::vector<ChannelErrorConfig> errors, core::RandomStream rng)
      : Sensor(std::move(common), channel_names(), std::move(errors), rng) {}
  std::string_view type() const override { return "angular_gps"; }
  static const std::vector<std::string>& channel_names();
  // Heading σ (degrees) of the Gauss–Markov term for a baseline.
  static double heading_sigma_deg(const AngularGpsParameters& p);

 protected:
  void truth_values(const Truth& truth, const SensorWorld& world, double* values) override;
  void encode(const Truth& truth, const SensorWorld& world, const double* measured, bool valid,
              SampleSentences& out) override;

 private:
  core::TrueNorthCache north_;
};

std::unique_ptr<Sensor> build_angular_gps(core::ObjectReader& r, const SensorBuild& b);

// HDT/THS for a measured heading, shared by the heading sensors.
void encode_heading(const std::vector<std::string>& sentences, const std::string& talker,
                    double heading_deg, bool valid, SampleSentences& out);

}  // namespace vw::sensors
