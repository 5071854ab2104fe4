// The real-time pacer against the steady clock: releases on the ideal deadlines, and after a
// stall catches up at a bounded rate (no burst) until the lag is gone.
#include "scenario/real_time_pacer.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <thread>
#include <vector>

namespace vw::scenario {
namespace {

using Clock = std::chrono::steady_clock;
// A loaded host may wake a sleeper late, never early. Lateness gets 120 ms: CTest runs two
// tests at once on two cores, and wake-ups 65 ms late were seen then. A drifting pacer (a
// deadline from the last release instead of from the start) would be 0.3 s late by step 20 of
// the uneven-work test, so the bound still catches drift; the 50 ms of the real-time requirement
// is checked end to end by vwsim_real_time, which runs alone.
constexpr double kLateS = 0.12;
constexpr double kEarlyS = 0.001;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

TEST(RealTimePacer, ReleasesEachStepOnItsDeadlineWithoutDrift) {
  RealTimePacer pacer(10.0);  // 0.5 s simulated steps = 50 ms wall
  pacer.start();
  const auto t0 = Clock::now();
  for (int k = 1; k <= 20; ++k) {
    // Uneven work per step must not accumulate into drift.
    std::this_thread::sleep_for(std::chrono::milliseconds(k % 3 == 0 ? 30 : 5));
    pacer.wait_for(0.5 * k);
    const double now_s = since(t0);
    EXPECT_GE(now_s, 0.05 * k - kEarlyS) << "step " << k << " released early";
    EXPECT_LE(now_s, 0.05 * k + kLateS) << "step " << k << " late: drift";
  }
  EXPECT_LT(pacer.max_lag_s(), kLateS);
  EXPECT_EQ(pacer.steps(), 20);
}

TEST(RealTimePacer, CatchesUpAfterAStallAtTwiceRealTimeAtMost) {
  RealTimePacer pacer(10.0, 2.0);
  pacer.start();
  std::vector<double> release_s, lag_s;
  const auto t0 = Clock::now();
  for (int k = 1; k <= 30; ++k) {
    if (k == 3) std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the host stalls
    lag_s.push_back(pacer.wait_for(0.5 * k));
    release_s.push_back(since(t0));
  }
  EXPECT_GT(lag_s[2], 0.2);  // the stalled step is late ...
  for (std::size_t k = 3; k < release_s.size(); ++k) {
    // ... the next ones come no faster than half the nominal 50 ms spacing ...
    EXPECT_GE(release_s[k] - release_s[k - 1], 0.025 - 0.002) << "burst at step " << k + 1;
  }
  // ... and the lag shrinks by about 25 ms per step until it is gone: the schedule is the ideal
  // one again, not shifted by the stall.
  EXPECT_LT(lag_s[2 + 14], kLateS);
  EXPECT_LT(lag_s.back(), kLateS);
  EXPECT_GE(release_s.back(), 1.5 - kEarlyS);
  EXPECT_LE(release_s.back(), 1.5 + kLateS);
  EXPECT_GT(pacer.late_steps(), 5);
  EXPECT_GT(pacer.max_lag_s(), 0.2);
}

TEST(RealTimePacer, StartSamplesTheSystemClock) {
  RealTimePacer pacer(1.0);
  pacer.start();
  const double now =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  EXPECT_NEAR(pacer.start_utc_s(), now, 0.5);
  EXPECT_THROW(RealTimePacer(0.0), std::invalid_argument);
}

// The page's pause and speed factor (docs/web-station.md): from the step of the change on, steps
// go at the new factor, the time paused counts as no lag, and the UTC of simulated 0 stays.
TEST(RealTimePacer, ChangeFactorPacesOnFromNowAfterAPause) {
  RealTimePacer pacer(10.0);
  pacer.start();
  const double utc_s = pacer.start_utc_s();
  pacer.wait_for(0.5);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // paused
  pacer.change_factor(2.0, 0.5);
  const auto t0 = Clock::now();
  pacer.wait_for(1.0);  // 0.5 simulated s at 2x: 250 ms from the change
  const double gap_s = since(t0);
  EXPECT_GE(gap_s, 0.25 - kEarlyS);
  EXPECT_LE(gap_s, 0.25 + kLateS);
  EXPECT_LT(pacer.max_lag_s(), kLateS) << "the pause counted as lag";
  EXPECT_EQ(pacer.factor(), 2.0);
  EXPECT_EQ(pacer.start_utc_s(), utc_s);
  EXPECT_THROW(pacer.change_factor(0.0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace vw::scenario
