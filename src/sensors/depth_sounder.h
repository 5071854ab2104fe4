#pragma once
// Echo sounder: chart depth at the transducer's position minus the transducer's depth below
// the water line (depth below transducer), with white noise and a scale error (sound speed).
// DPT carries the offset transducer → keel (negative), so a receiver adding it gets the depth
// below keel. No bottom (unknown depth, out of range): empty fields.
// Channel: depth_m. Sentences: DBT, DPT (talker SD).
#include <memory>

#include "sensors/sensor.h"
#include "sensors/sensor_build.h"

namespace vw::sensors {

struct DepthSounderParameters {
  double transducer_forward_m = 0.0;
  double transducer_depth_m = -1.0;  // below the water line; < 0: the vessel's draft
  double max_range_m = 200.0;
};

class DepthSounder final : public Sensor {
 public:
  DepthSounder(SensorCommon common, std::vector<ChannelErrorConfig> errors, core::RandomStream rng,
               DepthSounderParameters p)
      : Sensor(std::move(common), channel_names(), std::move(errors), rng), p_(p) {}
  std::string_view type() const override { return "depth_sounder"; }
  static const std::vector<std::string>& channel_names();
  double transducer_depth_m(const vessel::VesselType& t) const;

 protected:
  void truth_values(const Truth& truth, const SensorWorld& world, double* values) override;
  void encode(const Truth& truth, const SensorWorld& world, const double* measured, bool valid,
              SampleSentences& out) override;

 private:
  DepthSounderParameters p_;
};

std::unique_ptr<Sensor> build_depth_sounder(core::ObjectReader& r, const SensorBuild& b);

}  // namespace vw::sensors
