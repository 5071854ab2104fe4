#pragma once
// Constant-velocity Kalman filter in a local metric frame (the net frame: metres east and
// north of the grid). State (x, y, vx, vy); the motion model is white-noise acceleration of
// spectral density q = σ_a² per axis (Bar-Shalom, "Estimation with Applications to Tracking
// and Navigation", §6.2: the continuous white-noise acceleration model); measurements are
// positions with a 2×2 covariance (a polar plot converted to the frame, see
// polar_covariance).
#include <array>

namespace vw::radar {

using Vector4 = std::array<double, 4>;
using Matrix4 = std::array<std::array<double, 4>, 4>;

struct PositionMeasurement {
  double t_s = 0;
  double x_m = 0, y_m = 0;
  double r_xx = 1, r_xy = 0, r_yy = 1;  // covariance, m²
};

// Covariance in the frame of a polar measurement: σ_r along the bearing (grid azimuth
// `grid_azimuth_rad`), range × σ_a across it.
PositionMeasurement polar_measurement(double t_s, double x_m, double y_m, double range_m,
                                      double grid_azimuth_rad, double sigma_range_m,
                                      double sigma_azimuth_rad);

struct Innovation {
  double dx = 0, dy = 0;                // measurement − prediction
  double s_xx = 0, s_xy = 0, s_yy = 0;  // its covariance
  double distance2() const;             // Mahalanobis, χ² with 2 dof
  double log_det() const;
};

class KalmanCv {
 public:
  KalmanCv() = default;
  // Starts at a measurement with zero velocity of σ `speed_sigma_mps` per axis.
  KalmanCv(const PositionMeasurement& m, double speed_sigma_mps, double accel_sigma_mps2);
  // The state moved on to t_s (no change of the filter itself).
  KalmanCv predicted(double t_s) const;
  void predict(double t_s);
  Innovation innovation(const PositionMeasurement& m) const;  // at the filter's time
  void update(const PositionMeasurement& m);                  // predict to m.t_s first
  const Vector4& state() const { return x_; }
  const Matrix4& covariance() const { return p_; }
  double t_s() const { return t_s_; }

 private:
  Vector4 x_{};
  Matrix4 p_{};
  double t_s_ = 0;
  double q_ = 0;  // σ_a²
};

}  // namespace vw::radar
