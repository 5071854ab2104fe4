#pragma once
// Detection behind a cell-averaging CFAR in K-distributed clutter plus noise, the law the plot
// model draws its plots with (docs/radar-processing.md §3). The cell under test holds
// exponential speckle of mean N + C·τ, τ the clutter's texture (unit-mean gamma of shape ν,
// Ward's compound model: a Swerling I target adds S to that mean); the CFAR's M training
// cells, whose textures are independent of the cell's, average to N + C, a gamma variate of M
// looks. Given τ, the CA-CFAR law (Richards, Fundamentals of Radar Signal Processing, §6.5)
// with the cell's own mean:
//   P(x > α·mean) = (1 + α·(1 + CNR)/(M·(1 + SNR + CNR·τ)))^−M,
// averaged over τ (Watts, "Radar detection prediction in K-distributed sea clutter and
// thermal noise", IEEE Trans. AES 23(1), 1987; Ward, Tough and Watts, Sea Clutter, IET 2006,
// ch. 10). SNR = 0 gives the false-alarm probability.
#include <vector>

namespace vw::radar {

// E[f(τ)] ≈ Σ w_i·f(τ_i) for a unit-mean gamma τ of shape ν: the trapezoid rule in ln τ (the
// integrand is smooth there, so the rule converges geometrically), the mass below the first
// node lumped at τ = 0, weights summing to 1.
struct TextureQuadrature {
  std::vector<double> tau, weight;
};
TextureQuadrature texture_quadrature(double shape);

class KClutterDetection {
 public:
  // `training_cells_total`: M, the cells averaged on both sides.
  explicit KClutterDetection(int training_cells_total);
  // P(cell > α × training mean) for SNR and CNR over the noise and the clutter's shape ν
  // (between the nodes of a table of ν from 0.1 to 20, interpolated in ln ν).
  double exceedance(double alpha, double snr, double cnr, double shape) const;
  // … for a quadrature of one shape.
  double exceedance(double alpha, double snr, double cnr, const TextureQuadrature& q) const;
  // The α for which the false-alarm probability in clutter of `q` is `pfa`.
  double threshold(double pfa, double cnr, const TextureQuadrature& q) const;
  int training_cells() const { return m_; }

 private:
  int m_;
};

}  // namespace vw::radar
