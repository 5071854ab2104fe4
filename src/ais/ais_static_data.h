#pragma once
// The static and voyage data of one vessel's transponder: scenario overrides (per vessel id,
// then per vessel type) over deterministic defaults derived from the vessel id and type.
#include <cstdint>
#include <string>

#include "ais/ais_config.h"
#include "protocols/ais_messages.h"
#include "vessel/vessel_type.h"

namespace vw::ais {

struct AisStaticData {
  TransponderClass transponder_class = TransponderClass::kA;
  std::uint32_t mmsi = 0;
  std::uint32_t imo = 0;
  std::string name;
  std::string callsign;
  std::string destination;
  int ship_type = 0;
  protocols::ais::ShipDimensions dimensions;
  double draught_m = 0.0;
  double antenna_height_m = 0.0;
  bool extended_class_b = false;
};

// Defaults: MMSI 211xxxxxx (MID 211, Germany — the demo waterway) from a hash of the id; name:
// the id upper-cased, '_' as '-', characters outside the AIS alphabet as spaces, at most 20;
// call sign "D" + 5 characters of the hash; dimensions with the GNSS antenna at 80 % of the length
// from the bow on the centre line; ship type by type name (cargo 79, tanker 89, passenger 69, tug
// 52, push/tow 31, recreational/pleasure 37, else 90); draught = the type's draft; antenna height =
// the type's air draft (at least 2 m); class B-CS for recreational/pleasure types, else A.
AisStaticData default_static_data(const std::string& vessel_id, const vessel::VesselType& type);

// default_static_data, then the type's override, then the vessel's override.
AisStaticData static_data_for(const std::string& vessel_id, const vessel::VesselType& type,
                              const AisConfig& config);

// The next MMSI after `mmsi` in the same 211xxxxxx block (wraps), to resolve hash clashes.
std::uint32_t next_ship_mmsi(std::uint32_t mmsi);

}  // namespace vw::ais
