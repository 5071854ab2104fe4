// Geometry of the radar picture, each against values derived here from the radar's parameters:
// range cell and azimuth of a point target, range merging within c·τ/2, azimuth extent Θ,
// shadows behind an island, the radar horizon with k = 4/3, multipath ghosts, rain attenuation.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/angles.h"
#include "radar/radar_physics.h"
#include "radar_test_util.h"

using namespace vw::radar;
using namespace vw::radar::test;
using vw::core::deg_to_rad;

namespace {

struct Rig {
  std::shared_ptr<StaticScene> world;
  std::shared_ptr<VesselScene> vessels = std::make_shared<VesselScene>();
  std::unique_ptr<RadarVideo> video;
  Rig(const RadarParameters& p, const RadarEffects& e, RadarWorld w = {},
      std::vector<VesselBox> boats = {}) {
    world = std::make_shared<StaticScene>(w);
    vessels->update(boats);
    video = std::make_unique<RadarVideo>(p, world, vessels, e, 42);
    video->set_antenna(0.0, 0.0);
  }
};

double bearing_deg(double x, double y) {
  return vw::core::rad_to_deg(vw::core::wrap_two_pi(std::atan2(x, y)));
}

}  // namespace

TEST(RadarGeometry, PointTargetInItsRangeCellAndAzimuth) {
  const RadarParameters p = quiet_parameters();
  for (const auto& [range, bearing] : {std::pair{3000.0, 60.0}, {7321.0, 200.5}, {850.0, 359.0}}) {
    SCOPED_TRACE(range);
    const double x = range * std::sin(deg_to_rad(bearing)),
                 y = range * std::cos(deg_to_rad(bearing));
    Rig rig(p, no_effects(), {}, {boat(x, y, 4.0, 4.0, 5.0, 100.0)});
    const Picture pic = revolution(*rig.video);
    const Peak pk = peak(pic, 0, p.azimuths - 1, 0, p.range_cells - 1);
    ASSERT_GT(pk.count, 0);
    // The near face of a 4 m box is 2…2√2 m short of its centre; the pulse fills c·τ/2 behind it.
    // The leading edge is the cell whose start is nearest the face.
    const int first_cell =
        static_cast<int>(std::floor((range - 2.0 * std::sqrt(2.0)) / p.cell_size_m() + 0.5));
    const int last_cell = static_cast<int>(std::floor((range - 2.0) / p.cell_size_m() + 0.5));
    const int pulse_cells = static_cast<int>(std::lround(p.range_resolution_m() / p.cell_size_m()));
    int echo_start = 0;
    while (echo_start < p.range_cells && pic.at(pk.spoke, echo_start) == 0) ++echo_start;
    EXPECT_GE(echo_start, first_cell);
    EXPECT_LE(echo_start, last_cell);
    EXPECT_GE(pk.cell, echo_start);
    EXPECT_LE(pk.cell, last_cell + pulse_cells);
    const int spoke = spoke_of_bearing(bearing, p.azimuths);
    EXPECT_LE(std::abs(pk.spoke - spoke), 1) << pk.spoke << " vs " << spoke;
  }
}

// The range convention of docs/radar.md and docs/protocols-asterix.md: cell k read at its start
// k·Δr (CAT240: CELL_DUR · (START_RG + n − 1) · c/2) gives the hull's near face within ±½ cell
// and without bias. Hulls end-on at ranges spread over one cell: the error of the first lit
// cell's start averages to zero (it was −½ cell, 5 m, while echoes took the cell they fell in).
TEST(RadarGeometry, LeadingEdgeReadAtCellStartsIsTheNearFaceWithoutBias) {
  const RadarParameters p = quiet_parameters();
  const double cell = p.cell_size_m();
  double sum_m = 0.0, worst_m = 0.0;
  const int n = 20;
  for (int i = 0; i < n; ++i) {
    const double face_m = 4000.0 + (i + 0.5) * cell / n;
    // A 40 m hull along the beam (heading 0, due north of the antenna): its stern is the face.
    Rig rig(p, no_effects(), {}, {boat(0.0, face_m + 20.0, 40.0, 8.0, 5.0, 100.0)});
    const Picture pic = revolution(*rig.video);
    const Peak pk = peak(pic, 0, p.azimuths - 1, 0, p.range_cells - 1);
    ASSERT_GT(pk.count, 0);
    int first = 0;
    while (first < p.range_cells && pic.at(pk.spoke, first) == 0) ++first;
    const double error_m = first * cell - face_m;
    sum_m += error_m;
    worst_m = std::max(worst_m, std::abs(error_m));
  }
  EXPECT_NEAR(sum_m / n, 0.0, 0.1 * cell) << "mean leading-edge error, cells of " << cell << " m";
  EXPECT_LE(worst_m, 0.5 * cell + 0.01);
}

