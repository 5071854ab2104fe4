// Damaged or mis-assembled charts: each case is made here from the real NOAA cells in a temporary
// folder, and the error or warning must name the file at fault and what is wrong with it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include "../temp_path.h"
#include "enc2sumo/chart.h"

namespace fs = std::filesystem;
using namespace vw::converters;

namespace {

const fs::path kCharts = VW_CONVERTERS_TEST_DIR "/../data/charts";
const fs::path kInland = VW_CONVERTERS_TEST_DIR "/data/inland_fixture";

// A fresh folder per test; removed at the end.
struct TempFolder {
  fs::path path;
  explicit TempFolder(const std::string& name)
      : path(vw::test::process_temp_path("chart_damage_" + name)) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempFolder() { fs::remove_all(path); }
  std::string copy(const std::string& file, const std::string& as = "") const {
    const fs::path to = path / (as.empty() ? file : as);
    fs::copy_file(kCharts / file, to, fs::copy_options::overwrite_existing);
    return to.string();
  }
};

std::string bytes_of(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
void write_bytes(const std::string& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

// The message of the ChartError reading `paths` throws ("" when it reads).
std::string read_error(const std::vector<std::string>& paths) {
  try {
    ChartSet::read(paths);
  } catch (const ChartError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ChartDamage, AGapInTheUpdateSequenceNamesTheMissingUpdate) {
  TempFolder t("gap");
  const std::string cell = t.copy("US4MD81M.000");
  t.copy("US4MD81M.002");
  t.copy("US4MD81M.003");
  const std::string e = read_error({cell});
  EXPECT_NE(e.find(cell), std::string::npos) << e;
  EXPECT_NE(e.find("US4MD81M.001 is missing"), std::string::npos) << e;
  EXPECT_NE(e.find("fix:"), std::string::npos) << e;
}

TEST(ChartDamage, TheCompleteSequenceIsAppliedToTheLastUpdate) {
  TempFolder t("complete");
  const std::string cell = t.copy("US4MD81M.000");
  for (const char* u : {"US4MD81M.001", "US4MD81M.002", "US4MD81M.003"}) t.copy(u);
  const ChartSet set = ChartSet::read({cell});
  EXPECT_EQ(set.source_info().at(0).update, "3");
}

TEST(ChartDamage, ACellGivenTwiceIsRefused) {
  TempFolder t("twice");
  const std::string cell = t.copy("US5MA1BO.000");
  std::string e = read_error({cell, cell});
  EXPECT_NE(e.find("US5MA1BO.000"), std::string::npos) << e;
  EXPECT_NE(e.find("given twice"), std::string::npos) << e;
  // The same cell from another folder, and a folder plus a file in it.
  fs::create_directories(t.path / "copy");
  const std::string other = (t.path / "copy" / "US5MA1BO.000").string();
  fs::copy_file(cell, other);
  e = read_error({cell, other});
  EXPECT_NE(e.find("same cell"), std::string::npos) << e;
  e = read_error({(kInland / "DEPARE.geojson").string(), kInland.string()});
  EXPECT_NE(e.find("DEPARE.geojson"), std::string::npos) << e;
  EXPECT_NE(e.find("give each chart once"), std::string::npos) << e;
}

TEST(ChartDamage, SwappedUpdatesNameTheUpdateFile) {
  TempFolder t("swapped");
  const std::string cell = t.copy("US4MD81M.000");
  t.copy("US4MD81M.001");
  const std::string second = t.copy("US4MD81M.003", "US4MD81M.002");
  t.copy("US4MD81M.002", "US4MD81M.003");
  const std::string e = read_error({cell});
  EXPECT_NE(e.find(second + ": holds update 3"), std::string::npos) << e;
  EXPECT_NE(e.find("swapped"), std::string::npos) << e;
}

TEST(ChartDamage, AZeroedBlockNamesTheFileAndTheOffset) {
  TempFolder t("zeroed");
  const std::string cell = t.copy("US5MA1BO.000");
  std::string bytes = bytes_of(cell);
  const std::size_t at = bytes.size() / 2;
  std::fill(bytes.begin() + static_cast<std::ptrdiff_t>(at),
            bytes.begin() + static_cast<std::ptrdiff_t>(at + 4096), '\0');
  write_bytes(cell, bytes);
  const std::string e = read_error({cell});
  EXPECT_NE(e.find(cell + ": damaged at byte"), std::string::npos) << e;
  EXPECT_EQ(e.find("navigable water"), std::string::npos) << e;
}

TEST(ChartDamage, ADamagedUpdateIsNamedNotTheCell) {
  TempFolder t("damaged_update");
  const std::string cell = t.copy("US4MD81M.000");
  const std::string update = t.copy("US4MD81M.001");
  std::string bytes = bytes_of(update);
  write_bytes(update, bytes.substr(0, bytes.size() - 100));  // cut short
  const std::string e = read_error({cell});
  EXPECT_NE(e.find(update + ": damaged at byte"), std::string::npos) << e;
}

TEST(ChartDamage, AnInvalidGeometryIsRepairedAndNamedWithItsFeature) {
  TempFolder t("invalid_geometry");
  for (const auto& e : fs::directory_iterator(kInland))
    fs::copy_file(e.path(), t.path / e.path().filename());
  // A depth area whose ring crosses itself (a bow tie), as a damaged coordinate makes one.
  const std::string depare = (t.path / "DEPARE.geojson").string();
  std::string text = bytes_of(depare);
  const std::string features = "\"features\": [\n";
  const std::size_t at = text.find(features);
  ASSERT_NE(at, std::string::npos);
  text.insert(
      at + features.size(),
      R"({ "type": "Feature", "properties": { "DRVAL1": 5.0, "DRVAL2": 10.0 }, "geometry": { "type": "Polygon",)"
      R"( "coordinates": [ [ [ 7.601, 50.301 ], [ 7.603, 50.303 ], [ 7.603, 50.301 ], [ 7.601, 50.303 ], [ 7.601, 50.301 ] ] ] } },)"
      "\n");
  write_bytes(depare, text);
  const ChartSet set = ChartSet::read({t.path.string()});
  ASSERT_EQ(set.warnings().size(), 1u);
  const std::string& w = set.warnings()[0];
  EXPECT_NE(w.find("DEPARE.geojson: layer DEPARE, FID 0: invalid geometry"), std::string::npos)
      << w;
  EXPECT_NE(w.find("Self-intersection"), std::string::npos)
      << w;  // GEOS's reason, kept in the warning
  EXPECT_NE(w.find("repaired"), std::string::npos) << w;
  for (const Feature* f : set.of_class("DEPARE")) EXPECT_TRUE(f->geometry->IsValid());
  // The undamaged fixture reads without a warning.
  EXPECT_TRUE(ChartSet::read({kInland.string()}).warnings().empty());
}

// Ten flipped bytes anywhere in a cell: whatever they hit, the reader names the file (a damaged
// record or DSID) or, with the feature, what it repaired or left out. (Bytes inside attribute
// text change only that text: S-57 cells carry no checksum that could show it.)
TEST(ChartDamage, FlippedBytesAreNamedWithTheFileAndTheFeature) {
  TempFolder t("flipped");
  const std::string original = bytes_of((kCharts / "US5MA1BO.000").string());
  int errors = 0, warned = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    std::string bytes = original;
    std::mt19937 rng(seed);
    for (int k = 0; k < 10; ++k) bytes[rng() % bytes.size()] ^= static_cast<char>(0xff);
    const std::string cell = (t.path / "US5MA1BO.000").string();
    write_bytes(cell, bytes);
    try {
      const ChartSet set = ChartSet::read({cell});
      for (const auto& w : set.warnings()) {
        EXPECT_EQ(w.rfind("US5MA1BO.000: layer ", 0), 0u) << w;
        EXPECT_NE(w.find(", RCID "), std::string::npos) << w;
        EXPECT_NE(w.find("invalid geometry ("), std::string::npos) << w;
      }
      warned += !set.warnings().empty();
    } catch (const ChartError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(cell + ": ", 0), 0u) << e.what();
      EXPECT_NE(std::string(e.what()).find("corrupt"), std::string::npos) << e.what();
      ++errors;
    }
  }
  std::printf("  20 damaged copies: %d refused, %d read with warnings\n", errors, warned);
  EXPECT_GT(errors, 0);
  EXPECT_GT(warned, 0);
}
