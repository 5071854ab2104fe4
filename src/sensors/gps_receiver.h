#pragma once
// GNSS position receiver in four grades. Position errors per horizontal axis are a first-order
// Gauss–Markov process plus white noise (values and sources: docs/sensors.md, "GPS grades");
// velocity errors are white. Channels: x_m, y_m (antenna position east/north, network frame),
// ve_mps, vn_mps (velocity over ground east/north of true north: RMC/VTG courses are true).
// Sentences: GGA, RMC, VTG, GLL, ZDA (talker GP).
#include <memory>
#include <string>

#include "core/json_object_reader.h"
#include "core/true_north_cache.h"
#include "sensors/local_geo_frame.h"
#include "sensors/sensor.h"
#include "sensors/sensor_build.h"

namespace vw::sensors {

enum class GpsGrade { kStandard, kDgps, kPdgps, kCpdgps };

struct GpsGradeModel {
  const char* name;
  double gm_sigma_m;          // Gauss–Markov σ per horizontal axis
  double gm_tau_s;            // its correlation time
  double noise_sigma_m;       // white position noise per axis
  double velocity_sigma_mps;  // white velocity noise per axis
  int gga_quality;            // 1 SPS, 2 DGPS, 5 float RTK, 4 fixed RTK
  char mode;                  // FAA mode indicator for RMC/VTG/GLL
  double hdop;
};

// The table of docs/sensors.md. Throws std::out_of_range for a name not in it.
const GpsGradeModel& gps_grade(GpsGrade grade);
bool parse_gps_grade(const std::string& name, GpsGrade& grade);

struct GpsParameters {
  GpsGrade grade = GpsGrade::kStandard;
  double antenna_forward_m = 0.0;    // antenna ahead of the reference point
  double antenna_starboard_m = 0.0;  // antenna to starboard of the reference point
  double antenna_height_m = 10.0;    // above the waterline: GGA altitude
  int satellites = 9;
  int dgps_station_id = 0;  // GGA field for the differential grades
};

class GpsReceiver final : public Sensor {
 public:
  GpsReceiver(SensorCommon common, std::vector<ChannelErrorConfig> errors, core::RandomStream rng,
              GpsParameters p);
  std::string_view type() const override { return "gps"; }
  static const std::vector<std::string>& channel_names();
  const GpsParameters& parameters() const { return p_; }

 protected:
  void truth_values(const Truth& truth, const SensorWorld& world, double* values) override;
  void encode(const Truth& truth, const SensorWorld& world, const double* measured, bool valid,
              SampleSentences& out) override;

 private:
  GpsParameters p_;
  LocalGeoFrame frame_;
  core::TrueNorthCache north_;
};

std::unique_ptr<Sensor> build_gps(core::ObjectReader& r, const SensorBuild& b);

}  // namespace vw::sensors
