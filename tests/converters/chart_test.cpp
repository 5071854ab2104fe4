// Chart reading in the library: UTM zone choice, class names from layer and file names, merging.
#include "enc2sumo/chart.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "../temp_path.h"
#include "enc2sumo/network.h"

namespace fs = std::filesystem;
using namespace vw::converters;

namespace {

const std::string kInland = VW_CONVERTERS_TEST_DIR "/data/inland_fixture";

TEST(UtmZone, MatchesTheStandardZoneFormula) {
  EXPECT_EQ(utm_zone_for(-76.3, 38.9).zone, 18);  // Chesapeake Bay
  EXPECT_EQ(utm_zone_for(-70.3, 41.3).zone, 19);  // Nantucket Sound
  EXPECT_EQ(utm_zone_for(7.6, 50.3).zone, 32);
  EXPECT_EQ(utm_zone_for(3.0, 51.5).zone, 31);
  EXPECT_EQ(utm_zone_for(-180.0, 0.0).zone, 1);
  EXPECT_EQ(utm_zone_for(179.9, 0.0).zone, 60);
  EXPECT_FALSE(utm_zone_for(151.2, -33.9).north);
  EXPECT_EQ(utm_zone_for(-76.3, 38.9).proj_string(),
            "+proj=utm +zone=18 +ellps=WGS84 +datum=WGS84 +units=m +no_defs");
  EXPECT_NE(utm_zone_for(151.2, -33.9).proj_string().find("+south"), std::string::npos);
}

TEST(ChartSet, MergesSourcesGivenOneByOneOrAsAFolder) {
  ChartSet folder = ChartSet::read({kInland});
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(kInland)) files.push_back(e.path().string());
  ChartSet one_by_one = ChartSet::read(files);
  EXPECT_EQ(folder.features().size(), one_by_one.features().size());
  EXPECT_EQ(folder.sources().size(), files.size());
  for (const char* cls : {"WTWAXS", "DISMAR", "DEPARE", "LNDARE", "BRIDGE", "LOKBSN"})
    EXPECT_TRUE(folder.has_class(cls)) << cls;
  EXPECT_EQ(folder.of_class("DISMAR").size(), 13u);
  EXPECT_EQ(folder.zone().zone, 32);
  // Attributes are upper case and numbers parse.
  EXPECT_DOUBLE_EQ(*folder.of_class("BRIDGE")[0]->number("VERCLR"), 9.1);
}

TEST(ChartSet, TakesTheClassFromTheLastTokenOfAFileName) {
  fs::path dir = vw::test::process_temp_path("chart_test");
  fs::create_directories(dir);
  fs::copy_file(kInland + "/LOKBSN.geojson", dir / "my_river-lokbsn.geojson",
                fs::copy_options::overwrite_existing);
  // GeoJSON written by OGR carries its layer name; drop it so the file name counts.
  std::ifstream in(dir / "my_river-lokbsn.geojson");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  auto pos = text.find("\"name\": \"LOKBSN\",");
  if (pos != std::string::npos) text.erase(pos, std::string("\"name\": \"LOKBSN\",").size());
  std::ofstream(dir / "my_river-lokbsn.geojson") << text;
  ChartSet set = ChartSet::read({(dir / "my_river-lokbsn.geojson").string()});
  EXPECT_TRUE(set.has_class("LOKBSN"));
  fs::remove_all(dir);
}

TEST(ChartSet, ErrorsNameTheSource) {
  try {
    ChartSet::read({"/no/such/CELL0001.000"});
    FAIL() << "no exception";
  } catch (const ChartError& e) {
    EXPECT_EQ(e.chart(), "/no/such/CELL0001.000");
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos);
  }
}

TEST(NavigableWater, ShrinksWithTheDraftAndThrowsWhenNoneIsLeft) {
  ChartSet set = ChartSet::read({kInland});
  NetworkOptions shallow, deep, too_deep;
  shallow.draft_m = 0.5;
  deep.draft_m = 3.2;
  too_deep.draft_m = 9.0;
  auto a = navigable_water(set, shallow), b = navigable_water(set, deep);
  double area_a = 0, area_b = 0;
  if (auto* mp = dynamic_cast<OGRMultiPolygon*>(a.get())) area_a = mp->get_Area();
  if (auto* p = dynamic_cast<OGRPolygon*>(a.get())) area_a = p->get_Area();
  if (auto* mp = dynamic_cast<OGRMultiPolygon*>(b.get())) area_b = mp->get_Area();
  if (auto* p = dynamic_cast<OGRPolygon*>(b.get())) area_b = p->get_Area();
  EXPECT_GT(area_a, area_b);
  EXPECT_GT(area_b, 0.0);  // only the harbour basin (3.5 m) is left
  EXPECT_THROW(navigable_water(set, too_deep), ChartError);
}

}  // namespace
