#pragma once
// A vessel's route as one polyline in the network frame: the lane shapes of its route edges,
// joined across the junctions, with the distance along it and the edge each piece belongs to.
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace vw::pilot {

struct RouteEdge {
  std::string edge_id;
  int lane_index = 0;
  double speed_limit_mps = 0.0;
  double start_m = 0.0;  // distance along the path where this edge's lane begins
  double width_m = 0.0;  // lane width (0: unknown, no room to pass assumed)
};

struct PathProjection {
  std::size_t segment = 0;     // index of the segment's first point
  double along_m = 0.0;        // distance along the path of the foot point
  double cross_track_m = 0.0;  // signed, positive when the point lies to starboard of the path
};

class RoutePath {
 public:
  // Appends a lane's shape; the first point of each new lane is joined to the last of the
  // previous one by a straight segment (the junction). Consecutive duplicate points are dropped.
  void append_lane(const std::string& edge_id, int lane_index, double speed_limit_mps,
                   const std::vector<std::pair<double, double>>& shape_xy_m, double width_m = 0.0);

  // Appends points that belong to the current edge (a junction lane between two route edges).
  void append_connector(const std::vector<std::pair<double, double>>& shape_xy_m);

  double length_m() const { return along_.empty() ? 0.0 : along_.back(); }
  std::size_t size() const { return x_.size(); }
  bool empty() const { return x_.size() < 2; }

  // Nearest foot point on the path, searched from segment `hint` forward to the segments that
  // start within `window_m` past `from_along_m` (vessels move forward along their route; a
  // global search could jump to a parallel lane or a later pass of a bend).
  PathProjection project(double x_m, double y_m, std::size_t hint, double from_along_m,
                         double window_m) const;
  // The segments project() searches for these arguments: [first, end) by the index of each
  // segment's first point (empty on a path of fewer than two points).
  std::pair<std::size_t, std::size_t> projection_segments(std::size_t hint, double from_along_m,
                                                          double window_m) const;
  // The point at a distance along the path (clamped to the ends).
  std::pair<double, double> point_at(double along_m) const;
  // Nautical heading of the path at a distance along it.
  double heading_at_rad(double along_m) const;
  // The route edge at a distance along the path.
  const RouteEdge& edge_at(double along_m) const;
  std::size_t edge_index_at(double along_m) const;
  // The segment (index of its first point) at a distance along the path: a hint for project().
  std::size_t segment_index_at(double along_m) const { return segment_at(along_m); }
  // The narrowest lane between two distances along the path (0 if any lane's width is unknown).
  double min_width_m(double from_along_m, double to_along_m) const;
  const std::vector<RouteEdge>& edges() const { return edges_; }
  // The points of the polyline, in order (consecutive duplicates dropped).
  const std::vector<double>& points_x_m() const { return x_; }
  const std::vector<double>& points_y_m() const { return y_; }

 private:
  std::size_t segment_at(double along_m) const;
  // Adds a point (not a duplicate of the last one) with its segment's heading and index.
  void push_point(double x_m, double y_m);
  std::vector<double> x_;
  std::vector<double> y_;
  std::vector<double> along_;
  // The heading of the segment from each point to the next, computed once (the pilots and the
  // traffic rules ask for it many times a step).
  std::vector<double> heading_rad_;
  // For each kIndexStep_m of the path, the last point at or before its start: segment_at
  // starts its search there instead of halving the whole path.
  static constexpr double kIndexStep_m = 100.0;
  std::vector<std::uint32_t> point_at_index_;
  std::vector<RouteEdge> edges_;
  bool starts_in_order_ = true;  // edge_index_at searches by halves (else edge by edge)
};

}  // namespace vw::pilot
