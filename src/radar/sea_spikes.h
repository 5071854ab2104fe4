#pragma once
// Discrete sea spikes: steep and breaking wave crests that echo far above the mean clutter for
// a second or several, in one place, so that a CFAR detector and a tracker see them on more
// than one scan (docs/radar.md §3, "Sea spikes"). A space-time Poisson process on the sea
// surface (net frame), drawn tile by tile and second by second from the radar's seed: the
// spikes do not depend on how the renders cut the revolutions. Each spike has a birth time, a
// lifetime (exponential: steep crests short, whitecaps long), a depth in range and a strength
// relative to the mean clutter of a reference patch; its echo rises and falls over its life.
#include <cstdint>
#include <map>
#include <vector>

#include "radar/radar_parameters.h"

namespace vw::radar {

struct SeaSpike {
  double x_m = 0, y_m = 0;  // net frame
  double born_s = 0, lifetime_s = 1;
  float depth_m = 10;   // extent in range
  float strength = 10;  // σ_spike / (σ0·kReferencePatchM2)
};

// The process per sea state (Douglas): density of live spikes and their statistics.
struct SeaSpikeStatistics {
  double alive_per_km2 = 0;  // mean number alive at any time per km² of sea
  double births_per_km2_s = 0;
  double mean_lifetime_s = 0;
};
SeaSpikeStatistics sea_spike_statistics(double sea_state);

// One spike's echo on a spoke: cells [c0, c1) get `power` (over noise, before the wind factor).
struct SpikeEcho {
  std::uint32_t c0, c1;
  float power;
};

class SeaSpikes {
 public:
  static constexpr double kTileM = 500.0;  // squares of the net frame drawn together
  static constexpr double kSlotS = 1.0;    // births drawn per tile and second
  static constexpr double kReferencePatchM2 = 1000.0;
  static constexpr double kMaxLifetimeS = 16.0;  // longer lives are cut (whitecaps: ~4 s)
  static constexpr double kSteepLifetimeS = 1.0, kWhitecapLifetimeS = 4.0;
  static constexpr double kWhitecapFraction = 0.3;
  static constexpr double kAliveAtSeaState4PerKm2 = 2.0;
  static constexpr double kMedianStrengthDb = 10.0, kStrengthSigmaDb = 4.0;
  static constexpr double kMinDepthM = 5.0, kMaxDepthM = 20.0;

  // `two_way_pattern`: the two-way pattern per spoke offset 0…k (pattern_table); the echo of a
  // spike spreads over the spokes of its main lobe up to `main_lobe_spokes`.
  SeaSpikes(const RadarParameters& p, std::vector<float> two_way_pattern, int main_lobe_spokes,
            double footprint_rad, std::uint64_t seed);
  // Sea state and the mean sea clutter per cell over noise (as the video's, before the wind
  // factor; zero where there is none): spikes stand out of it in proportion.
  void set_weather(double sea_state, const std::vector<float>& sea_mean);
  // Spikes alive between t0 and t1 seen from the antenna at (x, y) (γ as RadarVideo's), sorted
  // by spoke, for the echoes_on calls of the spokes of that interval.
  void prepare(double x_m, double y_m, double true_north_grid_rad, double t0_s, double t1_s);
  // The echoes of the prepared spikes on spoke s at time t (into an internal list).
  const std::vector<SpikeEcho>& echoes_on(std::uint32_t s, double t_s);
  // Every spike born in the tiles within `radius_m` of (x, y) that is alive at t: for tests and
  // the plot model.
  void alive(double x_m, double y_m, double radius_m, double t_s, std::vector<SeaSpike>& out);
  // Power over noise of a spike at cell c at full strength (before pattern and envelope).
  float peak_power(const SeaSpike& spike, std::uint32_t c) const;
  // The rise and fall of a spike's echo over its life, 0…1 (sin of the life fraction).
  static double envelope(const SeaSpike& spike, double t_s);
  double reach_m() const { return reach_m_; }

 private:
  // The births of second k in every tile of a square of tiles; a slot is drawn again over a
  // larger square when a later call needs more (each tile's births depend on the tile only).
  struct Slot {
    std::int64_t ix0 = 0, iy0 = 0, ix1 = -1, iy1 = -1;  // tiles [ix0, ix1] × [iy0, iy1]
    std::vector<SeaSpike> spikes;
  };
  const Slot& slot(std::int64_t k, double x_m, double y_m, double radius_m);
  void draw_tile(std::int64_t ix, std::int64_t iy, std::int64_t k, std::vector<SeaSpike>& out);
  struct Placed {
    std::int64_t spoke;  // spoke its bearing falls in
    double offset;       // … and where in it, 0…1
    std::uint32_t c0, c1;
    SeaSpike spike;
  };
  RadarParameters p_;
  std::vector<float> pattern_;
  int k_main_;
  double footprint_rad_;
  std::uint64_t seed_;
  double sea_state_ = 0;
  SeaSpikeStatistics stats_;
  double births_limit_ = 1.0;  // e^−(mean births per tile and slot)
  std::vector<float> gain_;    // per cell: spike power over noise per unit strength
  double reach_m_ = 0;         // spikes farther than this do not show above the noise
  std::map<std::int64_t, Slot> slots_;
  std::vector<SeaSpike> live_;
  std::vector<Placed> placed_;  // sorted by spoke
  std::vector<SpikeEcho> echoes_;
};

}  // namespace vw::radar
