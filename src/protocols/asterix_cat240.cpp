#include "protocols/asterix_cat240.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace vw::protocols::cat240 {
namespace {

// FSPEC bits: octet 1 holds FRN 1..7 from the most significant bit down, bit 1 is FX.
constexpr std::uint8_t kFspec1_010 = 0x80;
constexpr std::uint8_t kFspec1_000 = 0x40;
constexpr std::uint8_t kFspec1_020 = 0x20;
constexpr std::uint8_t kFspec1_030 = 0x10;
constexpr std::uint8_t kFspec1_040 = 0x08;
constexpr std::uint8_t kFspec1_041 = 0x04;
constexpr std::uint8_t kFspec1_048 = 0x02;
constexpr std::uint8_t kFspecFx = 0x01;
constexpr std::uint8_t kFspec2_049 = 0x80;
constexpr std::uint8_t kFspec2_050 = 0x40;
constexpr std::uint8_t kFspec2_051 = 0x20;
constexpr std::uint8_t kFspec2_052 = 0x10;
constexpr std::uint8_t kFspec2_140 = 0x08;

constexpr double kSecondsPerDay = 86400.0;
constexpr std::uint32_t kTimeOfDayTicksPerDay = 86400u * 128u;

// Octets of a video message without the cell data: CAT+LEN 3, FSPEC 2, 010 2, 000 1, 020 4,
// 040/041 12, 048 2, 049 5, REP of the video block 1 (+ 140 3).
constexpr std::size_t kVideoOverhead = 3 + 2 + 2 + 1 + 4 + 12 + 2 + 5 + 1;
constexpr std::size_t kTimeOfDaySize = 3;
constexpr std::size_t kMaxUdpPayload = 65507;

void put_u8(std::vector<std::uint8_t>& out, std::uint32_t v) {
  out.push_back(static_cast<std::uint8_t>(v & 0xFFu));
}
void put_u16(std::vector<std::uint8_t>& out, std::uint32_t v) {
  put_u8(out, v >> 8);
  put_u8(out, v);
}
void put_u24(std::vector<std::uint8_t>& out, std::uint32_t v) {
  put_u8(out, v >> 16);
  put_u16(out, v);
}
void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  put_u16(out, v >> 16);
  put_u16(out, v);
}

// Writes CAT and a placeholder LEN; finish_block fills LEN with the block's final size.
std::vector<std::uint8_t> start_block(std::size_t reserve) {
  std::vector<std::uint8_t> out;
  out.reserve(reserve);
  put_u8(out, kCategory);
  put_u16(out, 0);
  return out;
}
void finish_block(std::vector<std::uint8_t>& out) {
  out[1] = static_cast<std::uint8_t>(out.size() >> 8);
  out[2] = static_cast<std::uint8_t>(out.size() & 0xFFu);
}

std::size_t max_repetitions(BlockSize block) {
  // The spec asks for REP ≤ 254 in I240/052 to keep the item under 64 KiB.
  return block == BlockSize::kHigh256 ? 254 : 255;
}

// Most octets of cell data one datagram can carry in blocks of `block`.
std::size_t block_capacity(BlockSize block, std::size_t room_octets) {
  const auto b = static_cast<std::size_t>(block);
  return std::min(room_octets / b, max_repetitions(block)) * b;
}

constexpr std::array<BlockSize, 3> kBlockSizes = {BlockSize::kLow4, BlockSize::kMedium64,
                                                  BlockSize::kHigh256};

std::uint8_t fspec2_bit(BlockSize block) {
  switch (block) {
    case BlockSize::kLow4:
      return kFspec2_050;
    case BlockSize::kMedium64:
      return kFspec2_051;
    default:
      return kFspec2_052;
  }
}

template <typename T>
std::uint32_t cell_at(const std::vector<T>& cells, std::size_t i) {
  return static_cast<std::uint32_t>(cells[i]);
}

}  // namespace

std::uint16_t azimuth_from_deg(double azimuth_deg) {
  if (!std::isfinite(azimuth_deg)) return 0;
  double wrapped = std::fmod(azimuth_deg, 360.0);
  if (wrapped < 0.0) wrapped += 360.0;
  const auto lsb = static_cast<std::uint32_t>(std::llround(wrapped * 65536.0 / 360.0));
  return static_cast<std::uint16_t>(lsb & 0xFFFFu);  // 360° rounds to 0
}

std::uint16_t azimuth_from_acp(std::uint32_t acp_count, std::uint32_t acp_per_revolution) {
  if (acp_per_revolution == 0) throw std::invalid_argument("CAT240: acp_per_revolution is 0");
  const std::uint64_t acp = acp_count % acp_per_revolution;
  // Rounded to nearest: (acp · 2^16 + per_rev / 2) / per_rev; exact for 4096 (×16).
  const std::uint64_t lsb = (acp * 65536u + acp_per_revolution / 2) / acp_per_revolution;
  return static_cast<std::uint16_t>(lsb & 0xFFFFu);
}

