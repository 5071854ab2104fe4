#pragma once
// A local east/north plane in metres around a reference point (equirectangular on a sphere of
// the WGS-84 mean radius). Scoring distances are tens to hundreds of metres inside an area of a
// few tens of kilometres, where this plane's scale error stays below 0.1 %.
#include "core/geodesy.h"

namespace vw::score {

class LocalPlane {
 public:
  explicit LocalPlane(core::GeoPoint reference);
  // Metres east and north of the reference.
  void to_plane(double lat_deg, double lon_deg, double& x_m, double& y_m) const;
  core::GeoPoint to_geo(double x_m, double y_m) const;

 private:
  core::GeoPoint reference_;
  double metres_per_deg_lat_ = 0.0;
  double metres_per_deg_lon_ = 0.0;
};

}  // namespace vw::score
