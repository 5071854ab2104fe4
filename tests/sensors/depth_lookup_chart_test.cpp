// "depth": {"chart": ...}: the depth sounder reads the chart's depth areas of a world file named
// relative to the scenario file, and bad chart entries fail with the JSON path and the file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "../temp_path.h"
#include "core/config_error.h"
#include "navigation_test_util.h"
#include "sensors/depth_lookup.h"

using namespace vw::sensors;
using namespace vw::sensors::test;

namespace {

const std::string kScenario = std::string(VW_SOURCE_DIR) + "/scenarios/ownship_coastal.json";
const std::string kChart = "../sumo_net/charts/US4MD81M.world.json";

std::unique_ptr<DepthLookup> chart_lookup(const std::string& chart,
                                          const std::string& scenario = kScenario) {
  return read_depth_lookup(nlohmann::json{{"chart", chart}}, scenario, "/sensors/depth");
}

std::string error_of(const nlohmann::json& entry, const std::string& scenario = kScenario) {
  try {
    read_depth_lookup(entry, scenario, "/sensors/depth");
  } catch (const vw::core::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

// The third field of "$SDDBT,f,f,M,f,M,F,F*hh": metres.
double dbt_metres(const std::string& s) {
  std::size_t at = 0;
  for (int i = 0; i < 3; ++i) at = s.find(',', at) + 1;
  const std::string f = s.substr(at, s.find(',', at) - at);
  return f.empty() ? NAN : std::stod(f);
}

TEST(ChartDepthLookup, PathRelativeToTheScenarioFile) {
  const auto depth = chart_lookup(kChart);
  // Fishing Creek Channel, a dredged area with DRVAL1 1.6 m.
  ASSERT_TRUE(depth->depth_m({1620.0, 32350.0}).has_value());
  EXPECT_DOUBLE_EQ(*depth->depth_m({1620.0, 32350.0}), 1.6);
  // The same file by an absolute path gives the same answer.
  const auto absolute = chart_lookup(
      std::string(VW_SOURCE_DIR) + "/sumo_net/charts/US4MD81M.world.json", "elsewhere.json");
  EXPECT_DOUBLE_EQ(*absolute->depth_m({1620.0, 32350.0}), 1.6);
}

TEST(ChartDepthLookup, SounderReadsTheChartBelowItsTransducer) {
  const auto depth = chart_lookup(kChart);
  auto s = sensor_from(R"({"type": "depth_sounder", "transducer_depth_m": 0.5,
      "errors": {"depth_m": {"noise_sigma": 0}}})");
  OneVesselWorld w;
  w.depth = depth.get();
  w.state.x_m = 1620.0;
  w.state.y_m = 32350.0;
  CapturingSink sink;
  w.step(*s, sink);
  ASSERT_EQ(sink.texts("DBT").size(), 1u);
  EXPECT_NEAR(dbt_metres(sink.texts("DBT")[0]), 1.6 - 0.5, 1e-9);
}

TEST(ChartDepthLookup, BadChartEntriesNameThePathAndTheFile) {
  EXPECT_NE(error_of({{"chart", "../sumo_net/charts/NOPE.world.json"}})
                .find("/sensors/depth/chart: file not found: "),
            std::string::npos);
  EXPECT_NE(error_of({{"chart", "../sumo_net/charts/NOPE.world.json"}}).find("NOPE.world.json"),
            std::string::npos);
  EXPECT_NE(error_of({{"chart", 5}}).find("/sensors/depth/chart: must be a string"),
            std::string::npos);
  EXPECT_NE(error_of({{"chart", ""}}).find("/sensors/depth/chart: must name a world file"),
            std::string::npos);
  EXPECT_NE(
      error_of({{"chart", kChart}, {"constant", 3}}).find("/sensors/depth/constant: unknown field"),
      std::string::npos);
  EXPECT_NE(error_of(nlohmann::json::object()).find("\"chart\""), std::string::npos);

  // A broken file: the JSON path, the file and what is wrong with it.
  const auto dir = vw::test::process_temp_path("depth_chart");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "broken.world.json") << "{\"vw_world\": ";
  std::ofstream(dir / "net.world.json") << R"({"type": "FeatureCollection", "features": []})";
  const std::string scenario = (dir / "scn.json").string();
  const std::string broken = error_of({{"chart", "broken.world.json"}}, scenario);
  EXPECT_NE(
      broken.find("/sensors/depth/chart: " + (dir / "broken.world.json").string() + ": not JSON"),
      std::string::npos)
      << broken;
  EXPECT_NE(error_of({{"chart", "net.world.json"}}, scenario).find("not a vw-world-geojson file"),
            std::string::npos);
}

}  // namespace
