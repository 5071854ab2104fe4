#pragma once
// Reads back what a shore station's receiver decoded (ITU-R M.1371-5 payloads, one bit per
// element as ais_bits.h writes them): the position reports of class A (types 1–3) and class B
// (18, 19), base station reports (4), aid-to-navigation reports (21, with the name extension)
// and the names of the static messages (5, 19, 24 part A). Fields "not available" stay empty;
// other messages give nothing.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vw::web {

struct AisReport {
  int message_type = 0;
  std::uint32_t mmsi = 0;
  char transponder_class = 'A';            // 'B' for types 18, 19, 24
  std::optional<double> lat_deg, lon_deg;  // position reports (1–3, 4, 18, 19, 21) only
  std::optional<double> sog_kn, cog_deg, heading_deg;
  int nav_status = 15;              // class A: 0 under way, 1 at anchor, 5 moored, 15 not defined
  std::optional<std::string> name;  // types 5, 19, 21, 24A, trailing '@' and spaces removed
  int aid_type = 0;                 // type 21 (M.1371-5 Table 74)
  bool virtual_aid = false;         // type 21
};

// A base station (type 4) or an aid to navigation (type 21): a fixed station, not a vessel.
inline bool is_fixed_station_report(int message_type) {
  return message_type == 4 || message_type == 21;
}

// nullopt for a payload too short for its type or of a type not listed above.
std::optional<AisReport> decode_ais_report(const std::vector<std::uint8_t>& bits);

}  // namespace vw::web
