#pragma once
// A river current: flow parallel to the waterway axis, its magnitude interpolated over river
// kilometre from measurements, full in the fairway and falling to zero at the banks.
//
// Cross profile (distance n from the axis, fairway half-width F, bank distance B):
//   f(n) = 1                          for n ≤ F
//   f(n) = ((B − n) / (B − F))^p      for F < n < B     (p: bank_exponent, default 1/7)
//   f(n) = 0                          for n ≥ B
// The 1/7 power law is the classic turbulent wall profile (Prandtl; Chen 1991, J. Hydraul.
// Eng. 117(3)), applied here across the channel from the bank. See docs/vessel-model.md.
#include <cstdint>
#include <utility>
#include <vector>

#include "core/interpolation.h"
#include "world/environment.h"

namespace vw::world {

struct RiverCurrentSettings {
  // Waterway axis in the network frame (east, north in m), from upstream to downstream:
  // the water flows in the order of the points.
  std::vector<std::pair<double, double>> axis_m;
  // River kilometre at each axis point (strictly increasing or strictly decreasing).
  std::vector<double> axis_km;
  // Measured surface speed in the fairway (m/s) over river kilometre.
  core::LinearTable speed_mps_by_km;
  double fairway_half_width_m = 50.0;  // F: full speed up to this distance from the axis
  double bank_distance_m = 100.0;      // B: zero speed from here on (the bank)
  double bank_exponent = 1.0 / 7.0;    // p
};

// Where a point lies relative to the axis: the basis of the river field, tested on its own.
struct AxisLocation {
  double km = 0.0;         // river kilometre of the closest axis point
  double offset_m = 0.0;   // distance from the axis (perpendicular to the axis line past its ends)
  double east_unit = 0.0;  // downstream direction of the axis there
  double north_unit = 1.0;
};

class RiverCurrentField final : public FlowField {
 public:
  // Throws std::invalid_argument on inconsistent settings (the JSON reader checks first).
  explicit RiverCurrentField(RiverCurrentSettings settings);
  FlowVector at(double x_m, double y_m, double t_s) const override;

  // The closest axis segment (ordinary polyline distance); past the first or last point the
  // offset is measured from the axis line extended straight, so the flow does not fade there.
  AxisLocation locate(double x_m, double y_m) const;
  // f(n) of the cross profile.
  double cross_profile(double offset_m) const;

 private:
  AxisLocation location_on(std::size_t segment, double x_m, double y_m) const;
  double clamped_distance2(std::size_t segment, double x_m, double y_m) const;

  RiverCurrentSettings s_;
  // Bucket grid over the axis: each cell lists the segments within bank_distance of it, so a
  // point in the water looks at a few segments instead of all (benchmark: model_bench).
  double cell_m_ = 0.0;
  double min_x_ = 0.0, min_y_ = 0.0;
  long columns_ = 0, rows_ = 0;
  std::vector<std::vector<std::uint32_t>> cells_;
};

}  // namespace vw::world
