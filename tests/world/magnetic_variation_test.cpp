// MagneticVariation against hand-made MAGVAR features (known answers): the nearest compass rose
// wins, its annual change counts from its reference year, a chart without roses falls back to
// the isogonic area around the position, and a damaged feature is named.
#include "world/magnetic_variation.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <stdexcept>

namespace vw::world {
namespace {

using nlohmann::json;

json magvar(json geometry, double valmag, const std::string& year, double valacm) {
  return {{"type", "Feature"},
          {"properties",
           {{"layer", "magnetic_variation"},
            {"class", "MAGVAR"},
            {"VALMAG", valmag},
            {"RYRMGV", year},
            {"VALACM", valacm}}},
          {"geometry", std::move(geometry)}};
}

json point(double x, double y) { return {{"type", "Point"}, {"coordinates", {x, y}}}; }

json square(double x0, double y0, double x1, double y1) {
  return {{"type", "Polygon"},
          {"coordinates", {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}}}}};
}

json world_of(json features) { return {{"features", std::move(features)}}; }

TEST(MagneticVariation, NearestRoseWithItsAnnualChange) {
  // Two roses as on US4MD81M: 11.03° W (+0.3'/yr) and 11.3° W (+0.7'/yr), 2021.
  const auto m = MagneticVariation::from_world(
      world_of({magvar(square(-1e5, -1e5, 1e5, 1e5), -12.0, "2021", 0.0),
                magvar(point(0.0, 0.0), -11.03, "2021", 0.3),
                magvar(point(10000.0, 0.0), -11.3, "2021", 0.7)}),
      "test.world.json");
  EXPECT_EQ(m.rose_count(), 2u);
  EXPECT_EQ(m.area_count(), 1u);
  EXPECT_NEAR(*m.variation_deg({100.0, 0.0}, 2021.0), -11.03, 1e-12);
  EXPECT_NEAR(*m.variation_deg({9000.0, 500.0}, 2021.0), -11.3, 1e-12);
  // Five years later: 0.7'/yr · 5 = 3.5' = 0.0583° towards east.
  EXPECT_NEAR(*m.variation_deg({9000.0, 500.0}, 2026.0), -11.3 + 3.5 / 60.0, 1e-12);
  // Roses give the value everywhere, also outside the area.
  EXPECT_NEAR(*m.variation_deg({5e5, 0.0}, 2021.0), -11.3, 1e-12);
}

TEST(MagneticVariation, AreasWhenTheChartHasNoRoses) {
  const auto m = MagneticVariation::from_world(
      world_of({magvar(square(0, 0, 100, 100), -11.0, "2021", 0.0),
                magvar(square(100, 0, 200, 100), -12.0, "2021", 6.0)}),
      "test.world.json");
  EXPECT_NEAR(*m.variation_deg({50, 50}, 2030.0), -11.0, 1e-12);
  EXPECT_NEAR(*m.variation_deg({150, 50}, 2031.0), -11.0, 1e-12);  // 6'/yr for 10 years
  EXPECT_FALSE(m.variation_deg({250, 50}, 2030.0));                // off the chart
  EXPECT_FALSE(MagneticVariation::from_world(world_of(json::array()), "x").has_values());
  EXPECT_NEAR(*MagneticVariation::uniform(3.5).variation_deg({1e6, 1e6}, 1990.0), 3.5, 1e-12);
}

TEST(MagneticVariation, DamagedFeaturesAreNamed) {
  auto message = [](json feature) {
    try {
      MagneticVariation::from_world(world_of({std::move(feature)}), "chart.world.json");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  json no_value = magvar(point(0, 0), 0.0, "2021", 0.0);
  no_value["properties"].erase("VALMAG");
  EXPECT_EQ(message(no_value).rfind("chart.world.json: feature 0 (MAGVAR): VALMAG", 0), 0u)
      << message(no_value);
  EXPECT_NE(message(magvar(point(0, 0), -11.0, "last year", 0.0)).find("RYRMGV"),
            std::string::npos);
  EXPECT_NE(message(magvar(point(0, 0), 400.0, "2021", 0.0)).find("VALMAG"), std::string::npos);
}

}  // namespace
}  // namespace vw::world
