#pragma once
// The direction finder's output sentence (docs/direction-finder.md). tshark decodes no ASTERIX
// CAT205, so bearings go out as a documented NMEA 0183 proprietary sentence:
//   $PVWDB,<station>,<hhmmss.ss>,<bearing>,T,<sigma>,<mmsi>,<channel>*hh
// station: the DF's id (NMEA-safe characters), hhmmss.ss: UTC of the transmission's start,
// bearing: measured true bearing in degrees (1 decimal), sigma: the 1σ error the DF claims
// (1 decimal), mmsi: the sender's MMSI when the DF is fed by an AIS receiver (empty otherwise),
// channel: A or B (AIS 1/2), or V for a voice call.
#include <cstdint>
#include <optional>
#include <string>

namespace vw::direction_finder {

struct DfReport {
  std::string station;
  double utc_s = 0.0;
  double bearing_deg = 0.0;
  double sigma_deg = 0.0;
  std::optional<std::uint32_t> mmsi;
  char channel = 'A';
};

// The sentence with checksum and CR LF. Throws protocols::NmeaError on a station id with a
// reserved character.
std::string df_sentence(const DfReport& report);

}  // namespace vw::direction_finder