TEST(RadarGeometry, TargetsCloserThanHalfThePulseLengthMerge) {
  RadarParameters p = quiet_parameters();
  p.pulse_length_s = 1000e-9;  // c·τ/2 = 150 m, cells of 9.77 m
  const double res = p.range_resolution_m();
  ASSERT_NEAR(res, 149.9, 0.1);
  auto gap_cells = [&](double separation) {
    const double r1 = 3000.0, r2 = r1 + separation;
    Rig rig(p, no_effects(), {}, {boat(0, r1, 4, 4, 5, 100), boat(0, r2, 4, 4, 5, 100)});
    const Picture pic = revolution(*rig.video);
    const int spoke = spoke_of_bearing(0.0, p.azimuths);
    int zeros = 0;
    for (int c = static_cast<int>((r1 - 2) / p.cell_size_m() + 0.5);
         c < static_cast<int>((r2 - 2) / p.cell_size_m() + 0.5); ++c) {
      zeros += pic.at(spoke, c) == 0;
    }
    return zeros;
  };
  EXPECT_EQ(gap_cells(0.6 * res), 0) << "one blob";
  EXPECT_EQ(gap_cells(0.9 * res), 0) << "one blob";
  EXPECT_GT(gap_cells(1.5 * res), 3) << "two echoes with a gap";
  EXPECT_GT(gap_cells(2.0 * res), 10);
}

TEST(RadarGeometry, PointTargetAzimuthExtentIsTheBeamWidth) {
  for (const double antenna_m : {1.2, 2.4, 3.6}) {
    RadarParameters p = quiet_parameters();
    p.antenna_length_m = antenna_m;
    const double theta_deg = vw::core::rad_to_deg(1.2 * p.wavelength_m() / antenna_m);
    Rig rig(p, no_effects(), {}, {boat(2000, 2000, 3, 3, 5, 50)});
    const Picture pic = revolution(*rig.video);
    const Peak pk = peak(pic, 0, p.azimuths - 1, 0, p.range_cells - 1);
    ASSERT_GT(pk.count, 0);
    ASSERT_LT(pk.count, 255) << "saturated";
    // Θ is the one-way −3 dB width: the two-way echo is 6 dB down at its edges.
    const double edge = pk.count - 6.0 * p.counts_per_db();
    int wide = 0;
    for (int s = pk.spoke - 200; s <= pk.spoke + 200; ++s) wide += pic.at(s, pk.cell) >= edge;
    const double extent_deg = wide * 360.0 / p.azimuths;
    SCOPED_TRACE(antenna_m);
    EXPECT_NEAR(extent_deg, theta_deg, 0.1 * theta_deg + 360.0 / p.azimuths) << theta_deg;
  }
}

TEST(RadarGeometry, VesselBehindAnIslandIsShadowed) {
  RadarParameters p = quiet_parameters();
  p.antenna_height_m = 15.0;
  RadarWorld w;
  w.land_height_m = 30.0;  // a wooded island higher than the antenna
  w.add_land_polygon({{-300, 1500}, {300, 1500}, {300, 2000}, {-300, 2000}, {-300, 1500}});
  // Behind the island (north) and a control at the same range in the open (east).
  Rig rig(p, no_effects(), w, {boat(0, 3000, 60, 10, 12, 2000), boat(3000, 0, 60, 10, 12, 2000)});
  const Picture pic = revolution(*rig.video);
  const int cell = static_cast<int>(2970 / p.cell_size_m());
  const Peak hidden = peak(pic, spoke_of_bearing(355, p.azimuths),
                           spoke_of_bearing(365, p.azimuths), cell - 5, cell + 10);
  const Peak open = peak(pic, spoke_of_bearing(85, p.azimuths), spoke_of_bearing(95, p.azimuths),
                         cell - 5, cell + 10);
  EXPECT_EQ(hidden.count, 0);
  EXPECT_GT(open.count, 100);
  // The island's face is seen, its lee is not.
  const Peak face = peak(pic, -5, 5, static_cast<int>(1480 / p.cell_size_m()),
                         static_cast<int>(1560 / p.cell_size_m()));
  EXPECT_GT(face.count, 50);

  // A low antenna under a low island top sees over nothing; raise the antenna well above the
  // island and the vessel (12 m tall) reappears over it.
  p.antenna_height_m = 200.0;
  Rig high(p, no_effects(), w, {boat(0, 3000, 60, 10, 12, 2000)});
  const Picture pic2 = revolution(*high.video);
  const double e_island = elevation_rad(30, 200, 2000, p.effective_earth_radius_m());
  const double e_ship = elevation_rad(12, 200, 2970, p.effective_earth_radius_m());
  ASSERT_GT(e_ship, e_island);
  EXPECT_GT(peak(pic2, -5, 5, cell - 5, cell + 10).count, 50);
}

