// CAT010 records byte by byte against the layout of edition 1.1: FSPEC bits per FRN, item
// encodings (LSBs, two's complement, wrapping angles), clamping, and data blocks that carry
// whole records within the datagram size.
#include "protocols/asterix_cat010.h"

#include <gtest/gtest.h>

using namespace vw::protocols::cat010;

TEST(Cat010, PlotRecordItemsInUapOrder) {
  TargetReport r;
  r.source = {1, 2};
  r.time_of_day_s = 3600.5;  // 460864 = 0x070840
  r.range_m = 1234.4;        // 0x04D2
  r.azimuth_deg = 90.0;      // 0x4000
  r.x_m = -10.0;             // 0xFFF6
  r.y_m = 300.0;             // 0x012C
  const auto b = encode_record(r);
  // FSPEC: FRN 1, 2, 3, 4, 6, 7 in octet 1, no extension.
  const std::vector<std::uint8_t> want = {0xF6, 1,    2,    1,    0x60, 0x07, 0x08, 0x40,
                                          0x04, 0xD2, 0x40, 0x00, 0xFF, 0xF6, 0x01, 0x2C};
  EXPECT_EQ(b, want);
}

TEST(Cat010, TrackRecordVelocityNumberStatusAndSigma) {
  TargetReport r;
  r.source = {0, 9};
  r.ground_speed_mps = 1852.0 / 16384.0 * 100;  // 100 LSB of 2^-14 NM/s
  r.track_angle_deg = -90.0;                    // wraps to 270°: 0xC000
  r.vx_mps = -2.5;                              // −40 LSB of 1/16 m/s
  r.vy_mps = 1.0;
  r.track_number = 4095;
  r.status = TrackStatus{false, true, Coasting::kUnpredictableAbsence, true};
  r.sigma = PositionSigma{2.5, 70.0, -1.0};  // 70 m clamps to 255 × 0.25
  int clamped = 0;
  const auto b = encode_record(r, &clamped);
  EXPECT_EQ(clamped, 1);
  // FSPEC: octet 1 FRN 1, 2, 3 + FX; octet 2 FRN 8, 9, 10, 11 + FX; octet 3 nothing + FX;
  // octet 4 FRN 22.
  ASSERT_GE(b.size(), 4u);
  EXPECT_EQ(b[0], 0xE1);
  EXPECT_EQ(b[1], 0xF1);
  EXPECT_EQ(b[2], 0x01);
  EXPECT_EQ(b[3], 0x80);
  const std::vector<std::uint8_t> items(b.begin() + 4, b.end());
  const std::vector<std::uint8_t> want = {0,    9,    1,    0x60, 0x00,
                                          100,  0xC0, 0x00, 0xFF, 0xD8,
                                          0x00, 0x10, 0x0F, 0xFF, 0x80 | 0x40 | 0x30 | 0x02,
                                          10,   255,  0xFF, 0xFC};
  EXPECT_EQ(items, want);
}

TEST(Cat010, StartOfUpdateCycleHasNoDescriptor) {
  TargetReport r;
  r.type = MessageType::kStartOfUpdateCycle;
  r.time_of_day_s = 1.0 / 128.0;
  EXPECT_EQ(encode_record(r), (std::vector<std::uint8_t>{0xD0, 0, 0, 2, 0, 0, 1}));
}

TEST(Cat010, BlocksCarryWholeRecordsWithinTheDatagramSize) {
  std::vector<std::vector<std::uint8_t>> records;
  for (int i = 0; i < 100; ++i) records.push_back(std::vector<std::uint8_t>(30, 0x11));
  const auto blocks = pack_records(records, 100);
  std::size_t total = 0;
  for (const auto& b : blocks) {
    ASSERT_LE(b.size(), 100u);
    EXPECT_EQ(b[0], 10);
    EXPECT_EQ(static_cast<std::size_t>(b[1] << 8 | b[2]), b.size());
    EXPECT_EQ((b.size() - 3) % 30, 0u);
    total += (b.size() - 3) / 30;
  }
  EXPECT_EQ(total, 100u);
  EXPECT_EQ(blocks.size(), 34u);  // 3 records per 100-octet block
}
