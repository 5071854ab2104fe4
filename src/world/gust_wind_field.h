#pragma once
// Wind gusts: a base wind (uniform or gridded) whose speed and direction each carry a
// first-order Gauss–Markov process (Ornstein–Uhlenbeck), the same over the whole area:
//   ds = −s/τ_s dt + σ_s·sqrt(2/τ_s) dW,   dθ = −θ/τ_θ dt + σ_θ·sqrt(2/τ_θ) dW
// sampled exactly on a fixed time grid (x_{k+1} = a·x_k + σ·sqrt(1 − a²)·n_k, a = e^(−Δ/τ))
// and interpolated linearly in between. Stationary: mean 0, standard deviation σ,
// autocorrelation e^(−|lag|/τ). Deterministic per seed, whatever order times are asked in.
#include <memory>
#include <vector>

#include "core/random_stream.h"
#include "world/environment.h"

namespace vw::world {

struct GustSettings {
  double speed_sigma_mps = 0.0;             // σ_s of the speed fluctuation
  double speed_time_constant_s = 10.0;      // τ_s, correlation time of the speed
  double direction_sigma_deg = 0.0;         // σ_θ of the direction fluctuation
  double direction_time_constant_s = 30.0;  // τ_θ
  double step_s = 0.5;                      // time grid of the process
};

class GustWindField final : public FlowField {
 public:
  GustWindField(std::shared_ptr<const FlowField> base, GustSettings settings,
                core::RandomStream rng);
  // Base wind with its speed increased by s(t) (never below 0) and turned by θ(t) clockwise.
  FlowVector at(double x_m, double y_m, double t_s) const override;

  // The processes at time t (speed fluctuation in m/s, direction fluctuation in degrees).
  double speed_fluctuation_mps(double t_s) const;
  double direction_fluctuation_deg(double t_s) const;

 private:
  void extend_to(std::size_t k) const;  // samples 0..k exist afterwards
  double interpolate(const std::vector<double>& samples, double t_s) const;

  std::shared_ptr<const FlowField> base_;
  GustSettings s_;
  double a_speed_ = 0.0, b_speed_ = 0.0;  // x_{k+1} = a·x_k + b·n_k
  double a_direction_ = 0.0, b_direction_ = 0.0;
  // Lazily grown sample sequences: the run is single-threaded, at() is logically const.
  mutable core::RandomStream rng_;
  mutable std::vector<double> speed_;
  mutable std::vector<double> direction_;
};

}  // namespace vw::world
