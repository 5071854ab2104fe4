#pragma once
// One radar's video: for each spoke (azimuth) the echo power per range cell from the static
// world and the vessels, with shadows, earth curvature, beam pattern and the artefacts, turned
// into log video counts as a real receiver would (STC, gain, FTC). Static echoes are cached per
// antenna position (a shore site computes them once); vessels are traced each call.
#include <cstdint>
#include <memory>
#include <vector>

#include "sensors/radar/radar_parameters.h"
#include "sensors/radar/radar_scene.h"

namespace vw::sensors::radar {

struct RainCell {
  double x_m = 0, y_m = 0, radius_m = 1000, rate_mm_h = 4;
};

// Another radar on the same band: its pulses reach us while its beam sweeps over us.
struct Interferer {
  double x_m = 0, y_m = 0;
  double prf_hz = 1200;
  double rotation_period_s = 2.4;
  double level_db = 110;    // its main lobe into our main lobe, dB above our noise (a few km)
  double beam_deg = 1.5;    // its horizontal beam: how long it points at us
  double pulse_cells = 3;   // length of its pulse in our range cells
};

struct RadarEffects {
  bool receiver_noise = true;
  bool sea_clutter = true;
  double sea_state = 2;               // Douglas 0–6
  double upwind_deg = 0;              // direction the wind comes from: clutter is stronger upwind
  bool side_lobes = true;
  bool multipath = true;
  double mirror_reflectivity = 0.6;   // amplitude… power reflection coefficient of smooth walls
  double land_backscatter_db = -18;   // σ0 of land and its cover at low grazing
  double wall_backscatter_db = -8;    // γ of coast walls
  std::vector<RainCell> rain;
  std::vector<Interferer> interferers;
};

struct RadarVideoCounters {
  std::uint64_t spokes = 0;
  std::uint64_t static_cache_builds = 0;
  std::uint64_t vessel_rays = 0;
  std::uint64_t ghost_echoes = 0;
  std::uint64_t parity_retries = 0;  // rays nudged because they crossed a coast vertex
};

class RadarVideo {
 public:
  RadarVideo(const RadarParameters& p, std::shared_ptr<const StaticScene> world,
             std::shared_ptr<const VesselScene> vessels, const RadarEffects& effects,
             std::uint64_t seed);
  ~RadarVideo();

  // New sea state (Douglas), upwind direction and rain cells (weather events): the clutter and
  // rain tables follow; the static cache does not depend on them.
  void set_weather(double sea_state, double upwind_deg, std::vector<RainCell> rain);
  const RadarEffects& effects() const { return effects_; }
  // Moves the antenna (net frame). The static cache is rebuilt when it moved more than half a
  // range cell. `own_vessel` is the index in the vessel scene of the ship carrying it, or −1.
  // `true_north_grid_rad` is the grid convergence γ at the antenna (core/geodesy.h): spoke 0
  // starts at true north, so spoke s points at grid azimuth (s + ½)·Δφ + γ.
  void set_antenna(double x_m, double y_m, int own_vessel = -1, double true_north_grid_rad = 0.0);
  // Spokes [first, first + count) (count ≤ azimuths, wrapping) of revolution `revolution` at
  // simulation times spread over the revolution; writes count × range_cells counts (one byte per
  // cell, values < 2^video_bits). Deterministic in (seed, revolution, spoke).
  void render(std::uint32_t first_spoke, std::uint32_t count, std::uint64_t revolution,
              std::uint8_t* out);

  const RadarParameters& parameters() const { return p_; }
  const RadarVideoCounters& counters() const { return counters_; }
  double antenna_x_m() const { return x_m_; }
  double antenna_y_m() const { return y_m_; }
  double true_north_grid_rad() const { return north_built_rad_; }
  // Whether the antenna sits over land (shore site) — from the ray parity of land edges.
  bool antenna_over_land();
  // Video count of an echo `snr_db` above the noise (after gain and STC at `range_m`).
  int counts_for(double snr_db, double range_m) const;
  // Echo power over noise of σ at R, boresight, no losses: for tests and documentation.
  double snr_db(double rcs_m2, double range_m) const;

 private:
  struct Impl;
  void build_static_cache();
  void build_directions();
  void build_weather_tables();
  RadarParameters p_;
  RadarEffects effects_;
  std::uint64_t seed_;
  std::shared_ptr<const StaticScene> world_;
  std::shared_ptr<const VesselScene> vessels_;
  double x_m_ = 0, y_m_ = 0;
  double cache_x_m_ = 1e300, cache_y_m_ = 1e300;
  int own_vessel_ = -1;
  double north_rad_ = 0.0, north_built_rad_ = 0.0;  // γ asked for, γ the tables were made for
  RadarVideoCounters counters_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vw::sensors::radar
