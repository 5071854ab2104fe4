#pragma once
// The grid convergence γ (core/geodesy.h) of a moving point, taken again (two PROJ calls) only
// when the point has left a radius around where it was last taken. γ changes by tan φ / R per
// metre across the grid: over 100 m less than 0.002° up to 60° latitude, so a 10 Hz compass on
// thousands of vessels does not pay two PROJ calls per sample.
#include "core/geodesy.h"

namespace vw::core {

class TrueNorthCache {
 public:
  explicit TrueNorthCache(double radius_m = 100.0) : radius_m_(radius_m) {}
  // γ at p for `georeference` (0 when it is null: a net without projection).
  double true_north_grid_rad(const NetGeoreference* georeference, NetPoint p);

 private:
  double radius_m_;
  bool taken_ = false;
  const NetGeoreference* taken_for_ = nullptr;
  NetPoint taken_at_;
  double gamma_rad_ = 0.0;
};

}  // namespace vw::core
