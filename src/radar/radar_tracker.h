#pragma once
// A tracker on one radar's plots (docs/radar-processing.md §4): constant-velocity Kalman
// filters in the net frame, χ² gating, global nearest neighbour association (an exact
// assignment with a cost for leaving a track without a plot), M-of-N initiation, deletion after
// K revolutions without a plot, track numbers that persist (1…4095, reused last).
#include <cstdint>
#include <utility>
#include <vector>

#include "radar/gated_assignment.h"
#include "radar/kalman_cv.h"
#include "radar/radar_processing_config.h"

namespace vw::radar {

struct RadarTrack {
  std::uint16_t number = 0;  // 1…4095 (I010/161)
  KalmanCv filter;
  double first_t_s = 0, last_update_t_s = 0;
  int hits = 0;
  bool confirmed = false;
  bool updated = false;                                // by the last batch of plots
  double plot_range_m = 0, plot_azimuth_true_rad = 0;  // the plot that updated it last
};

class RadarTracker {
 public:
  RadarTracker(const TrackerSettings& settings, double rotation_period_s);
  // One batch of plots (those of one simulation step, in time order): association, updates,
  // new tentative tracks. `ranges`/`azimuths` are the plots' polar values, kept for outputs.
  void process(const std::vector<PositionMeasurement>& plots, const std::vector<double>& ranges_m,
               const std::vector<double>& azimuths_true_rad);
  // Drops tracks that missed delete_misses revolutions and tentative ones that did not make M of
  // N by time t_s; returns the tracks that were confirmed when dropped (their last report).
  std::vector<RadarTrack> prune(double t_s);
  const std::vector<RadarTrack>& tracks() const { return tracks_; }
  std::uint64_t tracks_started() const { return started_; }
  std::uint64_t tracks_confirmed() const { return confirmed_; }

 private:
  std::uint16_t next_number();
  TrackerSettings s_;
  double period_s_;
  double q_;  // σ_a²
  std::vector<RadarTrack> tracks_;
  std::vector<char> number_in_use_;
  std::uint16_t last_number_ = 0;
  std::uint64_t started_ = 0, confirmed_ = 0;
  // Scratch of process(), kept between calls.
  std::vector<GatedPair> edges_;
  std::vector<double> no_plot_;
  std::vector<std::pair<double, int>> by_x_;  // plots by x
  GatedAssignment assignment_;
};

}  // namespace vw::radar
