// Where the sea clutter's knee lies. Below the critical grazing angle ψc = λ/(4π·h_rms) the
// model's σ0 falls as ψ⁴ instead of ψ, so the clutter's fall with range steepens from about
// R⁻⁴ (σ0·R·Θ·Δr/R⁴ with ψ ≈ h_a/R) to about R⁻⁷ where the grazing angle
// ψ = h_a/R − R/(2kR_e) reaches ψc. Measured in the rendered video (the mean log video of a
// whole revolution, per range), against the knee range solved here from the same formulas.
// Prints the table of docs/radar.md ("Sea clutter knee").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "core/angles.h"
#include "radar/radar_physics.h"
#include "radar_test_util.h"

using namespace vw::radar;
using namespace vw::radar::test;

namespace {

constexpr double kPi = 3.14159265358979323846;
// RMS wave height per Douglas sea state, as radar_physics.cpp has it (the docs' table).
constexpr double kHrmsM[7] = {0.01, 0.05, 0.15, 0.35, 0.65, 1.0, 1.5};

double critical_grazing_rad(const RadarParameters& p, int sea_state) {
  return p.wavelength_m() / (4.0 * kPi * kHrmsM[sea_state]);
}

// Range at which h_a/R − R/(2kR_e) = ψc.
double knee_range_m(const RadarParameters& p, int sea_state) {
  const double psi_c = critical_grazing_rad(p, sea_state);
  const double ke = p.effective_earth_radius_m();
  return ke * (-psi_c + std::sqrt(psi_c * psi_c + 2.0 * p.antenna_height_m / ke));
}

// d ln ψ / d ln R for ψ = h_a/R − R/(2kR_e): −1 on a flat earth, steeper towards the horizon.
double grazing_log_slope(const RadarParameters& p, double range_m) {
  const double a = p.antenna_height_m / range_m, b = range_m / (2.0 * p.effective_earth_radius_m());
  return -(a + b) / (a - b);
}

struct ClutterProfile {
  RadarParameters p;
  std::vector<double> level_db;  // mean log video per cell over the revolution, dB
  double at_db(double range_m) const {
    const int c = static_cast<int>(range_m / p.cell_size_m());
    double sum = 0.0;
    for (int k = c - 3; k <= c + 3; ++k) sum += level_db[static_cast<std::size_t>(k)];
    return sum / 7.0;
  }
  // Local slope of the level, dB per decade of range, over R/1.25 … R·1.25.
  double slope_db_per_decade(double range_m) const {
    return (at_db(range_m * 1.25) - at_db(range_m / 1.25)) / std::log10(1.25 * 1.25);
  }
};

ClutterProfile render_sea(double antenna_height_m, int sea_state) {
  ClutterProfile out;
  RadarParameters& p = out.p;
  p = quiet_parameters();
  p.antenna_height_m = antenna_height_m;
  p.stc_depth_db = 0.0;
  p.max_range_m = 12000.0;
  p.dynamic_range_db = 120.0;
  // Gain: the clutter at the knee about 60 dB above the bottom of the log video, so that the
  // speckle stays clear of both ends over R_knee/2.5 … 2.5·R_knee.
  const double r_knee = knee_range_m(p, sea_state);
  const double psi = p.antenna_height_m / r_knee - r_knee / (2.0 * p.effective_earth_radius_m());
  const double sigma_m2 =
      sea_clutter_sigma0(sea_state, psi, p) * r_knee * p.horizontal_beam_rad() * p.cell_size_m();
  RadarEffects fx = no_effects();
  fx.sea_clutter = true;
  fx.sea_state = sea_state;
  {
    RadarVideo probe(p, std::make_shared<StaticScene>(RadarWorld{}),
                     std::make_shared<VesselScene>(), fx, 3);
    p.gain_db = 60.0 - probe.snr_db(sigma_m2, r_knee);
  }
  RadarVideo video(p, std::make_shared<StaticScene>(RadarWorld{}), std::make_shared<VesselScene>(),
                   fx, 3);
  video.set_antenna(0.0, 0.0);
  const Picture pic = revolution(video);
  out.level_db.assign(static_cast<std::size_t>(pic.cells), 0.0);
  for (int c = 0; c < pic.cells; ++c) {
    double sum = 0.0;
    for (int s = 0; s < pic.azimuths; ++s) sum += pic.at(s, c);
    out.level_db[static_cast<std::size_t>(c)] = sum / pic.azimuths / p.counts_per_db();
  }
  return out;
}

// The range where the measured slope crosses −55 dB/decade, midway between R⁻⁴ and R⁻⁷.
double measured_knee_m(const ClutterProfile& profile, double from_m, double to_m) {
  double previous = profile.slope_db_per_decade(from_m);
  for (double r = from_m; r <= to_m; r *= 1.01) {
    const double s = profile.slope_db_per_decade(r);
    if (previous > -55.0 && s <= -55.0) return r;
    previous = s;
  }
  return -1.0;
}

}  // namespace

TEST(RadarSeaClutterKnee, TheKneeIsWhereTheGrazingAngleReachesTheCriticalAngle) {
  std::printf("| sea state | h_rms m | ψc X band ° | knee 15 m | knee 25 m | knee 30 m |\n");
  for (int ss = 1; ss <= 5; ++ss) {
    RadarParameters p;
    std::printf("| %d | %.2f | %.3f |", ss, kHrmsM[ss],
                vw::core::rad_to_deg(critical_grazing_rad(p, ss)));
    for (const double h : {15.0, 25.0, 30.0}) {
      p.antenna_height_m = h;
      std::printf(" %.2f km |", knee_range_m(p, ss) / 1000.0);
    }
    std::printf("\n");
  }
  std::printf("\nmeasured in the video (X band, mean log video of a revolution):\n");
  std::printf(
      "| antenna m | sea state | knee solved | knee measured | slope at knee/2 (expected) | "
      "slope at 2·knee (expected) |\n");
  for (const auto& [height_m, sea_state] : {std::pair{15.0, 3}, {25.0, 3}, {30.0, 3}, {25.0, 2}}) {
    SCOPED_TRACE(height_m);
    SCOPED_TRACE(sea_state);
    const ClutterProfile profile = render_sea(height_m, sea_state);
    const double r_knee = knee_range_m(profile.p, sea_state);
    const double measured = measured_knee_m(profile, r_knee / 2.0, r_knee * 2.0);
    const double before = profile.slope_db_per_decade(r_knee / 2.0);
    const double after = profile.slope_db_per_decade(r_knee * 2.0);
    // Clutter power ∝ σ0·R/R⁴: ∝ ψ·R⁻³ above the knee (about R⁻⁴), ∝ ψ⁴·R⁻³ below it (about
    // R⁻⁷; the earth's curvature makes ψ fall faster than 1/R, so a little steeper).
    const double expected_before = 10.0 * (-3.0 + grazing_log_slope(profile.p, r_knee / 2.0));
    const double expected_after = 10.0 * (-3.0 + 4.0 * grazing_log_slope(profile.p, r_knee * 2.0));
    std::printf(
        "| %.0f | %d | %.2f km | %.2f km | %.1f (%.1f) dB/decade | %.1f (%.1f) dB/decade |\n",
        height_m, sea_state, r_knee / 1000.0, measured / 1000.0, before, expected_before, after,
        expected_after);
    EXPECT_NEAR(before, expected_before, 2.0);
    EXPECT_NEAR(after, expected_after, 3.0);
    EXPECT_NEAR(measured, r_knee, 0.1 * r_knee);
  }
}
