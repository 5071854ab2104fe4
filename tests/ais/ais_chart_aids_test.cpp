// Aids to navigation from a real chart: the buoys of the Chesapeake Bay ENC (US4MD81M, converted
// by enc2sumo into sumo_net/charts) go on the air as type 21 and libais decodes each one at its
// chart position, with the aid type of its S-57 class and category and its chart name.
#include "ais/ais_chart_aids.h"

#include <gtest/gtest.h>

#include <map>

#include "ais/ais_system.h"
#include "ais_test_util.h"

using namespace vw::ais;
using Json = nlohmann::json;

TEST(AisChartAids, BuoyClassesGiveAidTypes) {
  EXPECT_EQ(aid_type_of_buoy("BOYLAT", 1), 24);  // port hand
  EXPECT_EQ(aid_type_of_buoy("BOYLAT", 2), 25);  // starboard hand
  EXPECT_EQ(aid_type_of_buoy("BOYLAT", 3), 26);
  EXPECT_EQ(aid_type_of_buoy("BOYCAR", 1), 20);  // north cardinal
  EXPECT_EQ(aid_type_of_buoy("BOYCAR", 4), 23);
  EXPECT_EQ(aid_type_of_buoy("BOYISD", 0), 28);
  EXPECT_EQ(aid_type_of_buoy("BOYSAW", 0), 29);
  EXPECT_EQ(aid_type_of_buoy("BOYSPP", 0), 30);
  EXPECT_EQ(aid_type_of_buoy("BOYLAT", 0), 0);
}

TEST(AisChartAids, ChesapeakeBuoysDecodeAtTheirChartPositions) {
  const std::string charts = std::string(VW_SOURCE_DIR) + "/sumo_net/charts/";
  const vw::core::NetGeoreference geo(vw::core::read_net_location(charts + "US4MD81M.net.xml"));
  const Json world = Json::parse(test::slurp(charts + "US4MD81M.world.json"));
  std::map<std::string, Json> buoys;  // upper-cased name → feature
  std::map<std::string, int> name_count;
  std::size_t buoy_count = 0;
  for (const auto& f : world["features"]) {
    const std::string cls = f["properties"].value("class", "");
    if (f["properties"].value("layer", "") == "aid" && cls.rfind("BOY", 0) == 0 &&
        f["geometry"]["type"] == "Point") {
      std::string name = f["properties"].value("OBJNAM", "");
      for (char& c : name) c = static_cast<char>(std::toupper(c));
      buoys[name.substr(0, 34)] = f;
      ++name_count[name.substr(0, 34)];
      ++buoy_count;
    }
  }
  ASSERT_GT(buoy_count, 50u);

  const std::string dir = test::temp_dir("chart_aids");
  const Json ais = {{"chart_aids", {{"world_file", "US4MD81M.world.json"}}}};
  const Json shore = Json::parse(R"({"bay": {"position": {"lat_deg": 38.99, "lon_deg": -76.38},
      "antenna_height_m": 200, "ais": {"max_range_km": 150, "output": {"udp": false, "log_file": "bay.log"}}}})");
  AisConfig config = parse_ais_config(ais, shore, "chart.json", charts);
  AisSystem system(config, {"chart.json", dir, 1, &geo});
  vw::vessel::TrafficView view;
  view.georeference = &geo;
  for (double t = 0; t < 400; t += 1.0) {
    view.t_s = t;
    view.utc_s = 1781078400.0 + t;
    system.on_step(view);
  }
  system.finish();
  EXPECT_EQ(system.metrics()["transponders"]["aids_to_navigation"].get<std::size_t>(), buoy_count);

  std::map<std::uint32_t, Json> heard;
  for (const auto& m : test::libais_decode(dir + "/bay.log")) {
    ASSERT_EQ(m["id"].get<int>(), 21);
    heard[m["mmsi"].get<std::uint32_t>()] = m;
  }
  EXPECT_EQ(heard.size(), buoy_count);  // every buoy, in 400 s (a report every 3 min each)
  int matched = 0;
  for (const auto& [mmsi, m] : heard) {
    EXPECT_TRUE(is_aid_mmsi(mmsi));
    std::string name = test::trim_ais_text(m["name"].get<std::string>());
    if (m.contains("name_ext")) name += test::trim_ais_text(m["name_ext"].get<std::string>());
    const auto it = buoys.find(name);
    if (it == buoys.end() || name_count[name] > 1) continue;  // names shared by several buoys
    const auto& coords = it->second["geometry"]["coordinates"];
    const auto g = geo.to_geo({coords[0].get<double>(), coords[1].get<double>()});
    EXPECT_NEAR(m["y"].get<double>(), g.lat_deg, 0.5 / 600000.0 + 1e-9) << name;
    EXPECT_NEAR(m["x"].get<double>(), g.lon_deg, 0.5 / 600000.0 + 1e-9) << name;
    const auto& p = it->second["properties"];
    const std::string cls = p["class"].get<std::string>();
    EXPECT_EQ(m["aton_type"].get<int>(),
              aid_type_of_buoy(cls, static_cast<int>(p.value("CATLAM", 0.0))))
        << name;
    ++matched;
  }
  EXPECT_GT(matched, 50);
}
