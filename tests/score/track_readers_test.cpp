#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "../temp_path.h"
#include "score/track_file_reader.h"

namespace vw::score {
namespace {

namespace fs = std::filesystem;

std::string write_file(const std::string& name, const std::string& text) {
  const fs::path dir = vw::test::process_temp_path("score_readers");
  fs::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string error_of(const std::string& path) {
  try {
    read_track_file(path, TrackReadContext{});
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(TrackCsv, ReadsTruthColumnsAndOptionalMmsi) {
  const std::string path = write_file("a.csv",
                                      "t_s,id,type,x_m,y_m,lat_deg,lon_deg,sog_mps,cog_deg,mmsi\n"
                                      "1.000,ship,cargo,0,0,38.9,-76.4,2.5,90,211000001\n"
                                      "2.000,ship,cargo,0,0,38.9001,-76.4,2.5,90,\n");
  const TrackFile f = read_track_file(path, {});
  EXPECT_EQ(f.format, "csv");
  ASSERT_EQ(f.samples.size(), 2u);
  EXPECT_TRUE(f.samples[0].geographic);
  EXPECT_DOUBLE_EQ(f.samples[1].lat_deg, 38.9001);
  EXPECT_EQ(*f.samples[0].mmsi, 211000001u);
  EXPECT_FALSE(f.samples[1].mmsi);
  EXPECT_TRUE(f.samples[0].has_velocity);
  EXPECT_FALSE(f.partial);
}

TEST(TrackCsv, ABadNumberNamesFileLineAndColumn) {
  const std::string path =
      write_file("bad.csv", "t_s,id,lat_deg,lon_deg\n1,a,38,-76\n2,a,north,-76\n3,a,38,-76\n");
  const std::string e = error_of(path);
  EXPECT_NE(e.find("bad.csv: line 3: column lat_deg: 'north' is not a number"), std::string::npos)
      << e;
}

TEST(TrackCsv, ALastLineCutShortIsAPartialRead) {
  const std::string path = write_file("cut.csv", "t_s,id,lat_deg,lon_deg\n1,a,38,-76\n2,a,38.");
  const TrackFile f = read_track_file(path, {});
  ASSERT_TRUE(f.partial);
  EXPECT_EQ(f.samples.size(), 1u);
  EXPECT_NE(f.partial->where.find("line 3"), std::string::npos) << f.partial->where;
}

TEST(TrackFiles, UnknownFormatSaysWhatIsRead) {
  const std::string path = write_file("what.txt", "hello world\n");
  const std::string e = error_of(path);
  EXPECT_NE(e.find("what.txt: unknown tracks format"), std::string::npos) << e;
  EXPECT_NE(
      error_of(write_file("missing.csv", "t_s,name\n1,a\n")).find("needs the columns t_s, id"),
      std::string::npos);
}

std::string with_checksum(const std::string& body) {
  unsigned sum = 0;
  for (char c : body) sum ^= static_cast<unsigned char>(c);
  char tail[8];
  std::snprintf(tail, sizeof tail, "*%02X\r\n", sum);
  return "$" + body + tail;
}

TEST(NmeaTracks, TllPositionsTakeTheLogStampAndTtmVelocity) {
  TrackReadContext c;
  c.start_utc_s = 1781078400.0;  // 2026-06-10T08:00:00Z
  const std::string text =
      "2026-06-10T08:00:10.000Z " + with_checksum("RATLL,07,3854.000,N,07624.000,W,,080010.00,T,") +
      "2026-06-10T08:00:10.000Z " +
      with_checksum("RATTM,07,1.50,45.0,T,10.0,270.0,T,0.5,3.0,N,,T,,080010.00,A") +
      with_checksum("RATLL,08,3854.500,N,07624.500,W,,080011.50,T,") +
      "2026-06-10T08:00:12.000Z $RATLL,09,3854.000,N,07624.000,W,,080012.00,T,*00\r\n";
  const TrackFile f = read_nmea_tracks(write_file("arpa.log", text), c);
  ASSERT_EQ(f.samples.size(), 2u);
  EXPECT_EQ(f.samples[0].track_id, "RA07");
  EXPECT_DOUBLE_EQ(f.samples[0].t_s, 10.0);
  EXPECT_NEAR(f.samples[0].lat_deg, 38.9, 1e-12);
  EXPECT_NEAR(f.samples[0].lon_deg, -76.4, 1e-12);
  EXPECT_TRUE(f.samples[0].has_velocity);
  EXPECT_NEAR(f.samples[0].sog_mps, 10.0 * 1852.0 / 3600.0, 1e-12);
  EXPECT_DOUBLE_EQ(f.samples[0].cog_deg, 270.0);
  EXPECT_DOUBLE_EQ(f.samples[1].t_s, 11.5);  // the sentence's own time on the start's day
  ASSERT_FALSE(f.warnings.empty());
  EXPECT_NE(f.warnings[0].find("bad or missing checksum"), std::string::npos);
}

TEST(NmeaTracks, TtmWithoutTllKeepsRangeAndBearing) {
  const std::string text =
      with_checksum("RATTM,03,2.00,90.0,T,5.0,180.0,T,0.5,3.0,N,,T,,080005.00,A");
  const TrackFile f = read_nmea_tracks(write_file("ttm.nmea", text), TrackReadContext{});
  ASSERT_EQ(f.samples.size(), 1u);
  EXPECT_DOUBLE_EQ(*f.samples[0].range_m, 2.0 * 1852.0);
  EXPECT_DOUBLE_EQ(*f.samples[0].bearing_deg, 90.0);
  EXPECT_DOUBLE_EQ(f.samples[0].t_s, 5.0);
}

// A pcap (µs, little-endian, Ethernet) of IPv4/UDP datagrams, each payload one ASTERIX block.
std::string pcap_of(const std::vector<std::vector<std::uint8_t>>& payloads, double t0) {
  std::string out;
  auto le32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out += static_cast<char>(v >> (8 * i) & 0xff);
  };
  auto le16 = [&](std::uint32_t v) {
    out += static_cast<char>(v & 0xff), out += static_cast<char>(v >> 8);
  };
  le32(0xa1b2c3d4), le16(2), le16(4), le32(0), le32(0), le32(65535), le32(1);
  for (std::size_t k = 0; k < payloads.size(); ++k) {
    const auto& p = payloads[k];
    const std::size_t n = 14 + 20 + 8 + p.size();
    const double t = t0 + static_cast<double>(k);
    le32(static_cast<std::uint32_t>(t)), le32(0), le32(static_cast<std::uint32_t>(n)),
        le32(static_cast<std::uint32_t>(n));
    out += std::string(12, '\0') + std::string("\x08\x00", 2);
    const std::size_t ip_len = 20 + 8 + p.size();
    const std::uint8_t ip[20] = {0x45,
                                 0,
                                 static_cast<std::uint8_t>(ip_len >> 8),
                                 static_cast<std::uint8_t>(ip_len & 0xff),
                                 0,
                                 0,
                                 0,
                                 0,
                                 64,
                                 17,
                                 0,
                                 0,
                                 127,
                                 0,
                                 0,
                                 1,
                                 127,
                                 0,
                                 0,
                                 1};
    out.append(reinterpret_cast<const char*>(ip), 20);
    const std::size_t udp_len = 8 + p.size();
    const std::uint8_t udp[8] = {0x21,
                                 0x98,
                                 0x21,
                                 0x98,
                                 static_cast<std::uint8_t>(udp_len >> 8),
                                 static_cast<std::uint8_t>(udp_len & 0xff),
                                 0,
                                 0};
    out.append(reinterpret_cast<const char*>(udp), 8);
    out.append(reinterpret_cast<const char*>(p.data()), p.size());
  }
  return out;
}

void put(std::vector<std::uint8_t>& v, std::int64_t value, int bytes) {
  for (int i = bytes - 1; i >= 0; --i)
    v.push_back(static_cast<std::uint8_t>(value >> (8 * i) & 0xff));
}

// CAT010 target report: 010, 000, 020, 140, 041 | 202, 161.
std::vector<std::uint8_t> cat010(double tod_s, double lat, double lon, int track, double vx,
                                 double vy) {
  std::vector<std::uint8_t> r = {0xF9, 0x60};  // FRN 1,2,3,4,5 + FX | FRN 9, 10
  put(r, 0x0101, 2);
  put(r, 1, 1);
  put(r, 0x00, 1);
  put(r, std::llround(tod_s * 128), 3);
  put(r, std::llround(lat / 180.0 * 2147483648.0), 4);
  put(r, std::llround(lon / 180.0 * 2147483648.0), 4);
  put(r, std::llround(vx * 16), 2);
  put(r, std::llround(vy * 16), 2);
  put(r, track, 2);
  std::vector<std::uint8_t> block = {10};
  put(block, static_cast<std::int64_t>(3 + r.size()), 2);
  block.insert(block.end(), r.begin(), r.end());
  return block;
}

// CAT062 track: 010, 070, 105, 185 | 040, 080.
std::vector<std::uint8_t> cat062(double tod_s, double lat, double lon, int track, double vx,
                                 double vy) {
  std::vector<std::uint8_t> r = {0x9B, 0x0C};  // FRN 1,4,5,7 + FX | FRN 12, 13
  put(r, 0x0203, 2);
  put(r, std::llround(tod_s * 128), 3);
  put(r, std::llround(lat / 180.0 * 33554432.0), 4);
  put(r, std::llround(lon / 180.0 * 33554432.0), 4);
  put(r, std::llround(vx * 4), 2);
  put(r, std::llround(vy * 4), 2);
  put(r, track, 2);
  put(r, 0x00, 1);
  std::vector<std::uint8_t> block = {62};
  put(block, static_cast<std::int64_t>(3 + r.size()), 2);
  block.insert(block.end(), r.begin(), r.end());
  return block;
}

TEST(AsterixPcap, ReadsCat010AndCat062Tracks) {
  TrackReadContext c;
  c.start_utc_s = 1781078400.0;
  const double tod = 8 * 3600.0;
  const std::string path =
      write_file("tracks.pcap", pcap_of({cat010(tod + 1.5, 38.95, -76.41, 17, 3.0, -4.0),
                                         cat062(tod + 2.0, 38.96, -76.42, 300, 0.0, 5.0)},
                                        c.start_utc_s + 1.0));
  const TrackFile f = read_track_file(path, c);
  EXPECT_EQ(f.format, "pcap");
  ASSERT_EQ(f.samples.size(), 2u);
  EXPECT_EQ(f.samples[0].track_id, "cat10:1/1:17");
  EXPECT_DOUBLE_EQ(f.samples[0].t_s, 1.5);
  EXPECT_NEAR(f.samples[0].lat_deg, 38.95, 1e-7);
  EXPECT_NEAR(f.samples[0].lon_deg, -76.41, 1e-7);
  EXPECT_NEAR(f.samples[0].sog_mps, 5.0, 1e-9);
  EXPECT_NEAR(f.samples[0].cog_deg, std::atan2(3.0, -4.0) * 180.0 / std::numbers::pi, 1e-9);
  EXPECT_EQ(f.samples[1].track_id, "cat62:2/3:300");
  EXPECT_DOUBLE_EQ(f.samples[1].t_s, 2.0);
  EXPECT_NEAR(f.samples[1].lat_deg, 38.96, 1e-5);
  EXPECT_NEAR(f.samples[1].cog_deg, 0.0, 1e-9);
  EXPECT_FALSE(f.partial);
}

TEST(AsterixPcap, ATruncatedPcapIsReadUpToTheBreak) {
  const double tod = 8 * 3600.0;
  std::string bytes =
      pcap_of({cat010(tod + 1, 38.95, -76.41, 1, 0, 0), cat010(tod + 2, 38.95, -76.41, 1, 0, 0),
               cat010(tod + 3, 38.95, -76.41, 1, 0, 0)},
              1781078401.0);
  bytes.resize(bytes.size() - 10);
  const TrackFile f = read_track_file(write_file("cut.pcap", bytes), TrackReadContext{});
  ASSERT_TRUE(f.partial);
  EXPECT_EQ(f.samples.size(), 2u);
  EXPECT_NE(f.partial->where.find("packet 3"), std::string::npos) << f.partial->where;
}

TEST(AsterixPcap, Cat010CartesianPositionsNeedTheirRadarSite) {
  // 010, 000, 140, 042 | 161: a track 1000 m east, 2000 m north of radar 1/5.
  std::vector<std::uint8_t> r = {0xD3, 0x20};
  put(r, 0x0105, 2);
  put(r, 1, 1);
  put(r, std::llround((8 * 3600.0 + 4) * 128), 3);
  put(r, 1000, 2);
  put(r, 2000, 2);
  put(r, 42, 2);
  std::vector<std::uint8_t> block = {10};
  put(block, static_cast<std::int64_t>(3 + r.size()), 2);
  block.insert(block.end(), r.begin(), r.end());
  const std::string path = write_file("cart.pcap", pcap_of({block}, 1781078404.0));
  const TrackFile without = read_track_file(path, TrackReadContext{});
  EXPECT_TRUE(without.samples.empty());
  ASSERT_FALSE(without.warnings.empty());
  TrackReadContext c;
  c.radar_sites[{1, 5}] = {38.9, -76.4};
  const TrackFile with = read_track_file(path, c);
  ASSERT_EQ(with.samples.size(), 1u);
  EXPECT_NEAR((with.samples[0].lat_deg - 38.9) * 111195.0, 2000.0, 2.0);
  EXPECT_NEAR(
      (with.samples[0].lon_deg + 76.4) * 111195.0 * std::cos(38.909 * std::numbers::pi / 180),
      1000.0, 2.0);
}

}  // namespace
}  // namespace vw::score
