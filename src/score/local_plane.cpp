#include "score/local_plane.h"

#include <cmath>
#include <numbers>

namespace vw::score {
namespace {
constexpr double kEarthMeanRadiusM = 6371008.8;
}

LocalPlane::LocalPlane(core::GeoPoint reference) : reference_(reference) {
  metres_per_deg_lat_ = kEarthMeanRadiusM * std::numbers::pi / 180.0;
  metres_per_deg_lon_ =
      metres_per_deg_lat_ * std::cos(reference.lat_deg * std::numbers::pi / 180.0);
}

void LocalPlane::to_plane(double lat_deg, double lon_deg, double& x_m, double& y_m) const {
  double dlon = lon_deg - reference_.lon_deg;
  if (dlon > 180.0) dlon -= 360.0;
  if (dlon < -180.0) dlon += 360.0;
  x_m = dlon * metres_per_deg_lon_;
  y_m = (lat_deg - reference_.lat_deg) * metres_per_deg_lat_;
}

core::GeoPoint LocalPlane::to_geo(double x_m, double y_m) const {
  return {reference_.lat_deg + y_m / metres_per_deg_lat_,
          reference_.lon_deg + x_m / metres_per_deg_lon_};
}

}  // namespace vw::score
