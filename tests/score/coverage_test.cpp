#include "score/coverage.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../temp_path.h"

namespace vw::score {
namespace {

TEST(Coverage, RadarCirclesTakeTheSiteRangeOrTheDefaults) {
  const auto radar = nlohmann::json::parse(R"({
    "defaults": { "max_range_m": 8000 },
    "sites": [ { "id": "a", "lat_deg": 38.9, "lon_deg": -76.4 },
               { "id": "b", "lat_deg": 38.8, "lon_deg": -76.3, "parameters": { "max_range_m": 5000 } } ],
    "vessels": [ { "vessel_id": "ferry_1" } ] })");
  const auto circles = radar_range_circles(radar, "s.json");
  ASSERT_EQ(circles.size(), 3u);
  EXPECT_DOUBLE_EQ(circles[0].radius_m, 8000.0);
  EXPECT_DOUBLE_EQ(circles[1].radius_m, 5000.0);
  EXPECT_EQ(circles[2].vessel_id, "ferry_1");
  EXPECT_THROW(radar_range_circles(nlohmann::json::parse(R"({"sites":[{"id":"x"}]})"), "s.json"),
               std::runtime_error);
}

TEST(Coverage, AisReceiversGiveTheirRange) {
  const auto stations = nlohmann::json::parse(R"({
    "south": { "position": { "lat_deg": 51.2, "lon_deg": 6.7 }, "ais": { "max_range_km": 30 } },
    "north": { "position": { "lat_deg": 51.3, "lon_deg": 6.7 }, "ais": { "receiver": false } },
    "mast":  { "position": { "lat_deg": 51.3, "lon_deg": 6.8 }, "radar": {} } })");
  const auto circles = ais_receiver_circles(stations, "s.json");
  ASSERT_EQ(circles.size(), 1u);
  EXPECT_DOUBLE_EQ(circles[0].radius_m, 30000.0);
}

TEST(Coverage, GeoJsonPolygonsAndTheEvenOddRule) {
  const auto path = vw::test::process_temp_path("score_areas.geojson");
  std::ofstream(path) << R"({"type":"FeatureCollection","features":[
    {"type":"Feature","properties":{"name":"channel"},
     "geometry":{"type":"Polygon","coordinates":[[[0,0],[10,0],[10,10],[0,10],[0,0]]]}}]})";
  const auto areas = read_area_file(path.string());
  ASSERT_EQ(areas.size(), 1u);
  EXPECT_EQ(areas[0].name, "channel");
  EXPECT_TRUE(inside_ring(areas[0].ring, 5, 5));
  EXPECT_FALSE(inside_ring(areas[0].ring, 11, 5));
  std::ofstream(path) << R"({"type":"FeatureCollection","features":[]})";
  EXPECT_THROW(read_area_file(path.string()), std::runtime_error);
}

}  // namespace
}  // namespace vw::score
