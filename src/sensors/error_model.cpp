#include "sensors/error_model.h"

#include <cmath>

namespace vw::sensors {

ChannelErrorConfig read_channel_error(core::ObjectReader& r, ChannelErrorConfig c) {
  c.bias = r.number("bias", c.bias);
  c.drift_per_s = r.number("drift_per_s", c.drift_per_s);
  c.noise_sigma = r.non_negative("noise_sigma", c.noise_sigma);
  c.gm_sigma = r.non_negative("gm_sigma", c.gm_sigma);
  c.gm_tau_s = r.number("gm_tau_s", c.gm_tau_s);
  if (!(c.gm_tau_s > 0.0))
    r.fail(r.at("gm_tau_s"), "must be > 0 s", "a correlation time in seconds");
  c.scale = r.number("scale", c.scale);
  if (c.scale <= -1.0)
    r.fail(r.at("scale"), "must be > -1", "a relative scale error, e.g. 0.01 for +1 %");
  r.reject_unknown_keys();
  return c;
}

double GaussMarkovProcess::step(double dt_s, core::RandomStream& rng) {
  if (dt_s != last_dt_s_) {
    phi_ = std::exp(-dt_s / tau_s_);
    q_ = std::sqrt(std::max(0.0, 1.0 - phi_ * phi_));
    last_dt_s_ = dt_s;
  }
  value_ = phi_ * value_ + sigma_ * q_ * rng.normal();
  return value_;
}

double ChannelError::apply(double truth, double t_s, double dt_s, double sigma_factor,
                           core::RandomStream& rng) {
  // Draw both deviates every sample, so a degraded interval does not shift the stream.
  gm_.set_sigma(config_.gm_sigma * sigma_factor);
  const double gm = config_.gm_sigma > 0.0 ? gm_.step(dt_s, rng) : 0.0;
  const double white =
      config_.noise_sigma > 0.0 ? config_.noise_sigma * sigma_factor * rng.normal() : 0.0;
  return truth * (1.0 + config_.scale) + config_.bias + config_.drift_per_s * t_s + gm + white;
}

}  // namespace vw::sensors
