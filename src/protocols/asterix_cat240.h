#pragma once
// ASTERIX CAT240 v1.3 (EUROCONTROL, 2015-05-13) radar video encoder. Pure: bytes in, bytes out,
// no I/O and no simulation state. Layout, units and the block-size choice:
// docs/protocols-asterix.md.
//
// One data block per datagram, one record per data block:
//   CAT (240) | LEN (2 octets, whole block) | FSPEC | items in UAP order.
// UAP (FRN: item): 1 I240/010, 2 I240/000, 3 I240/020, 4 I240/030, 5 I240/040, 6 I240/041,
//   7 I240/048, FX, 8 I240/049, 9 I240/050, 10 I240/051, 11 I240/052, 12 I240/140, 13 RE, 14 SP,
//   FX.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace vw::protocols::cat240 {

inline constexpr std::uint8_t kCategory = 240;

// I240/000 values.
enum class MessageType : std::uint8_t { kVideoSummary = 1, kVideoMessage = 2 };

// Video block item: repetition of 4 (I240/050), 64 (I240/051) or 256 (I240/052) octets.
enum class BlockSize : std::uint16_t { kAuto = 0, kLow4 = 4, kMedium64 = 64, kHigh256 = 256 };

// I240/040 (nanoseconds) or I240/041 (femtoseconds) carries the video header.
enum class CellDurationUnit : std::uint8_t { kNanoseconds, kFemtoseconds };

// I240/010.
struct DataSource {
  std::uint8_t sac = 0;  // System Area Code
  std::uint8_t sic = 0;  // System Identification Code
};

// ---- Field encodings (LSBs from the spec) ----

// Azimuth in units of 360°/2^16, rounded to nearest, wrapped into [0, 360°). 90° -> 0x4000.
std::uint16_t azimuth_from_deg(double azimuth_deg);
// Azimuth from ACP (azimuth change pulse) counts, `acp_per_revolution` per 360°
// (4096 -> each ACP is 16 LSB). Counts wrap modulo one revolution.
std::uint16_t azimuth_from_acp(std::uint32_t acp_count, std::uint32_t acp_per_revolution = 4096);
// Degrees of an encoded azimuth.
double azimuth_to_deg(std::uint16_t azimuth);
// I240/140: seconds since UTC midnight in 1/128 s, rounded to nearest, wrapped into [0, 86400 s).
std::uint32_t time_of_day_from_s(double seconds_since_midnight);
// I240/048 RES code of a bit depth: 1->1, 2->2, 4->3, 8->4, 16->5, 32->6; 0 when not allowed.
std::uint8_t resolution_code(int bits_per_cell);
// Cell duration for I240/040 (ns) or I240/041 (fs) from seconds, rounded to nearest; throws
// std::invalid_argument when it does not fit 32 bits in that unit or is negative.
std::uint32_t cell_duration_from_s(double cell_duration_s, CellDurationUnit unit);

// ---- Messages ----

// Message type 001: stream metadata (free ASCII text).
struct VideoSummary {
  DataSource source;
  std::string text;                     // I240/030, at most 255 characters
  std::optional<double> time_of_day_s;  // I240/140, seconds since UTC midnight
};

// One radar spoke (video radial): cells consecutive in range, all of the same size.
struct Spoke {
  DataSource source;
  std::uint16_t start_azimuth = 0;     // 360°/2^16 units (azimuth_from_deg / azimuth_from_acp)
  std::uint16_t end_azimuth = 0;       // 360°/2^16 units
  std::uint32_t start_range_cell = 0;  // STARTRG: range of cell n (1-based) is
                                       // cell_duration · (STARTRG + n − 1) · c / 2
  std::uint32_t cell_duration = 0;     // in `cell_duration_unit`
  CellDurationUnit cell_duration_unit = CellDurationUnit::kNanoseconds;
  int bits_per_cell = 8;  // 1, 2, 4, 8, 16 or 32
  // Amplitudes, nearest cell first. Values above 2^bits − 1 are saturated (and counted).
  std::variant<std::vector<std::uint8_t>, std::vector<std::uint16_t>, std::vector<std::uint32_t>>
      cells;
  std::optional<double> time_of_day_s;  // I240/140, seconds since UTC midnight
};

struct VideoOptions {
  // Largest datagram (ASTERIX data block = UDP payload) produced, octets. 1400 keeps
  // IPv4 + UDP under a 1500-octet Ethernet MTU with room for tunnels; at most 65507.
  std::size_t max_datagram_bytes = 1400;
  // kAuto: the smallest block size that holds each datagram's cells (least padding).
  BlockSize block_size = BlockSize::kAuto;
};

struct EncodedVideo {
  std::vector<std::vector<std::uint8_t>> datagrams;  // one video message each
  std::uint32_t next_sequence_id = 0;                // I240/020 for the next message
  std::size_t saturated_cells = 0;                   // cells clamped to 2^bits − 1
};

// Octets of a whole video message record (block header included) carrying `video_octets`
// of cell data in blocks of `block` octets (no rounding checks; for sizing).
std::size_t video_message_size(std::size_t video_octets, BlockSize block, bool with_time_of_day);

// A video summary data block. Throws std::invalid_argument when the text exceeds 255 characters.
std::vector<std::uint8_t> encode_video_summary(const VideoSummary& summary);

// Video messages for one spoke. A spoke whose cells do not fit one datagram of
// `options.max_datagram_bytes` is split in range into several messages with consecutive
// sequence ids (starting at `first_sequence_id`), the same azimuths, and STARTRG advanced by the
// cells already sent. Sub-octet cells are packed most significant bits first; 16/32-bit cells
// big-endian. Throws std::invalid_argument on a bit depth not in {1,2,4,8,16,32}, no cells,
// a forced block size that cannot carry the data, or a datagram limit below one 4-octet block.
EncodedVideo encode_video(const Spoke& spoke, std::uint32_t first_sequence_id,
                          const VideoOptions& options = {});

}  // namespace vw::protocols::cat240
