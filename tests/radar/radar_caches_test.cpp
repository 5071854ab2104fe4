// What the radar caches and shares must not change what it shows: the land raster agrees with
// the even-odd rule of the land edges, a radar that moved renders what a radar built at its new
// place renders, and radars sharing the deviate tables still get noise of their own.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "radar/radar_scene.h"
#include "radar_test_util.h"

using namespace vw::radar;
using namespace vw::radar::test;

namespace {

// Two square islands, 1 km and 2 km wide, with open water between them.
RadarWorld two_islands() {
  RadarWorld w;
  w.land_height_m = 12;
  w.add_land_polygon({{-3000, 2000}, {-2000, 2000}, {-2000, 3000}, {-3000, 3000}, {-3000, 2000}});
  w.add_land_polygon({{1000, -4000}, {3000, -4000}, {3000, -2000}, {1000, -2000}, {1000, -4000}});
  return w;
}

}  // namespace

TEST(RadarCaches, LandRasterFollowsTheEvenOddRule) {
  const StaticScene scene(two_islands());
  EXPECT_EQ(scene.surface_at(-2500, 2500), Surface::kLand);
  EXPECT_EQ(scene.surface_at(2000, -3000), Surface::kLand);
  EXPECT_EQ(scene.surface_at(0, 0), Surface::kWater) << "between the islands";
  EXPECT_EQ(scene.surface_at(-2500, 1000), Surface::kWater);
  EXPECT_EQ(scene.surface_at(-2000, 2500), Surface::kUnknown) << "on a coast the ray decides";
  EXPECT_EQ(scene.surface_at(1e6, 1e6), Surface::kUnknown) << "off the chart";
  EXPECT_EQ(StaticScene(RadarWorld{}).surface_at(0, 0), Surface::kUnknown) << "no land at all";
}

TEST(RadarCaches, RadarThatMovedRendersWhatOneBuiltThereRenders) {
  RadarParameters p = quiet_parameters();
  p.max_range_m = 6000;
  p.range_cells = 512;
  p.antenna_height_m = 20;
  RadarEffects fx = no_effects();
  fx.side_lobes = true;  // wide point echoes of the coast walls: rows across north in the ring
  fx.sea_clutter = true;
  const auto world = std::make_shared<StaticScene>(two_islands());
  auto vessels = std::make_shared<VesselScene>();
  vessels->update({boat(500, 1500, 60, 10, 12, 5000)});
  RadarVideo moved(p, world, vessels, fx, 3), built(p, world, vessels, fx, 3);
  moved.set_antenna(-1500, -500);
  const Picture before = revolution(moved);
  moved.set_antenna(200, 300);
  built.set_antenna(200, 300);
  const Picture a = revolution(moved), b = revolution(built);
  EXPECT_NE(before.counts, a.counts) << "the move must show";
  EXPECT_EQ(a.counts, b.counts);
  EXPECT_EQ(moved.counters().static_cache_builds, 2u);
  // Both islands are in the picture: land clutter or coast echoes at their bearings.
  EXPECT_GT(
      peak(a, spoke_of_bearing(300, p.azimuths), spoke_of_bearing(310, p.azimuths), 150, 511).count,
      0);
  EXPECT_GT(
      peak(a, spoke_of_bearing(150, p.azimuths), spoke_of_bearing(160, p.azimuths), 150, 511).count,
      0);
}

namespace {

// Mean over spokes [s0, s1] of the first cell from c0 on whose count reaches `level`.
double mean_leading_edge(const Picture& pic, int s0, int s1, int c0, int level) {
  double sum = 0;
  int n = 0;
  for (int s = s0; s <= s1; ++s) {
    for (int c = c0; c < pic.cells; ++c) {
      if (pic.at(s, c) >= level) {
        sum += c;
        ++n;
        break;
      }
    }
  }
  return n > 0 ? sum / n : -1.0;
}

}  // namespace

// A ship radar that moved less than static_reuse_m() keeps its static cache, moved in range by
// the displacement along each spoke: the coast stands where a cache traced there puts it.
TEST(RadarCaches, SmallMoveShiftsTheStaticCacheInRange) {
  RadarParameters p = quiet_parameters();
  p.max_range_m = 6000;
  p.range_cells = 512;  // 11.7 m cells; c·τ/2 = 37.5 m
  p.antenna_height_m = 20;
  const RadarEffects fx = no_effects();
  const auto world = std::make_shared<StaticScene>(two_islands());
  const auto vessels = std::make_shared<VesselScene>();
  RadarVideo moved(p, world, vessels, fx, 3), built(p, world, vessels, fx, 3);
  ASSERT_GT(moved.static_reuse_m(), 30.0);
  moved.set_antenna(0, 0);
  const Picture before = revolution(moved);
  // 36 m away from the island to the south-east, along the bearings looked at (150°–160°):
  // there the move is along the spokes (sideways by 3 m at most), 3 cells farther.
  moved.set_antenna(-18, 31.2);
  built.set_antenna(-18, 31.2);
  const Picture a = revolution(moved), b = revolution(built);
  EXPECT_EQ(moved.counters().static_cache_builds, 1u) << "the cache is kept";
  const int s0 = spoke_of_bearing(150, p.azimuths), s1 = spoke_of_bearing(160, p.azimuths);
  const int level = 40;
  const double edge_before = mean_leading_edge(before, s0, s1, 100, level);
  const double edge_moved = mean_leading_edge(a, s0, s1, 100, level);
  const double edge_built = mean_leading_edge(b, s0, s1, 100, level);
  ASSERT_GT(edge_before, 0.0);
  EXPECT_GT(edge_built - edge_before, 2.0) << "the move must show";
  EXPECT_NEAR(edge_moved, edge_built, 0.5 * (edge_built - edge_before))
      << "before " << edge_before << ", built there " << edge_built;
  // Moving back is no move at all: the picture of the traced cache again, bit for bit.
  moved.set_antenna(0, 0);
  EXPECT_EQ(revolution(moved).counts, before.counts);
  EXPECT_EQ(moved.counters().static_cache_builds, 1u);
}

TEST(RadarCaches, RadarsWithOtherSeedsGetOtherNoise) {
  const RadarParameters p = quiet_parameters();
  RadarEffects fx = no_effects();
  fx.receiver_noise = true;
  fx.sea_clutter = true;
  const auto world = std::make_shared<StaticScene>(RadarWorld{});
  const auto vessels = std::make_shared<VesselScene>();
  RadarVideo a(p, world, vessels, fx, 11), b(p, world, vessels, fx, 12),
      a2(p, world, vessels, fx, 11);
  const Picture pa = revolution(a), pb = revolution(b), pa2 = revolution(a2);
  EXPECT_EQ(pa.counts, pa2.counts) << "same seed, same video";
  EXPECT_NE(pa.counts, pb.counts);
  // The same spoke reads other slices of the shared tables: it differs cell by cell.
  int differ = 0;
  for (int c = 0; c < p.range_cells; ++c) differ += pa.at(100, c) != pb.at(100, c);
  EXPECT_GT(differ, p.range_cells / 4);
}
