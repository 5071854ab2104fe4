// Model-mode plots: P_d from the radar equation (≈ 1 near, falling with range as the Swerling I
// law says), nothing below the radar horizon or behind an island, plots within their σ of the
// truth, false plots whose mean count per scan is the expected Poisson mean, and the same
// seed giving the same plots.
#include "radar/plot_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/angles.h"
#include "radar_test_util.h"

using namespace vw::radar;
using vw::core::kPi;

namespace {

ProcessingConfig model_config() {
  ProcessingConfig c;
  c.mode = ProcessingMode::kModel;
  return c;
}

std::vector<RadarPlot> scans(PlotModel& m, const std::vector<ModelTarget>& targets, int n,
                             int azimuths) {
  std::vector<RadarPlot> plots;
  for (int k = 0; k < n; ++k)
    m.sweep(static_cast<std::uint64_t>(k) * azimuths, azimuths, targets, 0.0, plots);
  return plots;
}

}  // namespace

TEST(PlotModel, DetectionProbabilityFollowsTheRadarEquation) {
  RadarParameters p;
  PlotModel m(model_config(), p, nullptr, 0.0, 1, 0.0);
  EXPECT_GT(m.detection_probability(100, 1000), 0.999);
  // Swerling I: P_d = P_fa^(1/(1+SNR)); SNR ∝ σ/R⁴, so at twice the range 1/16 of it.
  const double far = m.detection_probability(1, 9000);
  EXPECT_LT(far, m.detection_probability(1, 4500));
  EXPECT_GT(far, 0.0);
  EXPECT_LT(far, 1.0);
}

TEST(PlotModel, PlotsNearTheTruthAndReproducible) {
  RadarParameters p;
  ProcessingConfig c = model_config();
  c.model.false_alarm_probability = 1e-12;
  c.model.clutter_false_alarm_probability = 0;
  std::vector<ModelTarget> targets;
  for (int k = 0; k < 8; ++k) {
    const double b = k * 45.0 * kPi / 180, r = 1000 + 500 * k;
    targets.push_back({r * std::sin(b), r * std::cos(b), 0, 0, 15, 1000});
  }
  PlotModel m(c, p, nullptr, 0.0, 42, 0.0);
  const auto plots = scans(m, targets, 50, p.azimuths);
  EXPECT_GE(plots.size(), 8u * 50 * 95 / 100);  // strong targets: nearly always seen
  double sum_r2 = 0;
  for (const RadarPlot& pl : plots) {
    double best = 1e9;
    for (const auto& t : targets) best = std::min(best, std::hypot(pl.x_m - t.x_m, pl.y_m - t.y_m));
    const double across = pl.range_m * pl.sigma_azimuth_rad;
    EXPECT_LT(best, 5 * std::hypot(pl.sigma_range_m, across));
    sum_r2 += best * best;
  }
  EXPECT_GT(sum_r2, 0);  // errors are drawn
  PlotModel again(c, p, nullptr, 0.0, 42, 0.0);
  const auto plots2 = scans(again, targets, 50, p.azimuths);
  ASSERT_EQ(plots.size(), plots2.size());
  for (std::size_t i = 0; i < plots.size(); ++i) {
    EXPECT_EQ(plots[i].range_m, plots2[i].range_m);
    EXPECT_EQ(plots[i].azimuth_true_rad, plots2[i].azimuth_true_rad);
  }
}

TEST(PlotModel, HorizonAndIslandHideTargets) {
  RadarParameters p;
  p.max_range_m = 40000;
  p.range_cells = 4096;
  ProcessingConfig c = model_config();
  c.model.false_alarm_probability = 1e-12;
  c.model.clutter_false_alarm_probability = 0;
  // An island wall 30 m high across the bearing 90° at 2 km.
  RadarWorld w;
  w.walls.push_back({2000, -300, 2000, 300, 30, WallKind::kLand, true, false, true});
  w.max_height_m = 30;
  auto world = std::make_shared<StaticScene>(w);
  PlotModel m(c, p, world, 0.0, 1, 0.0);
  // Behind the island; beyond the horizon of a 3 m target (√(2kRe·15) + √(2kRe·3) ≈ 23 km);
  // in the open at 5 km north.
  const std::vector<ModelTarget> targets = {
      {3000, 0, 0, 0, 10, 1e5}, {0, -30000, 0, 0, 3, 1e5}, {0, 5000, 0, 0, 10, 1e5}};
  const auto plots = scans(m, targets, 5, p.azimuths);
  ASSERT_EQ(plots.size(), 5u);
  for (const RadarPlot& pl : plots) EXPECT_NEAR(pl.y_m, 5000, 50);
  EXPECT_EQ(m.hidden(), 10u);
}

TEST(PlotModel, FalsePlotsArePoissonWithTheExpectedMean) {
  RadarParameters p;
  ProcessingConfig c = model_config();
  c.model.false_alarm_probability = 1e-4;
  PlotModel m(c, p, nullptr, 3.0, 8, 0.0);
  EXPECT_GT(m.clutter_range_m(), 0);
  const double expected = m.false_plots_per_scan();
  const int n = 400;
  std::vector<RadarPlot> plots;
  for (int k = 0; k < n; ++k) {
    // A scan in four sectors, as steps would cut it.
    for (int q = 0; q < 4; ++q)
      m.sweep(static_cast<std::uint64_t>(k) * p.azimuths + q * p.azimuths / 4, p.azimuths / 4, {},
              0.0, plots);
  }
  // Sea spikes make false plots of their own (sea_spikes.h), not in false_plots_per_scan.
  const double mean = static_cast<double>(plots.size() - m.spike_plots()) / n;
  // Poisson: the mean of n scans has σ = √(λ/n).
  EXPECT_NEAR(mean, expected, 4 * std::sqrt(expected / n) + 1e-9) << expected;
  for (const RadarPlot& pl : plots) {
    EXPECT_TRUE(pl.false_alarm);
    EXPECT_LE(pl.range_m, p.max_range_m);
  }
}

