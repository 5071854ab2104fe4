#pragma once
// One radar's video: for each spoke (azimuth) the echo power per range cell from the static
// world and the vessels, with shadows, earth curvature, beam pattern and the artefacts, turned
// into log video counts as a real receiver would (STC, gain, FTC). Static echoes are cached per
// antenna position (a shore site computes them once, a ship radar when it moved more than
// static_reuse_m()); vessels are traced each call.
#include <cstdint>
#include <memory>
#include <vector>

#include "radar/radar_parameters.h"
#include "radar/radar_scene.h"

namespace vw::radar {

struct RainCell {
  double x_m = 0, y_m = 0, radius_m = 1000, rate_mm_h = 4;
};

// Another radar on the same band: its pulses reach us while its beam sweeps over us.
struct Interferer {
  double x_m = 0, y_m = 0;
  double prf_hz = 1200;
  double rotation_period_s = 2.4;
  double level_db = 110;   // its main lobe into our main lobe, dB above our noise (a few km)
  double beam_deg = 1.5;   // its horizontal beam: how long it points at us
  double pulse_cells = 3;  // length of its pulse in our range cells
};

struct RadarEffects {
  bool receiver_noise = true;
  bool sea_clutter = true;
  double sea_state = 2;   // Douglas 0–6
  double upwind_deg = 0;  // direction the wind comes from: clutter is stronger upwind
  bool side_lobes = true;
  bool multipath = true;
  double mirror_reflectivity = 0.6;  // amplitude… power reflection coefficient of smooth walls
  double land_backscatter_db = -18;  // σ0 of land and its cover at low grazing
  double wall_backscatter_db = -8;   // γ of coast walls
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
  // Moves the antenna (net frame). The static cache is rebuilt when it moved more than
  // static_reuse_m() from where it was traced; closer, the cached static echoes of each spoke
  // are moved in range by the displacement along the spoke (whole cells). `own_vessel` is the
  // index in the vessel scene of the ship carrying it, or −1.
  // `true_north_grid_rad` is the grid convergence γ at the antenna (core/geodesy.h): spoke 0
  // starts at true north, so spoke s points at grid azimuth (s + ½)·Δφ + γ.
  void set_antenna(double x_m, double y_m, int own_vessel = -1, double true_north_grid_rad = 0.0);
  // Traces the static cache for the antenna as placed now, if it is due, instead of in the next
  // render: a shore site does it before the run's paced start (same cache, same video).
  void prepare_static_cache() { refresh_static_cache(); }
  // Spokes [first, first + count) (count ≤ azimuths, wrapping) of revolution `revolution` at
  // simulation times spread over the revolution; writes count × range_cells counts (one byte per
  // cell, values < 2^video_bits). Deterministic in (seed, revolution, spoke).
  void render(std::uint32_t first_spoke, std::uint32_t count, std::uint64_t revolution,
              std::uint8_t* out);

  // How far the antenna may move before the static cache is traced again: one range
  // resolution c·τ/2 (at least half a cell). Within it a static echo is off sideways by less
  // than the radar resolves in range, and by less than a beam width beyond c·τ/(2·Θ).
  double static_reuse_m() const;
  static constexpr double kStaticReuseResolutions = 1.0;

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
  void build_directions();
  void build_weather_tables();
  // The stages of build_static_cache and of render (radar_video.cpp) and the state they share.
  struct StaticBuild;
  struct StaticRay;
  struct RenderFrame;
  struct SideRow;
  struct SpokeRain;
  struct SpokeDeviates;
  void build_static_cache();
  StaticBuild start_static_build();
  void list_point_targets(StaticBuild& b);
  void locate_interferers(const StaticBuild& b);
  void trace_first_rays(StaticBuild& b);
  void trace_static_spoke(StaticBuild& b, std::uint32_t s);
  double retrace_until_parity_holds(StaticBuild& b, std::uint32_t s);
  Surface static_ray_end(const StaticBuild& b, double az, float& trace_m) const;
  bool static_parity_ok(const StaticBuild& b, const std::vector<RayHit>& hits, Surface end) const;
  bool static_wall_hit(StaticBuild& b, StaticRay& ray, std::uint32_t s, const RayHit& h);
  void static_interval(StaticBuild& b, StaticRay& ray, double d0, double d1);
  void spread_point_echo(StaticBuild& b, std::uint32_t spoke, double range_m, float snr);
  void add_point_targets(StaticBuild& b, std::uint32_t s);
  void finish_static_row(StaticBuild& b, std::uint32_t t, const float* row);
  void refresh_static_cache();
  RenderFrame open_render_frame(std::uint32_t first_spoke, std::uint32_t count);
  void mark_vessel_spokes(RenderFrame& f);
  void trace_vessel_rays(RenderFrame& f);
  void collect_vessel_hits(RenderFrame& f, std::uint32_t w);
  void visible_vessel_parts(RenderFrame& f, std::uint32_t s, std::uint32_t w, int j, double dx,
                            double dy);
  void add_ghost(RenderFrame& f, std::uint32_t s, std::uint32_t w, double dx, double dy);
  void form_vessel_echoes(RenderFrame& f);
  void merge_cell_echoes(RenderFrame& f);
  void group_strong_echoes(RenderFrame& f);
  void render_spoke(RenderFrame& f, std::uint32_t s, std::uint64_t revolution, std::uint8_t* o);
  SpokeDeviates spoke_deviates(const RenderFrame& f, std::uint32_t s,
                               std::uint64_t revolution) const;
  void lay_static_echoes(const RenderFrame& f, std::uint32_t s);
  void subtract_vessel_shadows(const RenderFrame& f, std::uint32_t w);
  void add_vessel_echoes(const RenderFrame& f, std::uint32_t w);
  void add_side_lobes(RenderFrame& f, std::uint32_t w);
  void fill_side_row(const RenderFrame& f, SideRow& row, std::int64_t g);
  SpokeRain rain_along_spoke(RenderFrame& f, std::uint32_t s);
  void rain_to_linear(RenderFrame& f, SpokeRain& rain);
  void fill_sea_clutter(const RenderFrame& f, std::uint32_t s);
  void apply_rain(const RenderFrame& f, const SpokeRain& rain, const float* speckle);
  void add_interference(const RenderFrame& f, std::uint32_t s, std::uint64_t revolution);
  void receive(RenderFrame& f, std::uint32_t s, bool sea_by_runs, const float* noise,
               const float* speckle, std::uint8_t* o);
  void receive_with_ftc(RenderFrame& f, const float* noise, const float* speckle, std::uint8_t* o);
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

}  // namespace vw::radar
