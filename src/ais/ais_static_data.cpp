#include "ais/ais_static_data.h"

#include <algorithm>

#include "core/random_stream.h"
#include "protocols/ais_bits.h"

namespace vw::ais {
namespace {

constexpr std::uint32_t kMmsiBlock = 211000000u;

bool has(const std::string& name, const char* word) { return name.find(word) != std::string::npos; }

int ship_type_of(const std::string& type_name) {
  if (has(type_name, "tanker")) return 89;
  if (has(type_name, "passenger")) return 69;
  if (has(type_name, "tug")) return 52;
  if (has(type_name, "push") || has(type_name, "tow")) return 31;
  if (has(type_name, "recreational") || has(type_name, "pleasure")) return 37;
  if (has(type_name, "cargo")) return 79;
  return 90;
}

std::string ais_name_of(const std::string& id) {
  std::string out;
  for (char c : id) {
    char u = (c >= 'a' && c <= 'z') ? static_cast<char>(c - 32) : c;
    if (u == '_') u = '-';  // decoders disagree on how to show code 31
    if (!protocols::ais::sixbit_text_code(u) || u == '@') u = ' ';
    out.push_back(u);
    if (out.size() == 20) break;
  }
  return out;
}

}  // namespace

std::uint32_t next_ship_mmsi(std::uint32_t mmsi) {
  return kMmsiBlock + (mmsi - kMmsiBlock + 1) % 1000000u;
}

AisStaticData default_static_data(const std::string& vessel_id, const vessel::VesselType& type) {
  AisStaticData d;
  const std::uint64_t h = core::hash_name(vessel_id);
  d.mmsi = kMmsiBlock + static_cast<std::uint32_t>(h % 1000000u);
  d.name = ais_name_of(vessel_id);
  static const char* const kAlnum = "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  d.callsign = std::string(1, 'D');  // not = "D": GCC 12 warns falsely (-Wrestrict) on that
  std::uint64_t k = h / 1000000u;
  for (int i = 0; i < 5; ++i, k /= 36) d.callsign.push_back(kAlnum[k % 36]);
  d.ship_type = ship_type_of(type.name);
  d.dimensions = {0.8 * type.length_m, 0.2 * type.length_m, 0.5 * type.beam_m, 0.5 * type.beam_m};
  d.draught_m = std::min(25.5, type.draft_m);
  d.antenna_height_m = std::max(2.0, type.air_draft_m);
  d.transponder_class = (d.ship_type == 37) ? TransponderClass::kBCs : TransponderClass::kA;
  return d;
}

namespace {
void apply(const StaticDataOverride& o, AisStaticData& d) {
  if (o.transponder_class) d.transponder_class = *o.transponder_class;
  if (o.mmsi) d.mmsi = *o.mmsi;
  if (o.imo) d.imo = *o.imo;
  if (o.name) d.name = *o.name;
  if (o.callsign) d.callsign = *o.callsign;
  if (o.destination) d.destination = *o.destination;
  if (o.ship_type) d.ship_type = *o.ship_type;
  if (o.dimensions) d.dimensions = *o.dimensions;
  if (o.draught_m) d.draught_m = *o.draught_m;
  if (o.antenna_height_m) d.antenna_height_m = *o.antenna_height_m;
  if (o.extended_class_b) d.extended_class_b = *o.extended_class_b;
}
}  // namespace

AisStaticData static_data_for(const std::string& vessel_id, const vessel::VesselType& type,
                              const AisConfig& config) {
  AisStaticData d = default_static_data(vessel_id, type);
  if (auto it = config.by_type.find(type.name); it != config.by_type.end()) apply(it->second, d);
  if (auto it = config.by_vessel.find(vessel_id); it != config.by_vessel.end())
    apply(it->second, d);
  return d;
}

}  // namespace vw::ais