double azimuth_to_deg(std::uint16_t azimuth) { return azimuth * 360.0 / 65536.0; }

std::uint32_t time_of_day_from_s(double seconds_since_midnight) {
  if (!std::isfinite(seconds_since_midnight)) return 0;
  double wrapped = std::fmod(seconds_since_midnight, kSecondsPerDay);
  if (wrapped < 0.0) wrapped += kSecondsPerDay;
  const auto ticks = static_cast<std::uint32_t>(std::llround(wrapped * 128.0));
  return ticks % kTimeOfDayTicksPerDay;
}

std::uint8_t resolution_code(int bits_per_cell) {
  switch (bits_per_cell) {
    case 1:
      return 1;
    case 2:
      return 2;
    case 4:
      return 3;
    case 8:
      return 4;
    case 16:
      return 5;
    case 32:
      return 6;
    default:
      return 0;
  }
}

std::uint32_t cell_duration_from_s(double cell_duration_s, CellDurationUnit unit) {
  const double scale = unit == CellDurationUnit::kNanoseconds ? 1e9 : 1e15;
  const double value = std::round(cell_duration_s * scale);
  if (!(value >= 0.0) || value > static_cast<double>(std::numeric_limits<std::uint32_t>::max())) {
    throw std::invalid_argument(
        "CAT240: cell duration " + std::to_string(cell_duration_s) + " s does not fit 32 bits in " +
        (unit == CellDurationUnit::kNanoseconds ? "ns (I240/040)" : "fs (I240/041)") +
        "; use the other unit");
  }
  return static_cast<std::uint32_t>(value);
}

std::size_t video_message_size(std::size_t video_octets, BlockSize block, bool with_time_of_day) {
  const auto b = static_cast<std::size_t>(block == BlockSize::kAuto ? BlockSize::kLow4 : block);
  const std::size_t padded = (video_octets + b - 1) / b * b;
  return kVideoOverhead + padded + (with_time_of_day ? kTimeOfDaySize : 0);
}

std::vector<std::uint8_t> encode_video_summary(const VideoSummary& summary) {
  if (summary.text.size() > 255) {
    throw std::invalid_argument("CAT240: video summary text (I240/030) has " +
                                std::to_string(summary.text.size()) +
                                " characters; at most 255 fit the 8-bit repetition factor");
  }
  auto out = start_block(3 + 2 + 2 + 1 + 1 + summary.text.size() + kTimeOfDaySize);
  const bool tod = summary.time_of_day_s.has_value();
  // FSPEC: 010, 000, 030 (+ FX and 140 in the second octet).
  put_u8(out, kFspec1_010 | kFspec1_000 | kFspec1_030 | (tod ? kFspecFx : 0));
  if (tod) put_u8(out, kFspec2_140);
  put_u8(out, summary.source.sac);
  put_u8(out, summary.source.sic);
  put_u8(out, static_cast<std::uint8_t>(MessageType::kVideoSummary));
  put_u8(out, static_cast<std::uint32_t>(summary.text.size()));
  for (char c : summary.text) put_u8(out, static_cast<std::uint8_t>(c));
  if (tod) put_u24(out, time_of_day_from_s(*summary.time_of_day_s));
  finish_block(out);
  return out;
}

