// The fixed-target map: a plot at a charted buoy is dropped, inside the window of the documented
// size (margin before the object, its pulse and the margin behind it, ± the azimuth margin) and
// not outside it; the window wraps through north; γ turns the grid into true azimuths; objects
// beyond the range are left out; a ship radar takes the objects again only once it has moved
// half the margin; the scenario key with its defaults and errors.
#include "radar/fixed_target_mask.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "core/angles.h"
#include "radar/radar_processing_config.h"

using namespace vw::radar;

namespace {

double az_rad(double deg) { return vw::core::wrap_two_pi(vw::core::deg_to_rad(deg)); }

RadarWorld buoys(std::initializer_list<std::pair<double, double>> xy_m) {
  RadarWorld w;
  for (const auto& [x, y] : xy_m) w.add_point({x, y, 3.0, 10.0, "BOYLAT"});
  return w;
}

}  // namespace

TEST(FixedTargetMask, DropsPlotsInTheWindowOfAChartedBuoyOnly) {
  const RadarWorld world = buoys({{4000, 0}});  // due east, 4 km
  RadarParameters p;                            // 250 ns: c·τ/2 = 37.5 m; Θ ≈ 0.92°
  FixedTargetSettings s;                        // 50 m, 1 Θ
  FixedTargetMask mask(s, p);
  mask.place(world, 0, 0, 0);
  EXPECT_EQ(mask.objects(), 1u);
  const double theta_deg = vw::core::rad_to_deg(p.horizontal_beam_rad());
  const double echo_m = p.range_resolution_m();
  EXPECT_TRUE(mask.masked(4000, az_rad(90)));
  EXPECT_TRUE(mask.masked(4000 - 49, az_rad(90)));
  EXPECT_FALSE(mask.masked(4000 - 51, az_rad(90)));
  EXPECT_TRUE(mask.masked(4000 + echo_m + 49, az_rad(90)));
  EXPECT_FALSE(mask.masked(4000 + echo_m + 51, az_rad(90)));
  EXPECT_TRUE(mask.masked(4010, az_rad(90 + 0.98 * theta_deg)));
  EXPECT_TRUE(mask.masked(4010, az_rad(90 - 0.98 * theta_deg)));
  EXPECT_FALSE(mask.masked(4010, az_rad(90 + 1.02 * theta_deg)));
  EXPECT_FALSE(mask.masked(4010, az_rad(270)));
}

TEST(FixedTargetMask, WindowWrapsThroughNorthAndFollowsGamma) {
  RadarParameters p;
  FixedTargetMask mask(FixedTargetSettings{}, p);
  // A buoy due north in the grid; with γ = 2° (grid north 2° east of true north) its true
  // azimuth is 358°.
  mask.place(buoys({{0, 3000}}), 0, 0, vw::core::deg_to_rad(2.0));
  EXPECT_TRUE(mask.masked(3000, az_rad(358)));
  EXPECT_TRUE(mask.masked(3000, az_rad(358.5)));
  EXPECT_FALSE(mask.masked(3000, az_rad(0.0)));
  FixedTargetMask at_north(FixedTargetSettings{}, p);
  at_north.place(buoys({{0, 3000}}), 0, 0, 0);
  EXPECT_TRUE(at_north.masked(3000, az_rad(359.7)));
  EXPECT_TRUE(at_north.masked(3000, az_rad(0.3)));
}

TEST(FixedTargetMask, ObjectsBeyondTheRangeAreLeftOutAndAShipTakesThemAgainOnceMoved) {
  RadarParameters p;  // 10 km
  FixedTargetSettings s;
  FixedTargetMask mask(s, p);
  const RadarWorld world = buoys({{2000, 0}, {0, 12000}});
  mask.place(world, 0, 0, 0);
  EXPECT_EQ(mask.objects(), 1u);
  // Moved less than half the margin: the map is kept (the buoy still at 2000 m).
  mask.place(world, 20, 0, 0);
  EXPECT_TRUE(mask.masked(2000, az_rad(90)));
  // Moved more: the buoy is now 1900 m away.
  mask.place(world, 100, 0, 0);
  EXPECT_FALSE(mask.masked(1990 + p.range_resolution_m() + 10, az_rad(90)));
  EXPECT_TRUE(mask.masked(1900, az_rad(90)));
}

TEST(FixedTargetMask, NothingIsMaskedWithoutObjects) {
  RadarParameters p;
  FixedTargetMask mask(FixedTargetSettings{}, p);
  mask.place(RadarWorld{}, 0, 0, 0);
  EXPECT_EQ(mask.objects(), 0u);
  EXPECT_FALSE(mask.masked(1000, az_rad(45)));
}

TEST(FixedTargetMask, ProcessingKeyIsReadWithItsDefaultsAndBadValuesNameTheirPath) {
  using nlohmann::json;
  const ProcessingConfig d = read_processing_config(json{{"mode", "video"}}, "s.json", "/p");
  EXPECT_TRUE(d.fixed_targets.enabled);
  EXPECT_EQ(d.fixed_targets.margin_m, 50.0);
  EXPECT_EQ(d.fixed_targets.azimuth_margin_beams, 1.0);
  EXPECT_FALSE(
      read_processing_config(json{{"mode", "model"}, {"fixed_targets", false}}, "s.json", "/p")
          .fixed_targets.enabled);
  const ProcessingConfig c = read_processing_config(
      json::parse(
          R"({"mode": "video", "fixed_targets": {"margin_m": 80, "azimuth_margin_beams": 2}})"),
      "s.json", "/p");
  EXPECT_EQ(c.fixed_targets.margin_m, 80.0);
  EXPECT_EQ(c.fixed_targets.azimuth_margin_beams, 2.0);
  try {
    read_processing_config(json::parse(R"({"mode": "video", "fixed_targets": {"margin_m": -1}})"),
                           "s.json", "/p");
    FAIL() << "a negative margin was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/p/fixed_targets/margin_m"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(
      read_processing_config(json::parse(R"({"mode": "video", "fixed_targets": {"margin": 5}})"),
                             "s.json", "/p"),
      std::exception);
}
