#pragma once
// The error of one measured channel (a position axis, a heading, a speed, a range):
//   measured = truth·(1 + scale) + bias + drift·t + gauss_markov(σ_gm, τ) + white(σ_noise)
// The Gauss–Markov term is the first-order (exponentially correlated) process
//   x_k+1 = e^(−Δt/τ)·x_k + σ_gm·sqrt(1 − e^(−2Δt/τ))·w_k,  w_k ~ N(0, 1),
// stationary with standard deviation σ_gm and autocorrelation e^(−|Δt|/τ); it starts in its
// stationary distribution, so statistics hold from the first sample.
#include <nlohmann/json.hpp>
#include <string>

#include "core/json_object_reader.h"
#include "core/random_stream.h"

namespace vw::sensors {

// Units: those of the channel (e.g. m for "x_m", deg for "heading_deg").
struct ChannelErrorConfig {
  double bias = 0.0;         // constant offset
  double drift_per_s = 0.0;  // linear growth of the offset, per second of simulation time
  double noise_sigma = 0.0;  // white noise σ, per sample
  double gm_sigma = 0.0;     // Gauss–Markov σ (stationary)
  double gm_tau_s = 1.0;     // Gauss–Markov correlation time
  double scale = 0.0;        // relative scale error (0.01 = reads 1 % high)
};

// Reads the overrides of `base` from an object {"bias", "drift_per_s", "noise_sigma",
// "gm_sigma", "gm_tau_s", "scale"}; negative σ or τ ≤ 0 are errors naming the path.
ChannelErrorConfig read_channel_error(core::ObjectReader& reader, ChannelErrorConfig base);

class GaussMarkovProcess {
 public:
  GaussMarkovProcess() = default;
  GaussMarkovProcess(double sigma, double tau_s) : sigma_(sigma), tau_s_(tau_s) {}
  // Draws the stationary start value.
  void start(core::RandomStream& rng) { value_ = sigma_ * rng.normal(); }
  // Advances by dt ≥ 0 and returns the new value.
  double step(double dt_s, core::RandomStream& rng);
  double value() const { return value_; }
  void set_sigma(double sigma) { sigma_ = sigma; }

 private:
  double sigma_ = 0.0;
  double tau_s_ = 1.0;
  double value_ = 0.0;
  double last_dt_s_ = -1.0;  // cache of the discrete coefficients for the last dt
  double phi_ = 0.0;
  double q_ = 0.0;
};

// The error state of one channel: a configuration plus its Gauss–Markov process. The random
// stream is the sensor's (one per sensor), drawn in a fixed order: deterministic.
class ChannelError {
 public:
  ChannelError() = default;
  explicit ChannelError(const ChannelErrorConfig& c) : config_(c), gm_(c.gm_sigma, c.gm_tau_s) {}
  void start(core::RandomStream& rng) { gm_.start(rng); }
  // The measured value for `truth` at simulation time t_s, dt_s after the previous sample.
  // sigma_factor > 1 degrades the accuracy (failure mode "degraded").
  double apply(double truth, double t_s, double dt_s, double sigma_factor, core::RandomStream& rng);
  const ChannelErrorConfig& config() const { return config_; }

 private:
  ChannelErrorConfig config_;
  GaussMarkovProcess gm_;
};

}  // namespace vw::sensors