TEST(RadarGeometry, LowTargetBeyondTheHorizonUnseenTallOneSeen) {
  RadarParameters p = quiet_parameters();
  p.max_range_m = 40000;
  p.antenna_height_m = 15;
  const double re = p.effective_earth_radius_m();
  const double range = 25000;
  ASSERT_GT(range, radar_horizon_m(15, 3, re));   // 3 m boat: horizon ≈ 23 km
  ASSERT_LT(range, radar_horizon_m(15, 40, re));  // 40 m superstructure: ≈ 42 km
  Rig rig(
      p, no_effects(), {},
      {boat(range * std::sin(deg_to_rad(45)), range * std::cos(deg_to_rad(45)), 30, 8, 3, 1e6),
       boat(range * std::sin(deg_to_rad(135)), range * std::cos(deg_to_rad(135)), 30, 8, 40, 1e6)});
  const Picture pic = revolution(*rig.video);
  const int cell = static_cast<int>((range - 20) / p.cell_size_m());
  EXPECT_EQ(
      peak(pic, spoke_of_bearing(40, 4096), spoke_of_bearing(50, 4096), cell - 3, cell + 10).count,
      0);
  EXPECT_GT(peak(pic, spoke_of_bearing(130, 4096), spoke_of_bearing(140, 4096), cell - 3, cell + 10)
                .count,
            0);

  // Superrefraction (k = 4) lifts the low one over the horizon.
  p.refraction_k = 4.0;
  ASSERT_LT(range, radar_horizon_m(15, 3, p.effective_earth_radius_m()));
  Rig duct(
      p, no_effects(), {},
      {boat(range * std::sin(deg_to_rad(45)), range * std::cos(deg_to_rad(45)), 30, 8, 3, 1e6)});
  EXPECT_GT(peak(revolution(*duct.video), spoke_of_bearing(40, 4096), spoke_of_bearing(50, 4096),
                 cell - 3, cell + 10)
                .count,
            0);
}

TEST(RadarGeometry, MultipathGhostWhereTheMirrorPutsIt) {
  RadarParameters p = quiet_parameters();
  RadarWorld w;
  Wall quay{500, -1500, 500, 1500, 6.0, WallKind::kShoreConstruction, true, true, true};
  w.add_wall(quay);
  const double tx = 300, ty = 200;          // the vessel, between radar and quay
  const double gx = 2 * 500 - tx, gy = ty;  // its mirror image in the quay
  const double ghost_range = std::hypot(gx, gy), ghost_bearing = bearing_deg(gx, gy);
  RadarEffects fx = no_effects();
  fx.multipath = true;
  Rig rig(p, fx, w, {boat(tx, ty, 4, 4, 8, 5000)});
  const Picture pic = revolution(*rig.video);
  const int s = spoke_of_bearing(ghost_bearing, p.azimuths);
  const int c = static_cast<int>(ghost_range / p.cell_size_m());
  const Peak ghost = peak(pic, s - 3, s + 3, c - 3, c + 3);
  EXPECT_GT(ghost.count, 0);
  // Centre of the ghost in azimuth (count-weighted over its range cells) on the mirror bearing.
  double sum = 0, weight = 0;
  for (int k = s - 30; k <= s + 30; ++k) {
    for (int cc = c - 3; cc <= c + 3; ++cc) {
      sum += k * pic.at(k, cc);
      weight += pic.at(k, cc);
    }
  }
  EXPECT_NEAR(sum / weight, s + 0.5, 1.0);
  EXPECT_GT(rig.video->counters().ghost_echoes, 0u);
  // Without multipath nothing is there (the quay itself is nearer, at 500/sin(bearing)).
  Rig plain(p, no_effects(), w, {boat(tx, ty, 4, 4, 8, 5000)});
  EXPECT_EQ(peak(revolution(*plain.video), s - 3, s + 3, c - 3, c + 3).count, 0);
}

TEST(RadarGeometry, RainAttenuatesFarEchoes) {
  RadarParameters p = quiet_parameters();
  p.max_range_m = 12000;
  RadarEffects fx = no_effects();
  const double range = 10000, rate = 16.0;
  auto echo_at = [&](const RadarEffects& e) {
    Rig rig(p, e, {}, {boat(0, range, 4, 4, 5, 2000)});
    const Picture pic = revolution(*rig.video);
    const int c = static_cast<int>((range - 2) / p.cell_size_m());
    return peak(pic, -3, 3, c, c + 20).count;
  };
  const int dry = echo_at(fx);
  fx.rain.push_back({0.0, 5000.0, 2000.0, rate});  // 4 km of rain on the way
  const int wet = echo_at(fx);
  const double expected_db = 2.0 * rain_attenuation_db_per_km(rate, p) * 4.0;
  ASSERT_GT(expected_db, 2.0);
  EXPECT_NEAR((dry - wet) / p.counts_per_db(), expected_db, 0.5);
  // S band barely notices the same rain.
  EXPECT_LT(rain_attenuation_db_per_km(rate, RadarParameters{.band = Band::kS}),
            0.1 * rain_attenuation_db_per_km(rate, p));
}