TEST(PlotModel, SeaClutterMasksSmallCraftNotShips) {
  // A runabout's 3 m² at 3 km: lost in the clutter as the sea rises (the K clutter's mean and
  // spiky tail raise the CFAR's threshold); a ship of 5,000 m² is seen through it.
  RadarParameters p;
  std::vector<double> pd;
  for (const double sea_state : {1.0, 2.0, 3.0, 4.0}) {
    PlotModel m(model_config(), p, nullptr, sea_state, 1, 0.0);
    pd.push_back(m.detection_probability(3, 3000));
    EXPECT_GT(m.detection_probability(5000, 3000), 0.95) << sea_state;
  }
  for (std::size_t i = 1; i < pd.size(); ++i) EXPECT_LT(pd[i], pd[i - 1]) << i;
  EXPECT_GT(pd.front(), 0.8);
  EXPECT_LT(pd.back(), 0.5);
}

TEST(PlotModel, RainAttenuationHalvesDetectionBehindIt) {
  // A 16 mm/h cell of 1.5 km radius between the radar and a target 8 km north, calm sea: the
  // two-way attenuation 2·k·R^b·3 km (ITU-R P.838 coefficients) lowers the SNR; the RCS is
  // chosen (here, from the CA-CFAR law in noise) so that it halves P_d.
  RadarParameters p;
  ProcessingConfig c = model_config();
  PlotModel m(c, p, nullptr, 0.0, 1, 0.0);
  m.set_antenna(0, 0, 0);
  const int cells = 2 * c.cfar.training_cells;
  const double pfa = c.model.false_alarm_probability;
  const double alpha = cells * (std::pow(pfa, -1.0 / cells) - 1.0);
  auto pd = [&](double snr) { return std::pow(1.0 + alpha / (cells * (1.0 + snr)), -cells); };
  const double att_db = 2.0 * 0.0101 * std::pow(16.0, 1.276) * 3.0;
  const double att = std::pow(10.0, -att_db / 10.0);
  // SNR of 1 m² at 8 km from the model's own clear-air P_d (inverting the law).
  const double pd1 = m.detection_probability_at(1, 0, 8000);
  const double snr1 = alpha / (cells * (std::pow(pd1, -1.0 / cells) - 1.0)) - 1.0;
  double lo = 1e-3, hi = 1e6;  // RCS with pd(with rain) = ½ pd(without)
  for (int k = 0; k < 100; ++k) {
    const double mid = std::sqrt(lo * hi);
    (pd(snr1 * mid * att) < 0.5 * pd(snr1 * mid) ? lo : hi) = mid;
  }
  const double rcs = std::sqrt(lo * hi);
  const double clear = m.detection_probability_at(rcs, 0, 8000);
  m.set_rain({{0, 4000, 1500, 16}});
  const double rain = m.detection_probability_at(rcs, 0, 8000);
  EXPECT_NEAR(rain / clear, 0.5, 0.01) << clear << " " << rain;
  // Off the rain's line of sight nothing changes.
  EXPECT_DOUBLE_EQ(m.detection_probability_at(rcs, 8000, 0), clear);
}

TEST(PlotModel, RainCellsMakeFalsePlotsInside) {
  RadarParameters p;
  PlotModel m(model_config(), p, nullptr, 0.0, 3, 0.0);
  m.set_antenna(0, 0, 0);
  const double cx = 0, cy = 6000, radius = 2000;
  m.set_rain({{cx, cy, radius, 16}});
  const double expected = m.rain_false_plots_per_scan();
  EXPECT_GT(expected, 0.1);
  const int n = 200;
  std::vector<RadarPlot> plots;
  for (int k = 0; k < n; ++k) {
    for (int q = 0; q < 4; ++q)
      m.sweep(static_cast<std::uint64_t>(k) * p.azimuths + q * p.azimuths / 4, p.azimuths / 4, {},
              0.0, plots);
  }
  // Outside: beyond the sea clutter near the radar (its own false plots).
  const double near = m.clutter_range_m();
  int inside = 0, outside = 0;
  for (const RadarPlot& pl : plots) {
    if (std::hypot(pl.x_m - cx, pl.y_m - cy) < radius + 50)
      ++inside;
    else if (pl.range_m > near)
      ++outside;
  }
  const double area_in = kPi * radius * radius;
  const double area_out = kPi * (p.max_range_m * p.max_range_m - near * near) - area_in;
  EXPECT_GT(inside / area_in, 20 * (outside + 1) / area_out) << inside << " " << outside;
  EXPECT_GE(static_cast<std::uint64_t>(inside), m.rain_plots());  // (and a few noise plots)
  EXPECT_NEAR(static_cast<double>(m.rain_plots()) / n, expected, 4 * std::sqrt(expected / n));
}
