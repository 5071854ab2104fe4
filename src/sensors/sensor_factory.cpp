#include "sensors/sensor_factory.h"

#include "core/json_object_reader.h"
#include "sensors/angular_gps.h"
#include "sensors/depth_sounder.h"
#include "sensors/distance_meter.h"
#include "sensors/gps_receiver.h"
#include "sensors/gyro_compass.h"
#include "sensors/rate_gyro.h"
#include "sensors/rudder_indicator.h"
#include "sensors/speed_log.h"

namespace vw::sensors {

const std::vector<std::string>& sensor_types() {
  static const std::vector<std::string> t{"gps",           "angular_gps",         "gyro_compass",
                                          "rate_gyro",     "rudder_indicator",    "speed_log",
                                          "depth_sounder", "ultrasonic_distance", "laser_distance"};
  return t;
}

std::unique_ptr<Sensor> make_sensor(const nlohmann::json& entry, const std::string& file,
                                    const std::string& path, const SensorBuild& build) {
  core::ObjectReader r(entry, file, path);
  const auto& type_json = r.required("type");
  if (!type_json.is_string()) r.fail(r.at("type"), "must be a string");
  const std::string type = type_json.get<std::string>();
  std::unique_ptr<Sensor> s;
  if (type == "gps")
    s = build_gps(r, build);
  else if (type == "angular_gps")
    s = build_angular_gps(r, build);
  else if (type == "gyro_compass")
    s = build_gyro_compass(r, build);
  else if (type == "rate_gyro")
    s = build_rate_gyro(r, build);
  else if (type == "rudder_indicator")
    s = build_rudder_indicator(r, build);
  else if (type == "speed_log")
    s = build_speed_log(r, build);
  else if (type == "depth_sounder")
    s = build_depth_sounder(r, build);
  else if (type == "ultrasonic_distance")
    s = build_distance_meter(r, build, DistanceKind::kUltrasonic);
  else if (type == "laser_distance")
    s = build_distance_meter(r, build, DistanceKind::kLaser);
  else {
    std::string known;
    for (const auto& t : sensor_types()) known += (known.empty() ? "" : ", ") + t;
    r.fail(r.at("type"), "unknown sensor type '" + type + "'", "one of " + known);
  }
  r.reject_unknown_keys();
  return s;
}

}  // namespace vw::sensors
