// Plot extraction: hand-made video whose clusters and centroids are known (a blob across
// spokes, a U whose arms join on a later spoke, a blob across spoke 0), and the radar's own
// video of boats whose plots fall within the resolution of where the boats are.
#include "radar/plot_extractor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/angles.h"
#include "radar_test_util.h"

using namespace vw::radar;
using namespace vw::radar::test;
using vw::core::kPi;

namespace {

RadarParameters small_radar() {
  RadarParameters p = quiet_parameters();
  p.azimuths = 256;
  p.range_cells = 256;
  p.max_range_m = 2560;
  return p;
}

struct Feed {
  RadarParameters p = small_radar();
  ProcessingConfig config;
  std::vector<std::vector<std::uint8_t>> spokes;
  Feed() {
    config.mode = ProcessingMode::kVideo;
    config.cluster.min_cells = 1;
    spokes.assign(static_cast<std::size_t>(p.azimuths),
                  std::vector<std::uint8_t>(static_cast<std::size_t>(p.range_cells), 0));
  }
  void set(int spoke, int c0, int c1, std::uint8_t count = 200) {
    for (int c = c0; c <= c1; ++c)
      spokes[static_cast<std::size_t>(spoke)][static_cast<std::size_t>(c)] = count;
  }
  std::vector<RadarPlot> run(int revolutions = 1) {
    PlotExtractor x(config, p, 0.0);
    std::vector<RadarPlot> plots;
    for (int r = 0; r < revolutions; ++r)
      for (int s = 0; s < p.azimuths; ++s)
        x.add_spoke(static_cast<std::uint64_t>(r * p.azimuths + s),
                    spokes[static_cast<std::size_t>(s)].data(), plots);
    x.flush(plots);
    return plots;
  }
};

}  // namespace

TEST(PlotExtractor, BlobAcrossSpokesIsOnePlotAtItsCentroid) {
  Feed f;
  for (int s = 10; s <= 14; ++s) f.set(s, 100, 103);
  const auto plots = f.run();
  ASSERT_EQ(plots.size(), 1u);
  const RadarPlot& pl = plots[0];
  EXPECT_EQ(pl.cells, 20);
  EXPECT_NEAR(pl.range_m, (101.5 + 0.5) * f.p.cell_size_m(), 1e-6);
  EXPECT_NEAR(pl.azimuth_true_rad, (12.5) * 2 * kPi / 256, 1e-9);
  EXPECT_NEAR(pl.range_extent_m, 4 * f.p.cell_size_m(), 1e-6);
  EXPECT_NEAR(pl.azimuth_extent_rad, 5 * 2 * kPi / 256, 1e-9);
  EXPECT_NEAR(pl.t_s, 12.5 / 256 * f.p.rotation_period_s, 1e-9);
  // Net frame: antenna at 0, 0 and γ = 0.
  EXPECT_NEAR(pl.x_m, pl.range_m * std::sin(pl.azimuth_true_rad), 1e-6);
}

TEST(PlotExtractor, WeightedCentroidAndJoiningArms) {
  Feed f;
  f.config.cfar.guard_cells = 12;  // the 12-cell run of spoke 23 is not its own background
  // A U: two arms on spokes 20–22 at cells 50–51 and 60–61, joined on spoke 23 by 50–61.
  for (int s = 20; s <= 22; ++s) {
    f.set(s, 50, 51);
    f.set(s, 60, 61);
  }
  f.set(23, 50, 61);
  // A separate blob, one cell much stronger than its neighbour: the centroid leans to it.
  f.set(100, 150, 150, 250);
  f.set(100, 151, 151, 150);
  const auto plots = f.run();
  ASSERT_EQ(plots.size(), 2u);
  EXPECT_EQ(plots[0].cells, 12 + 12);
  const double w_strong = std::pow(10.0, 250 / f.p.counts_per_db() / 10.0);
  const double w_weak = std::pow(10.0, 150 / f.p.counts_per_db() / 10.0);
  const double cell = (150 * w_strong + 151 * w_weak) / (w_strong + w_weak);
  EXPECT_NEAR(plots[1].range_m, (cell + 0.5) * f.p.cell_size_m(), 1e-3);
}

TEST(PlotExtractor, BlobAcrossNorthStaysWhole) {
  Feed f;
  for (int s : {254, 255, 0, 1}) f.set(s, 30, 31);
  // Two revolutions: the blob at spokes 254–255 of revolution 0 continues into spokes 0–1 of
  // revolution 1; spokes 0–1 of revolution 0 are a plot of their own.
  const auto plots = f.run(2);
  ASSERT_EQ(plots.size(), 3u);
  EXPECT_EQ(plots[1].cells, 8);
  EXPECT_NEAR(plots[1].azimuth_true_rad, 0.0, 1e-9);
  EXPECT_NEAR(plots[1].t_s, f.p.rotation_period_s, 1e-9);
}

TEST(PlotExtractor, BoatsInTheRadarsOwnVideoGivePlotsWithinTheResolution) {
  RadarParameters p = quiet_parameters();
  RadarEffects e = no_effects();
  e.receiver_noise = true;
  const std::vector<std::pair<double, double>> where = {{3000, 60}, {6000, 200}, {1500, 355.0}};
  std::vector<VesselBox> boats;
  for (const auto& [r, b] : where)
    boats.push_back(boat(r * std::sin(b * kPi / 180), r * std::cos(b * kPi / 180), 30, 8, 8, 500));
  auto world = std::make_shared<StaticScene>(RadarWorld{});
  auto vessels = std::make_shared<VesselScene>();
  vessels->update(boats);
  RadarVideo video(p, world, vessels, e, 3);
  video.set_antenna(0, 0);
  ProcessingConfig config;
  config.mode = ProcessingMode::kVideo;
  PlotExtractor x(config, p, 0.0);
  std::vector<RadarPlot> plots;
  const Picture pic = revolution(video);
  for (int s = 0; s < p.azimuths; ++s)
    x.add_spoke(static_cast<std::uint64_t>(s),
                pic.counts.data() + static_cast<std::size_t>(s) * p.range_cells, plots);
  const Picture pic2 = revolution(video, 1);
  for (int s = 0; s < p.azimuths; ++s)
    x.add_spoke(static_cast<std::uint64_t>(p.azimuths + s),
                pic2.counts.data() + static_cast<std::size_t>(s) * p.range_cells, plots);
  x.flush(plots);
  for (const auto& [r, b] : where) {
    SCOPED_TRACE(b);
    int near = 0;
    for (const RadarPlot& pl : plots) {
      // Range: the near face and the pulse (c·τ/2 behind it); across: half a beam.
      const double along = std::fabs(pl.range_m - r),
                   across =
                       r * std::fabs(std::remainder(pl.azimuth_true_rad - b * kPi / 180, 2 * kPi));
      if (along < 15 + p.range_resolution_m() + p.cell_size_m() &&
          across < r * p.horizontal_beam_rad() / 2)
        ++near;
    }
    EXPECT_EQ(near, 2) << "one plot per revolution";
  }
  // Noise alone at 13 dB over the CA mean: P_fa ≈ 1.9e-7 per cell (4 M cells a revolution),
  // and single cells are dropped: hardly any false plots.
  EXPECT_LE(plots.size(), 6u + 4u);
}
