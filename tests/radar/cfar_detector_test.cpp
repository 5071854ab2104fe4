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
  EXPECT_NEAR(ratio_db(found[0].ratio), 16.0, 0.5);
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

namespace {

// The definition, written plainly: powers over the log law, the training means from a running
// sum in doubles over the spoke, the test against α × mean.
std::vector<CellDetection> reference_detect(const CfarSettings& s, double counts_per_db,
                                            const std::vector<std::uint8_t>& counts) {
  const int cells = static_cast<int>(counts.size());
  const double alpha = std::pow(10.0, s.threshold_db / 10.0);
  std::vector<float> power(counts.size());
  std::vector<double> prefix(counts.size() + 1, 0.0);
  for (std::size_t i = 0; i < counts.size(); ++i) {
    power[i] = static_cast<float>(std::pow(10.0, counts[i] / counts_per_db / 10.0));
    prefix[i + 1] = prefix[i] + power[i];
  }
  const float floor_power = static_cast<float>(std::pow(10.0, 0.0));
  std::vector<CellDetection> out;
  for (int i = 0; i < cells; ++i) {
    const auto at = [](int k) { return static_cast<std::size_t>(k); };
    if (!(power[at(i)] > alpha * floor_power)) continue;  // cannot beat even count 0 around it
    const int lead0 = std::max(0, i - s.guard_cells - s.training_cells),
              lead1 = std::max(0, i - s.guard_cells);
    const int lag0 = std::min(cells, i + s.guard_cells + 1),
              lag1 = std::min(cells, i + s.guard_cells + 1 + s.training_cells);
    const int n = (lead1 - lead0) + (lag1 - lag0);
    if (n == 0) continue;
    const double mean =
        ((prefix[at(lead1)] - prefix[at(lead0)]) + (prefix[at(lag1)] - prefix[at(lag0)])) / n;
    const float p = power[at(i)];
    if (p > alpha * mean) out.push_back({i, p, p / mean});
  }
  return out;
}

// Every screen this CPU runs (radar/cfar_screen.h): plain, then SSE2, AVX2 and AVX-512 where it
// has them.
std::vector<SimdLevel> screens_this_cpu_runs() {
  std::vector<SimdLevel> levels{SimdLevel::kScalar};
  for (const SimdLevel level : {SimdLevel::kSse2, SimdLevel::kAvx2, SimdLevel::kAvx512})
    if (best_simd_level() >= level) levels.push_back(level);
  return levels;
}

// Random detector settings and a spoke of their length drawn from exponential noise powers on a
// random floor, as counts of the log law.
struct RandomNoiseSpoke {
  CfarSettings settings;
  std::vector<std::uint8_t> cells;
};

RandomNoiseSpoke random_noise_spoke(vw::core::RandomStream& random, double counts_per_db) {
  RandomNoiseSpoke out;
  out.settings.guard_cells = static_cast<int>(random.uniform(0, 4));
  out.settings.training_cells = static_cast<int>(random.uniform(1, 24));
  out.settings.threshold_db = random.uniform(3, 20);
  out.cells.resize(static_cast<std::size_t>(random.uniform(40, 1500)));
  const double floor_db = random.uniform(-5, 30);
  for (auto& c : out.cells) {
    const double power = -std::log(1.0 - random.uniform());
    const double db = floor_db + 10.0 * std::log10(std::max(power, 1e-6));
    c = static_cast<std::uint8_t>(std::clamp(std::lround(db * counts_per_db), 0L, 255L));
  }
  return out;
}

}  // namespace

// The detector sums powers as exact integers around the candidate cells only (and falls back to
// a running sum in doubles where that could have rounded): the detections must be those of the
// plain definition bit for bit, on spokes of noise, clutter patches and targets, for the
// default 60 dB log law, for a 90 dB one (exact or not spoke by spoke) and for a 200 dB one
// whose large powers make the running sum round; with each vector screen the CPU has, and for
// the default window of 16 training cells with up to 7 guard cells (AVX-512's kernel in
// registers) and more.
TEST(CfarDetector, DetectionsEqualThePlainRunningSumDefinitionBitForBit) {
  vw::core::RandomStream random(11, "cfar.reference");
  std::size_t compared = 0;
  const std::vector<SimdLevel> levels = screens_this_cpu_runs();
  for (const double dynamic_range_db : {60.0, 90.0, 200.0}) {
    const double counts_per_db = 255.0 / dynamic_range_db;
    for (int k = 0; k < 200; ++k) {
      auto [s, spoke] = random_noise_spoke(random, counts_per_db);
      if (k % 4 == 0) s.training_cells = 16;     // the default window (a kernel of its own)
      if (k % 8 == 4) s.guard_cells = 9;         // ... but more guard cells than it takes
      for (int patch = 0; patch < 4; ++patch) {  // clutter patches and point targets
        const auto c0 =
            static_cast<std::size_t>(random.uniform(0, static_cast<double>(spoke.size())));
        const auto len = static_cast<std::size_t>(random.uniform(1, 120));
        const auto level = static_cast<std::uint8_t>(random.uniform(0, 256));
        for (std::size_t c = c0; c < std::min(spoke.size(), c0 + len); ++c) spoke[c] = level;
      }
      const std::vector<CellDetection> expected = reference_detect(s, counts_per_db, spoke);
      // Every screen this CPU runs (radar/cfar_screen.h): plain, SSE2, AVX2, AVX-512.
      for (const SimdLevel level : levels) {
        CfarDetector cfar(s, counts_per_db, 8, level);
        std::vector<CellDetection> found;
        cfar.detect(spoke.data(), static_cast<int>(spoke.size()), found);
        ASSERT_EQ(found.size(), expected.size())
            << dynamic_range_db << " dB, spoke " << k << ", level " << static_cast<int>(level);
        for (std::size_t i = 0; i < found.size(); ++i) {
          EXPECT_EQ(found[i].cell, expected[i].cell);
          EXPECT_EQ(found[i].power, expected[i].power);
          EXPECT_EQ(ratio_db(found[i].ratio), ratio_db(expected[i].ratio));
        }
        compared += found.size();
      }
    }
  }
  EXPECT_GT(compared, 2000u);  // the spokes had detections to compare
}

