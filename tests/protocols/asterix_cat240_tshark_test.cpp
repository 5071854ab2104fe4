// End to end with a real decoder: CAT240 messages -> pcap (UDP port 8600) -> tshark (Wireshark's
// ASTERIX dissector) -> every decoded item compared with what was sent.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../temp_path.h"
#include "ais_nmea_test_util.h"
#include "io/pcap_writer.h"
#include "protocols/asterix_cat240.h"

using namespace vw::protocols::cat240;
using nlohmann::json;

namespace {

bool have_tshark() { return std::system("command -v tshark > /dev/null 2>&1") == 0; }

std::vector<std::uint8_t> from_hex(const std::string& hex) {
  std::vector<std::uint8_t> out;
  for (std::size_t i = 0; i + 1 < hex.size(); i += 2) {
    out.push_back(static_cast<std::uint8_t>(std::stoul(hex.substr(i, 2), nullptr, 16)));
  }
  return out;
}

// tshark prints one repetition as an object and several as an array.
std::vector<json> repetitions(const json& item, const std::string& name) {
  const json& r = item.at(name);
  if (r.is_array()) return {r.begin(), r.end()};
  return {r};
}

std::uint64_t as_uint(const json& v) { return std::stoull(v.get<std::string>(), nullptr, 0); }
double as_double(const json& v) { return std::stod(v.get<std::string>()); }

// Cells of `bits` each from packed octets (most significant first, wide cells big-endian).
std::vector<std::uint32_t> unpack(const std::vector<std::uint8_t>& octets, int bits,
                                  std::size_t count) {
  std::vector<std::uint32_t> cells;
  for (std::size_t i = 0; i < count; ++i) {
    if (bits < 8) {
      const std::size_t bit = i * static_cast<std::size_t>(bits);
      const unsigned shift = static_cast<unsigned>(8 - bits - static_cast<int>(bit % 8));
      cells.push_back((octets.at(bit / 8) >> shift) & ((1u << bits) - 1));
    } else {
      const std::size_t w = static_cast<std::size_t>(bits) / 8;
      std::uint32_t v = 0;
      for (std::size_t k = 0; k < w; ++k) v = v << 8 | octets.at(i * w + k);
      cells.push_back(v);
    }
  }
  return cells;
}

struct SentVideo {
  Spoke spoke;
  VideoOptions options;
  std::vector<std::uint32_t> expected_cells;  // after saturation
};

template <typename T>
std::vector<std::uint32_t> widen(const std::vector<T>& v) {
  return {v.begin(), v.end()};
}

}  // namespace

