#include "sensors/local_geo_frame.h"

#include <cmath>

namespace vw::sensors {

core::GeoPoint LocalGeoFrame::to_geo(const core::NetGeoreference& geo, core::NetPoint p) {
  const double dx = p.x_m - anchor_.x_m, dy = p.y_m - anchor_.y_m;
  if (!anchored_ || anchored_to_ != &geo || dx * dx + dy * dy > radius_m_ * radius_m_) {
    // Central differences over ±radius around the new anchor.
    anchor_ = p;
    anchor_geo_ = geo.to_geo(p);
    const double h = radius_m_;
    const core::GeoPoint ex = geo.to_geo({p.x_m + h, p.y_m}), wx = geo.to_geo({p.x_m - h, p.y_m});
    const core::GeoPoint ny = geo.to_geo({p.x_m, p.y_m + h}), sy = geo.to_geo({p.x_m, p.y_m - h});
    dlat_dx_ = (ex.lat_deg - wx.lat_deg) / (2 * h);
    dlon_dx_ = (ex.lon_deg - wx.lon_deg) / (2 * h);
    dlat_dy_ = (ny.lat_deg - sy.lat_deg) / (2 * h);
    dlon_dy_ = (ny.lon_deg - sy.lon_deg) / (2 * h);
    anchored_ = true;
    anchored_to_ = &geo;
    return anchor_geo_;
  }
  return {anchor_geo_.lat_deg + dlat_dx_ * dx + dlat_dy_ * dy,
          anchor_geo_.lon_deg + dlon_dx_ * dx + dlon_dy_ * dy};
}

}  // namespace vw::sensors
