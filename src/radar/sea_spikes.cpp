#include "radar/sea_spikes.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"
#include "core/random_stream.h"
#include "radar/radar_physics.h"

namespace vw::radar {

using core::kPi;

namespace {

std::uint64_t mix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Wind speed of a Douglas sea state: the inverse of sea_state_from_wind.
double wind_of_sea_state(double sea_state) {
  static const double winds[7] = {0.0, 1.0, 3.4, 5.5, 8.0, 10.8, 13.9};
  const double ss = std::clamp(sea_state, 0.0, 6.0);
  const auto i = std::min(5, static_cast<int>(ss));
  return winds[i] + (ss - i) * (winds[i + 1] - winds[i]);
}

}  // namespace

SeaSpikeStatistics sea_spike_statistics(double sea_state) {
  // Spikes grow as the cube of the wind (Jessup, Keller and Melville 1990: spike frequency
  // ∝ u*³), anchored at kAliveAtSeaState4PerKm2 at sea state 4.
  SeaSpikeStatistics s;
  const double w = wind_of_sea_state(sea_state) / wind_of_sea_state(4.0);
  s.alive_per_km2 = SeaSpikes::kAliveAtSeaState4PerKm2 * w * w * w;
  s.mean_lifetime_s = SeaSpikes::kWhitecapFraction * SeaSpikes::kWhitecapLifetimeS +
                      (1.0 - SeaSpikes::kWhitecapFraction) * SeaSpikes::kSteepLifetimeS;
  s.births_per_km2_s = s.alive_per_km2 / s.mean_lifetime_s;
  return s;
}

SeaSpikes::SeaSpikes(const RadarParameters& p, std::vector<float> two_way_pattern,
                     int main_lobe_spokes, double footprint_rad, std::uint64_t seed)
    : p_(p),
      pattern_(std::move(two_way_pattern)),
      k_main_(std::min(main_lobe_spokes, static_cast<int>(pattern_.size()) - 1)),
      footprint_rad_(footprint_rad),
      seed_(mix(seed ^ core::hash_name("radar.sea_spikes"))) {}

void SeaSpikes::set_weather(double sea_state, const std::vector<float>& sea_mean) {
  sea_state_ = sea_state;
  stats_ = sea_spike_statistics(sea_state);
  // Poisson births per tile and slot: e^−λ, the same for every tile (drawn thousands of times a
  // revolution).
  births_limit_ = std::exp(-stats_.births_per_km2_s * (kTileM * kTileM / 1e6) * kSlotS);
  slots_.clear();
  const double cell = p_.cell_size_m();
  gain_.assign(sea_mean.size(), 0.0f);
  reach_m_ = 0;
  // The strongest spikes to reckon with: 3 σ above the median.
  const double strongest = std::pow(10.0, (kMedianStrengthDb + 3.0 * kStrengthSigmaDb) / 10.0);
  for (std::size_t c = 0; c < sea_mean.size(); ++c) {
    const double r = (static_cast<double>(c) + 0.5) * cell;
    gain_[c] = static_cast<float>(sea_mean[c] * kReferencePatchM2 /
                                  sea_clutter_patch_m2(r, footprint_rad_, p_));
    if (gain_[c] * strongest >= 0.05) reach_m_ = r;  // 5 % of the noise: what a display shows
  }
  if (stats_.alive_per_km2 <= 0) reach_m_ = 0;
}

void SeaSpikes::draw_tile(std::int64_t ix, std::int64_t iy, std::int64_t k,
                          std::vector<SeaSpike>& out) {
  const auto key = static_cast<std::uint64_t>(ix) * 0x9E3779B1ull ^
                   static_cast<std::uint64_t>(iy) * 0x85EBCA77C2B2AE63ull ^
                   static_cast<std::uint64_t>(k) * 0xC2B2AE3D27D4EB4Full;
  core::RandomStream rs(mix(seed_ ^ mix(key)));
  // Poisson number of births (Knuth: multiply uniforms until below e^−λ).
  int n = 0;
  const double limit = births_limit_;
  for (double prod = rs.uniform(); prod > limit; prod *= rs.uniform()) ++n;
  for (int i = 0; i < n; ++i) {
    SeaSpike s;
    s.x_m = (static_cast<double>(ix) + rs.uniform()) * kTileM;
    s.y_m = (static_cast<double>(iy) + rs.uniform()) * kTileM;
    s.born_s = (static_cast<double>(k) + rs.uniform()) * kSlotS;
    const bool whitecap = rs.uniform() < kWhitecapFraction;
    const double life =
        -std::log(1.0 - rs.uniform()) * (whitecap ? kWhitecapLifetimeS : kSteepLifetimeS);
    s.lifetime_s = std::min(life, kMaxLifetimeS);
    s.depth_m = static_cast<float>(rs.uniform(kMinDepthM, kMaxDepthM));
    s.strength = static_cast<float>(
        std::pow(10.0, (kMedianStrengthDb + kStrengthSigmaDb * rs.normal()) / 10.0));
    out.push_back(s);
  }
}

const SeaSpikes::Slot& SeaSpikes::slot(std::int64_t k, double x_m, double y_m, double radius_m) {
  // A margin of a few tiles: a ship radar's later calls of the same second find their tiles.
  const double margin = radius_m + 2.0 * kTileM;
  const auto ix0 = static_cast<std::int64_t>(std::floor((x_m - margin) / kTileM));
  const auto ix1 = static_cast<std::int64_t>(std::floor((x_m + margin) / kTileM));
  const auto iy0 = static_cast<std::int64_t>(std::floor((y_m - margin) / kTileM));
  const auto iy1 = static_cast<std::int64_t>(std::floor((y_m + margin) / kTileM));
  Slot& s = slots_[k];
  const auto need = [&](double x, double y) {
    const auto jx0 = static_cast<std::int64_t>(std::floor((x - radius_m) / kTileM));
    const auto jx1 = static_cast<std::int64_t>(std::floor((x + radius_m) / kTileM));
    const auto jy0 = static_cast<std::int64_t>(std::floor((y - radius_m) / kTileM));
    const auto jy1 = static_cast<std::int64_t>(std::floor((y + radius_m) / kTileM));
    return jx0 < s.ix0 || jx1 > s.ix1 || jy0 < s.iy0 || jy1 > s.iy1;
  };
  if (need(x_m, y_m)) {
    s.ix0 = s.ix1 < s.ix0 ? ix0 : std::min(s.ix0, ix0);
    s.iy0 = s.iy1 < s.iy0 ? iy0 : std::min(s.iy0, iy0);
    s.ix1 = std::max(s.ix1, ix1);
    s.iy1 = std::max(s.iy1, iy1);
    s.spikes.clear();
    for (std::int64_t ix = s.ix0; ix <= s.ix1; ++ix)
      for (std::int64_t iy = s.iy0; iy <= s.iy1; ++iy) draw_tile(ix, iy, k, s.spikes);
  }
  return s;
}

void SeaSpikes::alive(double x_m, double y_m, double radius_m, double t_s,
                      std::vector<SeaSpike>& out) {
  out.clear();
  if (stats_.alive_per_km2 <= 0 || radius_m <= 0) return;
  const auto k0 = static_cast<std::int64_t>(std::floor((t_s - kMaxLifetimeS) / kSlotS));
  const auto k1 = static_cast<std::int64_t>(std::floor(t_s / kSlotS));
  slots_.erase(slots_.begin(), slots_.lower_bound(k0));  // drawn again if asked for (same spikes)
  const double r2 = radius_m * radius_m;
  for (std::int64_t k = k0; k <= k1; ++k) {
    for (const SeaSpike& s : slot(k, x_m, y_m, radius_m).spikes) {
      if (s.born_s > t_s || s.born_s + s.lifetime_s <= t_s) continue;
      const double dx = s.x_m - x_m, dy = s.y_m - y_m;
      if (dx * dx + dy * dy < r2) out.push_back(s);
    }
  }
}

double SeaSpikes::envelope(const SeaSpike& spike, double t_s) {
  const double u = (t_s - spike.born_s) / spike.lifetime_s;
  return u <= 0 || u >= 1 ? 0.0 : std::sin(kPi * u);
}

float SeaSpikes::peak_power(const SeaSpike& spike, std::uint32_t c) const {
  return c < gain_.size() ? gain_[c] * spike.strength : 0.0f;
}

void SeaSpikes::prepare(double x_m, double y_m, double true_north_grid_rad, double t0_s,
                        double t1_s) {
  placed_.clear();
  if (reach_m_ <= 0) return;
  // Seconds no longer needed: before the oldest birth that can still be alive at t0.
  const auto oldest = static_cast<std::int64_t>(std::floor((t0_s - kMaxLifetimeS) / kSlotS));
  slots_.erase(slots_.begin(), slots_.lower_bound(oldest));
  const auto k0 = oldest;
  const auto k1 = static_cast<std::int64_t>(std::floor(t1_s / kSlotS));
  const double r2 = reach_m_ * reach_m_, cell = p_.cell_size_m();
  const double dphi = 2.0 * kPi / p_.azimuths;
  const auto cells = static_cast<std::uint32_t>(p_.range_cells);
  const double pulse_m = p_.range_resolution_m();
  for (std::int64_t k = k0; k <= k1; ++k) {
    for (const SeaSpike& s : slot(k, x_m, y_m, reach_m_).spikes) {
      if (s.born_s > t1_s || s.born_s + s.lifetime_s <= t0_s) continue;
      const double dx = s.x_m - x_m, dy = s.y_m - y_m, d2 = dx * dx + dy * dy;
      if (d2 >= r2) continue;
      const double range = std::sqrt(d2);
      const double q = core::wrap_two_pi(std::atan2(dx, dy) - true_north_grid_rad) / dphi;
      Placed pl;
      pl.spoke = std::min<std::int64_t>(static_cast<std::int64_t>(q), p_.azimuths - 1);
      pl.offset = q - static_cast<double>(pl.spoke);
      // Leading edge at the cell whose start is nearest its near face; the echo fills its
      // depth and the pulse behind it.
      pl.c0 = static_cast<std::uint32_t>(std::lround(range / cell));
      pl.c1 = std::min<std::uint32_t>(
          cells,
          pl.c0 + std::max<std::uint32_t>(
                      1, static_cast<std::uint32_t>(std::lround((s.depth_m + pulse_m) / cell))));
      if (pl.c0 >= cells) continue;
      pl.spike = s;
      placed_.push_back(pl);
    }
  }
  std::sort(placed_.begin(), placed_.end(), [](const Placed& a, const Placed& b) {
    return a.spoke != b.spoke ? a.spoke < b.spoke : a.c0 < b.c0;
  });
}

const std::vector<SpikeEcho>& SeaSpikes::echoes_on(std::uint32_t s, double t_s) {
  echoes_.clear();
  if (placed_.empty()) return echoes_;
  const std::int64_t a = p_.azimuths;
  const double half_turn = 0.5 * p_.azimuths, turn = p_.azimuths;
  const auto add_range = [&](std::int64_t lo, std::int64_t hi) {  // spokes [lo, hi]
    auto it = std::lower_bound(placed_.begin(), placed_.end(), lo,
                               [](const Placed& p, std::int64_t v) { return p.spoke < v; });
    for (; it != placed_.end() && it->spoke <= hi; ++it) {
      const double env = envelope(it->spike, t_s);
      if (env <= 0) continue;
      // Offset from spoke s's centre in spokes, across north as needed.
      double d = static_cast<double>(it->spoke) + it->offset - (static_cast<double>(s) + 0.5);
      if (d > half_turn) d -= turn;
      if (d < -half_turn) d += turn;
      const auto o = static_cast<std::size_t>(std::lround(std::fabs(d)));
      if (o > static_cast<std::size_t>(k_main_)) continue;
      const float power = peak_power(it->spike, it->c0) * static_cast<float>(env) * pattern_[o];
      if (power >= 0.05f) echoes_.push_back({it->c0, it->c1, power});
    }
  };
  const std::int64_t lo = static_cast<std::int64_t>(s) - k_main_ - 1;
  const std::int64_t hi = static_cast<std::int64_t>(s) + k_main_ + 1;
  add_range(std::max<std::int64_t>(lo, 0), std::min<std::int64_t>(hi, a - 1));
  if (lo < 0) add_range(lo + a, a - 1);
  if (hi >= a) add_range(0, hi - a);
  return echoes_;
}

}  // namespace vw::radar
