#pragma once
// The scenario section "sensors" (format: docs/sensors.md): which equipment each vessel type,
// vessel and shore station carries, the chart depth and world segments the sensors see, and
// where the NMEA sentences go. Validated as a whole when the scenario is loaded.
#include <cstdint>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sensors/depth_lookup.h"
#include "sensors/ray_world.h"
#include "world/magnetic_variation.h"

namespace vw::sensors {

// One sink of the NMEA stream.
struct OutputConfig {
  enum class Kind { kUdp, kTcp, kIec450, kLog } kind = Kind::kUdp;
  std::string json_path;           // for error messages when the sink cannot be opened
  std::string host = "127.0.0.1";  // udp: destination; iec61162_450: multicast group
  std::uint16_t port = 10110;
  std::string bind_address = "127.0.0.1";    // loopback unless the scenario says otherwise
  std::string file;                          // log: path (relative paths: the run's out dir)
  bool timestamps = true;                    // log: "ISO-UTC sentence" lines, else raw NMEA
  int max_clients = 16;                      // tcp
  std::size_t client_buffer_bytes = 262144;  // tcp: queued bytes before a slow client is dropped
  std::vector<std::string> sources;          // platform ids whose sentences go here; empty: all
};

struct ShoreStationConfig {
  std::string id;
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_deg = 0.0;  // the reference direction of its sensors' bearings
  nlohmann::json equipment;  // array of sensor entries
  std::string json_path;
};

struct SensorsConfig {
  std::string file;  // scenario file, for errors
  std::vector<OutputConfig> outputs;
  std::shared_ptr<const DepthLookup> depth;     // null: no chart depth
  std::shared_ptr<const SegmentGrid> segments;  // null: no world segments
  // Magnetic variation for the sentences that carry magnetic angles (RMC, VTG); null: none
  // (those fields stay empty). "magnetic_variation" in the section, else the scenario's chart.
  std::shared_ptr<const world::MagneticVariation> magnetic_variation;
  bool magnetic_variation_given = false;  // the section has the key (false included)
  // Equipment arrays with their JSON paths.
  std::map<std::string, std::pair<nlohmann::json, std::string>> by_type;
  std::map<std::string, std::pair<nlohmann::json, std::string>> by_vessel;
  std::vector<ShoreStationConfig> shore_stations;
};

// Parses and validates the section (every equipment entry is built once to check it).
// `georeferenced`: whether the net can give latitude/longitude (GPS needs it).
SensorsConfig read_sensors_section(const nlohmann::json& section, const std::string& file,
                                   bool georeferenced);

}  // namespace vw::sensors
