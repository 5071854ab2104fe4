#pragma once
// The scenario's "direction_finders" and "voice_calls" sections (docs/direction-finder.md),
// parsed and validated before any output exists: every error is a core::ConfigError naming the
// scenario file, the JSON path and the fix.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/geodesy.h"
#include "direction_finder/df_bearing_model.h"

namespace vw::direction_finder {

struct DfUdpConfig {
  std::string host = "127.0.0.1";
  std::uint16_t port = 10115;
  std::string bind_address = "127.0.0.1";
};

struct DirectionFinderConfig {
  std::string id;  // in the sentence and the default log name df_<id>.log
  core::GeoPoint position;
  DfErrorModel model;
  bool report_mmsi = true;  // the DF decodes the AIS burst it takes a bearing on
  std::string log_file;     // relative to the run's output folder; "" = no log
  bool log_timestamps = true;
  std::optional<DfUdpConfig> udp;  // absent = no UDP
};

struct ScheduledVoiceCall {
  double t_s = 0.0;  // simulation time
  std::string vessel;
};

struct VoiceCallConfig {
  std::vector<ScheduledVoiceCall> scheduled;  // in time order
  double rate_per_vessel_h = 0.0;             // drawn calls: a Poisson process per vessel
};

struct DirectionFinderSetup {
  std::vector<DirectionFinderConfig> stations;
  VoiceCallConfig voice_calls;
};

// Either section may be null (absent). Throws core::ConfigError.
DirectionFinderSetup parse_direction_finders(const nlohmann::json& direction_finders,
                                             const nlohmann::json& voice_calls,
                                             const std::string& file);

}  // namespace vw::direction_finder
