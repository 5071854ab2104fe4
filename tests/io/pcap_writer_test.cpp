#include "io/pcap_writer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "../temp_path.h"

using namespace vw::io;

namespace {

std::vector<std::uint8_t> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
std::uint32_t le32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return b[at] | b[at + 1] << 8 | b[at + 2] << 16 | static_cast<std::uint32_t>(b[at + 3]) << 24;
}
std::uint16_t le16(const std::vector<std::uint8_t>& b, std::size_t at) {
  return static_cast<std::uint16_t>(b[at] | b[at + 1] << 8);
}
std::uint16_t be16(const std::vector<std::uint8_t>& b, std::size_t at) {
  return static_cast<std::uint16_t>(b[at] << 8 | b[at + 1]);
}
std::uint32_t be32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return static_cast<std::uint32_t>(be16(b, at)) << 16 | be16(b, at + 2);
}

std::string temp_path(const std::string& name) {
  return vw::test::process_temp_path(name + ".pcap").string();
}

}  // namespace

// The worked example of the IPv4 header checksum (Wikipedia "IPv4 header checksum"):
// 4500 0073 0000 4000 4011 [b861] c0a8 0001 c0a8 00c7.
TEST(Ipv4Checksum, MatchesTheWorkedExample) {
  std::vector<std::uint8_t> header = {0x45, 0x00, 0x00, 0x73, 0x00, 0x00, 0x40, 0x00, 0x40, 0x11,
                                      0x00, 0x00, 0xc0, 0xa8, 0x00, 0x01, 0xc0, 0xa8, 0x00, 0xc7};
  EXPECT_EQ(ipv4_header_checksum(header), 0xb861);
  header[10] = 0xb8;
  header[11] = 0x61;
  EXPECT_EQ(ipv4_header_checksum(header), 0x0000);  // a correct header sums to 0xFFFF
}

TEST(Ipv4Address, ParsesAndFormatsDottedQuads) {
  EXPECT_EQ(parse_ipv4("127.0.0.1"), 0x7F000001u);
  EXPECT_EQ(parse_ipv4("239.255.0.1"), 0xEFFF0001u);
  EXPECT_EQ(format_ipv4(0xC0A80001u), "192.168.0.1");
  for (const char* bad : {"", "1.2.3", "1.2.3.4.5", "256.0.0.1", "a.b.c.d", "1.2.3.4 "}) {
    EXPECT_THROW(parse_ipv4(bad), std::invalid_argument) << bad;
  }
}

TEST(UdpIpv4Packet, HasLengthsChecksumAndPayload) {
  const std::vector<std::uint8_t> payload = {1, 2, 3, 4, 5};
  const auto p = build_udp_ipv4_packet({0x0A000001, 40000}, {0x0A000002, 8600}, payload, 7, 33);
  ASSERT_EQ(p.size(), 20u + 8u + 5u);
  EXPECT_EQ(p[0], 0x45);
  EXPECT_EQ(be16(p, 2), 33);  // total length
  EXPECT_EQ(be16(p, 4), 7);   // identification
  EXPECT_EQ(be16(p, 6), 0);   // no fragmentation
  EXPECT_EQ(p[8], 33);        // TTL
  EXPECT_EQ(p[9], 17);        // UDP
  EXPECT_EQ(be32(p, 12), 0x0A000001u);
  EXPECT_EQ(be32(p, 16), 0x0A000002u);
  EXPECT_EQ(ipv4_header_checksum(std::span(p.data(), 20)), 0);
  EXPECT_EQ(be16(p, 20), 40000);
  EXPECT_EQ(be16(p, 22), 8600);
  EXPECT_EQ(be16(p, 24), 8 + 5);  // UDP length
  EXPECT_EQ(be16(p, 26), 0);      // checksum not computed
  EXPECT_EQ(std::vector<std::uint8_t>(p.begin() + 28, p.end()), payload);
  std::vector<std::uint8_t> too_big(kMaxUdpPayloadSize + 1);
  EXPECT_THROW(build_udp_ipv4_packet({}, {}, too_big), std::invalid_argument);
}

