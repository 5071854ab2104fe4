#pragma once
// The scenario's "radar" section (format: docs/radar.md §6): the world file, radar parameter
// defaults, effects (sea, rain, interference), shore radar sites and radars on vessels.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/geodesy.h"
#include "radar/radar_parameters.h"
#include "radar/radar_processing_config.h"
#include "radar/radar_video.h"
#include "radar/radar_world.h"

namespace vw::radar {

struct RadarOutputConfig {
  bool udp = true;
  std::string udp_host = "127.0.0.1";
  std::uint16_t udp_port = 8600;
  std::uint16_t source_port = 0;  // 0: 40000 + radar index (also the port written to the pcap)
  std::string pcap_file;          // "" = none; relative to the output directory
  std::vector<std::uint64_t> ppi_revolutions;  // revolutions pictured as PNG (0 = the first)
  int ppi_size_px = 1024;
  std::uint8_t sac = 0, sic = 1;
};

struct RadarSiteConfig {
  std::string id;
  std::string json_path;               // for error messages
  double x_m = 0, y_m = 0;             // sites: net frame
  std::string vessel_id, vessel_type;  // vessel radars: one of them
  RadarParameters parameters;
  RadarOutputConfig output;
  ProcessingConfig processing;  // mode kNone: no plots or tracks
};

struct RadarSectionConfig {
  std::string file;        // scenario file (error messages)
  std::string world_file;  // "" = open water only
  WorldOptions world;
  RadarEffects effects;
  bool sea_state_given = false;
  std::vector<RadarSiteConfig> sites;
  std::vector<RadarSiteConfig> vessel_radars;
};

// Throws core::ConfigError naming `file` and the JSON path ("/radar/...") of a bad entry.
RadarSectionConfig read_radar_section(const nlohmann::json& section, const std::string& file,
                                      const std::string& base_directory,
                                      const core::NetGeoreference* georeference);

}  // namespace vw::radar
