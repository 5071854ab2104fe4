#pragma once
// What the distance meters range against: other vessels' hulls (rectangles length × beam
// around the reference point, oriented by heading; refreshed every step) and static world
// line segments (quays, banks) from a small interface the chart world can implement. Both are
// bucketed in uniform grids so a ray only tests what lies near it.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>  // SegmentGrid
#include <vector>

#include "core/geodesy.h"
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
  virtual void segments_near(double x0, double y0, double x1, double y1, std::vector<const Segment*>& out) const = 0;
};

// Distance along the ray o + t·d (d a unit vector) to the segment, if it crosses within [0, max].
std::optional<double> ray_segment(core::NetPoint o, double dx, double dy, const Segment& s, double max_t);

// Segments in a uniform grid.
class SegmentGrid final : public LineWorld {
 public:
  explicit SegmentGrid(std::vector<Segment> segments, double cell_m = 50.0);
  void segments_near(double x0, double y0, double x1, double y1, std::vector<const Segment*>& out) const override;
  std::size_t size() const { return segments_.size(); }

 private:
  std::int64_t key(std::int64_t i, std::int64_t j) const { return (i << 32) ^ (j & 0xffffffff); }
  std::vector<Segment> segments_;
  double cell_m_;
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> cells_;
};

class RayWorld {
 public:
  explicit RayWorld(const LineWorld* lines = nullptr, double hull_cell_m = 100.0)
      : lines_(lines), cell_m_(hull_cell_m) {}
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
  // Hulls in a dense grid over this step's fleet, cells as index ranges into one array
  // (no hashing per cell; rebuilt every step by counting).
  struct HullGrid {
    double x0_m = 0.0, y0_m = 0.0, cell_m = 100.0;
    std::int64_t nx = 0, ny = 0;
    std::vector<std::uint32_t> start;  // nx·ny + 1 offsets into items
    std::vector<std::uint32_t> items;
  };
  const LineWorld* lines_;
  double cell_m_;
  std::vector<Hull> hulls_;
  HullGrid grid_;
  std::vector<std::uint32_t> scratch_fill_;  // update(): next free slot per cell
  mutable std::vector<std::uint32_t> seen_;  // per hull: the cast that last tested it
  mutable std::uint32_t cast_count_ = 0;
  mutable std::vector<const Segment*> scratch_;
};

}  // namespace vw::sensors