// The land mask's runs are blanked on the detector's own copy of the spoke: the detections are
// those of the plain definition on the spoke with those cells set to 0, with each vector screen
// the CPU has, and the caller's spoke is left as it was.
TEST(CfarDetector, BlankedRunsDetectAsIfTheirCellsWereZero) {
  vw::core::RandomStream random(13, "cfar.blanked");
  const std::vector<SimdLevel> levels = screens_this_cpu_runs();
  const double counts_per_db = 255.0 / 60.0;
  std::size_t compared = 0, blanked_cells = 0;
  for (int k = 0; k < 200; ++k) {
    auto [s, spoke] = random_noise_spoke(random, counts_per_db);
    for (int patch = 0; patch < 6; ++patch) {  // strong land-like patches, some then blanked
      const auto c0 =
          static_cast<std::size_t>(random.uniform(0, static_cast<double>(spoke.size())));
      const auto len = static_cast<std::size_t>(random.uniform(1, 200));
      const auto level = static_cast<std::uint8_t>(random.uniform(100, 256));
      for (std::size_t c = c0; c < std::min(spoke.size(), c0 + len); ++c) spoke[c] = level;
    }
    // Ascending runs, the last one possibly reaching beyond the spoke's end.
    std::vector<CellRun> runs;
    std::uint32_t at = static_cast<std::uint32_t>(random.uniform(0, 300));
    while (at < spoke.size()) {
      const auto len = static_cast<std::uint32_t>(random.uniform(1, 150));
      runs.push_back({at, at + len});
      at += len + static_cast<std::uint32_t>(random.uniform(1, 400));
    }
    std::vector<std::uint8_t> zeroed = spoke;
    for (const CellRun& r : runs)
      for (std::size_t c = r.lo; c < std::min<std::size_t>(r.hi, zeroed.size()); ++c) {
        blanked_cells += zeroed[c] != 0;
        zeroed[c] = 0;
      }
    const std::vector<CellDetection> expected = reference_detect(s, counts_per_db, zeroed);
    const std::vector<std::uint8_t> before = spoke;
    for (const SimdLevel level : levels) {
      CfarDetector cfar(s, counts_per_db, 8, level);
      std::vector<CellDetection> found;
      cfar.detect(spoke.data(), static_cast<int>(spoke.size()), found, runs);
      ASSERT_EQ(found.size(), expected.size())
          << "spoke " << k << ", level " << static_cast<int>(level);
      for (std::size_t i = 0; i < found.size(); ++i) {
        EXPECT_EQ(found[i].cell, expected[i].cell);
        EXPECT_EQ(found[i].power, expected[i].power);
        EXPECT_EQ(ratio_db(found[i].ratio), ratio_db(expected[i].ratio));
      }
      compared += found.size();
    }
    EXPECT_EQ(spoke, before);
  }
  EXPECT_GT(compared, 1000u);
  EXPECT_GT(blanked_cells, 10000u);  // the runs blanked cells that were not already 0
}

// A plot's peak takes one log10 instead of one per detected cell: the dB value must be the
// largest ratio_db of the cells added, bit for bit, also where ratios lie within a few units in
// the last place of each other (where a log could round the smaller one up) and when sets
// are joined, as clusters are.
TEST(PeakRatio, IsTheLargestRatioDbOfTheCellsAddedBitForBit) {
  vw::core::RandomStream random(17, "cfar.peak");
  int near_sets = 0;
  for (int k = 0; k < 2000; ++k) {
    std::vector<double> ratios;
    const double base = std::pow(10.0, random.uniform(0.3, 6.0));
    const int n = static_cast<int>(random.uniform(1, 12));
    for (int j = 0; j < n; ++j) {
      // Half the sets: ratios a few ulps apart; else spread over a few dB.
      ratios.push_back(k % 2 == 0 ? base * (1.0 + static_cast<int>(random.uniform(0, 8)) * 1e-16)
                                  : base * std::pow(10.0, random.uniform(0.0, 0.3)));
    }
    near_sets += k % 2 == 0 && n > 1;
    PeakRatio a, b;
    float expected_a = 0, expected_b = 0;
    const auto split = static_cast<std::size_t>(random.uniform(0, n + 1));
    for (std::size_t j = 0; j < ratios.size(); ++j) {
      (j < split ? a : b).add(ratios[j]);
      float& e = j < split ? expected_a : expected_b;
      e = std::max(e, ratio_db(ratios[j]));
    }
    EXPECT_EQ(a.db(0.0f), expected_a);
    EXPECT_EQ(b.db(0.0f), expected_b);
    a.add(b);
    EXPECT_EQ(a.db(0.0f), std::max(expected_a, expected_b));
  }
  EXPECT_GT(near_sets, 500);
  EXPECT_EQ(PeakRatio{}.db(3.0f), 3.0f);  // nothing added: the floor
}