TEST(Cat240Tshark, DecodedItemsEqualWhatWasSent) {
  if (!have_tshark()) GTEST_SKIP() << "tshark not installed";
  const std::string path = vw::test::process_temp_path("cat240_tshark_test.pcap").string();

  // One stream: a video summary, then spokes of every bit depth and block size, a femto header,
  // ACP azimuths, and a spoke split over three datagrams.
  const DataSource source{25, 107};
  const VideoSummary summary{source, "Virtual Waterway radar 1; 4096 ACP", 43200.25};
  std::vector<SentVideo> videos;
  auto add = [&](int bits, std::size_t n, BlockSize block, std::uint32_t modulus) {
    SentVideo v;
    v.spoke.source = source;
    v.spoke.start_azimuth = azimuth_from_deg(10.0 * static_cast<double>(videos.size()) + 0.3);
    v.spoke.end_azimuth = static_cast<std::uint16_t>(v.spoke.start_azimuth + 16);
    v.spoke.start_range_cell = 3 + static_cast<std::uint32_t>(videos.size());
    v.spoke.cell_duration = 40 + static_cast<std::uint32_t>(videos.size());
    v.spoke.bits_per_cell = bits;
    v.spoke.time_of_day_s = 43200.5 + static_cast<double>(videos.size()) / 128.0;
    std::vector<std::uint32_t> cells(n);
    for (std::size_t i = 0; i < n; ++i) {
      cells[i] = static_cast<std::uint32_t>((i * 2654435761u) % modulus);
    }
    v.spoke.cells = cells;
    v.expected_cells = cells;
    v.options.block_size = block;
    videos.push_back(v);
  };
  add(1, 77, BlockSize::kAuto, 2);              // 050
  add(2, 130, BlockSize::kAuto, 4);             // 050
  add(4, 301, BlockSize::kAuto, 16);            // 050, odd cell count
  add(8, 100, BlockSize::kAuto, 256);           // 050
  add(16, 600, BlockSize::kAuto, 65536);        // 1200 octets: 051
  add(32, 300, BlockSize::kAuto, 0xFFFFFFFFu);  // 1200 octets: 051
  add(8, 1100, BlockSize::kHigh256, 256);       // 052, padding
  add(8, 40, BlockSize::kMedium64, 256);        // 051 forced, mostly padding
  add(8, 3000, BlockSize::kAuto, 256);          // split: 1344 + 1344 + 312
  add(8, 50, BlockSize::kAuto, 256);            // femto header, ACP azimuths
  videos.back().spoke.cell_duration_unit = CellDurationUnit::kFemtoseconds;
  videos.back().spoke.cell_duration = 41666667;
  videos.back().spoke.start_azimuth = azimuth_from_acp(1023);
  videos.back().spoke.end_azimuth = azimuth_from_acp(1024);
  {  // 8-bit cells as uint8, with no time of day
    SentVideo v = videos[3];
    std::vector<std::uint8_t> c8(64);
    for (std::size_t i = 0; i < c8.size(); ++i) c8[i] = static_cast<std::uint8_t>(255 - i);
    v.spoke.cells = c8;
    v.expected_cells = widen(c8);
    v.spoke.time_of_day_s.reset();
    videos.push_back(v);
  }

  // Expected per datagram: header fields, cell slice, block kind.
  struct Expected {
    const SentVideo* video;
    std::uint32_t sequence_id;
    std::uint32_t start_range;
    std::size_t first_cell;
    std::size_t cell_count;
    std::vector<std::uint8_t> datagram;
  };
  std::vector<Expected> expected;
  std::uint32_t sequence = 1000;
  for (const auto& v : videos) {
    const auto enc = encode_video(v.spoke, sequence, v.options);
    std::size_t first = 0;
    for (const auto& d : enc.datagrams) {
      const std::size_t count = static_cast<std::size_t>(d[28]) << 16 | d[29] << 8 | d[30];
      expected.push_back({&v, sequence++,
                          v.spoke.start_range_cell + static_cast<std::uint32_t>(first), first,
                          count, d});
      first += count;
    }
    ASSERT_EQ(first, v.expected_cells.size());
    ASSERT_EQ(enc.next_sequence_id, sequence);
  }
  ASSERT_EQ(expected.size(), videos.size() + 2);  // one spoke became three datagrams

  {
    vw::io::PcapWriter writer(path);
    const vw::io::Ipv4Endpoint src{0x7F000001, 40000}, dst{0x7F000001, 8600};
    writer.write_udp({1700000000, 0}, src, dst, encode_video_summary(summary));
    std::uint32_t usec = 0;
    for (const auto& e : expected)
      writer.write_udp({1700000000, usec += 1000}, src, dst, e.datagram);
  }

  // 1. The dissector finds nothing wrong: no malformed block, no expert info of any level.
  const std::string verbose = vw::protocols::test::run_command(
      "tshark -o ip.check_checksum:TRUE -r '" + path + "' -V 2>&1");
  ASSERT_NE(verbose.find("ASTERIX packet, Category 240"), std::string::npos)
      << verbose.substr(0, 2000);
  EXPECT_EQ(verbose.find("Malformed"), std::string::npos);
  EXPECT_EQ(verbose.find("Expert Info"), std::string::npos);
  EXPECT_EQ(verbose.find("[Checksum Status: Bad]"), std::string::npos);

  // 2. Every item as decoded.
  const std::string text =
      vw::protocols::test::run_command("tshark -o ip.check_checksum:TRUE -r '" + path +
                                       "' -T json -x --no-duplicate-keys 2>/dev/null");
  const json packets = json::parse(text);
  ASSERT_EQ(packets.size(), expected.size() + 1);

  for (std::size_t p = 0; p < packets.size(); ++p) {
    SCOPED_TRACE("frame " + std::to_string(p + 1));
    const json& layers = packets[p].at("_source").at("layers");
    EXPECT_EQ(layers.at("ip").at("ip.checksum.status"), "1");  // good
    EXPECT_EQ(layers.at("udp").at("udp.dstport"), "8600");
    const json& block = layers.at("asterix");
    EXPECT_EQ(block.at("asterix.category"), "240");
    const json& m = block.at("asterix.message");
    EXPECT_EQ(as_uint(m.at("asterix.240_010").at("asterix.240_010_SAC")), source.sac);
    EXPECT_EQ(as_uint(m.at("asterix.240_010").at("asterix.240_010_SIC")), source.sic);
    const std::uint64_t type = as_uint(m.at("asterix.240_000").at("asterix.240_000_VALUE"));

    if (p == 0) {  // video summary
      EXPECT_EQ(type, 1u);
      EXPECT_EQ(as_uint(block.at("asterix.length")), encode_video_summary(summary).size());
      const json& item = m.at("asterix.240_030");
      EXPECT_EQ(as_uint(item.at("asterix.counter")), summary.text.size());
      std::string decoded;
      for (const json& r : repetitions(item, "asterix.240_030")) {
        const auto octets = from_hex(r.at("asterix.240_030_VALUE_raw").at(0).get<std::string>());
        decoded.append(octets.begin(), octets.end());
      }
      EXPECT_EQ(decoded, summary.text);
      EXPECT_DOUBLE_EQ(as_double(m.at("asterix.240_140").at("asterix.240_140_VALUE")), 43200.25);
      EXPECT_FALSE(m.contains("asterix.240_020"));
      continue;
    }

    const Expected& e = expected[p - 1];
    const Spoke& s = e.video->spoke;
    EXPECT_EQ(type, 2u);
    EXPECT_EQ(as_uint(block.at("asterix.length")), e.datagram.size());
    EXPECT_EQ(as_uint(m.at("asterix.240_020").at("asterix.240_020_VALUE")), e.sequence_id);
    const bool nano = s.cell_duration_unit == CellDurationUnit::kNanoseconds;
    const std::string hdr = nano ? "asterix.240_040" : "asterix.240_041";
    ASSERT_TRUE(m.contains(hdr));
    EXPECT_FALSE(m.contains(nano ? "asterix.240_041" : "asterix.240_040"));
    const json& h = m.at(hdr);
    EXPECT_DOUBLE_EQ(as_double(h.at(hdr + "_STARTAZ")), azimuth_to_deg(s.start_azimuth));
    EXPECT_DOUBLE_EQ(as_double(h.at(hdr + "_ENDAZ")), azimuth_to_deg(s.end_azimuth));
    EXPECT_EQ(as_uint(h.at(hdr + "_STARTRG")), e.start_range);
    EXPECT_DOUBLE_EQ(as_double(h.at(hdr + "_CELLDUR")), s.cell_duration);
    EXPECT_EQ(as_uint(m.at("asterix.240_048").at("asterix.240_048_C")), 0u);
    EXPECT_EQ(as_uint(m.at("asterix.240_048").at("asterix.240_048_RES")),
              resolution_code(s.bits_per_cell));
    const std::size_t valid_octets =
        (e.cell_count * static_cast<std::size_t>(s.bits_per_cell) + 7) / 8;
    EXPECT_EQ(as_uint(m.at("asterix.240_049").at("asterix.240_049_NBVB")), valid_octets);
    EXPECT_EQ(as_uint(m.at("asterix.240_049").at("asterix.240_049_NBCELLS")), e.cell_count);

    // Exactly one video block item; its repetitions concatenated are the cells + zero padding.
    int blocks = 0;
    std::vector<std::uint8_t> octets;
    std::size_t block_octets = 0;
    for (const auto& [name, size] : {std::pair<std::string, std::size_t>{"asterix.240_050", 4},
                                     {"asterix.240_051", 64},
                                     {"asterix.240_052", 256}}) {
      if (!m.contains(name)) continue;
      ++blocks;
      block_octets = size;
      const json& item = m.at(name);
      const auto reps = repetitions(item, name);
      EXPECT_EQ(as_uint(item.at("asterix.counter")), reps.size());
      for (const json& r : reps) {
        const auto chunk = from_hex(r.at(name + "_VALUE_raw").at(0).get<std::string>());
        EXPECT_EQ(chunk.size(), size);
        octets.insert(octets.end(), chunk.begin(), chunk.end());
      }
    }
    ASSERT_EQ(blocks, 1);
    if (e.video->options.block_size != BlockSize::kAuto) {
      EXPECT_EQ(block_octets, static_cast<std::size_t>(e.video->options.block_size));
    }
    EXPECT_EQ(octets.size() % block_octets, 0u);
    EXPECT_LT(octets.size() - valid_octets, block_octets);  // padding less than one block
    const auto cells = unpack(octets, s.bits_per_cell, e.cell_count);
    const std::vector<std::uint32_t> sent(
        e.video->expected_cells.begin() + static_cast<long>(e.first_cell),
        e.video->expected_cells.begin() + static_cast<long>(e.first_cell + e.cell_count));
    EXPECT_EQ(cells, sent);
    for (std::size_t i = valid_octets; i < octets.size(); ++i) EXPECT_EQ(octets[i], 0) << i;

    if (s.time_of_day_s) {
      EXPECT_DOUBLE_EQ(as_double(m.at("asterix.240_140").at("asterix.240_140_VALUE")),
                       time_of_day_from_s(*s.time_of_day_s) / 128.0);
    } else {
      EXPECT_FALSE(m.contains("asterix.240_140"));
    }
  }
  std::filesystem::remove(path);
}
