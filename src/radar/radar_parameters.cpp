#include "radar/radar_parameters.h"

#include <cmath>

#include "core/angles.h"
#include "core/config_error.h"
#include "core/json_object_reader.h"

namespace vw::radar {

double RadarParameters::vertical_beam_rad() const { return core::deg_to_rad(vertical_beam_deg); }

unsigned RadarParameters::cell_duration_fs() const {
  const double cell_s = 2.0 * max_range_m / range_cells / kSpeedOfLightMps;
  return static_cast<unsigned>(std::llround(cell_s * 1e15));
}

double RadarParameters::cell_size_m() const {
  return static_cast<double>(cell_duration_fs()) * 1e-15 * kSpeedOfLightMps / 2.0;
}

double RadarParameters::antenna_gain() const {
  return 4.0 * core::kPi * 0.6 / (horizontal_beam_rad() * vertical_beam_rad());
}

double RadarParameters::noise_power_w() const {
  const double k_boltzmann = 1.380649e-23, t0_k = 290.0;
  return k_boltzmann * t0_k / pulse_length_s * std::pow(10.0, noise_figure_db / 10.0);
}

double RadarParameters::counts_per_db() const {
  return static_cast<double>((1 << video_bits) - 1) / dynamic_range_db;
}

namespace {
void check_range(const std::string& file, const std::string& at, double v, double lo, double hi,
                 const std::string& unit, const std::string& hint) {
  if (!(v >= lo && v <= hi)) {
    throw core::ConfigError(file, at,
                            "must be within " + std::to_string(lo) + "…" + std::to_string(hi) +
                                " " + unit + ", got " + std::to_string(v),
                            hint);
  }
}
}  // namespace

void validate(const RadarParameters& p, const std::string& file, const std::string& path) {
  auto at = [&](const char* k) { return path + "/" + k; };
  check_range(file, at("antenna_height_m"), p.antenna_height_m, 0.5, 1000.0, "m",
              "height of the antenna above the water");
  check_range(file, at("rotation_period_s"), p.rotation_period_s, 1.0, 6.0, "s",
              "marine radars turn at 10–60 rpm");
  check_range(file, at("prf_hz"), p.prf_hz, 100.0, 20000.0, "Hz", "typical 500–4000 Hz");
  check_range(file, at("pulse_length_ns"), p.pulse_length_s * 1e9, 50.0, 1200.0, "ns",
              "50 ns inland … 1200 ns coastal");
  check_range(file, at("antenna_length_m"), p.antenna_length_m, 0.3, 30.0, "m",
              "a zero-length antenna has no beam width");
  check_range(file, at("vertical_beam_deg"), p.vertical_beam_deg, 1.0, 60.0, "deg", "typ. 20–25°");
  check_range(file, at("side_lobe_level_db"), p.side_lobe_level_db, -60.0, -10.0, "dB",
              "one-way, relative to the main lobe");
  check_range(file, at("max_range_m"), p.max_range_m, 100.0, 200000.0, "m", "");
  if (p.range_cells < 16 || p.range_cells > 65536) {
    throw core::ConfigError(file, at("range_cells"),
                            "must be within 16…65536, got " + std::to_string(p.range_cells),
                            "marine radars have 512…8192 cells a spoke; beyond 65536 the spoke "
                            "outgrows a revolution buffer");
  }
  const double cell_s = 2.0 * p.max_range_m / p.range_cells / kSpeedOfLightMps;
  if (cell_s * 1e15 > 4294967295.0) {
    throw core::ConfigError(file, at("range_cells"), "cell longer than I240/041 can carry (643 m)",
                            "use more range cells or a shorter max_range_m");
  }
  if (p.video_bits != 1 && p.video_bits != 2 && p.video_bits != 4 && p.video_bits != 8) {
    throw core::ConfigError(file, at("video_bits"), "must be 1, 2, 4 or 8",
                            "CAT240 I240/048 resolutions we send");
  }
  if (p.azimuths < 256 || p.azimuths > 65536 || (p.azimuths & (p.azimuths - 1)) != 0) {
    throw core::ConfigError(file, at("azimuths"), "must be a power of two within 256…65536",
                            "ACP counts per revolution; 4096 is the usual");
  }
  if (static_cast<double>(p.azimuths) * p.range_cells > 67108864.0) {
    throw core::ConfigError(
        file, at("range_cells"),
        std::to_string(p.azimuths) + " azimuths × " + std::to_string(p.range_cells) +
            " cells exceed 2^26 cells a revolution",
        "the static echo cache holds one revolution; use fewer cells or azimuths");
  }
  if (p.rays_per_azimuth < 1 || p.rays_per_azimuth > 16) {
    throw core::ConfigError(file, at("rays_per_azimuth"), "must be within 1…16");
  }
  const double theta_deg = core::rad_to_deg(p.horizontal_beam_rad());
  if (!(theta_deg >= 0.1 && theta_deg <= 10.0)) {
    throw core::ConfigError(file, at("antenna_length_m"),
                            "gives a horizontal beam of " + std::to_string(theta_deg) + "°",
                            "Θ = 1.2·λ/l_a must be within 0.1…10°");
  }
  check_range(file, at("peak_power_w"), p.peak_power_w, 1.0, 1e7, "W", "");
  check_range(file, at("noise_figure_db"), p.noise_figure_db, 0.0, 20.0, "dB", "");
  check_range(file, at("system_losses_db"), p.system_losses_db, 0.0, 30.0, "dB", "");
  check_range(file, at("gain_db"), p.gain_db, -40.0, 40.0, "dB", "");
  check_range(file, at("dynamic_range_db"), p.dynamic_range_db, 10.0, 120.0, "dB", "");
  check_range(file, at("stc_range_m"), p.stc_range_m, 0.0, p.max_range_m, "m", "");
  check_range(file, at("stc_depth_db"), p.stc_depth_db, 0.0, 80.0, "dB", "");
  check_range(file, at("ftc_time_constant_us"), p.ftc_time_constant_s * 1e6, 0.0, 100.0, "µs", "");
  check_range(file, at("refraction_k"), p.refraction_k, 0.5, 100.0, "",
              "4/3 standard atmosphere; larger for superrefraction and ducting");
}

RadarParameters read_radar_parameters(const nlohmann::json& j, const std::string& file,
                                      const std::string& path, const RadarParameters& base) {
  RadarParameters p = base;
  core::ObjectReader r(j, file, path);
  const std::string band = r.text("band", p.band == Band::kX ? "X" : "S");
  if (band == "X")
    p.band = Band::kX;
  else if (band == "S")
    p.band = Band::kS;
  else
    r.fail(r.at("band"), "must be \"X\" or \"S\", got \"" + band + "\"");
  p.antenna_height_m = r.number("antenna_height_m", p.antenna_height_m);
  p.rotation_period_s = r.number("rotation_period_s", p.rotation_period_s);
  p.prf_hz = r.number("prf_hz", p.prf_hz);
  p.pulse_length_s = r.number("pulse_length_ns", p.pulse_length_s * 1e9) * 1e-9;
  p.antenna_length_m = r.number("antenna_length_m", p.antenna_length_m);
  p.vertical_beam_deg = r.number("vertical_beam_deg", p.vertical_beam_deg);
  p.side_lobe_level_db = r.number("side_lobe_level_db", p.side_lobe_level_db);
  p.max_range_m = r.number("max_range_m", p.max_range_m);
  auto integer = [&](const char* key, int fallback) {
    const double d = r.number(key, fallback);
    if (d != std::floor(d) || std::fabs(d) > 1e9) r.fail(r.at(key), "must be an integer");
    return static_cast<int>(d);
  };
  p.range_cells = integer("range_cells", p.range_cells);
  p.video_bits = integer("video_bits", p.video_bits);
  p.azimuths = integer("azimuths", p.azimuths);
  p.rays_per_azimuth = integer("rays_per_azimuth", p.rays_per_azimuth);
  p.peak_power_w = r.number("peak_power_w", p.peak_power_w);
  p.noise_figure_db = r.number("noise_figure_db", p.noise_figure_db);
  p.system_losses_db = r.number("system_losses_db", p.system_losses_db);
  p.gain_db = r.number("gain_db", p.gain_db);
  p.dynamic_range_db = r.number("dynamic_range_db", p.dynamic_range_db);
  p.stc_range_m = r.number("stc_range_m", p.stc_range_m);
  p.stc_depth_db = r.number("stc_depth_db", p.stc_depth_db);
  p.ftc_time_constant_s = r.number("ftc_time_constant_us", p.ftc_time_constant_s * 1e6) * 1e-6;
  p.refraction_k = r.number("refraction_k", p.refraction_k);
  r.reject_unknown_keys();
  validate(p, file, path);
  return p;
}

}  // namespace vw::radar
