#pragma once
// The give-way rule's prediction of each vessel: where it is along its route and on the chart at
// every sample time (t = 0, Δt, ... up to the look-ahead) at a constant speed, until its route
// ends. The same for every pair the vessel is in, so found once a judgement, for the vessels
// that need it (a pair asks each of its two vessels), instead of once per pair.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "pilot/route_path.h"

namespace vw::traffic {

class TrackSamples {
 public:
  struct Sample {
    double along_m, x_m, y_m;
  };
  // A new judgement of `vessel_count` vessels; the times as the loop t = 0; t <= look_ahead_s;
  // t += sample_interval_s counts them (a look-ahead that could never end is refused).
  void start(std::size_t vessel_count, double sample_interval_s, double look_ahead_s) {
    if (!(sample_interval_s > 0.0) || !(look_ahead_s / sample_interval_s < 1e6))
      throw std::invalid_argument("track samples: look-ahead " + std::to_string(look_ahead_s) +
                                  " s in steps of " + std::to_string(sample_interval_s) + " s");
    times_s_.clear();
    for (double t = 0.0; t <= look_ahead_s; t += sample_interval_s) times_s_.push_back(t);
    first_.assign(vessel_count, kNone);
    count_.resize(vessel_count);
    samples_.clear();
  }
  const std::vector<double>& times_s() const { return times_s_; }

  // How many samples vessel i has before its route's end (along_m past the path's length),
  // found the first time it is asked in a judgement: at along_m on `path` now, sailing at
  // speed_mps. A vessel's own values, the same whichever pair asks (later calls return the
  // samples the first one found).
  std::size_t samples_of(std::size_t i, const pilot::RoutePath& path, double along_m,
                         double speed_mps) {
    if (first_[i] == kNone) {
      first_[i] = static_cast<std::uint32_t>(samples_.size());
      std::size_t n = 0;
      for (; n < times_s_.size(); ++n) {
        const double at_m = along_m + speed_mps * times_s_[n];
        if (at_m > path.length_m()) break;
        const auto [x, y] = path.point_at(at_m);
        samples_.push_back({at_m, x, y});
      }
      count_[i] = static_cast<std::uint32_t>(n);
    }
    return count_[i];
  }
  // Sample n (below samples_of(i, ...)) of vessel i.
  const Sample& sample(std::size_t i, std::size_t n) const { return samples_[first_[i] + n]; }

 private:
  static constexpr std::uint32_t kNone = ~std::uint32_t{0};
  std::vector<double> times_s_;
  std::vector<std::uint32_t> first_, count_;  // per vessel, into samples_
  std::vector<Sample> samples_;
};

}  // namespace vw::traffic
