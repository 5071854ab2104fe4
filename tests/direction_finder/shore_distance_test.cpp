// The distance to the shore that feeds the DF multipath term: from a world file's land area,
// the nearest edge (not a vertex only), nothing reported beyond the search distance, classes
// that are not shore (a depth area) ignored; and with it the bearing spread widens near land.
#include "direction_finder/shore_distance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "../temp_path.h"
#include "direction_finder/df_bearing_model.h"

using vw::direction_finder::ShoreDistance;

namespace {

std::string write_world() {
  const auto path = vw::test::process_temp_path("shore_distance_test.world.json");
  std::ofstream(path) << R"({"type": "FeatureCollection",
    "vw_world": {"format": "vw-world-geojson"},
    "features": [
      {"type": "Feature", "properties": {"class": "LNDARE"},
       "geometry": {"type": "Polygon",
                    "coordinates": [[[0, 0], [1000, 0], [1000, 1000], [0, 1000], [0, 0]]]}},
      {"type": "Feature", "properties": {"class": "DEPARE"},
       "geometry": {"type": "Polygon",
                    "coordinates": [[[3000, 0], [4000, 0], [4000, 1000], [3000, 1000], [3000, 0]]]}}
    ]})";
  return path.string();
}

}  // namespace

TEST(ShoreDistance, NearestLandEdgeWithinTheSearchDistance) {
  const ShoreDistance shore(write_world(), 500.0);
  EXPECT_EQ(shore.segments(), 4u);
  EXPECT_NEAR(shore.distance_m({1200, 500}), 200.0, 1e-9);   // off the east edge
  EXPECT_NEAR(shore.distance_m({1300, 1400}), 500.0, 1e-9);  // off the NE corner: 300-400-500
  EXPECT_LT(shore.distance_m({1000, 2000}), 0.0);            // 1 km off: beyond the search
  EXPECT_LT(shore.distance_m({2900, 500}), 0.0);             // a depth area is no shore
}

TEST(ShoreDistance, MultipathWidensTheBearingsOfATransmitterNearTheShore) {
  const ShoreDistance shore(write_world(), 500.0);
  vw::direction_finder::DfErrorModel model;  // σ 2°, multipath 5° at the waterline, 500 m
  const vw::core::GeoPoint station{38.9, -76.4}, ship{38.95, -76.4};
  vw::core::RandomStream near_rng(3, "near"), far_rng(3, "far");
  const double near_m = shore.distance_m({1100, 500}), far_m = shore.distance_m({1000, 2000});
  const auto near = measure_bearing(station, ship, near_m, model, near_rng);
  const auto far = measure_bearing(station, ship, far_m, model, far_rng);
  ASSERT_TRUE(near && far);
  // σ_mp(100 m) = 5 · (1 − 100/500) = 4°, combined with σ = 2°.
  EXPECT_NEAR(near->sigma_deg, std::hypot(2.0, 4.0), 1e-9);
  EXPECT_NEAR(far->sigma_deg, 2.0, 1e-12);
}
