// The grid's pairs against every pair by brute force: the same pairs, each once, in the order
// of the search before the grid (i, then the cells around i, then j), also at the range's edge.
#include "traffic/pair_grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>
#include <vector>

namespace {

using Pairs = std::vector<std::pair<std::size_t, std::size_t>>;

// The search before the grid: every pair (i < j) of the 3 x 3 cells around i, closer than the
// range by std::hypot, cells visited west to east, south to north, j ascending in each cell.
Pairs reference_pairs(const std::vector<double>& x, const std::vector<double>& y, double range_m,
                      const std::vector<char>& among) {
  Pairs out;
  auto cell = [&](double v) { return static_cast<long long>(std::floor(v / range_m)); };
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!among[i]) continue;
    for (long long dx = -1; dx <= 1; ++dx) {
      for (long long dy = -1; dy <= 1; ++dy) {
        for (std::size_t j = i + 1; j < x.size(); ++j) {
          if (!among[j] || cell(x[j]) != cell(x[i]) + dx || cell(y[j]) != cell(y[i]) + dy) continue;
          if (std::hypot(x[i] - x[j], y[i] - y[j]) < range_m) out.emplace_back(i, j);
        }
      }
    }
  }
  return out;
}

Pairs grid_pairs(const std::vector<double>& x, const std::vector<double>& y, double range_m,
                 const std::vector<char>* among) {
  vw::traffic::PairGrid grid;
  grid.build(x, y, range_m, among);
  Pairs out;
  grid.for_each_pair([&](std::size_t i, std::size_t j) { out.emplace_back(i, j); });
  return out;
}

TEST(PairGrid, FindsThePairsOfTheSearchBeforeItInItsOrder) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> place(-3000.0, 3000.0);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
  const double range_m = 400.0;
  std::vector<double> x, y;
  for (int k = 0; k < 600; ++k) {
    x.push_back(place(random));
    y.push_back(place(random));
  }
  // Points exactly at the range (and a rounding away from it) from others: the squares alone
  // would misjudge some of these.
  for (int k = 0; k < 200; ++k) {
    const double a = angle(random);
    const double d = range_m + (k % 3 - 1) * 1e-10;
    x.push_back(x[k] + d * std::cos(a));
    y.push_back(y[k] + d * std::sin(a));
  }
  const std::vector<char> all(x.size(), 1);
  const Pairs expected = reference_pairs(x, y, range_m, all);
  ASSERT_GT(expected.size(), 1000u);
  EXPECT_EQ(grid_pairs(x, y, range_m, nullptr), expected);

  std::vector<char> some(x.size());
  for (std::size_t i = 0; i < some.size(); ++i) some[i] = i % 3 != 0;
  const Pairs expected_some = reference_pairs(x, y, range_m, some);
  EXPECT_LT(expected_some.size(), expected.size());
  EXPECT_EQ(grid_pairs(x, y, range_m, &some), expected_some);
}

TEST(PairGrid, NoPointsNoPairsAndOnePointNone) {
  EXPECT_TRUE(grid_pairs({}, {}, 100.0, nullptr).empty());
  EXPECT_TRUE(grid_pairs({5.0}, {5.0}, 100.0, nullptr).empty());
  EXPECT_EQ(grid_pairs({0.0, 99.0, -99.0}, {0.0, 0.0, 0.0}, 100.0, nullptr),
            (Pairs{{0, 2}, {0, 1}}));  // the western cell first
}

}  // namespace
