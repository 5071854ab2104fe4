#pragma once
// Parameters of one pulse radar (transmitter, antenna, receiver, video) and the values derived
// from them. Units are in the names; sources of defaults and formulas: docs/radar.md §2.
#include <nlohmann/json.hpp>
#include <string>

namespace vw::radar {

inline constexpr double kSpeedOfLightMps = 299792458.0;

enum class Band { kX, kS };  // X: 9.41 GHz (IMO marine radar), S: 3.05 GHz

struct RadarParameters {
  Band band = Band::kX;
  double antenna_height_m = 15.0;     // above the waterline / chart datum
  double rotation_period_s = 2.5;     // 1–6 s (IEC 62388: ≥ 20 rpm for HSC, typ. 24–30 rpm)
  double prf_hz = 1000.0;             // pulse repetition frequency
  double pulse_length_s = 250e-9;     // τ, 50 ns (inland) … 1200 ns (coastal)
  double antenna_length_m = 2.4;      // l_a, horizontal aperture of the slotted waveguide
  double vertical_beam_deg = 22.0;    // one-way −3 dB vertical beam width
  double side_lobe_level_db = -28.0;  // one-way side-lobe level relative to the main lobe
  double max_range_m = 10000.0;
  int range_cells = 1024;
  int video_bits = 8;        // CAT240 cell depth: 1, 2, 4 or 8
  int azimuths = 4096;       // spokes per revolution (ACP count)
  int rays_per_azimuth = 4;  // rays against the vessel scene per spoke
  double peak_power_w = 25000.0;
  double noise_figure_db = 5.0;
  double system_losses_db = 6.0;     // plumbing, radome, processing
  double gain_db = -3.0;             // receiver gain: noise mean at −3 dB; + shows weaker echoes
  double dynamic_range_db = 60.0;    // log video: noise floor … full scale
  double stc_range_m = 1500.0;       // sensitivity time control: R^-4 compensation inside this
  double stc_depth_db = 20.0;        // … at most this much (0 switches STC off)
  double ftc_time_constant_s = 0.0;  // fast time constant (differentiator); 0 = off
  double refraction_k =
      4.0 / 3.0;  // effective earth radius factor (k<1 sub-, k>4/3 super-refraction)

  // Derived.
  double frequency_hz() const { return band == Band::kX ? 9.41e9 : 3.05e9; }
  double wavelength_m() const { return kSpeedOfLightMps / frequency_hz(); }
  // c·τ/2: two echoes closer in range than this merge.
  double range_resolution_m() const { return kSpeedOfLightMps * pulse_length_s / 2.0; }
  // Θ = 1.2·λ/l_a (one-way −3 dB width of a uniformly illuminated aperture with taper).
  double horizontal_beam_rad() const { return 1.2 * wavelength_m() / antenna_length_m; }
  double vertical_beam_rad() const;
  // Cell duration in femtoseconds as sent in I240/041; cell_size_m() is exactly what it encodes.
  unsigned cell_duration_fs() const;
  double cell_size_m() const;
  // Antenna gain from the beam widths, G ≈ 4π·0.6 / (Θ_h·Θ_v) (aperture efficiency 0.6).
  double antenna_gain() const;
  // Receiver noise power k·T0·B·F with B = 1/τ (matched filter), watts.
  double noise_power_w() const;
  // Video counts per dB of the log video.
  double counts_per_db() const;
  double effective_earth_radius_m() const { return refraction_k * 6371000.0; }
};

// Reads a parameters object (every key optional; missing keys keep `base`), validates the
// result and throws core::ConfigError naming `file` and the JSON path of the bad value.
RadarParameters read_radar_parameters(const nlohmann::json& j, const std::string& file,
                                      const std::string& path, const RadarParameters& base = {});
// Throws core::ConfigError for impossible values (path names the object they came from).
void validate(const RadarParameters& p, const std::string& file, const std::string& path);

}  // namespace vw::radar
