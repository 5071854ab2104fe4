#include "radar/plot_model.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"
#include "radar/plot_extractor.h"
#include "radar/radar_physics.h"
#include "radar/radar_viewshed.h"

namespace vw::radar {

using core::kPi;

namespace {

// Where a line of sight from the antenna along the unit (dx, dy) lies inside a rain cell centred
// at (cx, cy) from the antenna: along ± half_m; false when it misses the cell.
struct Chord {
  double along_m = 0, half_m = 0;
};
bool chord_through(double cx, double cy, double dx, double dy, double radius_m, Chord& c) {
  c.along_m = cx * dx + cy * dy;
  const double across2 = cx * cx + cy * cy - c.along_m * c.along_m;
  const double r2 = radius_m * radius_m;
  if (across2 >= r2) return false;
  c.half_m = std::sqrt(r2 - across2);
  return true;
}

}  // namespace

PlotModel::PlotModel(const ProcessingConfig& config, const RadarParameters& p,
                     std::shared_ptr<const StaticScene> world, double sea_state, std::uint64_t seed,
                     double start_t_s)
    : config_(config),
      p_(p),
      world_(std::move(world)),
      sea_state_(sea_state),
      random_(seed),
      start_t_s_(start_t_s),
      spike_random_(seed, "radar.model_spikes"),
      detection_(2 * config.cfar.training_cells),
      rain_random_(seed, "radar.model_rain") {
  signal_per_rcs_ = radar_equation_constant(p_) / p_.noise_power_w();
  resolution_m_ = std::max(p_.cell_size_m(), p_.range_resolution_m());
  const int k_main = main_lobe_half_width_spokes(p_);
  const std::vector<float> pattern = pattern_table(p_, k_main);
  footprint_rad_ = footprint_rad(pattern, p_.azimuths);
  spikes_ = std::make_unique<SeaSpikes>(p_, pattern, k_main, footprint_rad_, seed);
  // The CFAR's threshold per dB of clutter-to-noise, set for K clutter of shape ½.
  const TextureQuadrature design = texture_quadrature(kCfarDesignShape);
  for (double db = kCnrTableMinDb; db <= kCnrTableMaxDb; db += 1.0) {
    const double cnr = std::pow(10.0, db / 10.0);
    log_alpha_.push_back(
        std::log(detection_.threshold(held_false_alarm_probability(cnr), cnr, design)));
  }
  // Rain clutter over noise per unit η at range R: C·Θ_eff·θ_v·max(Δr, c·τ/2)/R² (as the video).
  rain_volume_ = signal_per_rcs_ * footprint_rad_ * p_.vertical_beam_rad() * resolution_m_;
  set_sea_state(sea_state);
}

double PlotModel::held_false_alarm_probability(double cnr) const {
  // From P_fa in noise to P_fa,c in clutter, geometrically by the clutter's share of the
  // interference (P_fa,c = 0: the threshold stays at P_fa's).
  const double pfa = config_.model.false_alarm_probability;
  const double pfa_c = config_.model.clutter_false_alarm_probability;
  if (pfa_c <= 0 || cnr <= 0) return pfa;
  const double share = cnr / (1.0 + cnr);
  return std::exp((1.0 - share) * std::log(pfa) + share * std::log(pfa_c));
}

double PlotModel::cfar_alpha(double cnr) const {
  const double db = cnr > 0 ? 10.0 * std::log10(cnr) : kCnrTableMinDb;
  const double u = std::clamp(db, kCnrTableMinDb, kCnrTableMaxDb) - kCnrTableMinDb;
  const auto i = std::min(static_cast<std::size_t>(u), log_alpha_.size() - 2);
  const double f = u - static_cast<double>(i);
  return std::exp(log_alpha_[i] + f * (log_alpha_[i + 1] - log_alpha_[i]));
}

double PlotModel::sea_shape(double range_m) const {
  // Ward's ν of the cell, looking across the swell (cos 2θ = 0: the middle of its look range).
  const double grazing =
      sea_grazing_rad(range_m, p_.antenna_height_m, p_.effective_earth_radius_m());
  return sea_clutter_shape(grazing, sea_clutter_patch_m2(range_m, footprint_rad_, p_), kPi / 4.0);
}

void PlotModel::set_rain(std::vector<RainCell> rain) {
  rain_.clear();
  for (const RainCell& c : rain) {
    if (c.rate_mm_h <= 0 || c.radius_m <= 0) continue;
    rain_.push_back({c.x_m, c.y_m, c.radius_m, rain_reflectivity_per_m(c.rate_mm_h, p_),
                     2.0 * rain_attenuation_db_per_km(c.rate_mm_h, p_) / 1000.0});
  }
}

PlotModel::Interference PlotModel::interference(double range_m, double grid_azimuth_rad) const {
  Interference at;
  const double sea = clutter_to_noise(range_m);
  double att_db = 0, eta = 0;
  if (!rain_.empty()) {
    const double dx = std::sin(grid_azimuth_rad), dy = std::cos(grid_azimuth_rad);
    const double tx = x_m_ + range_m * dx, ty = y_m_ + range_m * dy;
    for (const RainView& r : rain_) {
      // The chord of the line of sight through the cell, up to the target.
      Chord c;
      if (!chord_through(r.x_m - x_m_, r.y_m - y_m_, dx, dy, r.radius_m, c)) continue;
      const double t0 = std::max(0.0, c.along_m - c.half_m);
      const double t1 = std::min(range_m, c.along_m + c.half_m);
      if (t1 > t0) att_db += r.two_way_db_per_m * (t1 - t0);
      if ((tx - r.x_m) * (tx - r.x_m) + (ty - r.y_m) * (ty - r.y_m) < r.radius_m * r.radius_m)
        eta += r.eta_per_m;
    }
  }
  at.attenuation = att_db > 0 ? std::pow(10.0, -att_db / 10.0) : 1.0;
  const double sea_cnr = sea * at.attenuation;
  const double rain_cnr = eta * rain_volume_ / (range_m * range_m) * at.attenuation;
  at.cnr = sea_cnr + rain_cnr;
  if (at.cnr <= 0) return at;
  // Two independent textures: the sum's shape from its second moment, (C_s + C_r)² /
  // (C_s²/ν_s + C_r²/ν_r).
  const double nu_sea = sea_cnr > 0 ? sea_shape(range_m) : kSeaClutterShapeMax;
  at.shape =
      at.cnr * at.cnr / (sea_cnr * sea_cnr / nu_sea + rain_cnr * rain_cnr / kRainClutterShape);
  return at;
}

double PlotModel::detection(double snr, const Interference& at) const {
  return detection_.exceedance(cfar_alpha(at.cnr), snr * at.attenuation, at.cnr, at.shape);
}

void PlotModel::set_antenna(double x_m, double y_m, double true_north_grid_rad, int own_target) {
  x_m_ = x_m;
  y_m_ = y_m;
  gamma_rad_ = true_north_grid_rad;
  own_target_ = own_target;
}

double PlotModel::clutter_to_noise(double range_m) const {
  const double grazing =
      sea_grazing_rad(range_m, p_.antenna_height_m, p_.effective_earth_radius_m());
  if (grazing <= 0) return 0;
  const double area_m2 = sea_clutter_patch_m2(range_m, footprint_rad_, p_);  // as the video
  const double r2 = range_m * range_m;
  return signal_per_rcs_ * sea_clutter_sigma0(sea_state_, grazing, p_) * area_m2 / (r2 * r2);
}

void PlotModel::set_sea_state(double sea_state) {
  sea_state_ = sea_state;
  // Out to where the mean sea clutter falls below the noise (it falls with range beyond the
  // STC region): the cells where clutter makes false plots.
  clutter_range_m_ = 0;
  for (double r = resolution_m_; r <= p_.max_range_m; r += resolution_m_) {
    if (clutter_to_noise(r) >= 1.0) clutter_range_m_ = r;
  }
  // What the threshold lets through of the sea clutter beyond P_fa, per resolution cell out
  // to the clutter range, for Ward's ν of four look directions against the swell.
  const double kre = p_.effective_earth_radius_m();
  const double pfa = config_.model.false_alarm_probability;
  double held = 0, through = 0;
  clutter_false_cum_.clear();
  for (double r = resolution_m_; r <= clutter_range_m_; r += resolution_m_) {
    const double cnr = clutter_to_noise(r), alpha = cfar_alpha(cnr);
    const double grazing = sea_grazing_rad(r, p_.antenna_height_m, kre);
    const double patch = sea_clutter_patch_m2(r, footprint_rad_, p_);
    double cell = 0;
    for (const double look : {0.0, kPi / 8.0, kPi / 4.0, 3.0 * kPi / 8.0})
      cell += detection_.exceedance(alpha, 0.0, cnr, sea_clutter_shape(grazing, patch, look)) / 4;
    through += cell;
    held += held_false_alarm_probability(cnr);
    const double before = clutter_false_cum_.empty() ? 0.0 : clutter_false_cum_.back();
    clutter_false_cum_.push_back(before + std::max(0.0, cell - pfa));
  }
  shape_factor_ = held > 0 ? through / held : 1.0;
  clutter_false_per_scan_ = clutter_false_cum_.empty()
                                ? 0.0
                                : 2.0 * kPi / p_.horizontal_beam_rad() * clutter_false_cum_.back();
  // The mean clutter per cell as the video's (the spikes stand out of it).
  std::vector<float> sea_mean(static_cast<std::size_t>(p_.range_cells));
  for (std::size_t c = 0; c < sea_mean.size(); ++c)
    sea_mean[c] =
        static_cast<float>(clutter_to_noise((static_cast<double>(c) + 0.5) * p_.cell_size_m()));
  spikes_->set_weather(sea_state, sea_mean);
}

// Power over noise the spikes add to the CFAR's estimate at a vessel (at the sector's middle):
// all of it in the vessel's own resolution cell (they merge), its share of the training cells
// in the window.
double PlotModel::spike_interference(double range_m, double true_az_rad, double /*t_s*/) const {
  const double cell = p_.cell_size_m();
  const double window_m = (config_.cfar.guard_cells + config_.cfar.training_cells) * cell;
  const double half_beam = 0.5 * p_.horizontal_beam_rad();
  const double reach = window_m + SeaSpikes::kMaxDepthM + resolution_m_;
  double sum = 0;
  auto it = std::lower_bound(seen_.begin(), seen_.end(), range_m - reach,
                             [](const SpikeSeen& s, double r) { return s.range_m < r; });
  for (; it != seen_.end() && it->range_m <= range_m + reach; ++it) {
    const double dr = it->range_m - range_m;
    if (std::fabs(dr) > window_m + it->depth_m + resolution_m_) continue;
    if (std::fabs(core::wrap_pi(it->true_az_rad - true_az_rad)) > half_beam) continue;
    const double spike_cells = (it->depth_m + resolution_m_) / cell;
    sum += std::fabs(dr) < resolution_m_
               ? it->power
               : it->power * std::min(1.0, spike_cells / (2.0 * config_.cfar.training_cells));
  }
  return sum;
}

// A spike the beam sweeps is detected as a (false) plot with the P_d of its strength over the
// clutter of its cell.
void PlotModel::add_spike_plots(std::uint64_t first_spoke, std::uint64_t count, double t_s) {
  const auto azimuths = static_cast<std::uint64_t>(p_.azimuths);
  const double spoke_rad = 2.0 * kPi / p_.azimuths;
  const double sigma_r = plot_range_sigma_m(p_), sigma_a = plot_azimuth_sigma_rad(p_);
  for (const SeaSpike& s : alive_) {
    const double dx = s.x_m - x_m_, dy = s.y_m - y_m_;
    const double range = std::hypot(dx, dy);
    const double az = core::wrap_two_pi(std::atan2(dx, dy) - gamma_rad_);
    const auto in_revolution = static_cast<std::uint64_t>(az / spoke_rad) % azimuths;
    std::uint64_t spoke = first_spoke - first_spoke % azimuths + in_revolution;
    if (spoke < first_spoke) spoke += azimuths;
    if (spoke >= first_spoke + count) continue;
    const double draw = spike_random_.uniform();
    const double error_r = spike_random_.normal(), error_a = spike_random_.normal();
    const auto c = static_cast<std::uint32_t>(range / p_.cell_size_m());
    const double spike = spikes_->peak_power(s, c) * SeaSpikes::envelope(s, t_s);
    if (draw >= detection(spike, interference(range, az + gamma_rad_))) continue;
    sector_.push_back(
        false_plot(start_t_s_ + (static_cast<double>(spoke) + 0.5) / static_cast<double>(azimuths) *
                                    p_.rotation_period_s,
                   std::max(0.0, range + sigma_r * error_r),
                   core::wrap_two_pi(az + sigma_a * error_a), resolution_m_ + s.depth_m));
    ++spike_plots_;
  }
}

double PlotModel::detection_probability(double rcs_m2, double range_m) const {
  const double r2 = range_m * range_m;
  Interference at;
  at.cnr = clutter_to_noise(range_m);
  at.shape = sea_shape(range_m);
  return detection(signal_per_rcs_ * rcs_m2 / (r2 * r2), at);
}

double PlotModel::detection_probability_at(double rcs_m2, double x_m, double y_m) const {
  const double dx = x_m - x_m_, dy = y_m - y_m_, range = std::hypot(dx, dy);
  // No plot inside the first cells (as sweep): and no R⁻⁴ to take at the antenna.
  if (range < std::max(resolution_m_, config_.cluster.min_range_m)) return 0.0;
  const double r2 = range * range;
  return detection(signal_per_rcs_ * rcs_m2 / (r2 * r2), interference(range, std::atan2(dx, dy)));
}

double PlotModel::false_plots_per_scan() const {
  const double azimuth_cells = 2.0 * kPi / p_.horizontal_beam_rad();
  return azimuth_cells * config_.model.false_alarm_probability * p_.max_range_m / resolution_m_ +
         clutter_false_per_scan_;
}

void PlotModel::rain_chords(std::uint64_t first_spoke, std::uint64_t count,
                            std::vector<RainChord>& out) const {
  out.clear();
  if (rain_.empty()) return;
  const double spoke_rad = 2.0 * kPi / p_.azimuths;
  const double beams_per_spoke = spoke_rad / p_.horizontal_beam_rad();
  const double pfa = config_.model.false_alarm_probability;
  const double near_m = std::max(resolution_m_, clutter_range_m_);  // the sea's cells are counted
  for (const RainView& r : rain_) {
    const double cx = r.x_m - x_m_, cy = r.y_m - y_m_, d = std::hypot(cx, cy);
    if (d - r.radius_m > p_.max_range_m) continue;
    // Only the spokes within the cell's angular extent.
    const double centre = std::atan2(cx, cy) - gamma_rad_;
    const double half = d > r.radius_m ? std::asin(r.radius_m / d) : kPi;
    for (std::uint64_t k = 0; k < count; ++k) {
      const std::uint64_t spoke = first_spoke + k;
      const double az =
          (static_cast<double>(spoke % static_cast<std::uint64_t>(p_.azimuths)) + 0.5) * spoke_rad;
      if (std::fabs(core::wrap_pi(az - centre)) > half) continue;
      const double grid = az + gamma_rad_;
      Chord chord;
      if (!chord_through(cx, cy, std::sin(grid), std::cos(grid), r.radius_m, chord)) continue;
      const double t0 = std::max(near_m, chord.along_m - chord.half_m);
      const double t1 = std::min(p_.max_range_m, chord.along_m + chord.half_m);
      if (t1 <= t0) continue;
      // The rain's clutter (shape ½, the CFAR's design) at the chord's middle: the threshold
      // holds its P_fa there; what it holds beyond the noise's P_fa is the rain's.
      const double mid = 0.5 * (t0 + t1);
      const double cnr = r.eta_per_m * rain_volume_ / (mid * mid);
      const double excess = std::max(0.0, held_false_alarm_probability(cnr) - pfa);
      out.push_back({spoke, t0, t1, excess * (t1 - t0) / resolution_m_ * beams_per_spoke});
    }
  }
}

double PlotModel::rain_false_plots_per_scan() const {
  std::vector<RainChord> chords;
  rain_chords(0, static_cast<std::uint64_t>(p_.azimuths), chords);
  double sum = 0;
  for (const RainChord& c : chords) sum += c.mean;
  return sum;
}

RadarPlot PlotModel::false_plot(double t_s, double range_m, double azimuth_true_rad,
                                double range_extent_m) const {
  RadarPlot plot;
  plot.t_s = t_s;
  plot.range_m = range_m;
  plot.azimuth_true_rad = azimuth_true_rad;
  plot.range_extent_m = range_extent_m;
  plot.azimuth_extent_rad = p_.horizontal_beam_rad();
  plot.sigma_range_m = plot_range_sigma_m(p_);
  plot.sigma_azimuth_rad = plot_azimuth_sigma_rad(p_);
  plot.false_alarm = true;
  return plot;
}

void PlotModel::add_rain_plots(std::uint64_t first_spoke, std::uint64_t count) {
  rain_chords(first_spoke, count, chords_);
  if (chords_.empty()) return;
  double total = 0;
  for (RainChord& c : chords_) c.mean = total += c.mean;  // cumulative
  const int k = poisson(total, rain_random_);
  const auto azimuths = static_cast<std::uint64_t>(p_.azimuths);
  const double spoke_rad = 2.0 * kPi / p_.azimuths;
  for (int n = 0; n < k; ++n) {
    const double u = rain_random_.uniform() * total;
    const auto it = std::upper_bound(chords_.begin(), chords_.end(), u,
                                     [](double v, const RainChord& c) { return v < c.mean; });
    const RainChord& c = it == chords_.end() ? chords_.back() : *it;
    const double range_m = rain_random_.uniform(c.t0_m, c.t1_m);  // drawn before the azimuth
    const double azimuth_true_rad = core::wrap_two_pi(
        (static_cast<double>(c.spoke % azimuths) + rain_random_.uniform()) * spoke_rad);
    sector_.push_back(false_plot(start_t_s_ + (static_cast<double>(c.spoke) + 0.5) /
                                                  static_cast<double>(azimuths) *
                                                  p_.rotation_period_s,
                                 range_m, azimuth_true_rad, resolution_m_));
    ++rain_plots_;
  }
}

bool PlotModel::visible(double range_m, double grid_azimuth_rad, double height_m) {
  return in_viewshed(world_.get(), p_, x_m_, y_m_, grid_azimuth_rad, range_m, height_m, hits_);
}

int PlotModel::poisson(double mean, core::RandomStream& random) {
  if (mean <= 0) return 0;
  if (mean > 50) {
    return std::max(0, static_cast<int>(std::lround(mean + std::sqrt(mean) * random.normal())));
  }
  const double limit = std::exp(-mean);  // Knuth: multiply uniforms until below e^−λ
  int k = 0;
  for (double prod = random.uniform(); prod > limit; prod *= random.uniform()) ++k;
  return k;
}

void PlotModel::sweep(std::uint64_t first_spoke, std::uint64_t count,
                      const std::vector<ModelTarget>& targets, double t_s,
                      std::vector<RadarPlot>& out) {
  if (count == 0) return;
  const auto azimuths = static_cast<std::uint64_t>(p_.azimuths);
  const double spoke_rad = 2.0 * kPi / p_.azimuths;
  const double sigma_r = plot_range_sigma_m(p_), sigma_a = plot_azimuth_sigma_rad(p_);
  auto spoke_time = [&](double spoke) {
    return start_t_s_ + spoke / static_cast<double>(azimuths) * p_.rotation_period_s;
  };
  sector_.clear();
  // The spikes alive at the middle of the sector's sweep.
  const double t_mid =
      spoke_time(static_cast<double>(first_spoke) + 0.5 * static_cast<double>(count));
  spikes_->alive(x_m_, y_m_, std::min(spikes_->reach_m(), p_.max_range_m), t_mid, alive_);
  seen_.clear();
  for (const SeaSpike& sp : alive_) {
    const double dx = sp.x_m - x_m_, dy = sp.y_m - y_m_, r = std::hypot(dx, dy);
    const auto c = static_cast<std::uint32_t>(r / p_.cell_size_m());
    seen_.push_back({r, core::wrap_two_pi(std::atan2(dx, dy) - gamma_rad_),
                     spikes_->peak_power(sp, c) * SeaSpikes::envelope(sp, t_mid), sp.depth_m});
  }
  std::sort(seen_.begin(), seen_.end(),
            [](const SpikeSeen& a, const SpikeSeen& b) { return a.range_m < b.range_m; });
  for (std::size_t i = 0; i < targets.size(); ++i) {
    if (static_cast<int>(i) == own_target_) continue;
    const ModelTarget& g = targets[i];
    double dx = g.x_m - x_m_, dy = g.y_m - y_m_;
    double range = std::hypot(dx, dy);
    if (range < std::max(resolution_m_, config_.cluster.min_range_m) || range > p_.max_range_m)
      continue;
    double true_az = core::wrap_two_pi(std::atan2(dx, dy) - gamma_rad_);
    const auto in_revolution = static_cast<std::uint64_t>(true_az / spoke_rad) % azimuths;
    std::uint64_t spoke = first_spoke - first_spoke % azimuths + in_revolution;
    if (spoke < first_spoke) spoke += azimuths;
    if (spoke >= first_spoke + count) continue;
    // Where the target was when the beam crossed it.
    const double t = spoke_time(static_cast<double>(spoke) + 0.5);
    dx -= g.vx_mps * (t_s - t);
    dy -= g.vy_mps * (t_s - t);
    range = std::hypot(dx, dy);
    true_az = core::wrap_two_pi(std::atan2(dx, dy) - gamma_rad_);
    const double draw = random_.uniform();  // drawn for every target swept: the stream stays
    const double error_r = random_.normal(), error_a = random_.normal();  // aligned
    if (!visible(range, true_az + gamma_rad_, g.height_m)) {
      ++hidden_;
      continue;
    }
    const double r4 = range * range * range * range;
    // Spikes in the cell or its training window: power the CFAR sees as noise.
    const double spikes = 1.0 + spike_interference(range, true_az, t);
    Interference at = interference(range, true_az + gamma_rad_);
    at.cnr /= spikes;
    if (draw >= detection(signal_per_rcs_ * g.rcs_m2 / r4 / spikes, at)) continue;
    RadarPlot plot;
    plot.t_s = t;
    plot.range_m = std::max(0.0, range + sigma_r * error_r);
    plot.azimuth_true_rad = core::wrap_two_pi(true_az + sigma_a * error_a);
    const double r2 = range * range;
    plot.peak_db = 10.0 * std::log10(signal_per_rcs_ * g.rcs_m2 / (r2 * r2));
    plot.range_extent_m = resolution_m_;
    plot.azimuth_extent_rad = p_.horizontal_beam_rad();
    plot.sigma_range_m = sigma_r;
    plot.sigma_azimuth_rad = sigma_a;
    sector_.push_back(plot);
  }
  // False plots: noise over the whole coverage, clutter inside the clutter range.
  const double fraction = static_cast<double>(count) / static_cast<double>(azimuths);
  const double azimuth_cells = 2.0 * kPi / p_.horizontal_beam_rad();
  const double noise_mean = fraction * azimuth_cells * config_.model.false_alarm_probability *
                            p_.max_range_m / resolution_m_;
  const double clutter_mean = fraction * clutter_false_per_scan_;
  for (const bool clutter : {false, true}) {
    const int k = poisson(clutter ? clutter_mean : noise_mean, random_);
    for (int n = 0; n < k; ++n) {
      const double spoke =
          static_cast<double>(first_spoke) + random_.uniform() * static_cast<double>(count);
      const double revolutions = spoke / static_cast<double>(azimuths);
      double range_m = 0;
      if (clutter && !clutter_false_cum_.empty()) {
        // The cell from the clutter's own false-alarm profile (denser near the radar).
        const double u = random_.uniform() * clutter_false_cum_.back();
        const auto c = static_cast<double>(
            std::upper_bound(clutter_false_cum_.begin(), clutter_false_cum_.end(), u) -
            clutter_false_cum_.begin());
        range_m = (c + random_.uniform()) * resolution_m_ + 0.5 * resolution_m_;
      } else {
        range_m = random_.uniform(resolution_m_, std::max(resolution_m_, p_.max_range_m));
      }
      sector_.push_back(false_plot(spoke_time(spoke), range_m,
                                   (revolutions - std::floor(revolutions)) * 2.0 * kPi,
                                   resolution_m_));
    }
  }
  add_spike_plots(first_spoke, count, t_mid);
  add_rain_plots(first_spoke, count);
  std::stable_sort(sector_.begin(), sector_.end(),
                   [](const RadarPlot& a, const RadarPlot& b) { return a.t_s < b.t_s; });
  for (RadarPlot& plot : sector_) {
    const double grid = plot.azimuth_true_rad + gamma_rad_;
    plot.x_m = x_m_ + plot.range_m * std::sin(grid);
    plot.y_m = y_m_ + plot.range_m * std::cos(grid);
    out.push_back(plot);
  }
}

}  // namespace vw::radar
