// The give-way rule's predictions, found once per vessel: the same along-route distances and
// points as the loop over the sample times that found them for every pair, cut at the route's
// end.
#include "traffic/track_samples.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <stdexcept>

namespace {

using namespace vw;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(TrackSamples, TheLoopsSamplesUntilTheRouteEnds) {
  pilot::RoutePath path;
  path.append_lane("a", 0, 5.0, {{0, 0}, {0, 300}, {250, 700}, {260, 1900}}, 50.0);
  traffic::TrackSamples tracks;
  tracks.start(3, 5.0, 120.0);
  ASSERT_EQ(tracks.times_s().size(), 25u);
  const double speeds_mps[] = {0.5, 5.3, 7.7};
  const double alongs_m[] = {10.0, 333.3, 1200.0};
  for (std::size_t i : {2u, 0u, 1u}) {  // asked in any order, twice
    for (int ask = 0; ask < 2; ++ask) {
      const std::size_t count = tracks.samples_of(i, path, alongs_m[i], speeds_mps[i]);
      std::size_t want = 0;
      for (double t = 0.0; t <= 120.0; t += 5.0) {
        const double along_m = alongs_m[i] + speeds_mps[i] * t;
        if (along_m > path.length_m()) break;
        ASSERT_LT(want, count);
        const auto& s = tracks.sample(i, want);
        const auto [x, y] = path.point_at(along_m);
        EXPECT_TRUE(same_bits(s.along_m, along_m) && same_bits(s.x_m, x) && same_bits(s.y_m, y));
        ++want;
      }
      EXPECT_EQ(count, want);
    }
  }
  EXPECT_EQ(tracks.samples_of(0, path, alongs_m[0], speeds_mps[0]), 25u);  // 70 m in 120 s
  EXPECT_LT(tracks.samples_of(2, path, alongs_m[2], speeds_mps[2]), 25u);  // the route ends first

  // The next judgement finds them again: vessel 2 further back now has all 25.
  tracks.start(3, 5.0, 120.0);
  EXPECT_EQ(tracks.samples_of(2, path, 10.0, speeds_mps[2]), 25u);
  EXPECT_TRUE(same_bits(tracks.sample(2, 1).along_m, 10.0 + speeds_mps[2] * 5.0));
}

TEST(TrackSamples, ALookAheadThatWouldNeverEndIsRefused) {
  traffic::TrackSamples tracks;
  EXPECT_THROW(tracks.start(1, 5.0, std::numeric_limits<double>::infinity()),
               std::invalid_argument);
  EXPECT_THROW(tracks.start(1, 0.0, 120.0), std::invalid_argument);
}

}  // namespace
