#pragma once
// Reading the keys every sensor entry shares ("id", "rate_hz", "latency_s", "talker",
// "sentences", "errors", "failures"), for the per-sensor build functions.
#include <cstdint>
#include <string>
#include <vector>

#include "core/json_object_reader.h"
#include "core/random_stream.h"
#include "sensors/error_model.h"
#include "sensors/sensor.h"

namespace vw::sensors {

struct SensorDefaults {
  double rate_hz = 1.0;
  std::string talker;
  std::vector<std::string> sentences;  // written when the entry names none
  std::vector<std::string> allowed;    // formatters this sensor can write
};

// A mount point on the hull, metres from the reference point: the longest ships are under 460 m, so
// an offset beyond 500 m is a typo (docs/sensors.md).
inline double mount_offset_m(core::ObjectReader& r, const std::string& key, double fallback = 0.0) {
  return r.in_range(key, fallback, -500.0, 500.0,
                    "metres from the vessel's reference point; ships are under 460 m");
}

struct SensorBuild {
  std::uint64_t seed = 0;
  std::string stream_name;    // "<platform id>/<sensor id>": the sensor's random stream
  bool georeferenced = true;  // the net can give latitude/longitude
  bool shore = false;         // mounted on a shore station

  SensorCommon read_common(core::ObjectReader& r, const SensorDefaults& d,
                           const std::vector<std::string>& channels) const;
  // "errors": {"<channel>": {bias, drift_per_s, noise_sigma, gm_sigma, gm_tau_s, scale}}
  std::vector<ChannelErrorConfig> read_errors(core::ObjectReader& r,
                                              const std::vector<std::string>& channels,
                                              std::vector<ChannelErrorConfig> defaults) const;
  core::RandomStream rng() const { return core::RandomStream(seed, "sensor:" + stream_name); }
};

}  // namespace vw::sensors
