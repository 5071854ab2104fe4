#include "world/gust_wind_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/angles.h"

using namespace vw;

namespace {

world::GustSettings gusts() {
  world::GustSettings g;
  g.speed_sigma_mps = 1.5;
  g.speed_time_constant_s = 8.0;
  g.direction_sigma_deg = 12.0;
  g.direction_time_constant_s = 40.0;
  g.step_s = 0.5;
  return g;
}

std::shared_ptr<world::FlowField> base_wind() {
  return std::make_shared<world::UniformFlowField>(world::flow_towards(10.0, 60.0));
}

struct Statistics {
  double mean = 0.0;
  double sigma = 0.0;
  double correlation_time_s = 0.0;  // from the lag where the autocorrelation falls to 1/e
};

Statistics statistics(const std::vector<double>& x, double step_s) {
  Statistics s;
  const double n = static_cast<double>(x.size());
  for (double v : x) s.mean += v / n;
  double var = 0.0;
  for (double v : x) var += (v - s.mean) * (v - s.mean) / n;
  s.sigma = std::sqrt(var);
  auto autocorrelation = [&](std::size_t lag) {
    double c = 0.0;
    for (std::size_t i = 0; i + lag < x.size(); ++i) c += (x[i] - s.mean) * (x[i + lag] - s.mean);
    return c / (static_cast<double>(x.size() - lag) * var);
  };
  // First lag below 1/e, interpolated between lags.
  double previous = 1.0;
  for (std::size_t lag = 1; lag < x.size() / 10; ++lag) {
    const double rho = autocorrelation(lag);
    if (rho < std::exp(-1.0)) {
      const double f = (previous - std::exp(-1.0)) / (previous - rho);
      s.correlation_time_s = (static_cast<double>(lag) - 1.0 + f) * step_s;
      break;
    }
    previous = rho;
  }
  return s;
}

}  // namespace

// Over a long seeded run (about 10,000 correlation times of the speed) the wind speed has the
// base speed as mean, σ_s as standard deviation and τ_s as correlation time; the direction
// likewise around the base direction.
TEST(GustWindField, LongRunStatisticsMatchTheConfiguration) {
  const auto g = gusts();
  const world::GustWindField wind(base_wind(), g, core::RandomStream(42, "gusts"));
  std::vector<double> speed, direction;
  const int n = 400000;  // 200,000 s
  for (int k = 0; k < n; ++k) {
    const auto v = wind.at(0.0, 0.0, k * g.step_s);
    speed.push_back(std::hypot(v.east_mps, v.north_mps));
    direction.push_back(core::rad_to_deg(
        core::wrap_pi(core::heading_of_rad(v.east_mps, v.north_mps) - core::deg_to_rad(60.0))));
  }
  const auto s = statistics(speed, g.step_s);
  EXPECT_NEAR(s.mean, 10.0, 0.05);
  EXPECT_NEAR(s.sigma, 1.5, 0.03 * 1.5);
  EXPECT_NEAR(s.correlation_time_s, 8.0, 0.05 * 8.0);
  const auto d = statistics(direction, g.step_s);
  std::printf(
      "gusts over 200,000 s: speed mean %.4f sigma %.4f tau %.3f s; direction mean %.4f "
      "sigma %.4f tau %.3f s\n",
      s.mean, s.sigma, s.correlation_time_s, d.mean, d.sigma, d.correlation_time_s);
  EXPECT_NEAR(d.mean, 0.0, 1.0);
  EXPECT_NEAR(d.sigma, 12.0, 0.06 * 12.0);
  EXPECT_NEAR(d.correlation_time_s, 40.0, 0.1 * 40.0);
}

TEST(GustWindField, SameSeedSameGustsWhateverTheQueryOrder) {
  const world::GustWindField a(base_wind(), gusts(), core::RandomStream(5, "gusts"));
  const world::GustWindField b(base_wind(), gusts(), core::RandomStream(5, "gusts"));
  const double late = b.speed_fluctuation_mps(1234.25);  // b is asked out of order
  for (int k = 0; k < 5000; ++k) a.speed_fluctuation_mps(k * 0.3);
  EXPECT_EQ(a.speed_fluctuation_mps(1234.25), late);
  EXPECT_EQ(a.at(3.0, 4.0, 77.7).east_mps, b.at(3.0, 4.0, 77.7).east_mps);
  const world::GustWindField c(base_wind(), gusts(), core::RandomStream(6, "gusts"));
  EXPECT_NE(c.speed_fluctuation_mps(1234.25), late);
}

TEST(GustWindField, InterpolatesLinearlyBetweenSamplesAndNeverBlowsBackwards) {
  auto g = gusts();
  g.speed_sigma_mps = 30.0;  // far larger than the base speed
  const world::GustWindField wind(base_wind(), g, core::RandomStream(9, "gusts"));
  const double a = wind.speed_fluctuation_mps(10.0), b = wind.speed_fluctuation_mps(10.5);
  EXPECT_NEAR(wind.speed_fluctuation_mps(10.125), 0.75 * a + 0.25 * b, 1e-12);
  for (int k = 0; k < 2000; ++k) {
    const auto v = wind.at(0.0, 0.0, k * 0.5);
    const double along = v.east_mps * std::sin(core::deg_to_rad(60.0)) +
                         v.north_mps * std::cos(core::deg_to_rad(60.0));
    // Speed is clamped at 0; the direction deviation (σ 12°) never turns it past 90°.
    ASSERT_GE(along, -1e-12);
  }
}
