// The radar system end to end through a real decoder: a shore site turns one revolution over a
// vessel, sends CAT240 over UDP (received here on 127.0.0.1) and writes the same datagrams to a
// pcap; tshark decodes the pcap without a malformed mark and every decoded item equals what was
// sent (summary text, sequence, azimuths per ACP, range start, cell duration, resolution, cells,
// time of day), and the datagrams received over UDP are byte for byte those of the pcap.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../protocols/ais_nmea_test_util.h"
#include "../temp_path.h"
#include "protocols/asterix_cat240.h"
#include "radar/radar_system.h"
#include "radar_test_util.h"

using nlohmann::json;
using namespace vw::radar;
using vw::radar::test::Frame;
using vw::radar::test::read_pcap;
namespace cat = vw::protocols::cat240;

namespace {

std::vector<std::uint8_t> from_hex(const std::string& hex) {
  std::vector<std::uint8_t> out;
  for (std::size_t i = 0; i + 1 < hex.size(); i += 2)
    out.push_back(static_cast<std::uint8_t>(std::stoul(hex.substr(i, 2), nullptr, 16)));
  return out;
}
std::uint64_t as_uint(const json& v) { return std::stoull(v.get<std::string>(), nullptr, 0); }
double as_double(const json& v) { return std::stod(v.get<std::string>()); }
std::vector<json> repetitions(const json& item, const std::string& name) {
  const json& r = item.at(name);
  if (r.is_array()) return {r.begin(), r.end()};
  return {r};
}

}  // namespace

