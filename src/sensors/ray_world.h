#pragma once
// What the distance meters range against: other vessels' hulls (rectangles length × beam
// around the reference point, oriented by heading; refreshed every step) and static world
// line segments (quays, banks) from a small interface the chart world can implement. Both are
// bucketed in uniform grids so a ray only tests what lies near it; hulls the ray passes by
// are rejected by their bounding circle before their sides are tested.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/geodesy.h"
#include "sensors/box_grid.h"
#include "vessel/traffic_view.h"

namespace vw::sensors {

struct Segment {
  core::NetPoint a;
  core::NetPoint b;
};

class LineWorld {
 public:
  virtual ~LineWorld() = default;
  // Appends every segment that may cross the box [x0, x1] × [y0, y1] (more is allowed).
  virtual void segments_near(double x0, double y0, double x1, double y1,
                             std::vector<const Segment*>& out) const = 0;
};

// Distance along the ray o + t·d (d a unit vector) to the segment, if it crosses within [0, max].
std::optional<double> ray_segment(core::NetPoint o, double dx, double dy, const Segment& s,
                                  double max_t);

// Segments in a uniform grid (BoxGrid).
class SegmentGrid final : public LineWorld {
 public:
  explicit SegmentGrid(std::vector<Segment> segments, double cell_m = 50.0);
  void segments_near(double x0, double y0, double x1, double y1,
                     std::vector<const Segment*>& out) const override;
  std::size_t size() const { return segments_.size(); }

 private:
  std::vector<Segment> segments_;
  BoxGrid grid_;
};

class RayWorld {
 public:
  explicit RayWorld(const LineWorld* lines = nullptr, double hull_cell_m = 100.0)
      : lines_(lines), grid_(hull_cell_m) {}
  // Re-buckets the hulls of this step's vessels.
  void update(const vessel::TrafficView& view);
  // Nearest hit along the ray from `origin` with nautical bearing `bearing_rad`, up to
  // max_range_m, ignoring the hull of `exclude_id` (the sensor's own vessel).
  std::optional<double> cast(core::NetPoint origin, double bearing_rad, double max_range_m,
                             std::string_view exclude_id) const;

 private:
  struct Hull {
    std::string_view id;
    core::NetPoint centre;
    double radius_m = 0.0;  // half diagonal: every side lies within it
    Segment sides[4];
  };
  const LineWorld* lines_;
  std::vector<Hull> hulls_;
  std::vector<Box> boxes_;                   // update(): the hulls' bounding boxes
  BoxGrid grid_;                             // rebuilt every step
  mutable std::vector<std::uint32_t> seen_;  // per hull: the cast that last tested it
  mutable std::uint32_t cast_count_ = 0;
  mutable std::vector<const Segment*> scratch_;
};

}  // namespace vw::sensors
