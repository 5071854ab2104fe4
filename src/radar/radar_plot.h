#pragma once
// A radar plot: one detected target at one scan, in the radar's polar frame (azimuth from true
// north at the antenna) and in the net frame, with its extent and measurement σ.
#include <cstdint>

namespace vw::radar {

struct RadarPlot {
  double t_s = 0;               // simulation time of the centroid's spoke
  double range_m = 0;           // centroid, cell centres
  double azimuth_true_rad = 0;  // centroid, from true north, [0, 2π)
  double range_extent_m = 0;    // first to last detected cell, cell centres, + one cell
  double azimuth_extent_rad = 0;
  double peak_db = 0;       // video: peak over the CFAR mean (dB); model: SNR (dB)
  int cells = 0;            // detected cells (model: 0)
  double x_m = 0, y_m = 0;  // net frame
  double sigma_range_m = 0, sigma_azimuth_rad = 0;
  bool false_alarm = false;  // model mode only: drawn from the false-alarm statistics
};

}  // namespace vw::radar
