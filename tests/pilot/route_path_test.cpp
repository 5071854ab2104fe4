#include "pilot/route_path.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "core/angles.h"

using vw::pilot::RoutePath;

namespace {

// Two lanes: 1 km north, then (after a 10 m junction gap) 1 km east.
RoutePath corner_path() {
  RoutePath p;
  p.append_lane("north", 0, 5.0, {{0, 0}, {0, 1000}});
  p.append_lane("east", 0, 3.0, {{10, 1010}, {1010, 1010}});
  return p;
}

}  // namespace

TEST(RoutePath, LengthIncludesJunctionJoin) {
  EXPECT_NEAR(corner_path().length_m(), 2000.0 + std::hypot(10.0, 10.0), 1e-9);
}

TEST(RoutePath, ProjectionGivesAlongAndSignedCrossTrack) {
  const RoutePath p = corner_path();
  const auto east_of = p.project(20.0, 500.0, 0, 0.0, 5000.0);
  EXPECT_NEAR(east_of.along_m, 500.0, 1e-9);
  EXPECT_NEAR(east_of.cross_track_m, 20.0, 1e-9);  // east of a northbound path: starboard
  const auto west_of = p.project(-20.0, 500.0, 0, 0.0, 5000.0);
  EXPECT_NEAR(west_of.cross_track_m, -20.0, 1e-9);
}

TEST(RoutePath, WindowKeepsSearchNearTheVessel) {
  RoutePath p;
  // A hairpin: north 1 km, then back south 40 m to the east.
  p.append_lane("up", 0, 5.0, {{0, 0}, {0, 1000}});
  p.append_lane("down", 0, 5.0, {{40, 1000}, {40, 0}});
  // A vessel 15 m east of the northbound leg stays on it, though the southbound leg is near.
  const auto on_first = p.project(15.0, 200.0, 0, 190.0, 300.0);
  EXPECT_NEAR(on_first.along_m, 200.0, 1e-9);
}

TEST(RoutePath, EdgesAndHeadingsAlongThePath) {
  const RoutePath p = corner_path();
  EXPECT_EQ(p.edge_at(500.0).edge_id, "north");
  EXPECT_EQ(p.edge_at(1500.0).edge_id, "east");
  EXPECT_DOUBLE_EQ(p.edge_at(1500.0).speed_limit_mps, 3.0);
  EXPECT_NEAR(vw::core::rad_to_deg(p.heading_at_rad(500.0)), 0.0, 1e-9);
  EXPECT_NEAR(vw::core::rad_to_deg(p.heading_at_rad(1500.0)), 90.0, 1e-9);
  const auto [x, y] = p.point_at(p.length_m());
  EXPECT_NEAR(x, 1010.0, 1e-9);
  EXPECT_NEAR(y, 1010.0, 1e-9);
}

TEST(RoutePath, ConnectorBelongsToThePreviousEdge) {
  RoutePath p;
  p.append_lane("a", 0, 5.0, {{0, 0}, {0, 100}});
  p.append_connector({{0, 100}, {5, 110}});
  p.append_lane("b", 0, 5.0, {{10, 115}, {100, 115}});
  EXPECT_EQ(p.edge_at(105.0).edge_id, "a");
  EXPECT_EQ(p.edge_at(p.length_m() - 1.0).edge_id, "b");
}

// The segment and the heading at a distance along the path, from the path's index, are those of
// the last point at or before that distance (what a search by halves over the points finds),
// on uneven spacing, exactly at points and at the index's steps, outside the path and for NaN.
TEST(RoutePath, SegmentAndHeadingAtADistanceAreThoseOfTheLastPointBeforeIt) {
  RoutePath p;
  std::vector<std::pair<double, double>> first, second;
  double y = 0.0;
  for (int i = 0; i < 60; ++i) {
    first.emplace_back(3.0 * std::sin(i / 7.0), y);
    y += (i % 5 == 0) ? 100.0 : 0.5 + 37.0 * (i % 3);  // points on the index's 100 m steps too
  }
  for (int i = 0; i < 40; ++i) second.emplace_back(10.0 + 250.0 * i, y + 20.0 + 3.0 * (i % 2));
  p.append_lane("a", 0, 5.0, first);
  p.append_lane("b", 0, 5.0, second);
  const auto& xs = p.points_x_m();
  const auto& ys = p.points_y_m();
  std::vector<double> along{0.0};
  for (std::size_t i = 1; i < xs.size(); ++i)
    along.push_back(along.back() + std::hypot(xs[i] - xs[i - 1], ys[i] - ys[i - 1]));
  auto expected_segment = [&](double s) {
    const auto it = std::upper_bound(along.begin(), along.end(), s);
    const std::size_t i = static_cast<std::size_t>(it - along.begin());
    return std::clamp<std::size_t>(i == 0 ? 0 : i - 1, 0, xs.size() - 2);
  };
  std::vector<double> probes{-10.0, 0.0, p.length_m(), p.length_m() + 5.0, 1e9};
  for (const double a : along) {
    probes.push_back(a);
    probes.push_back(std::nextafter(a, -1e300));
    probes.push_back(std::nextafter(a, 1e300));
  }
  for (double s = 0.0; s <= p.length_m() + 200.0; s += 100.0) {
    probes.push_back(s);
    probes.push_back(std::nextafter(s, -1e300));
  }
  for (double s = -3.0; s <= p.length_m() + 3.0; s += 1.37) probes.push_back(s);
  for (const double s : probes) {
    const std::size_t i = expected_segment(s);
    EXPECT_EQ(p.segment_index_at(s), i) << s;
    const double clamped = std::clamp(s, 0.0, p.length_m());
    EXPECT_EQ(p.segment_index_at(clamped), expected_segment(clamped)) << s;
    const std::size_t h = expected_segment(clamped);
    EXPECT_EQ(p.heading_at_rad(s), vw::core::heading_of_rad(xs[h + 1] - xs[h], ys[h + 1] - ys[h]))
        << s;
  }
  EXPECT_EQ(p.segment_index_at(std::nan("")), xs.size() - 2);
}
