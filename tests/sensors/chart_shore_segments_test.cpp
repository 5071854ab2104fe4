// "world_segments": {"chart": ...}: the distance meters range against the chart's shore lines,
// quays and land edges; a ray towards a charted coastline ends on it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/config_error.h"
#include "sensors/ray_world.h"
#include "sensors/sensors_section.h"
#include "world/world_file.h"

using namespace vw;

namespace {

const std::string kScenario = std::string(VW_SOURCE_DIR) + "/scenarios/ownship_coastal.json";
const std::string kChart = "../sumo_net/charts/US4MD81M.world.json";

sensors::SensorsConfig config_with(const nlohmann::json& world_segments) {
  return sensors::read_sensors_section(
      {{"outputs", nlohmann::json::array()}, {"world_segments", world_segments}}, kScenario, true);
}

}  // namespace

TEST(ChartShoreSegments, AreTheChartsLandEdgesCoastlinesAndConstructions) {
  const auto world =
      world::read_world_file(std::string(VW_SOURCE_DIR) + "/sumo_net/charts/US4MD81M.world.json");
  const auto shore = world::shore_segments(world);
  std::size_t coastline_vertices = 0;
  for (const auto& f : world.at("features")) {
    if (f.at("properties").value("class", "") != "COALNE") continue;
    for (const auto& line : world::polylines_of(f.at("geometry")))
      coastline_vertices += line.size() - 1;
  }
  ASSERT_GT(coastline_vertices, 1000u);
  EXPECT_GT(shore.size(), coastline_vertices);  // coastline plus land edges and constructions

  const auto config = config_with({{"chart", kChart}});
  ASSERT_TRUE(config.segments);
  EXPECT_EQ(config.segments->size(), shore.size());

  // From 150 m off the middle of a coastline segment, looking at it: the ray ends there or on a
  // nearer piece of shore, never beyond.
  sensors::RayWorld rays(config.segments.get());
  rays.update({});
  int hits = 0;
  for (std::size_t k = 0; k < shore.size(); k += 97) {
    const auto [a, b] = shore[k];
    const double len = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
    if (len < 5.0) continue;
    const core::NetPoint mid{0.5 * (a.x_m + b.x_m), 0.5 * (a.y_m + b.y_m)};
    const double nx = -(b.y_m - a.y_m) / len, ny = (b.x_m - a.x_m) / len;
    const core::NetPoint origin{mid.x_m + 150.0 * nx, mid.y_m + 150.0 * ny};
    const double bearing = std::atan2(-nx, -ny);  // nautical: x east = sin, y north = cos
    const auto range = rays.cast(origin, bearing, 1000.0, "");
    ASSERT_TRUE(range) << "segment " << k;
    EXPECT_LE(*range, 150.0 + 1e-6) << "segment " << k;
    ++hits;
  }
  EXPECT_GT(hits, 20);
}

TEST(ChartShoreSegments, BadChartEntriesNameThePath) {
  auto error_of = [](const nlohmann::json& w) -> std::string {
    try {
      config_with(w);
    } catch (const core::ConfigError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(error_of({{"chart", "nowhere.world.json"}}).find("/world_segments/chart"),
            std::string::npos);
  EXPECT_NE(error_of({{"chart", kChart}, {"depth", 3}}).find("depth"),
            std::string::npos);  // unknown key
  EXPECT_NE(error_of("coast").find("/world_segments"), std::string::npos);
}
