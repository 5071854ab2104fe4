// Field encodings of ASTERIX CAT240 v1.3 checked against values worked out here from the spec.
#include "protocols/asterix_cat240.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

using namespace vw::protocols::cat240;

namespace {

std::uint32_t be16(const std::vector<std::uint8_t>& b, std::size_t at) {
  return static_cast<std::uint32_t>(b[at] << 8 | b[at + 1]);
}
std::uint32_t be24(const std::vector<std::uint8_t>& b, std::size_t at) {
  return be16(b, at) << 8 | b[at + 2];
}
std::uint32_t be32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return be16(b, at) << 16 | be16(b, at + 2);
}

// Offsets in a video message (FSPEC is 2 octets): CAT 0, LEN 1, FSPEC 3, 010 5, 000 7, 020 8,
// 040/041 12 (STARTAZ 12, ENDAZ 14, STARTRG 16, CELLDUR 20), 048 24, 049 26 (NBVB 26,
// NBCELLS 28), REP 31, cells 32.
constexpr std::size_t kRep = 31;
constexpr std::size_t kCells = 32;

Spoke small_spoke() {
  Spoke s;
  s.source = {0x12, 0x34};
  s.start_azimuth = azimuth_from_deg(90.0);
  s.end_azimuth = azimuth_from_deg(90.0 + 360.0 / 4096);
  s.start_range_cell = 1;
  s.cell_duration = 50;
  s.bits_per_cell = 8;
  s.cells = std::vector<std::uint8_t>{10, 20, 30, 40, 50};
  return s;
}

}  // namespace

TEST(Cat240Fields, AzimuthIn360Over2To16Units) {
  EXPECT_EQ(azimuth_from_deg(0.0), 0x0000);
  EXPECT_EQ(azimuth_from_deg(90.0), 0x4000);
  EXPECT_EQ(azimuth_from_deg(180.0), 0x8000);
  EXPECT_EQ(azimuth_from_deg(270.0), 0xC000);
  EXPECT_EQ(azimuth_from_deg(45.0), 0x2000);
  EXPECT_EQ(azimuth_from_deg(-90.0), 0xC000);  // wrapped
  EXPECT_EQ(azimuth_from_deg(450.0), 0x4000);
  EXPECT_EQ(azimuth_from_deg(360.0), 0x0000);
  EXPECT_EQ(azimuth_from_deg(360.0 - 360.0 / 65536 / 4), 0x0000);  // rounds up to 360 = 0
  EXPECT_EQ(azimuth_from_deg(360.0 / 65536), 0x0001);              // 1 LSB ≈ 0.0055°
  EXPECT_EQ(azimuth_from_deg(360.0 / 65536 * 0.6), 0x0001);        // nearest
  EXPECT_EQ(azimuth_from_deg(360.0 / 65536 * 0.4), 0x0000);
  EXPECT_DOUBLE_EQ(azimuth_to_deg(0x4000), 90.0);
  EXPECT_DOUBLE_EQ(azimuth_to_deg(0x0010), 360.0 / 4096);
}

TEST(Cat240Fields, AzimuthFromAcpCounts) {
  EXPECT_EQ(azimuth_from_acp(0), 0x0000);
  EXPECT_EQ(azimuth_from_acp(1), 0x0010);  // 2^16 / 4096 = 16 LSB per ACP
  EXPECT_EQ(azimuth_from_acp(1024), 0x4000);
  EXPECT_EQ(azimuth_from_acp(4095), 0xFFF0);
  EXPECT_EQ(azimuth_from_acp(4096), 0x0000);  // one revolution wraps
  EXPECT_EQ(azimuth_from_acp(4096 + 2048), 0x8000);
  EXPECT_EQ(azimuth_from_acp(90, 360), 0x4000);
  EXPECT_EQ(azimuth_from_acp(1, 3), 21845);  // 65536/3 = 21845.33 -> 21845
  EXPECT_THROW(azimuth_from_acp(1, 0), std::invalid_argument);
}

TEST(Cat240Fields, TimeOfDayIn128thsOfASecond) {
  EXPECT_EQ(time_of_day_from_s(0.0), 0u);
  EXPECT_EQ(time_of_day_from_s(1.0), 128u);
  EXPECT_EQ(time_of_day_from_s(3600.5), 3600u * 128 + 64);
  EXPECT_EQ(time_of_day_from_s(1.0 / 128), 1u);
  EXPECT_EQ(time_of_day_from_s(0.6 / 128), 1u);  // nearest
  EXPECT_EQ(time_of_day_from_s(86399.0), 86399u * 128);
  EXPECT_EQ(time_of_day_from_s(86400.0), 0u);  // midnight resets
  EXPECT_EQ(time_of_day_from_s(86400.0 + 10.0), 1280u);
  EXPECT_EQ(time_of_day_from_s(86400.0 - 0.001), 0u);  // rounds to the next midnight
}