TEST(PcapWriter, EthernetFileParsesBack) {
  const std::string path = temp_path("eth");
  const std::vector<std::uint8_t> a = {0xf0, 0x00, 0x03};
  const std::vector<std::uint8_t> b(100, 0xAB);
  {
    PcapWriter writer(path);
    writer.write_udp({1700000000, 250000}, {0x7F000001, 40000}, {0x7F000001, 8600}, a);
    writer.write_udp({1700000001, 1500000}, {0x7F000001, 40000}, {0xEFFF0001, 8600}, b);
    EXPECT_EQ(writer.packets_written(), 2u);
  }  // RAII close
  const auto f = read_file(path);
  ASSERT_EQ(f.size(), 24u + 2 * (16u + 14u + 28u) + a.size() + b.size());
  // Global header: magic a1b2c3d4 (little-endian on disk), 2.4, zone 0, sigfigs 0, snaplen, link.
  EXPECT_EQ(f[0], 0xd4);
  EXPECT_EQ(f[3], 0xa1);
  EXPECT_EQ(le32(f, 0), 0xa1b2c3d4u);
  EXPECT_EQ(le16(f, 4), 2);
  EXPECT_EQ(le16(f, 6), 4);
  EXPECT_EQ(le32(f, 8), 0u);
  EXPECT_EQ(le32(f, 12), 0u);
  EXPECT_EQ(le32(f, 16), 65535u);
  EXPECT_EQ(le32(f, 20), 1u);  // LINKTYPE_ETHERNET
  // Record 1.
  std::size_t at = 24;
  EXPECT_EQ(le32(f, at), 1700000000u);
  EXPECT_EQ(le32(f, at + 4), 250000u);
  EXPECT_EQ(le32(f, at + 8), 14u + 28u + 3u);
  EXPECT_EQ(le32(f, at + 12), 14u + 28u + 3u);
  at += 16;
  EXPECT_EQ(f[at], 0x02);  // unicast made-up MAC
  EXPECT_EQ(be16(f, at + 12), 0x0800);
  const std::size_t ip = at + 14;
  EXPECT_EQ(be16(f, ip + 2), 28 + 3);
  EXPECT_EQ(be16(f, ip + 4), 0);  // first identification
  EXPECT_EQ(ipv4_header_checksum(std::span(f.data() + ip, 20)), 0);
  EXPECT_EQ(be16(f, ip + 22), 8600);
  EXPECT_EQ(be16(f, ip + 24), 8 + 3);
  EXPECT_EQ(std::vector<std::uint8_t>(f.begin() + static_cast<long>(ip + 28),
                                      f.begin() + static_cast<long>(ip + 31)),
            a);
  // Record 2: microseconds ≥ 1e6 carry into seconds; multicast MAC 01:00:5e:7f:00:01.
  at = ip + 31;
  EXPECT_EQ(le32(f, at), 1700000002u);
  EXPECT_EQ(le32(f, at + 4), 500000u);
  at += 16;
  EXPECT_EQ(f[at], 0x01);
  EXPECT_EQ(f[at + 1], 0x00);
  EXPECT_EQ(f[at + 2], 0x5e);
  EXPECT_EQ(f[at + 3], 0x7f);
  EXPECT_EQ(f[at + 5], 0x01);
  EXPECT_EQ(be16(f, at + 14 + 4), 1);  // identification counts up
  std::filesystem::remove(path);
}

TEST(PcapWriter, RawIpv4AndSnaplenTruncation) {
  const std::string path = temp_path("raw");
  const std::vector<std::uint8_t> payload(200, 0x11);
  PcapWriter writer(path, {.link_type = PcapLinkType::kRawIpv4, .snaplen = 64, .ttl = 1});
  writer.write_udp({10, 20}, {0x7F000001, 1}, {0x7F000001, 2}, payload);
  writer.flush();
  auto f = read_file(path + ".partial");    // renamed when closed
  EXPECT_EQ(le32(f, 20), 101u);             // LINKTYPE_RAW
  EXPECT_EQ(le32(f, 24 + 8), 64u);          // incl_len
  EXPECT_EQ(le32(f, 24 + 12), 28u + 200u);  // orig_len
  ASSERT_EQ(f.size(), 24u + 16u + 64u);
  EXPECT_EQ(f[40], 0x45);   // frame starts with the IPv4 header
  EXPECT_EQ(f[40 + 8], 1);  // TTL
  writer.close();
  EXPECT_FALSE(writer.is_open());
  EXPECT_EQ(read_file(path), f);
  EXPECT_THROW(writer.write_udp({}, {}, {}, payload), std::runtime_error);
  writer.close();  // idempotent
  std::filesystem::remove(path);
}

TEST(PcapWriter, SameInputGivesSameBytes) {
  const std::string p1 = temp_path("det1"), p2 = temp_path("det2");
  for (const auto& p : {p1, p2}) {
    PcapWriter w(p);
    for (std::uint32_t i = 0; i < 5; ++i) {
      std::vector<std::uint8_t> payload(i * 10 + 1, static_cast<std::uint8_t>(i));
      w.write_udp({100 + i, i * 1000}, {0x7F000001, 5000}, {0x7F000001, 8600}, payload);
    }
  }
  EXPECT_EQ(read_file(p1), read_file(p2));
  std::filesystem::remove(p1);
  std::filesystem::remove(p2);
}

TEST(PcapWriter, OpenFailureNamesThePath) {
  const std::string path = "/dev/null/capture.pcap";  // no folder can be made under a device
  try {
    PcapWriter writer(path);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}
