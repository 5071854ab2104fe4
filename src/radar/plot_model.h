#pragma once
// Plots drawn from the truth without rendering video (`model` mode, docs/radar-processing.md
// §3). As the antenna sweeps past a vessel it is detected with the probability of a Swerling I
// target behind a CA-CFAR in K-distributed clutter plus noise (k_clutter_detection.h), its
// signal from the radar equation, its clutter the mean sea clutter of its range cell (the same
// σ0 and patch as the video's, radar_physics.h) of Ward's shape ν, plus the rain's volume
// clutter where it lies in a rain cell; the two-way attenuation through the rain cells on its
// line of sight lowers signal and sea clutter. The CFAR's threshold is set for K clutter of
// shape ½ to hold a false-alarm probability that goes from P_fa in noise to the clutter's
// P_fa,c as the clutter takes over. Hidden below the radar horizon or behind the static world
// (the viewshed of docs/radar.md §3) it is not. The plot lies off the truth by normal errors
// of the plot σ (plot_extractor.h). False plots come as a Poisson number per swept sector: P_fa
// per resolution cell over the coverage, plus, per cell of sea clutter and of rain, what that
// threshold lets through of the clutter's true ν beyond P_fa. The sea spikes of the video
// (sea_spikes.h) are drawn too: a spike the beam sweeps is a false plot with the P_d of its
// strength, and it raises the CFAR threshold of a vessel in its training window.
#include <cstdint>
#include <memory>
#include <vector>

#include "core/random_stream.h"
#include "radar/k_clutter_detection.h"
#include "radar/radar_parameters.h"
#include "radar/radar_physics.h"
#include "radar/radar_plot.h"
#include "radar/radar_processing_config.h"
#include "radar/radar_scene.h"
#include "radar/radar_video.h"
#include "radar/sea_spikes.h"

namespace vw::radar {

struct ModelTarget {
  double x_m = 0, y_m = 0;        // net frame, at the step's time
  double vx_mps = 0, vy_mps = 0;  // net frame
  double height_m = 0;            // its top above the water
  double rcs_m2 = 1;
};

class PlotModel {
 public:
  // The K shape the CFAR's threshold is set for (spiky low-grazing sea clutter; the rain's).
  static constexpr double kCfarDesignShape = 0.5;
  PlotModel(const ProcessingConfig& config, const RadarParameters& p,
            std::shared_ptr<const StaticScene> world, double sea_state, std::uint64_t seed,
            double start_t_s);
  void set_antenna(double x_m, double y_m, double true_north_grid_rad, int own_target = -1);
  void set_sea_state(double sea_state);
  // The rain cells of the weather (net frame), as the video's.
  void set_rain(std::vector<RainCell> rain);
  // Spokes [first_spoke, first_spoke + count) (counted from the start) were swept; targets as
  // at `t_s`. Appends the plots of the sector in order of their spoke.
  void sweep(std::uint64_t first_spoke, std::uint64_t count,
             const std::vector<ModelTarget>& targets, double t_s, std::vector<RadarPlot>& out);
  // Probability of detection of σ at a range, sea clutter included (no viewshed, no rain).
  double detection_probability(double rcs_m2, double range_m) const;
  // … of σ at (x, y) of the net frame: sea clutter, rain attenuation and rain clutter.
  double detection_probability_at(double rcs_m2, double x_m, double y_m) const;
  // The CFAR's threshold over its training mean where the clutter stands `cnr` over the noise,
  // and the false-alarm probability it holds there (for K clutter of shape ½).
  double cfar_alpha(double cnr) const;
  double held_false_alarm_probability(double cnr) const;
  double sea_state() const { return sea_state_; }
  double clutter_range_m() const { return clutter_range_m_; }
  double false_plots_per_scan() const;
  // Mean over the clutter range and the look directions of P_K(ν, α)/P_K(½, α), α the CFAR
  // threshold: the factor on clutter_false_alarm_probability.
  double clutter_shape_factor() const { return shape_factor_; }
  std::uint64_t spike_plots() const { return spike_plots_; }
  std::uint64_t rain_plots() const { return rain_plots_; }
  // Mean false plots per scan inside the rain cells (beyond the sea clutter), for the antenna
  // as placed.
  double rain_false_plots_per_scan() const;
  std::uint64_t hidden() const { return hidden_; }