TEST(Cat240Fields, ResolutionCodes) {
  EXPECT_EQ(resolution_code(1), 1);
  EXPECT_EQ(resolution_code(2), 2);
  EXPECT_EQ(resolution_code(4), 3);
  EXPECT_EQ(resolution_code(8), 4);
  EXPECT_EQ(resolution_code(16), 5);
  EXPECT_EQ(resolution_code(32), 6);
  EXPECT_EQ(resolution_code(3), 0);
  EXPECT_EQ(resolution_code(0), 0);
}

TEST(Cat240Fields, CellDuration) {
  EXPECT_EQ(cell_duration_from_s(50e-9, CellDurationUnit::kNanoseconds), 50u);
  EXPECT_EQ(cell_duration_from_s(50e-9, CellDurationUnit::kFemtoseconds), 50000000u);
  EXPECT_EQ(cell_duration_from_s(1.5e-9, CellDurationUnit::kNanoseconds), 2u);
  EXPECT_THROW(cell_duration_from_s(5e-6, CellDurationUnit::kFemtoseconds), std::invalid_argument);
  EXPECT_THROW(cell_duration_from_s(-1e-9, CellDurationUnit::kNanoseconds), std::invalid_argument);
}

TEST(Cat240Summary, ExactBytes) {
  const auto b = encode_video_summary({.source = {1, 2}, .text = "VW", .time_of_day_s = 1.0});
  // CAT, LEN = 14, FSPEC 010|000|030|FX = 1101 0001, then 140 = 0000 1000, SAC, SIC, type 1,
  // REP 2, 'V', 'W', ToD 1 s = 128 = 0x000080.
  const std::vector<std::uint8_t> expected = {240, 0, 14,  0xD1, 0x08, 1,    2,
                                              1,   2, 'V', 'W',  0x00, 0x00, 0x80};
  EXPECT_EQ(b, expected);
  const auto no_tod = encode_video_summary({.source = {1, 2}, .text = "", .time_of_day_s = {}});
  EXPECT_EQ(no_tod, (std::vector<std::uint8_t>{240, 0, 8, 0xD0, 1, 2, 1, 0}));
  EXPECT_THROW(
      encode_video_summary({.source = {}, .text = std::string(256, 'x'), .time_of_day_s = {}}),
      std::invalid_argument);
  EXPECT_NO_THROW(
      encode_video_summary({.source = {}, .text = std::string(255, 'x'), .time_of_day_s = {}}));
}

TEST(Cat240Video, ExactBytesOfASmallSpoke) {
  Spoke s = small_spoke();
  s.time_of_day_s = 3600.0;
  const auto enc = encode_video(s, 7);
  ASSERT_EQ(enc.datagrams.size(), 1u);
  EXPECT_EQ(enc.next_sequence_id, 8u);
  EXPECT_EQ(enc.saturated_cells, 0u);
  const auto& b = enc.datagrams[0];
  const std::vector<std::uint8_t> expected = {
      240,  0,    43,                // CAT, LEN = 3 + 2 + 2 + 1 + 4 + 12 + 2 + 5 + 1 + 8 + 3
      0xEB, 0xC8,                    // FSPEC 010 000 020 - 040 - 048 FX | 049 050 - - 140 - - -
      0x12, 0x34,                    // I240/010
      0x02,                          // I240/000 video message
      0,    0,    0,    7,           // I240/020
      0x40, 0x00, 0x40, 0x10,        // STARTAZ 90°, ENDAZ 90° + 1 ACP
      0,    0,    0,    1,           // STARTRG
      0,    0,    0,    50,          // CELLDUR ns
      0x00, 0x04,                    // I240/048 C=0, RES=4 (8 bits)
      0x00, 0x05, 0x00, 0x00, 0x05,  // I240/049 NBVB 5, NBCELLS 5
      0x02,                          // I240/050 REP 2
      10,   20,   30,   40,   50,   0, 0, 0,  // cells + zero padding to 2 × 4 octets
      0x07, 0x08, 0x00};                      // I240/140 3600 s × 128 = 0x070800
  EXPECT_EQ(b, expected);
  EXPECT_EQ(be16(b, 1), b.size());
}