TEST(RadarCat240Tshark, EveryDatagramDecodesAndMatchesWhatWasSent) {
  if (std::system("command -v tshark > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "tshark not installed";
  const auto dir = vw::test::process_temp_path("radar_tshark");
  std::filesystem::create_directories(dir);

  // A receiver on a free loopback port.
  const int rx = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(rx, 0);
  int big = 8 << 20;
  ::setsockopt(rx, SOL_SOCKET, SO_RCVBUF, &big, sizeof(big));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(rx, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)), 0);
  socklen_t alen = sizeof(addr);
  ::getsockname(rx, reinterpret_cast<sockaddr*>(&addr), &alen);
  const int port = ntohs(addr.sin_port);

  const json section = json::parse(R"({
    "sites": [{ "id": "pier", "x_m": 0, "y_m": 0, "sac": 7, "sic": 9,
                "parameters": { "range_cells": 64, "max_range_m": 3000, "rotation_period_s": 1.0,
                                "video_bits": 4, "stc_depth_db": 0 },
                "udp": { "host": "127.0.0.1", "port": )" +
                                   std::to_string(port) + R"( },
                "pcap": "pier.pcap" }],
    "effects": { "sea_state": 2 }
  })");
  RadarSectionConfig cfg = read_radar_section(section, "test.json", ".", nullptr);
  const RadarParameters& p = cfg.sites.at(0).parameters;
  RadarSystemSetup setup;
  setup.out_dir = dir.string();
  RadarSystem system(cfg, setup);

  vw::vessel::VesselType type;
  type.name = "coaster";
  type.length_m = 80;
  type.beam_m = 12;
  type.draft_m = 4;
  type.air_draft_m = 20;
  vw::vessel::VesselState state;
  state.x_m = 1500 * std::sin(1.0);  // bearing 57.3°
  state.y_m = 1500 * std::cos(1.0);
  state.heading_rad = 0.3;
  const std::string id = "coaster.0";
  const double utc0 = 1781078400.0 + 3600.25;
  for (int k = 0; k <= 11; ++k) {  // 0 … 1.1 s: one revolution and a bit
    vw::vessel::TrafficView view;
    view.t_s = 0.1 * k;
    view.step_s = 0.1;
    view.utc_s = utc0 + view.t_s;
    view.vessels.push_back({id, type, state});
    system.on_step(view);
  }
  system.finish();
  const json metrics = system.metrics();
  const json& m = metrics.at("radars").at("pier");
  EXPECT_GE(m.at("revolutions").get<int>(), 1);

  const std::string pcap = (dir / "pier.pcap").string();
  const std::vector<Frame> frames = read_pcap(pcap);
  ASSERT_EQ(frames.size(), m.at("datagrams").get<std::size_t>());
  ASSERT_GE(frames.size(), 4097u);

  // What arrived over UDP is what the pcap holds.
  std::vector<std::vector<std::uint8_t>> received;
  std::vector<std::uint8_t> buf(65536);
  for (;;) {
    const ssize_t n = ::recv(rx, buf.data(), buf.size(), MSG_DONTWAIT);
    if (n <= 0) break;
    received.emplace_back(buf.begin(), buf.begin() + n);
  }
  ::close(rx);
  ASSERT_EQ(received.size(), frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) ASSERT_EQ(received[i], frames[i].payload) << i;

  const std::string decode_as = " -d udp.port==" + std::to_string(port) + ",asterix ";
  const std::string verbose =
      vw::protocols::test::run_command("tshark -r '" + pcap + "'" + decode_as + "-V 2>&1");
  ASSERT_NE(verbose.find("Category 240"), std::string::npos) << verbose.substr(0, 1000);
  EXPECT_EQ(verbose.find("Malformed"), std::string::npos);
  EXPECT_EQ(verbose.find("Expert Info"), std::string::npos);

  const json packets = json::parse(vw::protocols::test::run_command(
      "tshark -r '" + pcap + "'" + decode_as + "-T json -x --no-duplicate-keys 2>/dev/null"));
  ASSERT_EQ(packets.size(), frames.size());
  std::uint64_t expected_seq = 0;
  int spoke = 0, echo_spokes = 0;
  const int target_spoke = static_cast<int>(1.0 / (2 * M_PI) * p.azimuths);
  for (std::size_t i = 0; i < packets.size(); ++i) {
    SCOPED_TRACE("frame " + std::to_string(i + 1));
    const json& block = packets[i].at("_source").at("layers").at("asterix");
    ASSERT_EQ(block.at("asterix.category"), "240");
    EXPECT_EQ(as_uint(block.at("asterix.length")), frames[i].payload.size());
    const json& msg = block.at("asterix.message");
    EXPECT_EQ(as_uint(msg.at("asterix.240_010").at("asterix.240_010_SAC")), 7u);
    EXPECT_EQ(as_uint(msg.at("asterix.240_010").at("asterix.240_010_SIC")), 9u);
    const double tod = as_double(msg.at("asterix.240_140").at("asterix.240_140_VALUE"));
    EXPECT_NEAR(tod, std::fmod(frames[i].time_s, 86400.0), 1.0 / 128 + 1e-6);
    if (as_uint(msg.at("asterix.240_000").at("asterix.240_000_VALUE")) == 1) {
      EXPECT_EQ(i % 4097, 0u) << "a summary opens every revolution";
      std::string text;
      for (const json& r : repetitions(msg.at("asterix.240_030"), "asterix.240_030")) {
        const auto o = from_hex(r.at("asterix.240_030_VALUE_raw").at(0).get<std::string>());
        text.append(o.begin(), o.end());
      }
      EXPECT_NE(text.find("radar pier"), std::string::npos) << text;
      EXPECT_NE(text.find("4096 ACP"), std::string::npos) << text;
      continue;
    }
    EXPECT_EQ(as_uint(msg.at("asterix.240_020").at("asterix.240_020_VALUE")), expected_seq++);
    ASSERT_TRUE(msg.contains("asterix.240_041"));
    const json& h = msg.at("asterix.240_041");
    EXPECT_DOUBLE_EQ(as_double(h.at("asterix.240_041_STARTAZ")),
                     cat::azimuth_to_deg(cat::azimuth_from_acp(static_cast<std::uint32_t>(spoke))));
    EXPECT_DOUBLE_EQ(
        as_double(h.at("asterix.240_041_ENDAZ")),
        cat::azimuth_to_deg(cat::azimuth_from_acp(static_cast<std::uint32_t>(spoke + 1))));
    EXPECT_EQ(as_uint(h.at("asterix.240_041_STARTRG")), 0u);
    EXPECT_DOUBLE_EQ(as_double(h.at("asterix.240_041_CELLDUR")), p.cell_duration_fs());
    EXPECT_EQ(as_uint(msg.at("asterix.240_048").at("asterix.240_048_RES")), 3u);  // 4 bits
    EXPECT_EQ(as_uint(msg.at("asterix.240_049").at("asterix.240_049_NBCELLS")), 64u);
    // Cells as decoded: the video block octets equal those of the datagram we sent.
    std::vector<std::uint8_t> octets;
    for (const char* name : {"asterix.240_050", "asterix.240_051", "asterix.240_052"}) {
      if (!msg.contains(name)) continue;
      for (const json& r : repetitions(msg.at(name), name)) {
        const auto chunk =
            from_hex(r.at(std::string(name) + "_VALUE_raw").at(0).get<std::string>());
        octets.insert(octets.end(), chunk.begin(), chunk.end());
      }
    }
    ASSERT_EQ(octets.size() % 4, 0u);
    ASSERT_GE(octets.size(), 32u);
    const std::vector<std::uint8_t>& d = frames[i].payload;
    EXPECT_TRUE(
        std::equal(octets.begin(), octets.end(), d.end() - static_cast<long>(octets.size()) - 3))
        << "cells";
    // The vessel shows on its bearing: a cell near 1500 m well above the noise.
    int strongest = 0;
    for (std::size_t c = 28; c < 36; ++c)
      strongest = std::max(strongest, (octets[c / 2] >> (c % 2 == 0 ? 4 : 0)) & 15);
    if (std::abs(spoke % p.azimuths - target_spoke) <= 3) echo_spokes += strongest >= 10;
    ++spoke;
  }
  EXPECT_GE(echo_spokes, 5) << "the vessel's echo at 1500 m on its bearing";
  std::filesystem::remove_all(dir);
}
