#include "direction_finder/df_bearing_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vw::direction_finder {
namespace {

constexpr core::GeoPoint kStation{38.98, -76.40};

TEST(DfBearing, TrueBearingsOfTheCardinalDirections) {
  EXPECT_NEAR(true_bearing_deg(kStation, {39.00, -76.40}), 0.0, 1e-9);
  EXPECT_NEAR(true_bearing_deg(kStation, {38.96, -76.40}), 180.0, 1e-9);
  EXPECT_NEAR(true_bearing_deg(kStation, {38.98, -76.38}), 90.0, 0.01);
  EXPECT_NEAR(true_bearing_deg(kStation, {38.98, -76.42}), 270.0, 0.01);
  // 0.01° of latitude is 1111.95 m on the mean sphere.
  EXPECT_NEAR(great_circle_m(kStation, {38.99, -76.40}), 1111.95, 0.01);
}

// Mean and standard deviation of the error (wrapped to ±180°) over many draws.
void error_statistics(double land_m, const DfErrorModel& m, double& mean, double& sd) {
  core::RandomStream rng(42, "df.test");
  const core::GeoPoint target{39.03, -76.35};
  const double truth = true_bearing_deg(kStation, target);
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const auto b = measure_bearing(kStation, target, land_m, m, rng);
    double e = b->measured_bearing_deg - truth;
    if (e > 180) e -= 360;
    if (e < -180) e += 360;
    sum += e, sum2 += e * e;
  }
  mean = sum / n;
  sd = std::sqrt(sum2 / n - mean * mean);
}

TEST(DfBearing, ErrorsHaveTheModelsBiasAndSigma) {
  DfErrorModel m;
  m.sigma_deg = 1.5;
  m.bias_deg = 0.8;
  double mean = 0, sd = 0;
  error_statistics(-1.0, m, mean, sd);
  EXPECT_NEAR(mean, 0.8, 0.05);
  EXPECT_NEAR(sd, 1.5, 0.05);
}

TEST(DfBearing, MultipathNearLandWidensTheSpread) {
  DfErrorModel m;
  m.sigma_deg = 1.0;
  m.multipath_land_m = 400.0;
  m.multipath_sigma_deg = 6.0;
  double mean = 0, sd_far = 0, sd_near = 0, sd_half = 0;
  error_statistics(1000.0, m, mean, sd_far);
  error_statistics(0.0, m, mean, sd_near);
  error_statistics(200.0, m, mean, sd_half);
  EXPECT_NEAR(sd_far, 1.0, 0.05);
  EXPECT_NEAR(sd_near, std::sqrt(1.0 + 36.0), 0.15);
  EXPECT_NEAR(sd_half, std::sqrt(1.0 + 9.0), 0.1);
  core::RandomStream rng(1, "x");
  EXPECT_NEAR(measure_bearing(kStation, {39.03, -76.35}, 0.0, m, rng)->sigma_deg, std::sqrt(37.0),
              1e-12);
}

TEST(DfBearing, NothingBeyondRangeAndTheSameSeedGivesTheSameBearings) {
  DfErrorModel m;
  m.max_range_m = 5000.0;
  core::RandomStream a(7, "df"), b(7, "df");
  EXPECT_FALSE(measure_bearing(kStation, {39.10, -76.40}, -1.0, m, a));
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(measure_bearing(kStation, {39.0, -76.39}, 50.0, m, a)->measured_bearing_deg,
              measure_bearing(kStation, {39.0, -76.39}, 50.0, m, b)->measured_bearing_deg);
  }
}

}  // namespace
}  // namespace vw::direction_finder
