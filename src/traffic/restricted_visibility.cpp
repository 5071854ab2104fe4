#include "traffic/restricted_visibility.h"

#include <algorithm>

#include "traffic/vessel_spacing.h"

namespace vw::traffic {

bool visibility_restricted(double visibility_m, const RestrictedVisibilitySettings& s) {
  return visibility_m < s.below_m;
}

double safe_speed_mps(const vessel::VesselType& type, double visibility_m, double free_speed_mps,
                      const RestrictedVisibilitySettings& s) {
  if (!visibility_restricted(visibility_m, s)) return free_speed_mps;
  const double stops_in_mps = stopping_speed_mps(type, s.stop_within_share * visibility_m, 1.0);
  return std::clamp(stops_in_mps, std::min(s.steerage_way_mps, free_speed_mps), free_speed_mps);
}

}  // namespace vw::traffic
