#pragma once
// The grid convergence γ (core/geodesy.h) across a net as a plane, γ0 + ∇γ·(p − centre),
// fitted by differences over ±10 km around the net's centre. γ grows as x·tan φ / R, so the
// plane leaves out terms of order x·y/R²: below 0.01° within 50 km of the centre. It turns
// directions given from true north for a whole net (a uniform wind, a current grid) into the
// grid where a field is sampled at every model sub-step, far too often for PROJ.
#include "core/geodesy.h"

namespace vw::core {

struct TrueNorthPlane {
  NetPoint centre;
  double gamma_rad = 0.0;  // at the centre
  double dgamma_dx_per_m = 0.0;
  double dgamma_dy_per_m = 0.0;

  static TrueNorthPlane around(const NetGeoreference& georeference, NetPoint centre);
  double true_north_grid_rad(double x_m, double y_m) const {
    return gamma_rad + dgamma_dx_per_m * (x_m - centre.x_m) + dgamma_dy_per_m * (y_m - centre.y_m);
  }
};

}  // namespace vw::core
