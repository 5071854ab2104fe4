// The land mask: cells over a charted island are masked, water in front of and behind it is
// not, the range and azimuth margins widen it by what they say, masked cells reach the CFAR as
// count 0, and a ship radar's mask follows the ship only once it has moved half the margin.
#include "radar/land_mask.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/angles.h"

using namespace vw::radar;

namespace {

// An island east of the antenna at the origin: x 2000…3000 m, y −500…500 m.
StaticScene island() {
  RadarWorld w;
  w.add_land_polygon({{2000, -500}, {3000, -500}, {3000, 500}, {2000, 500}, {2000, -500}});
  return StaticScene(w);
}

double az_rad(double deg) { return vw::core::deg_to_rad(deg); }

}  // namespace

TEST(LandMask, MasksTheIslandAndNotTheWaterAroundIt) {
  const StaticScene world = island();
  RadarParameters p;  // X band, 10 km, 1024 cells, 4096 azimuths
  LandMask mask(LandMaskSettings{}, p);
  mask.place(world, 0, 0, 0);
  EXPECT_TRUE(mask.masked(2500, az_rad(90)));   // middle of the island
  EXPECT_TRUE(mask.masked(2990, az_rad(90)));   // its far side
  EXPECT_FALSE(mask.masked(1500, az_rad(90)));  // open water in front
  EXPECT_FALSE(mask.masked(4000, az_rad(90)));  // open water behind
  EXPECT_FALSE(mask.masked(2500, az_rad(0)));   // another bearing
  // 50 m of range margin on the water side, not more.
  EXPECT_TRUE(mask.masked(1965, az_rad(90)));
  EXPECT_FALSE(mask.masked(1920, az_rad(90)));
  EXPECT_TRUE(mask.masked(3035, az_rad(90)));
  EXPECT_FALSE(mask.masked(3080, az_rad(90)));
  EXPECT_GT(mask.masked_cells_per_revolution(), 0u);
}

TEST(LandMask, AzimuthMarginCoversTheBeamWidthBesideTheCoast) {
  const StaticScene world = island();
  RadarParameters p;
  // The island's north-west corner (2000, 500) is at 75.96° and 2062 m; a spoke 0.25° north of
  // it crosses no land, but lies within half a beam width (Θ ≈ 0.92°) of spokes that do.
  const double corner_deg = vw::core::rad_to_deg(std::atan2(2000.0, 500.0));
  const double r = std::hypot(2000.0, 500.0) + 6;
  LandMaskSettings half_beam;
  LandMask with(half_beam, p);
  with.place(world, 0, 0, 0);
  EXPECT_TRUE(with.masked(r, az_rad(corner_deg - 0.25)));
  EXPECT_FALSE(with.masked(r, az_rad(corner_deg - 2.0)));
  LandMaskSettings none;
  none.azimuth_margin_beams = 0;
  LandMask without(none, p);
  without.place(world, 0, 0, 0);
  EXPECT_FALSE(without.masked(r, az_rad(corner_deg - 0.25)));
  EXPECT_TRUE(without.masked(2500, az_rad(90)));
}

TEST(LandMask, MaskedCellsReachTheDetectorAsCountZero) {
  const StaticScene world = island();
  RadarParameters p;
  LandMask mask(LandMaskSettings{}, p);
  mask.place(world, 0, 0, 0);
  const std::vector<std::uint8_t> video(static_cast<std::size_t>(p.range_cells), 200);
  const auto east = static_cast<std::uint32_t>(p.azimuths / 4);  // 90°
  const std::uint8_t* out = mask.apply(east, video.data());
  const double cell_m = p.cell_size_m();
  EXPECT_EQ(out[static_cast<int>(2500 / cell_m)], 0);
  EXPECT_EQ(out[static_cast<int>(1500 / cell_m)], 200);
  EXPECT_EQ(out[static_cast<int>(4000 / cell_m)], 200);
  // A spoke with no land is handed through untouched.
  EXPECT_EQ(mask.apply(0, video.data()), video.data());
}

TEST(LandMask, AShipRadarRebuildsOnlyAfterMovingHalfTheMargin) {
  const StaticScene world = island();
  RadarParameters p;
  LandMask mask(LandMaskSettings{}, p);  // margin 50 m
  mask.place(world, 0, 0, 0);
  mask.place(world, 20, 0, 0);
  EXPECT_EQ(mask.builds(), 1u);
  mask.place(world, 1000, 0, 0);
  EXPECT_EQ(mask.builds(), 2u);
  // Seen from 1000 m east, the island's middle is 1500 m away.
  EXPECT_TRUE(mask.masked(1500, az_rad(90)));
  EXPECT_FALSE(mask.masked(500, az_rad(90)));
}

TEST(LandMask, ShoreConstructionsAndBridgesAreMaskedWhenAsked) {
  RadarWorld w;
  Wall bridge;
  bridge.x0_m = 1000, bridge.y0_m = -200, bridge.x1_m = 1000, bridge.y1_m = 200;
  bridge.top_m = 20;
  bridge.kind = WallKind::kBridge;
  bridge.occludes = false;
  w.add_wall(bridge);
  const StaticScene world(w);
  RadarParameters p;
  LandMask with(LandMaskSettings{}, p);
  with.place(world, 0, 0, 0);
  EXPECT_TRUE(with.masked(1000, az_rad(90)));
  EXPECT_TRUE(with.masked(1040, az_rad(90)));   // within the 50 m margin
  EXPECT_FALSE(with.masked(1200, az_rad(90)));  // water beyond: a bridge does not toggle land
  LandMaskSettings off;
  off.structures = false;
  LandMask without(off, p);
  without.place(world, 0, 0, 0);
  EXPECT_FALSE(without.masked(1000, az_rad(90)));
}
