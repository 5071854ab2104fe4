#pragma once
// Ultrasonic and laser distance meters: range from a mount point on the hull (or on a shore
// station) along a bearing relative to the bow (or the station's reference direction) to the
// nearest other hull or world segment. The ultrasonic meter's beam is a cone: five rays across
// beam_width_deg, the nearest echo wins; the laser is one ray. Channel: range_m.
//
// Sentence (proprietary, IEC 61162-1 §7.3.3, manufacturer mnemonic "VWW"):
//   $PVWWDST,<sensor id>,<U|L>,<bearing rel. deg>,<range m>,<A|V>*hh
// U ultrasonic / L laser; range with 2 decimals, empty with status V when there is no echo
// within the maximum range or the sensor failed.
#include <memory>

#include "sensors/sensor.h"
#include "sensors/sensor_build.h"

namespace vw::sensors {

enum class DistanceKind { kUltrasonic, kLaser };

struct DistanceParameters {
  DistanceKind kind = DistanceKind::kUltrasonic;
  double forward_m = 0.0;     // mount ahead of the reference point
  double starboard_m = 0.0;   // mount to starboard of it
  double bearing_deg = 90.0;  // direction relative to the bow, clockwise
  double max_range_m = 15.0;
  double min_range_m = 0.3;  // closer echoes are lost in the ring-down
  double beam_width_deg = 20.0;
};

class DistanceMeter final : public Sensor {
 public:
  DistanceMeter(SensorCommon common, std::vector<ChannelErrorConfig> errors, core::RandomStream rng,
                DistanceParameters p)
      : Sensor(std::move(common), channel_names(), std::move(errors), rng), p_(p) {
    name_field_ = protocols::nmea::escape_text(this->common().name);  // once, not per sentence
  }
  std::string_view type() const override {
    return p_.kind == DistanceKind::kLaser ? "laser_distance" : "ultrasonic_distance";
  }
  static const std::vector<std::string>& channel_names();

 protected:
  void truth_values(const Truth& truth, const SensorWorld& world, double* values) override;
  void encode(const Truth& truth, const SensorWorld& world, const double* measured, bool valid,
              SampleSentences& out) override;

 private:
  DistanceParameters p_;
  std::string name_field_;
};

std::unique_ptr<Sensor> build_distance_meter(core::ObjectReader& r, const SensorBuild& b,
                                             DistanceKind kind);

}  // namespace vw::sensors
