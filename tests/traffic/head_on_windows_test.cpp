// The quick test before is_head_on's projection: wherever it says "surely off", the projection
// onto the vessel's path lies at least that far off it, so is_head_on is false; and it does say
// so for most points of a bending path's surroundings (else it would save nothing).
#include "traffic/head_on_windows.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <tuple>
#include <utility>
#include <vector>

#include "traffic/head_on.h"

namespace {

using namespace vw;

TEST(HeadOnWindows, SurelyOffOnlyWhereTheProjectionIsAtLeastThatFarOff) {
  pilot::RoutePath path;
  std::vector<std::pair<double, double>> shape;
  for (double x = 0.0; x <= 6000.0; x += 100.0)
    shape.emplace_back(x, 150.0 * std::sin(x / 700.0));  // bends sharper than the bench's
  path.append_lane("east", 0, 6.0, shape, 60.0);
  vessel::VesselType type;
  vessel::VesselState state;
  const std::string id = "a";
  const std::vector<std::pair<std::string, int>> route{{"east", 0}};
  const std::vector<double> lengths{path.length_m()};
  const traffic::HeadOnSettings settings;
  std::vector<traffic::EncounterVessel> vessels;
  for (double along_m : {0.0, 1234.5, 5200.0, 7000.0}) {
    vessels.push_back(
        {&id, &type, &state, &route, &lengths, 0, along_m, &path, along_m, 0.0, false});
  }
  traffic::HeadOnWindows windows;
  windows.build(vessels, settings.range_m);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> x_m(-2000.0, 8000.0), y_m(-400.0, 400.0);
  std::uniform_real_distribution<double> distance_m(0.0, 80.0);
  int off = 0, checked = 0;
  for (std::size_t i = 0; i < vessels.size(); ++i) {
    const double along_m = vessels[i].along_m;
    const std::size_t hint = path.segment_index_at(along_m);
    for (int k = 0; k < 20000; ++k) {
      const double x = x_m(random), y = y_m(random), d = distance_m(random);
      if (!windows.surely_off(i, x, y, d)) continue;
      ++off;
      const auto p = path.project(x, y, hint, along_m, settings.range_m);
      EXPECT_GE(std::abs(p.cross_track_m), d) << i << " " << x << " " << y;
      ++checked;
    }
  }
  EXPECT_GT(off, 40000);  // most of the 80,000 points
  // On the path within the window (1234.5 m on, 1.5 km ahead), never; nor for NaN.
  for (double x = 1300.0; x <= 2500.0; x += 10.0)
    EXPECT_FALSE(windows.surely_off(1, x, 150.0 * std::sin(x / 700.0), 0.0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(windows.surely_off(1, nan, 1e6, 10.0));
  EXPECT_FALSE(windows.surely_off(1, 1e6, 1e6, nan));
}

TEST(HeadOnWindows, ProjectionSegmentsAreTheOnesProjectSearches) {
  pilot::RoutePath path;
  path.append_lane("a", 0, 5.0, {{0, 0}, {0, 100}, {50, 300}, {50, 900}, {400, 1500}}, 50.0);
  // Segments start at along 0, 100, 306.2, 906.2: from the hint's segment on, every segment
  // that starts within 400 m past max(from, the hint segment's start).
  const std::vector<std::tuple<double, std::size_t, std::size_t>> expected{
      {-10.0, 0, 3}, {0.0, 0, 3}, {99.0, 0, 3}, {250.0, 1, 3}, {1000.0, 3, 4}, {3000.0, 3, 4}};
  for (const auto& [along_m, want_first, want_end] : expected) {
    const std::size_t hint = path.segment_index_at(along_m);
    const auto [first, end] = path.projection_segments(hint, along_m, 400.0);
    EXPECT_EQ(first, want_first) << along_m;
    EXPECT_EQ(end, want_end) << along_m;
    // Points near any segment of the range project onto it; past the range's end they do not.
    for (double x = -100.0; x <= 500.0; x += 25.0) {
      for (double y = -100.0; y <= 1600.0; y += 25.0) {
        const auto p = path.project(x, y, hint, along_m, 400.0);
        EXPECT_GE(p.segment, first);
        EXPECT_LT(p.segment, end);
      }
    }
  }
  pilot::RoutePath empty;
  const auto [first, end] = empty.projection_segments(0, 0.0, 100.0);
  EXPECT_EQ(first, end);
}

}  // namespace
