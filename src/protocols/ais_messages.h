#pragma once
// Encoders of AIS messages (ITU-R M.1371-5 Annex 8) into their bit payloads. Feed the bits to
// vdm_sentences() / VdmEncoder (ais_bits.h) to get "!AIVDM"/"!AIVDO" sentences.
//
// Inputs are physical units with the unit in the name: latitude/longitude in degrees (north,
// east positive), speed over ground in knots (_kn; convert m/s with core::mps_to_kn), course
// and heading in degrees clockwise from true north, rate of turn in degrees per minute
// (positive: turning to starboard), dimensions and draught in metres. A std::nullopt field is
// sent as the standard "not available" value. Rounding is to the nearest step of the field:
// position 1/10000 minute, SOG 0.1 kn, COG 0.1°, heading 1°, draught 0.1 m, dimensions 1 m.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/geodesy.h"
#include "protocols/ais_bits.h"

namespace vw::protocols::ais {

using Bits = std::vector<std::uint8_t>;

// ---- field conversions (exposed for tests and other encoders) -----------------------------

// Longitude field (28 bits signed): 1/10000 minute, 181° (0x6791AC0) when absent.
std::int32_t longitude_field(const std::optional<double>& lon_deg);
// Latitude field (27 bits signed): 1/10000 minute, 91° (0x3412140) when absent.
std::int32_t latitude_field(const std::optional<double>& lat_deg);
// SOG (10 bits): 0.1 kn, 1022 for 102.2 kn or more, 1023 when absent.
std::uint32_t sog_field(const std::optional<double>& sog_kn);
// COG (12 bits): 0.1°, 0..3599, 3600 when absent.
std::uint32_t cog_field(const std::optional<double>& cog_deg);
// True heading (9 bits): 0..359, 511 when absent.
std::uint32_t heading_field(const std::optional<double>& heading_deg);
// Rate of turn (8 bits signed). From a turn indicator: ROT_AIS = round(4.733·sqrt(|ROT|))
// with the sign of ROT, limited to ±126 (708°/min). Without a turn indicator
// (from_turn_indicator = false): ±127 when turning faster than 5° per 30 s, else 0.
// -128 when absent.
std::int32_t rot_field(const std::optional<double>& rot_deg_per_min,
                       bool from_turn_indicator = true);
// Draught (8 bits): 0.1 m, 255 for 25.5 m or more, 0 when absent.
std::uint32_t draught_field(const std::optional<double>& draught_m);

// ---- communication state (M.1371-5 Annex 2 §3.3.7.2.2 and §3.3.7.3.2) ---------------------

enum class SyncState : std::uint8_t {
  kUtcDirect = 0,
  kUtcIndirect = 1,
  kBaseStation = 2,       // synchronised to a base station
  kNumberOfStations = 3,  // synchronised to the station with the most received stations
};

// SOTDMA communication state (19 bits): sync state 2, slot time-out 3, sub message 14.
// The sub message depends on the slot time-out:
//   3, 5, 7: number of received stations;   2, 4, 6: slot number of this transmission;
//   1: UTC hour (5 bits) and minute (7 bits), 2 bits unused;   0: slot offset.
struct SotdmaState {
  SyncState sync_state = SyncState::kUtcDirect;
  int slot_timeout = 0;       // frames left until a new slot is chosen, 0..7
  int received_stations = 0;  // 0..16383
  int slot_number = 0;        // 0..2249
  int utc_hour = 0;           // 0..23 (24 = not available)
  int utc_minute = 0;         // 0..59 (60 = not available)
  int slot_offset = 0;        // 0..16383
};
std::uint32_t sotdma_bits(const SotdmaState& s);

// ITDMA communication state (19 bits): sync state 2, slot increment 13, number of slots 3,
// keep flag 1.
struct ItdmaState {
  SyncState sync_state = SyncState::kUtcDirect;
  int slot_increment = 0;   // 0..8191 (0: no more transmissions)
  int number_of_slots = 0;  // 0..7 (1..5 slots, or 6/7 for 1/2 slots with offset)
  bool keep_flag = false;
};
std::uint32_t itdma_bits(const ItdmaState& s);

// The fixed communication state a class B "CS" unit sends ("1100000000000000110", with the
// selector flag set to ITDMA), M.1371-5 Annex 8 Table 49.
inline constexpr ItdmaState kClassBCsCommState{SyncState::kNumberOfStations, 0, 3, false};

// ---- shared field groups -------------------------------------------------------------------

// Reference point of the reported position: distances to bow, stern, port and starboard, in
// metres (rounded; 511 m / 63 m mean "that much or more"; all 0 = not available).
struct ShipDimensions {
  double to_bow_m = 0.0;
  double to_stern_m = 0.0;
  double to_port_m = 0.0;
  double to_starboard_m = 0.0;
};

// Electronic position fixing device: 0 undefined, 1 GPS, 2 GLONASS, 3 combined GPS/GLONASS,
// 4 Loran-C, 5 Chayka, 6 integrated navigation system, 7 surveyed, 8 Galileo,
// 15 internal GNSS.
enum class Epfd : std::uint8_t {
  kUndefined = 0,
  kGps = 1,
  kGlonass = 2,
  kGpsGlonass = 3,
  kLoranC = 4,
  kChayka = 5,
  kIntegrated = 6,
  kSurveyed = 7,
  kGalileo = 8,
  kInternalGnss = 15,
};

// Navigational status (types 1-3).
enum class NavStatus : std::uint8_t {
  kUnderWayUsingEngine = 0,
  kAtAnchor = 1,
  kNotUnderCommand = 2,
  kRestrictedManoeuvrability = 3,
  kConstrainedByDraught = 4,
  kMoored = 5,
  kAground = 6,
  kEngagedInFishing = 7,
  kUnderWaySailing = 8,
  kAisSartActive = 14,
  kNotDefined = 15,
};

// The second of the UTC minute of the report, or 60 (not available), 61 (manual input),
// 62 (dead reckoning), 63 (positioning system inoperative).
int utc_second_of(double utc_s);  // floor(utc_s) mod 60

// ---- messages --------------------------------------------------------------------------------

// Types 1, 2 (SOTDMA) and 3 (ITDMA): class A position report, 168 bits.
struct PositionReportA {
  int message_type = 1;  // 1 scheduled, 2 assigned scheduled, 3 special (response to interrogation)
  int repeat = 0;        // 0..3
  std::uint32_t mmsi = 0;
  NavStatus nav_status = NavStatus::kNotDefined;
  std::optional<double> rot_deg_per_min;
  bool rot_from_turn_indicator = true;
  std::optional<double> sog_kn;
  bool position_accuracy_high = false;  // true: better than 10 m (DGNSS)
  std::optional<core::GeoPoint> position;
  std::optional<double> cog_deg;
  std::optional<double> heading_deg;
  int utc_second = 60;
  int special_manoeuvre = 0;  // 0 not available, 1 not engaged, 2 engaged
  bool raim = false;
  SotdmaState sotdma;  // types 1 and 2
  ItdmaState itdma;    // type 3
};
Bits encode_position_report_a(const PositionReportA& m);

// UTC date and time fields of types 4 and 11; the defaults are "not available".
struct AisUtc {
  int year = 0;     // 1..9999, 0 n/a
  int month = 0;    // 1..12, 0 n/a
  int day = 0;      // 1..31, 0 n/a
  int hour = 24;    // 0..23, 24 n/a
  int minute = 60;  // 0..59, 60 n/a
  int second = 60;  // 0..59, 60 n/a
};
// The AisUtc of a Unix time (seconds truncated).
AisUtc ais_utc_from_unix(double utc_s);

// Type 4: base station report, 168 bits (SOTDMA).
struct BaseStationReport {
  int repeat = 0;
  std::uint32_t mmsi = 0;
  AisUtc utc;
  bool position_accuracy_high = false;
  std::optional<core::GeoPoint> position;
  Epfd epfd = Epfd::kUndefined;
  bool raim = false;
  SotdmaState sotdma;
};
Bits encode_base_station_report(const BaseStationReport& m);

// Estimated time of arrival (type 5); the defaults are "not available".
struct AisEta {
  int month = 0;    // 1..12, 0 n/a
  int day = 0;      // 1..31, 0 n/a
  int hour = 24;    // 0..23, 24 n/a
  int minute = 60;  // 0..59, 60 n/a
};
AisEta ais_eta_from_unix(double utc_s);

// Type 5: static and voyage related data, 424 bits (two VDM fragments).
struct StaticVoyageData {
  int repeat = 0;
  std::uint32_t mmsi = 0;
  int ais_version = 0;    // 0: M.1371-1, 1: -3, 2: -5
  std::uint32_t imo = 0;  // 0 = not available
  std::string callsign;   // up to 7 characters
  std::string name;       // up to 20 characters
  int ship_type = 0;      // 0..255 (0 = not available)
  ShipDimensions dimensions;
  Epfd epfd = Epfd::kUndefined;
  AisEta eta;
  std::optional<double> draught_m;
  std::string destination;  // up to 20 characters
  bool dte_ready = true;    // data terminal equipment available (sent as 0)
};
Bits encode_static_voyage_data(const StaticVoyageData& m);

// Type 18: standard class B position report, 168 bits.
struct ClassBPositionReport {
  int repeat = 0;
  std::uint32_t mmsi = 0;
  int regional_reserved = 0;  // 8 bits, regional applications
  std::optional<double> sog_kn;
  bool position_accuracy_high = false;
  std::optional<core::GeoPoint> position;
  std::optional<double> cog_deg;
  std::optional<double> heading_deg;
  int utc_second = 60;
  int regional_reserved_2 = 0;  // 2 bits
  bool cs_unit = true;          // class B "CS" (carrier sense) unit, else "SO" (SOTDMA)
  bool has_display = false;
  bool has_dsc = false;
  bool whole_band = true;  // can use the whole marine band
  bool accepts_message_22 = false;
  bool assigned_mode = false;
  bool raim = false;
  bool itdma_selected = true;  // communication state selector: ITDMA (1) or SOTDMA (0)
  SotdmaState sotdma;
  ItdmaState itdma = kClassBCsCommState;
};
Bits encode_class_b_position_report(const ClassBPositionReport& m);

// Type 19: extended class B position report, 312 bits.
struct ExtendedClassBPositionReport {
  int repeat = 0;
  std::uint32_t mmsi = 0;
  int regional_reserved = 0;  // 8 bits
  std::optional<double> sog_kn;
  bool position_accuracy_high = false;
  std::optional<core::GeoPoint> position;
  std::optional<double> cog_deg;
  std::optional<double> heading_deg;
  int utc_second = 60;
  int regional_reserved_4 = 0;  // 4 bits
  std::string name;             // up to 20 characters
  int ship_type = 0;
  ShipDimensions dimensions;
  Epfd epfd = Epfd::kUndefined;
  bool raim = false;
  bool dte_ready = true;
  bool assigned_mode = false;
};
Bits encode_extended_class_b_position_report(const ExtendedClassBPositionReport& m);

// Type 24 part A (name), 160 bits, as class B CS units send it.
struct StaticDataReportA {
  int repeat = 0;
  std::uint32_t mmsi = 0;
  std::string name;  // up to 20 characters
};
Bits encode_static_data_report_a(const StaticDataReportA& m);

// Type 24 part B, 168 bits. The vendor id is the manufacturer (3 characters), unit model code
// (4 bits) and serial number (20 bits). Auxiliary craft (MMSI 98xxxyyyy) send the mother
// ship's MMSI instead of the dimensions.
struct StaticDataReportB {
  int repeat = 0;
  std::uint32_t mmsi = 0;
  int ship_type = 0;
  std::string vendor_id;            // manufacturer mnemonic, up to 3 characters
  int unit_model = 0;               // 0..15
  std::uint32_t serial_number = 0;  // 0..1048575
  std::string callsign;             // up to 7 characters
  ShipDimensions dimensions;
  std::optional<std::uint32_t> mothership_mmsi;
  Epfd epfd = Epfd::kUndefined;  // M.1371-5; older units send 0 (spare)
};
Bits encode_static_data_report_b(const StaticDataReportB& m);

// Type 21: aid-to-navigation report, 272 bits plus the name extension (up to 14 more
// characters, padded with spare bits to a whole number of bytes).
struct AidToNavigationReport {
  int repeat = 0;
  std::uint32_t mmsi = 0;
  int aid_type = 0;  // 0..31 (M.1371-5 Table 74), 0 = not specified
  std::string name;  // up to 34 characters: 20 in the name field, the rest in the extension
  bool position_accuracy_high = false;
  std::optional<core::GeoPoint> position;
  ShipDimensions dimensions;
  Epfd epfd = Epfd::kUndefined;
  int utc_second = 60;
  bool off_position = false;
  int regional_reserved = 0;  // 8 bits
  bool raim = false;
  bool virtual_aid = false;
  bool assigned_mode = false;
};
Bits encode_aid_to_navigation_report(const AidToNavigationReport& m);

}  // namespace vw::protocols::ais
