// End to end with a real decoder: CAT010 plot, track and start-of-update-cycle records ->
// pcap (UDP) -> tshark (Wireshark 4.0's ASTERIX dissector, CAT010 edition 1.1) -> every decoded
// item compared with what was sent, and no malformed or expert mark.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "ais_nmea_test_util.h"
#include "io/pcap_writer.h"
#include "protocols/asterix_cat010.h"

using namespace vw::protocols::cat010;
using vw::protocols::test::run_command;
using vw::protocols::test::split_lines;

namespace {

bool have_tshark() { return std::system("command -v tshark > /dev/null 2>&1") == 0; }

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == '\t') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

}  // namespace

TEST(Cat010Tshark, PlotsTracksAndCyclesDecodeAsSent) {
  if (!have_tshark()) GTEST_SKIP() << "tshark not installed";
  std::vector<std::vector<std::uint8_t>> records;
  TargetReport cycle;
  cycle.source = {1, 2};
  cycle.type = MessageType::kStartOfUpdateCycle;
  cycle.time_of_day_s = 30000.0;
  records.push_back(encode_record(cycle));
  for (int k = 0; k < 40; ++k) {
    TargetReport plot;
    plot.source = {1, 2};
    plot.time_of_day_s = 30000.0 + k * 0.0625;
    plot.lat_deg = 38.98 + k * 1e-4;
    plot.lon_deg = -76.4 - k * 1e-4;
    plot.range_m = 1000.0 + 37.0 * k;
    plot.azimuth_deg = 9.0 * k;
    plot.x_m = -5000.0 + 250.0 * k;
    plot.y_m = 4000.0 - 100.0 * k;
    plot.size = TargetSize{12.0, 9.0 * k, 40.0};
    plot.amplitude = 20.0 + k;
    records.push_back(encode_record(plot));
    TargetReport track = plot;
    track.size.reset();
    track.amplitude.reset();
    track.ground_speed_mps = 0.5 * k;
    track.track_angle_deg = 359.0 - 9.0 * k;
    track.vx_mps = -4.0 + 0.25 * k;
    track.vy_mps = 3.0 - 0.25 * k;
    track.track_number = static_cast<std::uint16_t>(100 + k);
    track.status = TrackStatus{
        k % 2 == 0, k == 39, k % 3 == 0 ? Coasting::kNone : Coasting::kUnpredictableAbsence, true};
    track.sigma = PositionSigma{3.0 + k * 0.25, 5.0, -2.0};
    records.push_back(encode_record(track));
  }
  const auto blocks = pack_records(records, 1400);
  ASSERT_GE(blocks.size(), 2u);
  const std::string path = ::testing::TempDir() + "vw_cat010.pcap";
  {
    vw::io::PcapWriter pcap(path);
    std::uint32_t s = 1765900000;
    for (const auto& b : blocks)
      pcap.write_udp({s++, 0}, {0x7F000001, 41000}, {0x7F000001, 8610}, b);
    pcap.close();
  }
  const std::string decode = "tshark -r " + path + " -d udp.port==8610,asterix ";
  const std::string verbose = run_command(decode + "-V 2>&1");
  EXPECT_EQ(verbose.find("Malformed"), std::string::npos);
  EXPECT_EQ(verbose.find("[Expert Info"), std::string::npos) << verbose.substr(0, 4000);

  // One line per frame, each field's occurrences (one per record that has it) joined by ';'.
  const char* fields[] = {
      "asterix.010_010_SIC",   "asterix.010_000_VALUE",  "asterix.010_020_TYP",
      "asterix.010_140_VALUE", "asterix.010_040_RHO",    "asterix.010_040_TH",
      "asterix.010_042_X",     "asterix.010_042_Y",      "asterix.010_041_LAT",
      "asterix.010_161_TRK",   "asterix.010_170_CNF",    "asterix.010_202_VX",
      "asterix.010_200_TRA",   "asterix.010_270_LENGTH", "asterix.010_131_VALUE",
      "asterix.010_500_DEVX"};
  std::string cmd = decode + "-T fields -E occurrence=a -E 'aggregator=;' ";
  for (const char* f : fields) cmd += std::string("-e ") + f + " ";
  int rc = 0;
  const std::string out = run_command(cmd + "2>/dev/null", &rc);
  ASSERT_EQ(rc, 0) << out;
  std::vector<std::vector<std::string>> columns(std::size(fields));
  for (const auto& line : split_lines(out)) {
    if (line.empty()) continue;
    const auto cells = split_tabs(line);
    ASSERT_EQ(cells.size(), std::size(fields)) << line;
    for (std::size_t f = 0; f < cells.size(); ++f) {
      std::string v = cells[f];
      std::size_t at = 0;
      while (!v.empty()) {
        const std::size_t end = v.find(';', at);
        columns[f].push_back(v.substr(at, end == std::string::npos ? std::string::npos : end - at));
        if (end == std::string::npos) break;
        at = end + 1;
      }
    }
  }
  // Every record was decoded: SIC and message type once per record.
  ASSERT_EQ(columns[0].size(), records.size()) << out.substr(0, 2000);
  ASSERT_EQ(columns[1].size(), records.size());
  EXPECT_EQ(columns[1][0], "2");
  for (std::size_t i = 1; i < records.size(); ++i) EXPECT_EQ(columns[1][i], "1");
  ASSERT_EQ(columns[2].size(), records.size() - 1);  // TYP: all but the cycle start
  EXPECT_EQ(columns[2][0], "3");
  ASSERT_EQ(columns[4].size(), 80u);   // polar: plots and tracks
  ASSERT_EQ(columns[9].size(), 40u);   // track numbers
  ASSERT_EQ(columns[13].size(), 40u);  // sizes: plots
  for (int k = 0; k < 40; ++k) {
    SCOPED_TRACE(k);
    const auto plot = static_cast<std::size_t>(2 * k), track = plot + 1;
    EXPECT_NEAR(std::stod(columns[3][plot + 1]), 30000.0 + k * 0.0625, 1.0 / 128);
    EXPECT_NEAR(std::stod(columns[4][plot]), 1000.0 + 37.0 * k, 0.5);
    EXPECT_NEAR(std::stod(columns[5][track]), 9.0 * k, 360.0 / 65536);
    EXPECT_NEAR(std::stod(columns[6][plot]), -5000.0 + 250.0 * k, 0.5);
    EXPECT_NEAR(std::stod(columns[7][track]), 4000.0 - 100.0 * k, 0.5);
    EXPECT_NEAR(std::stod(columns[8][plot]), 38.98 + k * 1e-4, 1e-7);
    EXPECT_EQ(std::stoi(columns[9][static_cast<std::size_t>(k)]), 100 + k);
    EXPECT_EQ(std::stoi(columns[10][static_cast<std::size_t>(k)]), k % 2 == 0 ? 0 : 1);
    EXPECT_NEAR(std::stod(columns[11][static_cast<std::size_t>(k)]), -4.0 + 0.25 * k, 1.0 / 32);
    double tra = std::stod(columns[12][static_cast<std::size_t>(k)]);
    double want = 359.0 - 9.0 * k;
    if (want < 0) want += 360.0;
    EXPECT_NEAR(tra, want, 360.0 / 65536);
    EXPECT_NEAR(std::stod(columns[13][static_cast<std::size_t>(k)]), 12.0, 0.5);
    EXPECT_NEAR(std::stod(columns[14][static_cast<std::size_t>(k)]), 20.0 + k, 0.5);
    EXPECT_NEAR(std::stod(columns[15][static_cast<std::size_t>(k)]), 3.0 + k * 0.25, 0.125);
  }
}
