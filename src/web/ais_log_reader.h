#pragma once
// Reads back a receiver's AIS log as the run writes it (docs/ais.md, "Outputs"): one sentence a
// line behind an NMEA 4.0 tag block, \s:<station>,c:<unix seconds>*hh\!AIVDM,…; fragments put
// together into one payload per message, one bit per element as ais_bits.h writes them, for
// `vwsim view` to show what the station received (docs/web-station.md).
#include <cstdint>
#include <string>
#include <vector>

namespace vw::web {

struct LoggedAisMessage {
  double rx_utc_s = 0.0;  // c: the UTC second of reception
  bool own = false;       // !AIVDO: the station's own transmitter (its base station, own ship)
  std::vector<std::uint8_t> bits;
};

struct AisLog {
  std::string file;
  std::string station;                     // s: of its lines
  std::vector<LoggedAisMessage> messages;  // in the file's (slot) order
};

// Whether the file's first line is a tag-block AIS sentence (a receiver's log, not another log).
bool looks_like_ais_log(const std::string& path);

// Throws std::runtime_error naming the file, the line and what is wrong (no tag block, a bad
// checksum, another station's line, a fragment out of order, bad armour).
AisLog read_ais_log(const std::string& path);

// Appends the payload bits of an armoured VDM payload (six bits a character, less the fill
// bits) to `bits`; false when a character is outside the armour.
bool dearmour(const std::string& payload, int fill_bits, std::vector<std::uint8_t>& bits);

}  // namespace vw::web
