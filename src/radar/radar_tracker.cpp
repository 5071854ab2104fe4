#include "radar/radar_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace vw::radar {

RadarTracker::RadarTracker(const TrackerSettings& settings, double rotation_period_s)
    : s_(settings),
      period_s_(rotation_period_s),
      q_(settings.acceleration_sigma_mps2 * settings.acceleration_sigma_mps2),
      number_in_use_(4096, 0) {}

std::uint16_t RadarTracker::next_number() {
  // The next free number after the last one given: a number comes back only after the others.
  for (int k = 1; k <= 4095; ++k) {
    const int n = (last_number_ + k - 1) % 4095 + 1;
    if (!number_in_use_[static_cast<std::size_t>(n)]) {
      number_in_use_[static_cast<std::size_t>(n)] = 1;
      last_number_ = static_cast<std::uint16_t>(n);
      return last_number_;
    }
  }
  return 0;  // 4095 tracks at once: the new one gets no number and is not kept
}

void RadarTracker::process(const std::vector<PositionMeasurement>& plots,
                           const std::vector<double>& ranges_m,
                           const std::vector<double>& azimuths_true_rad) {
  for (auto& t : tracks_) t.updated = false;
  const int n = static_cast<int>(tracks_.size()), m = static_cast<int>(plots.size());
  // GNN: cost d² + ln|S| (the negative log-likelihood up to a constant) for a plot inside the
  // gate; each track also has its own "no plot" column at the cost of the gate, so a far plot
  // is left for a new track rather than forced onto a track.
  // Only pairs inside the gate are allowed: the matrix is sparse (radar/gated_assignment.h).
  edges_.clear();
  no_plot_.assign(static_cast<std::size_t>(n), s_.gate_chi2);
  // Plots sorted by x: each track looks only at those within a radius that bounds its gate
  // over the batch's time span (the exact tests below decide).
  by_x_.resize(static_cast<std::size_t>(m));
  double t_first_s = 0, t_last_s = 0, max_variance_m2 = 0;
  for (int j = 0; j < m; ++j) {
    const PositionMeasurement& z = plots[static_cast<std::size_t>(j)];
    by_x_[static_cast<std::size_t>(j)] = {z.x_m, j};
    t_first_s = j == 0 ? z.t_s : std::min(t_first_s, z.t_s);
    t_last_s = j == 0 ? z.t_s : std::max(t_last_s, z.t_s);
    max_variance_m2 = std::max(max_variance_m2, z.r_xx + z.r_yy);
  }
  std::sort(by_x_.begin(), by_x_.end());
  for (int i = 0; i < n && m > 0; ++i) {
    const RadarTrack& t = tracks_[static_cast<std::size_t>(i)];
    const Vector4& x = t.filter.state();
    const Matrix4& p = t.filter.covariance();
    // The cheap reject below is |e|² > χ²·trace(dt), trace convex in dt: its largest value over
    // the batch is at an end of the span. Around the prediction at the span's middle, every
    // plot that passes lies within √(χ²·trace_max) + ½ span·|v|.
    const double dt_lo = t_first_s - t.filter.t_s(), dt_hi = t_last_s - t.filter.t_s();
    auto trace_at = [&](double dt) {
      const double adt = std::fabs(dt);
      return p[0][0] + p[1][1] + 2.0 * dt * (p[0][2] + p[1][3]) + dt * dt * (p[2][2] + p[3][3]) +
             2.0 * q_ * adt * adt * adt / 3.0 + max_variance_m2;
    };
    const double dt_mid = 0.5 * (dt_lo + dt_hi);
    const double px = x[0] + dt_mid * x[2], py = x[1] + dt_mid * x[3];
    double reach = std::numeric_limits<double>::infinity();
    if (p[2][2] + p[3][3] >= 0) {
      const double trace_max = std::max(trace_at(dt_lo), trace_at(dt_hi));
      reach = (std::sqrt(s_.gate_chi2 * std::max(trace_max, 0.0)) +
               0.5 * (dt_hi - dt_lo) * std::hypot(x[2], x[3])) *
                  (1.0 + 1e-6) +
              1e-3;  // a margin far above rounding
    }
    auto it = std::lower_bound(by_x_.begin(), by_x_.end(), std::pair{px - reach, -1});
    double& no_plot = no_plot_[static_cast<std::size_t>(i)];
    for (; it != by_x_.end() && it->first <= px + reach; ++it) {
      const int j = it->second;
      const PositionMeasurement& z = plots[static_cast<std::size_t>(j)];
      if (std::fabs(z.y_m - py) > reach) continue;
      // Cheap reject first: the squared distance over the trace of S bounds d² from below.
      const double dt = z.t_s - t.filter.t_s(), adt = std::fabs(dt);
      const double ex = z.x_m - x[0] - dt * x[2], ey = z.y_m - x[1] - dt * x[3];
      const double trace = p[0][0] + p[1][1] + 2.0 * dt * (p[0][2] + p[1][3]) +
                           dt * dt * (p[2][2] + p[3][3]) + 2.0 * q_ * adt * adt * adt / 3.0 +
                           z.r_xx + z.r_yy;
      if (ex * ex + ey * ey > s_.gate_chi2 * trace) continue;
      const Innovation v = t.filter.predicted(z.t_s).innovation(z);
      const double d2 = v.distance2();
      if (d2 > s_.gate_chi2) continue;
      const double c = d2 + v.log_det();
      edges_.push_back({i, j, c});
      no_plot = std::max(no_plot, c + 1.0);  // ln|S| shifts costs: keep "no plot" dearer
    }
  }
  const std::vector<int>& column = assignment_.solve(n, m, edges_, no_plot_);
  std::vector<char> plot_taken(static_cast<std::size_t>(m), 0);
  for (int i = 0; i < n; ++i) {
    const int j = column[static_cast<std::size_t>(i)];
    if (j < 0 || j >= m) continue;
    RadarTrack& t = tracks_[static_cast<std::size_t>(i)];
    const PositionMeasurement& z = plots[static_cast<std::size_t>(j)];
    t.filter.update(z);
    t.last_update_t_s = z.t_s;
    t.updated = true;
    t.plot_range_m = ranges_m[static_cast<std::size_t>(j)];
    t.plot_azimuth_true_rad = azimuths_true_rad[static_cast<std::size_t>(j)];
    ++t.hits;
    if (!t.confirmed && t.hits >= s_.confirm_hits) {
      t.confirmed = true;
      ++confirmed_;
    }
    plot_taken[static_cast<std::size_t>(j)] = 1;
  }
  for (int j = 0; j < m; ++j) {
    if (plot_taken[static_cast<std::size_t>(j)]) continue;
    const std::uint16_t number = next_number();
    if (number == 0) continue;
    RadarTrack t;
    t.number = number;
    t.filter = KalmanCv(plots[static_cast<std::size_t>(j)], s_.initial_speed_sigma_mps,
                        s_.acceleration_sigma_mps2);
    t.first_t_s = t.last_update_t_s = plots[static_cast<std::size_t>(j)].t_s;
    t.hits = 1;
    t.updated = true;
    t.plot_range_m = ranges_m[static_cast<std::size_t>(j)];
    t.plot_azimuth_true_rad = azimuths_true_rad[static_cast<std::size_t>(j)];
    if (s_.confirm_hits <= 1) {
      t.confirmed = true;
      ++confirmed_;
    }
    tracks_.push_back(t);
    ++started_;
  }
}

std::vector<RadarTrack> RadarTracker::prune(double t_s) {
  std::vector<RadarTrack> ended;
  // A revolution is missed when no plot came for a period beyond the half period of slack
  // (a target's azimuth drifts a little between scans).
  auto drop = [&](const RadarTrack& t) {
    const double silent_s = t_s - t.last_update_t_s;
    if (t.confirmed) return silent_s > (s_.delete_misses + 0.5) * period_s_;
    return t_s - t.first_t_s > (s_.confirm_scans + 0.5) * period_s_ ||
           silent_s > (std::min(s_.delete_misses, s_.confirm_scans - s_.confirm_hits + 1) + 0.5) *
                          period_s_;
  };
  std::vector<RadarTrack> kept;
  kept.reserve(tracks_.size());
  for (auto& t : tracks_) {
    if (drop(t)) {
      number_in_use_[t.number] = 0;
      if (t.confirmed) ended.push_back(t);
    } else {
      kept.push_back(t);
    }
  }
  tracks_.swap(kept);
  return ended;
}

}  // namespace vw::radar
