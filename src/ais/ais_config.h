#pragma once
// The scenario's "ais" and "shore_stations" sections (docs/ais.md), parsed and validated: every
// error is a core::ConfigError naming the scenario file, the JSON path and the fix.
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/geodesy.h"
#include "protocols/ais_messages.h"

namespace vw::ais {

enum class TransponderClass { kA, kBCs, kBSo, kNone };
TransponderClass transponder_class_from(const std::string& text);  // "A", "B-CS", "B-SO", "none"
const char* to_string(TransponderClass c);

// Static data given for a vessel type or one vessel; anything absent keeps its default
// (docs/ais.md "Static data defaults").
struct StaticDataOverride {
  std::optional<TransponderClass> transponder_class;
  std::optional<std::uint32_t> mmsi;
  std::optional<std::uint32_t> imo;
  std::optional<std::string> name;
  std::optional<std::string> callsign;
  std::optional<std::string> destination;
  std::optional<int> ship_type;
  std::optional<protocols::ais::ShipDimensions> dimensions;
  std::optional<double> draught_m;
  std::optional<double> antenna_height_m;
  std::optional<bool> extended_class_b;  // class B: type 19 instead of the 24 A/B pair
};

// Where a receiver's (or the own ship's) sentences go. Relative log paths are under the run's
// output directory.
struct AisOutputConfig {
  bool udp = true;
  std::string host = "127.0.0.1";
  std::uint16_t port = 10110;
  std::string bind_address = "127.0.0.1";
  bool udp_tag_block = false;  // NMEA 4.0 tag block (s:, c:) on UDP sentences too
  std::string log_file;        // "" = no log
};

struct AidToNavigationConfig {
  std::uint32_t mmsi = 0;
  std::string name;
  core::GeoPoint position;
  int aid_type = 0;
  bool virtual_aid = false;
  double antenna_height_m = 3.0;
};

struct ChartAidsConfig {
  std::string world_file;  // DIR/NAME.world.json of enc2sumo; "" = none
  double antenna_height_m = 3.0;
  std::uint32_t first_mmsi = 992110000;  // 99 MID xxxx, numbered in file order
  int max_count = 500;
};

struct ShoreStationConfig {
  std::string name;
  core::GeoPoint position;
  double antenna_height_m = 30.0;
  // AIS equipment ("ais" sub-object); absent = the station has no AIS.
  bool has_ais = false;
  bool receiver = true;
  std::optional<std::uint32_t> base_station_mmsi;  // transmits type 4 every 10 s
  double max_range_km = 74.0;  // 40 NM: beyond the radio horizon nothing is received anyway
  AisOutputConfig output;
};

struct OwnShipConfig {
  std::string vessel_id;
  AisOutputConfig output;
};

struct VdlConfig {
  // Capture: the stronger of two overlapping transmissions is still decoded when it is at
  // least this much stronger; nullopt = every overlap destroys both.
  std::optional<double> capture_ratio_db = 10.0;
  double ship_max_range_km = 74.0;  // ship-to-ship and ship-to-own-ship limit
};

struct AisConfig {
  std::map<std::string, StaticDataOverride> by_type;    // key: vessel type name
  std::map<std::string, StaticDataOverride> by_vessel;  // key: vessel (SUMO) id
  std::vector<AidToNavigationConfig> aids;
  ChartAidsConfig chart_aids;
  std::vector<ShoreStationConfig> stations;  // only those with an "ais" sub-object
  std::optional<OwnShipConfig> own_ship;
  VdlConfig vdl;
};

// MMSI ranges we accept (ITU-R M.585): ships MID xxxxxx (MID 201..775), coast/base stations
// 00 MID xxxx, aids to navigation 99 MID xxxx.
bool is_ship_mmsi(std::uint32_t mmsi);
bool is_base_station_mmsi(std::uint32_t mmsi);
bool is_aid_mmsi(std::uint32_t mmsi);

// ais or shore_stations may be null (absent). Throws core::ConfigError.
AisConfig parse_ais_config(const nlohmann::json& ais, const nlohmann::json& shore_stations,
                           const std::string& file, const std::string& base_directory);

}  // namespace vw::ais
