// CA-CFAR against known answers: a target above the threshold found and one below it not, a
// uniform clutter region not detected (the threshold follows the local mean) while a target
// inside it is, and the false-alarm rate in exponential noise equal to the CA-CFAR formula
// P_fa = (1 + α/N)^−N for N training cells (Richards, "Fundamentals of Radar Signal
// Processing", §6.5).
#include "radar/cfar_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/random_stream.h"

using namespace vw::radar;

namespace {

constexpr double kCountsPerDb = 255.0 / 60.0;

std::uint8_t count_of_db(double db) {
  return static_cast<std::uint8_t>(std::clamp(std::lround(db * kCountsPerDb), 0L, 255L));
}

}  // namespace

TEST(CfarDetector, TargetAboveTheThresholdOnlyAndClutterEdgesFollowed) {
  CfarSettings s;  // 2 guard, 16 training, 13 dB
  CfarDetector cfar(s, kCountsPerDb, 8);
  std::vector<std::uint8_t> spoke(1024, count_of_db(10.0));
  spoke[200] = count_of_db(10.0 + 16.0);  // 16 dB over the mean: detected
  spoke[400] = count_of_db(10.0 + 10.0);  // 10 dB: not
  for (int c = 600; c < 800; ++c) spoke[static_cast<std::size_t>(c)] = count_of_db(35.0);
  spoke[700] = count_of_db(35.0 + 16.0);  // a target inside the clutter
  std::vector<CellDetection> found;
  cfar.detect(spoke.data(), 1024, found);
  std::vector<int> cells;
  for (const auto& d : found) cells.push_back(d.cell);
  // The clutter's leading edge: the first cells see the low level on their near side. Their
  // mean is about half the clutter, so α·mean exceeds the clutter and they are not detected.
  EXPECT_EQ(cells, (std::vector<int>{200, 700}));
  ASSERT_EQ(found.size(), 2u);
  EXPECT_NEAR(found[0].ratio_db, 16.0, 0.5);
  // 35 dB at an absolute 13 dB threshold would have given 200 detections.
}

TEST(CfarDetector, FalseAlarmRateInExponentialNoiseMatchesTheFormula) {
  CfarSettings s;
  s.guard_cells = 1;
  s.training_cells = 16;
  s.threshold_db = 6.0;
  CfarDetector cfar(s, kCountsPerDb, 8);
  vw::core::RandomStream random(7, "cfar");
  std::vector<std::uint8_t> spoke(1024);
  std::size_t alarms = 0, cells = 0;
  for (int k = 0; k < 300; ++k) {
    for (auto& c : spoke) {
      const double power = -std::log(1.0 - random.uniform());  // exponential, mean 1
      c = count_of_db(20.0 + 10.0 * std::log10(std::max(power, 1e-6)));
    }
    std::vector<CellDetection> found;
    cfar.detect(spoke.data(), 1024, found);
    for (const auto& d : found) {
      // Away from the spoke's ends the window is full.
      if (d.cell >= 17 && d.cell < 1024 - 17) ++alarms;
    }
    cells += 1024 - 34;
  }
  const double n = 32, alpha = std::pow(10.0, 0.6);
  const double expected = std::pow(1.0 + alpha / n, -n);  // 0.0235
  const double measured = static_cast<double>(alarms) / static_cast<double>(cells);
  // 0.24 dB count steps move the threshold by up to ±0.12 dB: a few % of P_fa.
  EXPECT_NEAR(measured, expected, 0.15 * expected) << measured << " vs " << expected;
}