EncodedVideo encode_video(const Spoke& spoke, std::uint32_t first_sequence_id,
                          const VideoOptions& options) {
  const std::uint8_t res = resolution_code(spoke.bits_per_cell);
  if (res == 0) {
    throw std::invalid_argument("CAT240: bits_per_cell " + std::to_string(spoke.bits_per_cell) +
                                " is not one of 1, 2, 4, 8, 16, 32 (I240/048 RES)");
  }
  const std::size_t n_cells = std::visit([](const auto& v) { return v.size(); }, spoke.cells);
  if (n_cells == 0) throw std::invalid_argument("CAT240: spoke has no cells");
  const auto bits = static_cast<std::size_t>(spoke.bits_per_cell);
  const bool tod = spoke.time_of_day_s.has_value();
  const std::size_t overhead = kVideoOverhead + (tod ? kTimeOfDaySize : 0);
  const std::size_t max_datagram = std::min(options.max_datagram_bytes, kMaxUdpPayload);
  if (max_datagram < overhead + 4) {
    throw std::invalid_argument("CAT240: max_datagram_bytes " +
                                std::to_string(options.max_datagram_bytes) +
                                " leaves no room for one video block (needs at least " +
                                std::to_string(overhead + 4) + ")");
  }
  const std::size_t room = max_datagram - overhead;

  // Octets of cell data per datagram: the best block size's capacity, or the forced one's.
  std::size_t chunk_capacity = 0;
  if (options.block_size == BlockSize::kAuto) {
    for (BlockSize b : kBlockSizes)
      chunk_capacity = std::max(chunk_capacity, block_capacity(b, room));
  } else {
    chunk_capacity = block_capacity(options.block_size, room);
    if (chunk_capacity == 0) {
      throw std::invalid_argument(
          "CAT240: block size " + std::to_string(static_cast<int>(options.block_size)) +
          " does not fit max_datagram_bytes " + std::to_string(options.max_datagram_bytes));
    }
  }
  const std::size_t cells_per_datagram = chunk_capacity * 8 / bits;
  const std::uint32_t max_value =
      bits == 32 ? 0xFFFFFFFFu : static_cast<std::uint32_t>((std::uint64_t{1} << bits) - 1);
  const std::uint8_t header_bit =
      spoke.cell_duration_unit == CellDurationUnit::kNanoseconds ? kFspec1_040 : kFspec1_041;
  const std::uint32_t tod_ticks = tod ? time_of_day_from_s(*spoke.time_of_day_s) : 0;

  EncodedVideo result;
  std::uint32_t sequence_id = first_sequence_id;
  for (std::size_t first = 0; first < n_cells; first += cells_per_datagram) {
    const std::size_t count = std::min(cells_per_datagram, n_cells - first);
    const std::size_t valid_octets = (count * bits + 7) / 8;
    BlockSize block = options.block_size;
    if (block == BlockSize::kAuto) {
      // Smallest block that carries the chunk: least padding.
      for (BlockSize b : kBlockSizes) {
        if (block_capacity(b, room) >= valid_octets) {
          block = b;
          break;
        }
      }
    }
    const auto block_octets = static_cast<std::size_t>(block);
    const std::size_t repetitions = (valid_octets + block_octets - 1) / block_octets;

    auto out = start_block(overhead + repetitions * block_octets);
    put_u8(out, kFspec1_010 | kFspec1_000 | kFspec1_020 | header_bit | kFspec1_048 | kFspecFx);
    put_u8(out, kFspec2_049 | fspec2_bit(block) | (tod ? kFspec2_140 : 0));
    put_u8(out, spoke.source.sac);  // I240/010
    put_u8(out, spoke.source.sic);
    put_u8(out, static_cast<std::uint8_t>(MessageType::kVideoMessage));  // I240/000
    put_u32(out, sequence_id);                                           // I240/020
    put_u16(out, spoke.start_azimuth);                                   // I240/040 or /041
    put_u16(out, spoke.end_azimuth);
    put_u32(out, spoke.start_range_cell + static_cast<std::uint32_t>(first));
    put_u32(out, spoke.cell_duration);
    put_u8(out, 0);  // I240/048: C = 0 (no compression), spare
    put_u8(out, res);
    put_u16(out, static_cast<std::uint32_t>(valid_octets));  // I240/049
    put_u24(out, static_cast<std::uint32_t>(count));
    put_u8(out, static_cast<std::uint32_t>(repetitions));  // I240/050/051/052 REP

    // Cell data, then zero padding to a whole number of blocks.
    const std::size_t data_start = out.size();
    out.resize(data_start + repetitions * block_octets, 0);
    std::visit(
        [&](const auto& cells) {
          if constexpr (std::is_same_v<std::decay_t<decltype(cells)>, std::vector<std::uint8_t>>) {
            if (bits == 8) {  // the radar's usual video: octets as they are, nothing to saturate
              std::memcpy(out.data() + data_start, cells.data() + first, count);
              return;
            }
          }
          for (std::size_t i = 0; i < count; ++i) {
            std::uint32_t v = cell_at(cells, first + i);
            if (v > max_value) {
              v = max_value;
              ++result.saturated_cells;
            }
            if (bits < 8) {
              const std::size_t bit_offset = i * bits;
              const auto shift = static_cast<unsigned>(8 - bits - bit_offset % 8);
              out[data_start + bit_offset / 8] |= static_cast<std::uint8_t>(v << shift);
            } else {
              const std::size_t octets = bits / 8;
              for (std::size_t k = 0; k < octets; ++k) {
                out[data_start + i * octets + k] =
                    static_cast<std::uint8_t>(v >> (8 * (octets - 1 - k)));
              }
            }
          }
        },
        spoke.cells);
    if (tod) put_u24(out, tod_ticks);  // I240/140
    finish_block(out);
    result.datagrams.push_back(std::move(out));
    ++sequence_id;
  }
  result.next_sequence_id = sequence_id;
  return result;
}

}  // namespace vw::protocols::cat240
