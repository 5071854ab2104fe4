#pragma once
// Reads one ASTERIX CAT240 data block (radar video, v1.3; the layout of
// docs/protocols-asterix.md, as the run's encoder writes it) back: the video summary's text, or
// a video message's azimuths, range start, cell duration, depth and cells. For `vwsim view`,
// which replays a run's CAT240 pcap (docs/web-station.md).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vw::web {

struct Cat240Message {
  int message_type = 0;  // 1 video summary, 2 video message
  std::uint8_t sac = 0, sic = 0;
  std::string summary_text;                          // I240/030
  std::uint16_t start_azimuth = 0, end_azimuth = 0;  // 360°/2^16
  std::uint32_t start_range_cell = 0;
  double cell_duration_s = 0.0;         // from I240/040 (ns) or 041 (fs)
  int bits_per_cell = 8;                // I240/048
  std::uint32_t cell_count = 0;         // I240/049 NB_CELLS
  const std::uint8_t* video = nullptr;  // the video block's octets (into the datagram)
  std::size_t video_octets = 0;
};

// nullopt when the bytes are not one well-formed CAT240 block (another category, cut short, an
// item this reader does not know).
std::optional<Cat240Message> read_cat240(const std::uint8_t* data, std::size_t size);

// Cell k of a video message (0 for k beyond its cells), packed most significant bits first;
// 16- and 32-bit cells keep their top 8 bits.
std::uint8_t cat240_cell(const Cat240Message& message, std::uint32_t k);

}  // namespace vw::web
