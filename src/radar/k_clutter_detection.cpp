#include "radar/k_clutter_detection.h"

#include <algorithm>
#include <cmath>

#include "radar/radar_physics.h"

namespace vw::radar {

namespace {

// The table of shapes the general exceedance interpolates between: log-spaced over Ward's
// clamped range, 24 steps (a factor 1.25 apart).
constexpr int kShapeSteps = 24;

double shape_node(int i) {
  return kSeaClutterShapeMin *
         std::pow(kSeaClutterShapeMax / kSeaClutterShapeMin, static_cast<double>(i) / kShapeSteps);
}

const std::vector<TextureQuadrature>& shape_table() {
  static const std::vector<TextureQuadrature> table = [] {
    std::vector<TextureQuadrature> t;
    for (int i = 0; i <= kShapeSteps; ++i) t.push_back(texture_quadrature(shape_node(i)));
    return t;
  }();
  return table;
}

}  // namespace

TextureQuadrature texture_quadrature(double shape) {
  // x = ν·τ is a gamma variate of shape ν and unit scale; in s = ln x its density is
  // e^(ν·s − e^s)/Γ(ν). From where the mass below falls under 1e-16 (or x = 1e-12, the rest
  // lumped at 0: the clutter there is far below the noise for any CNR of interest) to where the
  // upper tail does (ν + 10√ν + 40).
  const double nu = shape, log_gamma = std::lgamma(nu);
  const double x_lo = std::max(1e-12, std::exp((std::log(1e-16) + std::lgamma(nu + 1.0)) / nu));
  const double x_hi = nu + 10.0 * std::sqrt(nu) + 40.0;
  const double h = 0.5 / std::max(1.0, std::sqrt(nu));  // the bell narrows as 1/√ν
  const double s0 = std::log(x_lo), s1 = std::log(x_hi);
  const int n = static_cast<int>(std::ceil((s1 - s0) / h));
  TextureQuadrature q;
  // Mass below x_lo: γ(ν, x)/Γ(ν) = x^ν·e^−x·Σ x^k/Γ(ν + k + 1), two terms at x ≤ 1e-12… small.
  const double lump = std::exp(nu * s0 - x_lo - std::lgamma(nu + 1.0)) * (1.0 + x_lo / (nu + 1.0));
  q.tau.push_back(0.0);
  q.weight.push_back(lump);
  double sum = 0;
  std::vector<double> w;
  for (int i = 0; i <= n; ++i) {
    const double s = s0 + (s1 - s0) * i / n;
    const double end = (i == 0 || i == n) ? 0.5 : 1.0;
    const double wi = end * (s1 - s0) / n * std::exp(nu * s - std::exp(s) - log_gamma);
    q.tau.push_back(std::exp(s) / nu);
    w.push_back(wi);
    sum += wi;
  }
  // The rule starts where the density has not died out: its first correction (Euler–Maclaurin,
  // +h²/12·f′ at the lower end, f′ ≈ ν·f there as the integrand is flat at so small a τ) goes to
  // the first node. Then the rule's part is scaled to make the weights sum to 1 exactly.
  const double step = (s1 - s0) / n;
  w.front() += step * step / 12.0 * nu * std::exp(nu * s0 - x_lo - log_gamma);
  sum += step * step / 12.0 * nu * std::exp(nu * s0 - x_lo - log_gamma);
  const double scale = (1.0 - lump) / sum;
  for (double wi : w) q.weight.push_back(wi * scale);
  return q;
}

KClutterDetection::KClutterDetection(int training_cells_total)
    : m_(std::max(1, training_cells_total)) {}

double KClutterDetection::exceedance(double alpha, double snr, double cnr,
                                     const TextureQuadrature& q) const {
  const double m = m_;
  const double a = alpha * (1.0 + cnr) / m;
  double sum = 0;
  for (std::size_t i = 0; i < q.tau.size(); ++i)
    sum += q.weight[i] * std::exp(-m * std::log1p(a / (1.0 + snr + cnr * q.tau[i])));
  return sum;
}

double KClutterDetection::exceedance(double alpha, double snr, double cnr, double shape) const {
  if (cnr < 1e-3) {  // clutter far below the noise: its texture does not matter
    return std::exp(-m_ * std::log1p(alpha * (1.0 + cnr) / (m_ * (1.0 + snr + cnr))));
  }
  // The law rises with τ: its value at τ = 0 bounds it from below. A target that strong is
  // detected (to 10⁻⁶) whatever the texture.
  const double floor = std::exp(-m_ * std::log1p(alpha * (1.0 + cnr) / (m_ * (1.0 + snr))));
  if (floor >= 1.0 - 1e-6) return floor;
  const double u =
      std::log(std::clamp(shape, kSeaClutterShapeMin, kSeaClutterShapeMax) / kSeaClutterShapeMin) /
      std::log(kSeaClutterShapeMax / kSeaClutterShapeMin) * kShapeSteps;
  const int i = std::clamp(static_cast<int>(u), 0, kShapeSteps - 1);
  const double f = u - i;
  const auto& table = shape_table();
  const double lo = exceedance(alpha, snr, cnr, table[static_cast<std::size_t>(i)]);
  if (f <= 0) return lo;
  const double hi = exceedance(alpha, snr, cnr, table[static_cast<std::size_t>(i) + 1]);
  // Geometrically: the tails are near-exponential in ln ν.
  if (lo <= 0 || hi <= 0) return lo + f * (hi - lo);
  return std::exp(std::log(lo) + f * (std::log(hi) - std::log(lo)));
}

double KClutterDetection::threshold(double pfa, double cnr, const TextureQuadrature& q) const {
  // The exceedance falls with α: bisection in ln α over [1e-3, 1e9].
  double lo = std::log(1e-3), hi = std::log(1e9);
  for (int k = 0; k < 48; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (exceedance(std::exp(mid), 0.0, cnr, q) > pfa)
      lo = mid;
    else
      hi = mid;
  }
  return std::exp(0.5 * (lo + hi));
}

}  // namespace vw::radar
