#pragma once
// Where the depth sounder gets the chart depth. A small interface: the scenario offers a
// constant depth, a cross-section profile around a waterway axis, and the depth areas of a
// chart world file (DIR/NAME.world.json of enc2sumo, through world::ChartDepth).
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/geodesy.h"
#include "core/interpolation.h"
#include "world/chart_depth.h"

namespace vw::sensors {

class DepthLookup {
 public:
  virtual ~DepthLookup() = default;
  // Charted depth (below the chart datum ≈ water line) at a point of the network frame;
  // nullopt where nothing is known (the sounder then reports no bottom).
  virtual std::optional<double> depth_m(core::NetPoint p) const = 0;
};

class ConstantDepth final : public DepthLookup {
 public:
  explicit ConstantDepth(double depth_m) : depth_m_(depth_m) {}
  std::optional<double> depth_m(core::NetPoint) const override { return depth_m_; }

 private:
  double depth_m_;
};

// Depth by distance from a polyline (the waterway axis): a table distance_m → depth_m,
// e.g. a trapezoid river bed {0: 6, 40: 6, 70: 1}. Beyond the table its last depth.
class AxisProfileDepth final : public DepthLookup {
 public:
  AxisProfileDepth(std::vector<core::NetPoint> axis, core::LinearTable depth_by_distance_m);
  std::optional<double> depth_m(core::NetPoint p) const override;
  double distance_to_axis_m(core::NetPoint p) const;

 private:
  std::vector<core::NetPoint> axis_;
  core::LinearTable profile_;
};

// The chart's depth area DRVAL1 (shallowest depth of the area); none on land or off the chart,
// negative where the area dries (the sounder then has no water below its transducer).
class ChartAreaDepth final : public DepthLookup {
 public:
  explicit ChartAreaDepth(const std::string& world_file) : chart_(world_file) {}
  std::optional<double> depth_m(core::NetPoint p) const override { return chart_.depth_m(p); }
  const world::ChartDepth& chart() const { return chart_; }

 private:
  world::ChartDepth chart_;
};

// Reads "depth": {"constant_m": 8}, {"axis": [[x, y], ...], "profile": [[d, depth], ...]} or
// {"chart": "DIR/NAME.world.json"} (relative to the scenario file `file`).
std::unique_ptr<DepthLookup> read_depth_lookup(const nlohmann::json& j, const std::string& file,
                                               const std::string& path);

}  // namespace vw::sensors
