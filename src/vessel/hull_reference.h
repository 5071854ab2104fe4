#pragma once
// SUMO places a vessel by the front of its hull (the bow); the model's reference point is
// midships. The two conversions, written once for every place that crosses that boundary.
#include <cmath>

#include "core/geodesy.h"
#include "vessel/vessel_state.h"
#include "vessel/vessel_type.h"

namespace vw::vessel {

// The bow of a vessel whose midships is at the state's position.
inline core::NetPoint bow_position(const VesselType& type, const VesselState& state) {
  const double half_m = 0.5 * type.length_m;
  return {state.x_m + half_m * std::sin(state.heading_rad),
          state.y_m + half_m * std::cos(state.heading_rad)};
}

// Midships of a vessel whose bow is at `bow`, heading `heading_rad`.
inline core::NetPoint midships_position(const VesselType& type, core::NetPoint bow,
                                        double heading_rad) {
  const double half_m = 0.5 * type.length_m;
  return {bow.x_m - half_m * std::sin(heading_rad), bow.y_m - half_m * std::cos(heading_rad)};
}

}  // namespace vw::vessel
