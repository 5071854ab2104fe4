// The converter's lane geometry: corners turned into arcs a hull can sail, and each direction
// of a link moved to its starboard side.
#include <gtest/gtest.h>

#include <cmath>

#include "enc2sumo/corner_arcs.h"
#include "enc2sumo/starboard_offset.h"

namespace vw::converters {
namespace {

double heading_rad(XY a, XY b) { return std::atan2(b.y - a.y, b.x - a.x); }

// Least radius of a polyline's bends: each inner point's shorter neighbouring segment over its
// heading change (an arc drawn in chords gives its radius, a corner its segment over the turn).
double least_bend_radius_m(const std::vector<XY>& pts) {
  double least = INFINITY;
  for (size_t i = 1; i + 1 < pts.size(); ++i) {
    const double turn = std::abs(std::remainder(
        heading_rad(pts[i], pts[i + 1]) - heading_rad(pts[i - 1], pts[i]), 2.0 * M_PI));
    const double seg = std::min(std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y),
                                std::hypot(pts[i + 1].x - pts[i].x, pts[i + 1].y - pts[i].y));
    if (turn > 1e-9) least = std::min(least, seg / turn);
  }
  return least;
}

double distance_to_line_m(XY p, XY a, XY b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  return std::abs((p.x - a.x) * dy - (p.y - a.y) * dx) / std::hypot(dx, dy);
}

const auto kAnyArc = [](const std::vector<XY>&) { return true; };

TEST(CornerArcs, ARightAngleBecomesAnArcOfTheRadiusTangentToBothLegs) {
  const std::vector<XY> corner{{0, 0}, {2000, 0}, {2000, 2000}};
  CornerArcOptions o;
  o.radius_m = 400.0;
  const auto out = round_corners(corner, o, kAnyArc);
  ASSERT_GT(out.size(), 5u);
  EXPECT_DOUBLE_EQ(out.front().x, 0.0);
  EXPECT_DOUBLE_EQ(out.back().y, 2000.0);
  // Tangent points R tan(45°) = 400 m before and after the corner, every arc point R from the
  // centre (1600, 400).
  EXPECT_NEAR(out[1].x, 1600.0, 1e-6);
  EXPECT_NEAR(out[1].y, 0.0, 1e-6);
  EXPECT_NEAR(out[out.size() - 2].x, 2000.0, 1e-6);
  EXPECT_NEAR(out[out.size() - 2].y, 400.0, 1e-6);
  for (size_t k = 1; k + 1 < out.size(); ++k)
    EXPECT_NEAR(std::hypot(out[k].x - 1600.0, out[k].y - 400.0), 400.0, 1e-6) << k;
  EXPECT_GT(least_bend_radius_m(out), 0.95 * 400.0);
}

TEST(CornerArcs, ShortLegsLimitTheRadiusAndNeighbouringArcsDoNotOverlap) {
  // Two right turns 200 m apart: each corner may use 100 m of the shared leg.
  const std::vector<XY> zigzag{{0, 0}, {1000, 0}, {1000, 200}, {2000, 200}};
  CornerArcOptions o;
  o.radius_m = 400.0;
  const auto out = round_corners(zigzag, o, kAnyArc);
  const double r = least_bend_radius_m(out);
  EXPECT_NEAR(r, 100.0, 5.0);
  for (size_t k = 1; k < out.size(); ++k) EXPECT_GE(out[k].x, out[k - 1].x - 1e-9) << k;
}

TEST(CornerArcs, AnArcTheWaterRefusesIsTriedSmallerThenTheCornerStays) {
  const std::vector<XY> corner{{0, 0}, {2000, 0}, {2000, 2000}};
  CornerArcOptions o;
  o.radius_m = 400.0;
  // The arc's middle lies R (sqrt 2 - 1) = 0.41 R from the corner: accept only arcs whose
  // middle is within 60 m of it, so 400 and 200 m are refused and 100 m is laid.
  std::vector<double> tried;
  const auto out = round_corners(corner, o, [&](const std::vector<XY>& arc) {
    const XY mid = arc[arc.size() / 2];
    tried.push_back(std::hypot(mid.x - 2000.0, mid.y));
    return tried.back() < 60.0;
  });
  ASSERT_EQ(tried.size(), 3u);
  EXPECT_NEAR(least_bend_radius_m(out), 100.0, 5.0);
  const auto kept = round_corners(corner, o, [](const std::vector<XY>&) { return false; });
  EXPECT_EQ(kept.size(), 3u);
}

TEST(StarboardOffset, EachDirectionMovesToItsOwnRightAndStaysParallel) {
  const std::vector<XY> line{{0, 0}, {1000, 0}, {2000, 1000}};
  const auto fwd = offset_to_starboard(line, 20.0);
  const std::vector<XY> back_line{line.rbegin(), line.rend()};
  const auto back = offset_to_starboard(back_line, 20.0);
  // Eastbound on the first leg: starboard is south.
  EXPECT_NEAR(fwd[0].y, -20.0, 1e-9);
  EXPECT_NEAR(back.back().y, 20.0, 1e-9);
  // Both legs keep 20 m from the link line, at the mitred corner too.
  for (size_t k = 0; k + 1 < fwd.size(); ++k) {
    EXPECT_NEAR(distance_to_line_m(fwd[k], line[k], line[k + 1]), 20.0, 1e-6) << k;
    EXPECT_NEAR(distance_to_line_m(fwd[k + 1], line[k], line[k + 1]), 20.0, 1e-6) << k;
  }
  EXPECT_NEAR(std::hypot(fwd[1].x - back[1].x, fwd[1].y - back[1].y),
              2.0 * 20.0 / std::cos(M_PI / 8.0), 1e-6);
}

}  // namespace
}  // namespace vw::converters
