// Detection behind a CA-CFAR in K clutter plus noise: the texture quadrature has the gamma's
// moments, the law reduces to Richards' CA-CFAR formula in noise and to the K tail of
// radar_physics.h (k_exceedance) when the training mean is known, a Monte Carlo draw of the
// cells it describes gives the same probabilities, and the threshold for a P_fa in spiky
// clutter stands above the one for Rayleigh clutter.
#include "radar/k_clutter_detection.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/random_stream.h"
#include "radar/radar_physics.h"

using namespace vw::radar;

TEST(KClutterDetection, QuadratureHasTheGammaMoments) {
  for (const double nu : {0.1, 0.5, 3.0, 20.0}) {
    const TextureQuadrature q = texture_quadrature(nu);
    double w = 0, m1 = 0, m2 = 0;
    for (std::size_t i = 0; i < q.tau.size(); ++i) {
      w += q.weight[i];
      m1 += q.weight[i] * q.tau[i];
      m2 += q.weight[i] * q.tau[i] * q.tau[i];
    }
    EXPECT_NEAR(w, 1.0, 1e-12) << nu;
    EXPECT_NEAR(m1, 1.0, 1e-6) << nu;
    EXPECT_NEAR(m2, 1.0 + 1.0 / nu, 1e-5 * (1.0 + 1.0 / nu)) << nu;  // unit mean, var 1/ν
  }
}

TEST(KClutterDetection, NoiseOnlyIsRichardsFormula) {
  const int m = 32;
  const KClutterDetection d(m);
  const double alpha = 20;
  EXPECT_NEAR(d.exceedance(alpha, 0.0, 0.0, 0.5), std::pow(1.0 + alpha / m, -m), 1e-15);
  const TextureQuadrature q = texture_quadrature(0.5);
  const double pfa = 1e-6;
  EXPECT_NEAR(d.threshold(pfa, 0.0, q), m * (std::pow(pfa, -1.0 / m) - 1.0), 1e-6);
}

TEST(KClutterDetection, KnownMeanGivesTheKTail) {
  // Many training cells: the threshold is α times the mean clutter, the K tail exactly.
  const KClutterDetection d(1000000);
  for (const double nu : {0.5, 2.0}) {
    const TextureQuadrature q = texture_quadrature(nu);
    for (const double alpha : {5.0, 20.0}) {
      const double want = k_exceedance(nu, alpha);
      EXPECT_NEAR(d.exceedance(alpha, 0.0, 1e9, q), want, 1e-3 * want) << nu << " " << alpha;
    }
  }
}

TEST(KClutterDetection, MonteCarloOfTheCellsAgrees) {
  // The cell under test: exponential of mean 1 + SNR + CNR·τ, τ gamma of shape ν; the training
  // cells: M exponentials of mean 1 + CNR.
  const int m = 16;
  const KClutterDetection d(m);
  const double nu = 0.5, cnr = 30, alpha = 12;
  vw::core::RandomStream rs(7, "k_clutter_test");
  for (const double snr : {0.0, 100.0}) {
    const int n = 200000;
    int hits = 0;
    for (int k = 0; k < n; ++k) {
      const double tau = gamma_texture(nu, rs);
      const double cut = -std::log(1.0 - rs.uniform()) * (1.0 + snr + cnr * tau);
      double sum = 0;
      for (int j = 0; j < m; ++j) sum += -std::log(1.0 - rs.uniform()) * (1.0 + cnr);
      hits += cut > alpha * sum / m;
    }
    const double p = static_cast<double>(hits) / n;
    const double want = d.exceedance(alpha, snr, cnr, nu);
    EXPECT_NEAR(p, want, 4 * std::sqrt(want * (1 - want) / n) + 1e-4) << snr;
  }
}

TEST(KClutterDetection, SpikyClutterRaisesTheThreshold) {
  const KClutterDetection d(32);
  const double spiky = d.threshold(1e-4, 1e4, texture_quadrature(0.5));
  const double rayleigh = d.threshold(1e-4, 1e4, texture_quadrature(20.0));
  const double noise = d.threshold(1e-4, 0.0, texture_quadrature(0.5));
  EXPECT_GT(spiky, 1.5 * rayleigh);
  EXPECT_NEAR(rayleigh, noise, 0.2 * noise);  // ν = 20 is nearly Rayleigh
  // … and at that threshold the false-alarm probability is what was asked (ν = ½ lies between
  // the nodes of the shape table: interpolated).
  EXPECT_NEAR(d.exceedance(spiky, 0.0, 1e4, 0.5), 1e-4, 1e-6);
}
