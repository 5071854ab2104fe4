#include "radar/kalman_cv.h"

#include <algorithm>
#include <cmath>

namespace vw::radar {

PositionMeasurement polar_measurement(double t_s, double x_m, double y_m, double range_m,
                                      double grid_azimuth_rad, double sigma_range_m,
                                      double sigma_azimuth_rad) {
  // Unit vectors along (sin a, cos a) and across (cos a, −sin a) the bearing.
  const double s = std::sin(grid_azimuth_rad), c = std::cos(grid_azimuth_rad);
  const double v_along = sigma_range_m * sigma_range_m;
  const double across_m = std::max(range_m, 1.0) * sigma_azimuth_rad;
  const double v_across = across_m * across_m;
  PositionMeasurement m;
  m.t_s = t_s;
  m.x_m = x_m;
  m.y_m = y_m;
  m.r_xx = v_along * s * s + v_across * c * c;
  m.r_yy = v_along * c * c + v_across * s * s;
  m.r_xy = (v_along - v_across) * s * c;
  return m;
}

double Innovation::distance2() const {
  const double det = s_xx * s_yy - s_xy * s_xy;
  return (dx * dx * s_yy - 2.0 * dx * dy * s_xy + dy * dy * s_xx) / det;
}

double Innovation::log_det() const { return std::log(s_xx * s_yy - s_xy * s_xy); }

KalmanCv::KalmanCv(const PositionMeasurement& m, double speed_sigma_mps, double accel_sigma_mps2)
    : t_s_(m.t_s), q_(accel_sigma_mps2 * accel_sigma_mps2) {
  x_ = {m.x_m, m.y_m, 0, 0};
  p_ = {};
  p_[0][0] = m.r_xx;
  p_[0][1] = p_[1][0] = m.r_xy;
  p_[1][1] = m.r_yy;
  p_[2][2] = p_[3][3] = speed_sigma_mps * speed_sigma_mps;
}

void KalmanCv::predict(double t_s) {
  const double dt = t_s - t_s_;
  if (dt == 0) return;
  // x ← F x, P ← F P Fᵀ + Q with F = [I dt·I; 0 I] and, per axis,
  // Q = q·[dt³/3 dt²/2; dt²/2 dt].
  x_[0] += dt * x_[2];
  x_[1] += dt * x_[3];
  Matrix4 fp = p_;
  for (int j = 0; j < 4; ++j) {
    fp[0][j] += dt * p_[2][j];
    fp[1][j] += dt * p_[3][j];
  }
  Matrix4 n = fp;
  for (int i = 0; i < 4; ++i) {
    n[i][0] += dt * fp[i][2];
    n[i][1] += dt * fp[i][3];
  }
  const double adt = std::fabs(dt);  // a plot a little older than the track: noise still adds
  const double dt2 = dt * adt, dt3 = adt * adt * adt;
  for (int a = 0; a < 2; ++a) {
    n[a][a] += q_ * dt3 / 3.0;
    n[a][a + 2] += q_ * dt2 / 2.0;
    n[a + 2][a] += q_ * dt2 / 2.0;
    n[a + 2][a + 2] += q_ * adt;
  }
  p_ = n;
  t_s_ = t_s;
}

KalmanCv KalmanCv::predicted(double t_s) const {
  KalmanCv k = *this;
  k.predict(t_s);
  return k;
}

Innovation KalmanCv::innovation(const PositionMeasurement& m) const {
  Innovation v;
  v.dx = m.x_m - x_[0];
  v.dy = m.y_m - x_[1];
  v.s_xx = p_[0][0] + m.r_xx;
  v.s_xy = p_[0][1] + m.r_xy;
  v.s_yy = p_[1][1] + m.r_yy;
  return v;
}

void KalmanCv::update(const PositionMeasurement& m) {
  predict(m.t_s);
  const Innovation v = innovation(m);
  const double det = v.s_xx * v.s_yy - v.s_xy * v.s_xy;
  const double i_xx = v.s_yy / det, i_xy = -v.s_xy / det, i_yy = v.s_xx / det;
  // K = P Hᵀ S⁻¹ (H picks x and y): rows of P's first two columns times S⁻¹.
  double k[4][2];
  for (int i = 0; i < 4; ++i) {
    k[i][0] = p_[i][0] * i_xx + p_[i][1] * i_xy;
    k[i][1] = p_[i][0] * i_xy + p_[i][1] * i_yy;
  }
  for (int i = 0; i < 4; ++i) x_[i] += k[i][0] * v.dx + k[i][1] * v.dy;
  // P ← (I − K H) P.
  Matrix4 n = p_;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) n[i][j] = p_[i][j] - k[i][0] * p_[0][j] - k[i][1] * p_[1][j];
  // Keep it symmetric against rounding.
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) n[i][j] = n[j][i] = 0.5 * (n[i][j] + n[j][i]);
  p_ = n;
}

}  // namespace vw::radar
