#include "sensors/sensor.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"

namespace vw::sensors {

Sensor::Sensor(SensorCommon common, std::vector<std::string> channels,
               std::vector<ChannelErrorConfig> errors, core::RandomStream rng)
    : common_(std::move(common)), channels_(std::move(channels)), rng_(rng) {
  for (const auto& e : errors) errors_.emplace_back(e);
  truth_.assign(channels_.size(), 0.0);
  measured_.assign(channels_.size(), 0.0);
  last_good_.assign(channels_.size(), 0.0);
}

bool Sensor::wants(std::string_view formatter) const {
  return std::find(common_.sentences.begin(), common_.sentences.end(), formatter) !=
         common_.sentences.end();
}

vessel::VesselState extrapolate_back(const vessel::VesselState& s, double dt) {
  vessel::VesselState b = s;
  if (dt == 0.0) return b;
  b.x_m -= s.ground_east_mps * dt;
  b.y_m -= s.ground_north_mps * dt;
  b.heading_rad = core::wrap_two_pi(s.heading_rad - s.rot_radps * dt);
  return b;
}

core::NetPoint mount_point(const vessel::VesselState& s, double forward_m, double starboard_m) {
  const double sn = std::sin(s.heading_rad), cs = std::cos(s.heading_rad);
  return {s.x_m + forward_m * sn + starboard_m * cs, s.y_m + forward_m * cs - starboard_m * sn};
}

void Sensor::on_step(const Platform& platform, const SensorWorld& world, SentenceSink& out) {
  const vessel::TrafficView& view = *world.view;
  const double period = 1.0 / common_.rate_hz;
  // Sample k is taken at simulation time k·period (integer index: no drift of the schedule).
  if (!started_) {
    next_sample_ = static_cast<std::int64_t>(std::ceil(view.t_s * common_.rate_hz - 1e-9));
    for (auto& e : errors_) e.start(rng_);
    started_ = true;
  }
  const std::size_t n = channels_.size();
  while (static_cast<double>(next_sample_) * period <= view.t_s + 1e-9) {
    const double t_out = static_cast<double>(next_sample_) * period;
    ++next_sample_;
    const double back = (view.t_s - t_out) + common_.latency_s;
    Truth truth;
    truth.t_s = t_out - common_.latency_s;
    truth.utc_s = view.utc_s - back;
    truth.platform_id = platform.id;
    truth.type = platform.type;
    truth.state = extrapolate_back(*platform.state, back);
    truth_values(truth, world, truth_.data());

    // The error processes advance on every sample, failed or not: a failure never shifts the
    // random stream, so a run with a failure differs from one without only inside it.
    const double t = truth.t_s;
    const FailureState fs = common_.failures.at(t);
    const double base_factor = sigma_factor(truth, world);
    for (std::size_t c = 0; c < n; ++c) {
      const double k = base_factor * common_.failures.sigma_factor_of(t, static_cast<int>(c));
      measured_[c] = errors_[c].apply(truth_[c], t, period, k, rng_) +
                     common_.failures.offset_of(t, static_cast<int>(c));
    }
    dynamic_errors(truth, period, measured_.data());
    ++samples_;
    if (fs.dropout) continue;
    if (fs.frozen && have_good_) {
      measured_ = last_good_;
    } else if (!fs.invalid) {
      last_good_ = measured_;
      have_good_ = true;
    }
    SampleSentences sentences(
        out, Sentence{platform.id, common_.source, view.utc_s - (view.t_s - t_out), {}});
    encode(truth, world, measured_.data(), !fs.invalid, sentences);
    sentences_ += sentences.count();
  }
}

}  // namespace vw::sensors
