// ChartDepth against hand-made charts (known answers) and against an independent brute-force
// point-in-polygon over every area of the Chesapeake world file (the strip buckets must not
// change any answer).
#include "world/chart_depth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../temp_path.h"
#include "core/random_stream.h"

namespace vw::world {
namespace {

using nlohmann::json;

std::string temp_world(const std::string& name, const std::string& text) {
  const auto dir = vw::test::process_temp_path("chart_depth");
  std::filesystem::create_directories(dir);
  const auto file = dir / name;
  std::ofstream(file) << text;
  return file.string();
}

json square(double x0, double y0, double x1, double y1) {
  return json::array({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}});
}

json feature(const std::string& cls, json rings, json extra = json::object()) {
  json props = {{"class", cls}, {"layer", cls == "LNDARE" ? "land" : "depth_area"}};
  props.update(extra);
  return {{"type", "Feature"},
          {"properties", props},
          {"geometry", {{"type", "Polygon"}, {"coordinates", rings}}}};
}

json world_of(json features) {
  return {{"type", "FeatureCollection"},
          {"vw_world", {{"format", "vw-world-geojson"}, {"version", 1}}},
          {"features", features}};
}

// A 1 km basin 5.4 m deep with a 200 m island (a hole in the basin, charted as land), a
// dredged channel inside the basin, and a drying flat beside it.
std::string basin_file() {
  json basin =
      feature("DEPARE", json::array({square(0, 0, 1000, 1000), square(400, 400, 600, 600)}),
              {{"DRVAL1", 5.4}, {"DRVAL2", 9.1}});
  json island = feature("LNDARE", json::array({square(400, 400, 600, 600)}));
  json channel = feature("DRGARE", json::array({square(0, 100, 1000, 150)}), {{"DRVAL1", 7.0}});
  json flat = feature("DEPARE", json::array({square(1000, 0, 1500, 1000)}),
                      {{"DRVAL1", -0.4}, {"DRVAL2", 0.0}});
  return temp_world("basin.world.json",
                    world_of(json::array({basin, island, channel, flat})).dump());
}

TEST(ChartDepth, KnownAreasOfAHandMadeChart) {
  const ChartDepth chart(basin_file());
  EXPECT_EQ(chart.depth_area_count(), 3u);
  EXPECT_EQ(chart.land_area_count(), 1u);
  EXPECT_DOUBLE_EQ(*chart.depth_m({200, 800}), 5.4);
  EXPECT_DOUBLE_EQ(chart.area_at({200, 800}).drval2_m, 9.1);
  EXPECT_EQ(chart.area_at({200, 800}).kind, ChartAreaKind::kDepthArea);
  // The dredged channel overlaps the basin here: the channel's own depth counts.
  EXPECT_DOUBLE_EQ(*chart.depth_m({500, 120}), 7.0);
  EXPECT_EQ(chart.area_at({500, 120}).kind, ChartAreaKind::kDredgedArea);
  // The island: a hole in the basin and a land area.
  EXPECT_FALSE(chart.depth_m({500, 500}).has_value());
  EXPECT_EQ(chart.area_at({500, 500}).kind, ChartAreaKind::kLand);
  // The drying flat: a negative depth (drying height), not "no depth".
  EXPECT_DOUBLE_EQ(*chart.depth_m({1200, 500}), -0.4);
  // Off the chart, also below, above and beside every strip.
  for (core::NetPoint p :
       {core::NetPoint{-10, 500}, core::NetPoint{1600, 500}, core::NetPoint{500, -1},
        core::NetPoint{500, 1001}, core::NetPoint{NAN, 500}}) {
    EXPECT_FALSE(chart.depth_m(p).has_value()) << p.x_m << " " << p.y_m;
    EXPECT_EQ(chart.area_at(p).kind, ChartAreaKind::kUncharted);
  }
}

TEST(ChartDepth, BadFilesNameTheFile) {
  auto message_of = [](const std::string& file) {
    try {
      ChartDepth c(file);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string missing = "/nonexistent/none.world.json";
  EXPECT_NE(message_of(missing).find(missing + ": cannot open"), std::string::npos);
  const std::string broken = temp_world("broken.world.json", "{\"features\": [");
  EXPECT_NE(message_of(broken).find(broken + ": not JSON"), std::string::npos);
  const std::string plain =
      temp_world("plain.world.json", R"({"type": "FeatureCollection", "features": []})");
  EXPECT_NE(message_of(plain).find("not a vw-world-geojson file"), std::string::npos);
  const std::string dry = temp_world(
      "dry.world.json",
      world_of(json::array({feature("LNDARE", json::array({square(0, 0, 1, 1)}))})).dump());
  EXPECT_NE(message_of(dry).find(dry + ": no depth areas"), std::string::npos);
}

// Independent reference: every polygon of the file, every edge, no buckets.
struct BruteForceArea {
  std::string cls;
  double drval1_m = 0.0;
  std::vector<std::vector<std::array<double, 2>>> rings;
  bool contains(double x, double y) const {
    bool in = false;
    for (const auto& r : rings) {
      for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) {
        if (((r[i][1] > y) != (r[j][1] > y)) &&
            (x < (r[j][0] - r[i][0]) * (y - r[i][1]) / (r[j][1] - r[i][1]) + r[i][0])) {
          in = !in;
        }
      }
    }
    return in;
  }
};

TEST(ChartDepth, ChesapeakeAgreesWithBruteForce) {
  const std::string file = std::string(VW_SOURCE_DIR) + "/sumo_net/charts/US4MD81M.world.json";
  const ChartDepth chart(file);
  EXPECT_EQ(chart.depth_area_count(), 532u);  // 525 DEPARE + 7 DRGARE
  EXPECT_EQ(chart.land_area_count(), 162u);

  std::ifstream in(file);
  const json w = json::parse(in);
  std::vector<BruteForceArea> areas;
  for (const auto& f : w["features"]) {
    const std::string cls = f["properties"].value("class", "");
    if ((cls != "DEPARE" && cls != "DRGARE" && cls != "LNDARE") ||
        f["geometry"]["type"] != "Polygon")
      continue;
    BruteForceArea a{cls, f["properties"].value("DRVAL1", 0.0), {}};
    for (const auto& ring : f["geometry"]["coordinates"]) {
      a.rings.emplace_back();
      for (const auto& p : ring) a.rings.back().push_back({p[0].get<double>(), p[1].get<double>()});
    }
    areas.push_back(std::move(a));
  }

  core::RandomStream rng(42, "chart_depth_test");
  int water = 0, land = 0, outside = 0;
  for (int i = 0; i < 2000; ++i) {
    const double x = rng.uniform(-4280.0, 44726.0);
    const double y = rng.uniform(-3819.0, 69802.0);
    // Land wins over water, a dredged area over a depth area, the shallowest among equals.
    bool on_land = false, dredged = false;
    std::optional<double> expected;
    for (const auto& a : areas) {
      if (!a.contains(x, y)) continue;
      if (a.cls == "LNDARE") {
        on_land = true;
      } else if (a.cls == "DRGARE" && !dredged) {
        dredged = true;
        expected = a.drval1_m;
      } else if ((a.cls == "DRGARE") == dredged) {
        expected = std::min(expected.value_or(a.drval1_m), a.drval1_m);
      }
    }
    if (on_land) expected.reset();
    const auto got = chart.depth_m({x, y});
    ASSERT_EQ(got.has_value(), expected.has_value()) << x << " " << y;
    if (got) {
      EXPECT_DOUBLE_EQ(*got, *expected) << x << " " << y;
    }
    (got ? water : on_land ? land : outside) += 1;
  }
  // The sample covers all three answers.
  EXPECT_GT(water, 100);
  EXPECT_GT(land, 100);
  EXPECT_GT(outside, 10);
}

TEST(ChartDepth, ChesapeakeDredgedChannel) {
  const ChartDepth chart(std::string(VW_SOURCE_DIR) + "/sumo_net/charts/US4MD81M.world.json");
  // Inside "Fishing Creek Channel" (DRGARE, DRVAL1 1.6), between its vertices 1 and 2.
  EXPECT_DOUBLE_EQ(*chart.depth_m({1620.0, 32350.0}), 1.6);
  EXPECT_EQ(chart.area_at({1620.0, 32350.0}).kind, ChartAreaKind::kDredgedArea);
}

}  // namespace
}  // namespace vw::world
