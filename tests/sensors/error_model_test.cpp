// The channel error model: a first-order Gauss–Markov process has the configured stationary σ
// and correlation time (its autocorrelation at lag τ is 1/e), bias/drift/scale add as stated,
// and failure schedules switch at their times.
#include "sensors/error_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/config_error.h"
#include "navigation_test_util.h"
#include "sensors/failure_schedule.h"

using namespace vw::sensors;
using vw::sensors::test::stats_of;

TEST(GaussMarkov, StationarySigmaAndCorrelationTimeMatchTheConfiguration) {
  const double sigma = 2.0, tau = 50.0, dt = 1.0;
  vw::core::RandomStream rng(7, "gm-test");
  GaussMarkovProcess gm(sigma, tau);
  gm.start(rng);
  std::vector<double> x;
  for (int i = 0; i < 400000; ++i) x.push_back(gm.step(dt, rng));  // 8,000 correlation times
  const auto s = stats_of(x);
  // Effective sample count of a GM series: N·dt/(2τ) → σ of the mean ≈ σ/sqrt(4000).
  EXPECT_NEAR(s.mean, 0.0, 4.0 * sigma / std::sqrt(4000.0));
  EXPECT_NEAR(s.sigma, sigma, 0.05 * sigma);
  EXPECT_NEAR(s.autocorrelation(x, 50), std::exp(-1.0), 0.03);
  EXPECT_NEAR(s.autocorrelation(x, 100), std::exp(-2.0), 0.03);
  // τ estimated from the lag-1 correlation: −dt / ln ρ(1).
  EXPECT_NEAR(-dt / std::log(s.autocorrelation(x, 1)), tau, 0.06 * tau);
}

TEST(GaussMarkov, StatisticsDoNotDependOnTheSampleInterval) {
  vw::core::RandomStream rng(8, "gm-dt");
  GaussMarkovProcess gm(1.0, 20.0);
  gm.start(rng);
  std::vector<double> x;
  for (int i = 0; i < 200000; ++i) x.push_back(gm.step(0.1, rng));
  const auto s = stats_of(x);
  EXPECT_NEAR(s.sigma, 1.0, 0.08);
  EXPECT_NEAR(s.autocorrelation(x, 200), std::exp(-1.0), 0.06);  // lag 200·0.1 s = τ
}

TEST(ChannelError, BiasDriftScaleAndWhiteNoiseAdd) {
  ChannelErrorConfig c;
  c.bias = 1.5;
  c.drift_per_s = 0.01;
  c.scale = 0.02;
  c.noise_sigma = 0.3;
  ChannelError e(c);
  vw::core::RandomStream rng(9, "ch");
  e.start(rng);
  std::vector<double> err;
  for (int i = 0; i < 100000; ++i) {
    const double t = 100.0;
    err.push_back(e.apply(10.0, t, 1.0, 1.0, rng) - (10.0 * 1.02 + 1.5 + 0.01 * t));
  }
  const auto s = stats_of(err);
  EXPECT_NEAR(s.mean, 0.0, 0.01);
  EXPECT_NEAR(s.sigma, 0.3, 0.01);
  EXPECT_NEAR(s.autocorrelation(err, 1), 0.0, 0.02);  // white
}

TEST(ChannelError, SameSeedSameSequence) {
  ChannelErrorConfig c;
  c.gm_sigma = 1.0;
  c.gm_tau_s = 10.0;
  c.noise_sigma = 0.5;
  ChannelError a(c), b(c);
  vw::core::RandomStream ra(1, "same"), rb(1, "same"), rc(1, "other");
  a.start(ra);
  b.start(rb);
  ChannelError d(c);
  d.start(rc);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double va = a.apply(0, i, 1, 1, ra);
    EXPECT_EQ(va, b.apply(0, i, 1, 1, rb));
    differs = differs || va != d.apply(0, i, 1, 1, rc);
  }
  EXPECT_TRUE(differs);
}

TEST(FailureSchedule, ModesSwitchAtTheirTimes) {
  const auto j = nlohmann::json::parse(R"([
    {"mode": "dropout", "start_s": 10, "end_s": 20},
    {"mode": "step_offset", "start_s": 15, "offset": 3.0, "channel": "b"},
    {"mode": "degraded", "start_s": 30, "end_s": 40, "factor": 4},
    {"mode": "total_failure", "start_s": 50}])");
  const FailureSchedule f = read_failures(j, "s.json", "/x/failures", {"a", "b"});
  EXPECT_FALSE(f.at(9.99).dropout);
  EXPECT_TRUE(f.at(10.0).dropout);
  EXPECT_FALSE(f.at(20.0).dropout);
  EXPECT_EQ(f.offset_of(14.0, 1), 0.0);
  EXPECT_EQ(f.offset_of(16.0, 1), 3.0);
  EXPECT_EQ(f.offset_of(16.0, 0), 0.0);
  EXPECT_EQ(f.offset_of(1e6, 1), 3.0);  // no end: until the end of the run
  EXPECT_EQ(f.sigma_factor_of(35.0, 0), 4.0);
  EXPECT_EQ(f.sigma_factor_of(45.0, 0), 1.0);
  EXPECT_FALSE(f.at(49.0).invalid);
  EXPECT_TRUE(f.at(1e9).invalid);
}

TEST(FailureSchedule, BadEntriesNameTheirPath) {
  auto message = [](const char* text) {
    try {
      read_failures(nlohmann::json::parse(text), "s.json", "/sensors/vessels/own/0/failures",
                    {"a"});
    } catch (const vw::core::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(R"([{"mode": "explode"}])").find("/sensors/vessels/own/0/failures/0/mode"),
            std::string::npos);
  EXPECT_NE(message(R"([{"mode": "dropout", "start_s": 5, "end_s": 2}])").find("/0/end_s"),
            std::string::npos);
  EXPECT_NE(message(R"([{"mode": "degraded", "factor": 0.5}])").find("/0/factor"),
            std::string::npos);
  EXPECT_NE(
      message(R"([{"mode": "step_offset", "offset": 1, "channel": "zz"}])").find("/0/channel"),
      std::string::npos);
  EXPECT_NE(message(R"([{"mode": "dropout", "typo": 1}])").find("/0/typo"), std::string::npos);
}
