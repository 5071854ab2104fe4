// The index of a CAT240 pcap that `vwsim view` replays: written here as the run writes it (a
// video summary opening each revolution, one video message per spoke, io::PcapWriter), it
// finds every complete revolution with its bytes and times, gives back the cells of any of them
// exactly, leaves out a revolution the run ended within, and reads a file cut short up to the
// break with a warning that names the file and the byte.
#include "web/cat240_pcap_index.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "../temp_path.h"
#include "io/pcap_writer.h"
#include "test_cat240_pcap.h"

namespace vw::web {
namespace {

namespace fs = std::filesystem;
using namespace test_pcap;  // the pcap written as the run writes it

TEST(Cat240PcapIndex, FindsTheCompleteRevolutionsAndTheirCells) {
  // Two and a half revolutions: the third is cut off by the run's end.
  const std::string path = write_pcap("vw_cat240_index_whole.pcap", 2 * kAzimuths + 8);
  const Cat240PcapIndex index(path);
  EXPECT_FALSE(index.warning());
  const Cat240Geometry& g = index.geometry();
  EXPECT_EQ(g.radar_id, "west");
  EXPECT_EQ(g.azimuths, kAzimuths);
  EXPECT_EQ(g.range_cells, kCells);
  EXPECT_NEAR(g.cell_size_m, 25.0, 1e-6);
  EXPECT_NEAR(g.max_range_m, 1000.0, 1e-3);
  EXPECT_NEAR(g.rotation_period_s, kPeriodS, 1e-5);
  ASSERT_EQ(index.revolutions().size(), 2u);
  for (int rev = 0; rev < 2; ++rev) {
    const Cat240Revolution& r = index.revolutions()[static_cast<std::size_t>(rev)];
    EXPECT_EQ(r.spokes, static_cast<std::uint32_t>(kAzimuths));
    EXPECT_NEAR(r.first_utc_s, spoke_utc_s(rev, 0), 1e-6);
    EXPECT_NEAR(r.last_utc_s, spoke_utc_s(rev, kAzimuths - 1), 1e-6);
  }
  EXPECT_EQ(index.revolutions()[0].end_byte, index.revolutions()[1].first_byte);
  EXPECT_EQ(index.revolutions()[0].first_byte, 24u);

  // The revolution complete at a time: none before the first one's last spoke.
  EXPECT_FALSE(index.complete_at(spoke_utc_s(0, kAzimuths - 1) - 0.01));
  EXPECT_EQ(index.complete_at(spoke_utc_s(0, kAzimuths - 1)), 0u);
  EXPECT_EQ(index.complete_at(spoke_utc_s(1, 3)), 0u);
  EXPECT_EQ(index.complete_at(spoke_utc_s(1, kAzimuths - 1) + 0.001), 1u);
  EXPECT_EQ(index.complete_at(spoke_utc_s(9, 0)), 1u);

  for (int rev = 0; rev < 2; ++rev) {
    const auto cells = index.cells_of(static_cast<std::size_t>(rev));
    ASSERT_EQ(cells.size(), static_cast<std::size_t>(kAzimuths * kCells));
    int wrong = 0;
    for (int s = 0; s < kAzimuths; ++s) {
      for (int k = 0; k < kCells; ++k) {
        wrong += cells[static_cast<std::size_t>(s * kCells + k)] != cell_value(rev, s, k);
      }
    }
    EXPECT_EQ(wrong, 0) << "revolution " << rev;
  }
  fs::remove(path);
}

// Where each packet record starts (the file is little-endian, as io::PcapWriter writes it).
std::vector<std::uint64_t> record_offsets(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::uint64_t> out;
  std::uint64_t at = 24;
  while (at + 16 <= bytes.size()) {
    out.push_back(at);
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + at + 8);
    at += 16 + (p[0] | p[1] << 8 | p[2] << 16 | static_cast<std::uint64_t>(p[3]) << 24);
  }
  return out;
}

TEST(Cat240PcapIndex, ATruncatedFileReplaysUpToTheBreak) {
  const std::string path = write_pcap("vw_cat240_index_cut.pcap", 3 * kAzimuths);
  const Cat240PcapIndex whole(path);
  ASSERT_EQ(whole.revolutions().size(), 3u);
  // Cut within the third revolution's fifth packet: in its data, then in its record header.
  const std::vector<std::uint64_t> records = record_offsets(path);
  ASSERT_EQ(records.size(), static_cast<std::size_t>(3 * (kAzimuths + 1)));
  const std::uint64_t fifth = records[2 * (kAzimuths + 1) + 4];
  EXPECT_EQ(records[2 * (kAzimuths + 1)], whole.revolutions()[2].first_byte);
  for (const std::uint64_t cut : {fifth + 30, fifth + 7}) {
    const std::string cut_path = path + ".cut";
    {
      std::ifstream in(path, std::ios::binary);
      std::string bytes(static_cast<std::size_t>(cut), '\0');
      in.read(bytes.data(), static_cast<std::streamsize>(cut));
      std::ofstream(cut_path, std::ios::binary) << bytes;
    }
    const Cat240PcapIndex index(cut_path);
    ASSERT_TRUE(index.warning());
    const std::string& w = *index.warning();
    EXPECT_NE(w.find(cut_path), std::string::npos) << w;
    // The break is at the start of the record it cuts: the fifth packet of the revolution.
    EXPECT_NE(w.find("byte " + std::to_string(fifth)), std::string::npos) << w;
    EXPECT_NE(w.find("2 complete revolutions"), std::string::npos) << w;
    ASSERT_EQ(index.revolutions().size(), 2u);
    EXPECT_EQ(index.cells_of(1), whole.cells_of(1));
    EXPECT_EQ(index.complete_at(spoke_utc_s(5, 0)), 1u);
    fs::remove(cut_path);
  }
  fs::remove(path);
}

TEST(Cat240PcapIndex, LeavesOutTheRevolutionsARadarFailureCutInto) {
  // Spoke 5 of revolution 1 to spoke 9 of revolution 2 lost (its summary with them).
  const std::string path =
      write_pcap("vw_cat240_index_failure.pcap", 4 * kAzimuths, kAzimuths + 5, 2 * kAzimuths + 9);
  const Cat240PcapIndex index(path);
  EXPECT_FALSE(index.warning());
  ASSERT_EQ(index.revolutions().size(), 2u);
  EXPECT_NEAR(index.revolutions()[0].first_utc_s, spoke_utc_s(0, 0), 1e-6);
  EXPECT_NEAR(index.revolutions()[1].first_utc_s, spoke_utc_s(3, 0), 1e-6);
  EXPECT_EQ(index.revolutions()[1].spokes, static_cast<std::uint32_t>(kAzimuths));
  const auto cells = index.cells_of(1);
  EXPECT_EQ(cells[static_cast<std::size_t>(7 * kCells + 3)], cell_value(3, 7, 3));
  // Until revolution 3 is complete, the one shown is revolution 0.
  EXPECT_EQ(index.complete_at(spoke_utc_s(3, 2)), 0u);
  fs::remove(path);
}

TEST(Cat240PcapIndex, RefusesWhatIsNotAVideoPcap) {
  const std::string path = vw::test::process_temp_path("cat240_index_bad.pcap").string();
  std::ofstream(path, std::ios::binary) << "not a pcap at all, but long enough";
  try {
    const Cat240PcapIndex index(path);
    ADD_FAILURE() << "a text file was indexed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": byte 0: not a classic pcap"), std::string::npos)
        << e.what();
  }
  {
    io::PcapWriter pcap(path);
    const std::vector<std::uint8_t> cat010 = {10, 0, 3};
    pcap.write_udp({1781078400, 0}, {0x7F000001, 41000}, {0x7F000001, 8610}, cat010);
  }
  try {
    const Cat240PcapIndex index(path);
    ADD_FAILURE() << "a pcap without video was indexed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no CAT240 video"), std::string::npos) << e.what();
  }
  fs::remove(path);
}

}  // namespace
}  // namespace vw::web