TEST(Cat240Video, FemtoHeaderAndNoTimeOfDay) {
  Spoke s = small_spoke();
  s.cell_duration_unit = CellDurationUnit::kFemtoseconds;
  s.cell_duration = 50000000;
  const auto b = encode_video(s, 0).datagrams.at(0);
  EXPECT_EQ(b[3], 0xE7);  // 010 000 020 - - 041 048 FX
  EXPECT_EQ(b[4], 0xC0);  // 049 050, no 140
  EXPECT_EQ(be32(b, 20), 50000000u);
  EXPECT_EQ(be16(b, 1), b.size());
  EXPECT_EQ(b.size(), 32u + 8u);
}

TEST(Cat240Video, SubOctetCellsArePackedMostSignificantFirst) {
  Spoke s = small_spoke();
  s.bits_per_cell = 1;
  s.cells = std::vector<std::uint8_t>{1, 0, 1, 1, 0, 0, 0, 1, 1};
  auto b = encode_video(s, 0).datagrams.at(0);
  EXPECT_EQ(b[25], 1);         // RES monobit
  EXPECT_EQ(be16(b, 26), 2u);  // 9 bits -> 2 valid octets
  EXPECT_EQ(be24(b, 28), 9u);
  EXPECT_EQ(b[kRep], 1);
  EXPECT_EQ(b[kCells], 0b10110001);
  EXPECT_EQ(b[kCells + 1], 0b10000000);

  s.bits_per_cell = 2;
  s.cells = std::vector<std::uint8_t>{3, 0, 1, 2, 1};
  b = encode_video(s, 0).datagrams.at(0);
  EXPECT_EQ(b[25], 2);
  EXPECT_EQ(b[kCells], 0b11000110);
  EXPECT_EQ(b[kCells + 1], 0b01000000);

  s.bits_per_cell = 4;
  s.cells = std::vector<std::uint8_t>{0xA, 0x5, 0xF};
  b = encode_video(s, 0).datagrams.at(0);
  EXPECT_EQ(b[25], 3);
  EXPECT_EQ(be16(b, 26), 2u);
  EXPECT_EQ(b[kCells], 0xA5);
  EXPECT_EQ(b[kCells + 1], 0xF0);
}

TEST(Cat240Video, WideCellsAreBigEndian) {
  Spoke s = small_spoke();
  s.bits_per_cell = 16;
  s.cells = std::vector<std::uint16_t>{0x1234, 0xABCD};
  auto b = encode_video(s, 0).datagrams.at(0);
  EXPECT_EQ(b[25], 5);
  EXPECT_EQ(be16(b, 26), 4u);
  EXPECT_EQ(be32(b, kCells), 0x1234ABCDu);

  s.bits_per_cell = 32;
  s.cells = std::vector<std::uint32_t>{0xDEADBEEF};
  b = encode_video(s, 0).datagrams.at(0);
  EXPECT_EQ(b[25], 6);
  EXPECT_EQ(be32(b, kCells), 0xDEADBEEFu);
}

TEST(Cat240Video, ValuesAboveTheBitDepthSaturate) {
  Spoke s = small_spoke();
  s.cells = std::vector<std::uint16_t>{300, 255, 7};
  auto enc = encode_video(s, 0);
  EXPECT_EQ(enc.saturated_cells, 1u);
  EXPECT_EQ(enc.datagrams[0][kCells], 255);
  s.bits_per_cell = 2;
  s.cells = std::vector<std::uint8_t>{4, 3};
  enc = encode_video(s, 0);
  EXPECT_EQ(enc.saturated_cells, 1u);
  EXPECT_EQ(enc.datagrams[0][kCells], 0b11110000);
}

