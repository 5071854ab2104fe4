#pragma once
// Known fixed targets of one radar (docs/radar-processing.md §2b): the charted point objects of
// the world file (buoys, beacons, lights, piles, platforms) within its range, as a VTS plot
// extractor's fixed-target map. A plot inside the window of such an object is dropped before
// tracking, so that aids to navigation, which are real echoes, do not become steady tracks. The
// window is the object's echo (from the object to c·τ/2 behind it in range) widened by margin_m
// in range and by azimuth_margin_beams × Θ each side in azimuth.
#include <cstdint>
#include <vector>

#include "radar/radar_parameters.h"
#include "radar/radar_processing_config.h"
#include "radar/radar_world.h"

namespace vw::radar {

class FixedTargetMask {
 public:
  FixedTargetMask(const FixedTargetSettings& settings, const RadarParameters& p);
  // The antenna is at (x_m, y_m) of the net frame with γ there: takes the objects' polar
  // positions on the first call and again once the antenna is more than margin_m / 2 from where
  // they were last taken (a ship radar).
  void place(const RadarWorld& world, double x_m, double y_m, double true_north_grid_rad);
  // Whether a plot at range_m and true azimuth lies in the window of a charted object.
  bool masked(double range_m, double azimuth_true_rad) const;
  // Charted objects within the radar's range at the last placement.
  std::size_t objects() const { return objects_.size(); }

 private:
  struct Polar {
    double azimuth_true_rad, range_m;
  };
  FixedTargetSettings s_;
  double max_range_m_, echo_length_m_, azimuth_window_rad_;
  double x_m_ = 0, y_m_ = 0;
  bool placed_ = false;
  std::vector<Polar> objects_;  // sorted by azimuth
};

}  // namespace vw::radar