 private:
  bool visible(double range_m, double grid_azimuth_rad, double height_m);
  double clutter_to_noise(double range_m) const;
  double sea_shape(double range_m) const;
  // What a target at range and grid azimuth sees: two-way rain attenuation of its echo and of
  // the sea clutter, clutter (sea and rain) over noise and its shape.
  struct Interference {
    double attenuation = 1, cnr = 0, shape = kSeaClutterShapeMax;
  };
  Interference interference(double range_m, double grid_azimuth_rad) const;
  double detection(double snr, const Interference& at) const;
  // A false plot (noise, clutter, spike or rain) with the plot errors' sigmas of a target's.
  RadarPlot false_plot(double t_s, double range_m, double azimuth_true_rad,
                       double range_extent_m) const;
  // Rain: false plots of the sector [first_spoke, first_spoke + count).
  void add_rain_plots(std::uint64_t first_spoke, std::uint64_t count);
  struct RainView {
    double x_m, y_m, radius_m;
    double eta_per_m, two_way_db_per_m;
  };
  // Where the spokes of a sector cross the rain beyond the sea clutter, with the mean number
  // of false plots there (each spoke stands for Δφ/Θ of a beam).
  struct RainChord {
    std::uint64_t spoke;
    double t0_m, t1_m, mean;
  };
  void rain_chords(std::uint64_t first_spoke, std::uint64_t count,
                   std::vector<RainChord>& out) const;
  std::vector<RainChord> chords_;
  static int poisson(double mean, core::RandomStream& random);
  ProcessingConfig config_;
  RadarParameters p_;
  std::shared_ptr<const StaticScene> world_;
  double sea_state_;
  core::RandomStream random_;
  double start_t_s_;
  double x_m_ = 0, y_m_ = 0, gamma_rad_ = 0;
  int own_target_ = -1;
  double signal_per_rcs_ = 0;  // P_r/N of 1 m² at 1 m (× σ / R⁴)
  double resolution_m_ = 0, clutter_range_m_ = 0;
  double footprint_rad_ = 0;  // Θ_eff of the sea clutter patch (main lobe), as the video's
  double spike_interference(double range_m, double true_az_rad, double t_s) const;
  void add_spike_plots(std::uint64_t first_spoke, std::uint64_t count, double t_s);
  std::unique_ptr<SeaSpikes> spikes_;
  core::RandomStream spike_random_;  // draws of the spikes apart: the targets' stay aligned
  std::vector<SeaSpike> alive_;      // spikes alive in the swept sector
  struct SpikeSeen {
    double range_m, true_az_rad, power, depth_m;  // power over noise at the sector's middle
  };
  std::vector<SpikeSeen> seen_;  // alive_ seen from the antenna, by range
  double shape_factor_ = 1;
  KClutterDetection detection_;
  static constexpr double kCnrTableMinDb = -40, kCnrTableMaxDb = 80;  // 1 dB apart
  std::vector<double> log_alpha_;                                     // ln α per dB of CNR
  double rain_volume_ = 0;  // rain clutter over noise per unit η, × R²
  std::vector<RainView> rain_;
  core::RandomStream rain_random_;
  std::vector<double> clutter_false_cum_;  // cumulative excess P_fa per resolution cell
  double clutter_false_per_scan_ = 0;
  std::uint64_t spike_plots_ = 0, rain_plots_ = 0;
  std::vector<RayHit> hits_;
  std::vector<RadarPlot> sector_;
  std::uint64_t hidden_ = 0;
};

}  // namespace vw::radar
