#include "direction_finder/df_bearing_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vw::direction_finder {
namespace {
constexpr double kEarthMeanRadiusM = 6371008.8;
constexpr double kRad = std::numbers::pi / 180.0;

double wrap_360(double deg) {
  double w = std::fmod(deg, 360.0);
  if (w < 0) w += 360.0;
  return w >= 360.0 ? 0.0 : w;
}
}  // namespace

double true_bearing_deg(core::GeoPoint from, core::GeoPoint to) {
  const double p1 = from.lat_deg * kRad, p2 = to.lat_deg * kRad;
  const double dl = (to.lon_deg - from.lon_deg) * kRad;
  const double y = std::sin(dl) * std::cos(p2);
  const double x = std::cos(p1) * std::sin(p2) - std::sin(p1) * std::cos(p2) * std::cos(dl);
  return wrap_360(std::atan2(y, x) / kRad);
}

double great_circle_m(core::GeoPoint from, core::GeoPoint to) {
  const double p1 = from.lat_deg * kRad, p2 = to.lat_deg * kRad;
  const double dp = p2 - p1, dl = (to.lon_deg - from.lon_deg) * kRad;
  const double a = std::sin(dp / 2) * std::sin(dp / 2) +
                   std::cos(p1) * std::cos(p2) * std::sin(dl / 2) * std::sin(dl / 2);
  return 2.0 * kEarthMeanRadiusM * std::asin(std::min(1.0, std::sqrt(a)));
}

std::optional<DfBearing> measure_bearing(core::GeoPoint station, core::GeoPoint transmitter,
                                         double distance_to_land_m, const DfErrorModel& model,
                                         core::RandomStream& rng) {
  const double range = great_circle_m(station, transmitter);
  if (range > model.max_range_m) return std::nullopt;
  DfBearing b;
  b.range_m = range;
  b.true_bearing_deg = true_bearing_deg(station, transmitter);
  double multipath_sigma = 0.0;
  if (distance_to_land_m >= 0.0 && distance_to_land_m < model.multipath_land_m &&
      model.multipath_land_m > 0.0)
    multipath_sigma =
        model.multipath_sigma_deg * (1.0 - distance_to_land_m / model.multipath_land_m);
  b.sigma_deg = std::sqrt(model.sigma_deg * model.sigma_deg + multipath_sigma * multipath_sigma);
  const double noise = model.sigma_deg * rng.normal();
  const double multipath = multipath_sigma > 0.0 ? multipath_sigma * rng.normal() : 0.0;
  b.measured_bearing_deg = wrap_360(b.true_bearing_deg + model.bias_deg + noise + multipath);
  return b;
}

}  // namespace vw::direction_finder
