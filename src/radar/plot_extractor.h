#pragma once
// Plot extraction from polar video (docs/radar-processing.md §2): each spoke goes through the
// CFAR detector; runs of detected cells on a spoke are joined to the clusters of the previous
// spoke they touch in range (a run touching two clusters merges them); a cluster no spoke
// extended is closed into a plot: amplitude-weighted centroid (linear power), range and
// azimuth extent. Spokes come in order, across revolutions (a target on spoke 0 stays whole).
#include <cstdint>
#include <vector>

#include "radar/cfar_detector.h"
#include "radar/radar_parameters.h"
#include "radar/radar_plot.h"
#include "radar/radar_processing_config.h"

namespace vw::radar {

// Measurement σ of a plot: range σ_r = Δ/√12 with Δ = max(cell, c·τ/2); azimuth σ_a = Θ/√12
// (the beam width, uniform): the resolution of the radar.
double plot_range_sigma_m(const RadarParameters& p);
double plot_azimuth_sigma_rad(const RadarParameters& p);

class PlotExtractor {
 public:
  // `start_t_s`: simulation time at which spoke 0 of revolution 0 began.
  PlotExtractor(const ProcessingConfig& config, const RadarParameters& p, double start_t_s);
  // Where the antenna is (net frame) and γ there: applies to plots closed from now on.
  void set_antenna(double x_m, double y_m, double true_north_grid_rad);
  // Spoke number `spoke` counted from the start (revolution × azimuths + spoke in revolution);
  // its `blanked` cells count as 0 (the land mask).
  void add_spoke(std::uint64_t spoke, const std::uint8_t* counts, std::vector<RadarPlot>& out,
                 std::span<const CellRun> blanked = {});
  // Closes every open cluster (end of the run).
  void flush(std::vector<RadarPlot>& out);
  std::uint64_t detected_cells() const { return detected_cells_; }
  std::uint64_t dropped_clusters() const { return dropped_clusters_; }

 private:
  struct Cluster {
    double weight = 0, weighted_cell = 0, weighted_spoke = 0;
    int cells = 0, cell_lo = 0, cell_hi = 0;
    std::uint64_t first_spoke = 0, last_spoke = 0;
    int last_lo = 0, last_hi = -1;  // its cells on last_spoke
    int prev_lo = 0, prev_hi = -1;  // its cells on last_spoke − 1 (empty when none)
    PeakRatio peak;                 // its dB value taken once, when it closes as a plot
    bool open = true;
  };
  struct Run {
    int lo, hi;
    double weight, weighted_cell;
    PeakRatio peak;
  };
  void close(Cluster& c, std::vector<RadarPlot>& out);
  static void absorb(Cluster& into, Cluster& from, std::uint64_t spoke);
  ProcessingConfig config_;
  RadarParameters p_;
  double start_t_s_;
  double x_m_ = 0, y_m_ = 0, gamma_rad_ = 0;
  CfarDetector cfar_;
  std::vector<CellDetection> detections_;
  std::vector<Run> runs_;
  std::vector<Cluster> clusters_;
  struct Interval {  // a cluster's cells on the previous spoke
    int lo, hi;
    std::size_t cluster;
  };
  std::vector<std::size_t> touching_;
  std::vector<Interval> previous_;          // by lo
  std::vector<std::size_t> active_;         // into previous_: may touch the current run
  std::vector<std::size_t> absorbed_into_;  // per cluster, while a spoke joins them
  std::uint64_t detected_cells_ = 0, dropped_clusters_ = 0;
};

}  // namespace vw::radar