TEST(Cat240Video, BlockSizeChoice) {
  Spoke s = small_spoke();
  // 100 octets: 4-octet blocks hold them with no padding (REP 25).
  s.cells = std::vector<std::uint8_t>(100, 1);
  auto b = encode_video(s, 0).datagrams.at(0);
  EXPECT_EQ(b[4] & 0x70, 0x40);
  EXPECT_EQ(b[kRep], 25);
  // 1100 octets exceed 255 × 4 = 1020: 64-octet blocks, REP 18 (1152 octets, 52 padding).
  s.cells = std::vector<std::uint8_t>(1100, 1);
  b = encode_video(s, 0).datagrams.at(0);
  EXPECT_EQ(b[4] & 0x70, 0x20);
  EXPECT_EQ(b[kRep], 18);
  EXPECT_EQ(b.size(), 32u + 18 * 64);
  // Forced 256-octet blocks: REP 5 (1280 octets).
  b = encode_video(s, 0, {.max_datagram_bytes = 1400, .block_size = BlockSize::kHigh256})
          .datagrams.at(0);
  EXPECT_EQ(b[4] & 0x70, 0x10);
  EXPECT_EQ(b[kRep], 5);
  EXPECT_EQ(be16(b, 1), b.size());
  // Forced 4-octet blocks split 1100 octets into 1020 + 80.
  const auto enc = encode_video(s, 0, {.block_size = BlockSize::kLow4});
  ASSERT_EQ(enc.datagrams.size(), 2u);
  EXPECT_EQ(enc.datagrams[0][kRep], 255);
  EXPECT_EQ(enc.datagrams[1][kRep], 20);
  EXPECT_EQ(video_message_size(1100, BlockSize::kMedium64, false), 32u + 18 * 64);
}

TEST(Cat240Video, LongSpokeIsSplitInRange) {
  Spoke s = small_spoke();
  s.start_range_cell = 10;
  s.time_of_day_s = 12.0;
  std::vector<std::uint8_t> cells(4000);
  for (std::size_t i = 0; i < cells.size(); ++i) cells[i] = static_cast<std::uint8_t>(i * 7);
  s.cells = cells;
  const auto enc = encode_video(s, 0xFFFFFFFE);  // sequence id wraps
  // Room for cells in 1400 octets: 1400 − 35 = 1365 -> 21 × 64 = 1344 octets (050: 1020,
  // 052: 5 × 256 = 1280). 4000 = 1344 + 1344 + 1312.
  ASSERT_EQ(enc.datagrams.size(), 3u);
  EXPECT_EQ(enc.next_sequence_id, 1u);
  const std::uint32_t expected_ids[] = {0xFFFFFFFE, 0xFFFFFFFF, 0};
  const std::uint32_t expected_cells[] = {1344, 1344, 1312};
  std::size_t offset = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& b = enc.datagrams[k];
    EXPECT_LE(b.size(), 1400u);
    EXPECT_EQ(be16(b, 1), b.size());
    EXPECT_EQ(be32(b, 8), expected_ids[k]);
    EXPECT_EQ(be16(b, 12), 0x4000u);
    EXPECT_EQ(be32(b, 16), 10u + offset);
    EXPECT_EQ(be24(b, 28), expected_cells[k]);
    EXPECT_EQ(be16(b, 26), expected_cells[k]);
    EXPECT_EQ(b[4] & 0x70, 0x20);  // 051
    EXPECT_EQ(b[kRep], 21);
    for (std::size_t i = 0; i < expected_cells[k]; ++i) {
      ASSERT_EQ(b[kCells + i], cells[offset + i]) << k << " " << i;
    }
    EXPECT_EQ(be24(b, b.size() - 3), 12u * 128);
    offset += expected_cells[k];
  }
}

TEST(Cat240Video, LargeDatagramsFitOneSpoke) {
  Spoke s = small_spoke();
  s.bits_per_cell = 16;
  s.cells = std::vector<std::uint16_t>(20000, 0x0102);  // 40000 octets
  const auto enc = encode_video(s, 0, {.max_datagram_bytes = 65507});
  ASSERT_EQ(enc.datagrams.size(), 1u);
  const auto& b = enc.datagrams[0];
  EXPECT_EQ(b[4] & 0x70, 0x10);  // 052
  EXPECT_EQ(b[kRep], 157);       // ceil(40000 / 256)
  EXPECT_EQ(be16(b, 26), 40000u);
  EXPECT_EQ(be16(b, 1), b.size());
}

TEST(Cat240Video, RejectsBadInput) {
  Spoke s = small_spoke();
  s.bits_per_cell = 3;
  EXPECT_THROW(encode_video(s, 0), std::invalid_argument);
  s = small_spoke();
  s.cells = std::vector<std::uint8_t>{};
  EXPECT_THROW(encode_video(s, 0), std::invalid_argument);
  s = small_spoke();
  EXPECT_THROW(encode_video(s, 0, {.max_datagram_bytes = 30}), std::invalid_argument);
  EXPECT_THROW(encode_video(s, 0, {.max_datagram_bytes = 200, .block_size = BlockSize::kHigh256}),
               std::invalid_argument);
}
