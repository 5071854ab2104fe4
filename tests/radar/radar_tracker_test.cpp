// The tracker against known answers: the Kalman filter's velocity converging on a constant-velocity
// target, M-of-N confirmation and deletion after K missed revolutions, and two crossing targets
// keeping their numbers.
#include "radar/radar_tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "core/random_stream.h"

using namespace vw::radar;

namespace {

PositionMeasurement plot_at(double t, double x, double y, double sigma) {
  PositionMeasurement m;
  m.t_s = t;
  m.x_m = x;
  m.y_m = y;
  m.r_xx = m.r_yy = sigma * sigma;
  return m;
}

void feed(RadarTracker& tracker, const std::vector<PositionMeasurement>& plots) {
  std::vector<double> r(plots.size(), 0), a(plots.size(), 0);
  tracker.process(plots, r, a);
}

}  // namespace

TEST(RadarTracker, ConstantVelocityTrackConvergesAndIsConfirmedThenDeleted) {
  TrackerSettings s;
  const double period = 2.5;
  RadarTracker tracker(s, period);
  vw::core::RandomStream random(5, "cv");
  const double vx = 4.0, vy = -3.0, sigma = 10.0;
  double t = 0;
  for (int k = 0; k < 60; ++k, t += period) {
    feed(tracker, {plot_at(t, 1000 + vx * t + sigma * random.normal(),
                           2000 + vy * t + sigma * random.normal(), sigma)});
    tracker.prune(t);
    ASSERT_EQ(tracker.tracks().size(), 1u) << k;
    if (k == s.confirm_hits - 2) {
      EXPECT_FALSE(tracker.tracks()[0].confirmed);
    }
    if (k == s.confirm_hits - 1) {
      EXPECT_TRUE(tracker.tracks()[0].confirmed);
    }
  }
  const RadarTrack& track = tracker.tracks()[0];
  EXPECT_EQ(track.number, 1);
  // After 60 scans the velocity error is well under the 1 m/s that the position noise over one
  // scan would give (10 m / 2.5 s · √2 / ...): its filter σ is ≈ 0.2 m/s.
  EXPECT_NEAR(track.filter.state()[2], vx, 0.5);
  EXPECT_NEAR(track.filter.state()[3], vy, 0.5);
  EXPECT_LT(std::sqrt(track.filter.covariance()[2][2]), 0.5);
  // No more plots: deleted after delete_misses revolutions, not before.
  const double last = t - period;
  EXPECT_TRUE(tracker.prune(last + s.delete_misses * period).empty());
  EXPECT_EQ(tracker.tracks().size(), 1u);
  const auto ended = tracker.prune(last + (s.delete_misses + 1) * period);
  ASSERT_EQ(ended.size(), 1u);
  EXPECT_EQ(ended[0].number, 1);
  EXPECT_TRUE(tracker.tracks().empty());
}

TEST(RadarTracker, TwoCrossingTargetsKeepTheirNumbers) {
  TrackerSettings s;
  const double period = 2.5;
  RadarTracker tracker(s, period);
  vw::core::RandomStream random(9, "crossing");
  // A eastbound and B northbound at 5 m/s, crossing at (0, 0) at t = 100 s.
  auto a = [](double t) { return std::pair{-500.0 + 5.0 * t, 0.0}; };
  auto b = [](double t) { return std::pair{0.0, -500.0 + 5.0 * t}; };
  const double sigma = 5.0;
  std::map<int, std::set<int>> numbers;  // target → track numbers nearest to it
  for (double t = 0; t <= 200; t += period) {
    const auto [ax, ay] = a(t);
    const auto [bx, by] = b(t + 0.2);  // B a little later in the sweep
    feed(tracker,
         {plot_at(t, ax + sigma * random.normal(), ay + sigma * random.normal(), sigma),
          plot_at(t + 0.2, bx + sigma * random.normal(), by + sigma * random.normal(), sigma)});
    tracker.prune(t + 0.2);
    if (t < 20) continue;  // confirmation
    // While the two are within a few σ of each other "nearest track" says nothing; their numbers
    // before and after the crossing are what must agree.
    if (std::fabs(t - 100) < 10) continue;
    for (int target = 0; target < 2; ++target) {
      const auto [tx, ty] = target == 0 ? a(t) : b(t + 0.2);
      double best = 1e9;
      int number = -1;
      for (const RadarTrack& tr : tracker.tracks()) {
        if (!tr.confirmed) continue;
        const double d = std::hypot(tr.filter.state()[0] - tx, tr.filter.state()[1] - ty);
        if (d < best) {
          best = d;
          number = tr.number;
        }
      }
      EXPECT_LT(best, 30.0) << t;
      numbers[target].insert(number);
    }
  }
  EXPECT_EQ(numbers[0].size(), 1u);
  EXPECT_EQ(numbers[1].size(), 1u);
  EXPECT_NE(*numbers[0].begin(), *numbers[1].begin());
  EXPECT_EQ(tracker.tracks_started(), 2u);
}
