#include "core/geodesy.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace vw::core;

TEST(Geodesy, UtmRoundTripWithNetOffset) {
  NetLocation loc;
  loc.offset_x_m = -350000.0;
  loc.offset_y_m = -5650000.0;
  loc.proj_parameter = "+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs";
  NetGeoreference geo(loc);
  const GeoPoint g{51.0, 7.0};
  const NetPoint p = geo.to_net(g);
  // 7°E is 2° west of zone 32's central meridian (9°E): easting < 500 km.
  EXPECT_LT(p.x_m - loc.offset_x_m, 500000.0);
  const GeoPoint back = geo.to_geo(p);
  EXPECT_NEAR(back.lat_deg, 51.0, 1e-9);
  EXPECT_NEAR(back.lon_deg, 7.0, 1e-9);
  // One km north in the net frame is about 0.009° of latitude (grid convergence aside).
  const GeoPoint north = geo.to_geo({p.x_m, p.y_m + 1000.0});
  EXPECT_NEAR((north.lat_deg - 51.0) * 111200.0, 1000.0, 5.0);
}

TEST(Geodesy, RejectsUngeoreferencedNet) {
  NetLocation loc;
  loc.proj_parameter = "!";
  EXPECT_THROW(NetGeoreference geo(loc), std::invalid_argument);
}

namespace {

NetLocation utm_location(int zone) {
  NetLocation loc;
  loc.offset_x_m = -350000.0;
  loc.offset_y_m = -4000000.0;
  loc.proj_parameter =
      "+proj=utm +zone=" + std::to_string(zone) + " +ellps=WGS84 +datum=WGS84 +units=m +no_defs";
  return loc;
}

double deg(double rad) { return rad * 180.0 / std::acos(-1.0); }
double rad(double deg) { return deg * std::acos(-1.0) / 180.0; }

// Meridians converge on the pole, which lies on the central meridian: west of it true north
// leans grid-east (γ > 0), east of it grid-west. On the sphere tan γ = tan(λ0 − λ)·sin φ; the
// ellipsoid adds terms of order e'²·Δλ³, below 1e-7 rad within a zone.
double spherical_convergence_deg(double lat_deg, double lon_deg, double central_lon_deg) {
  return deg(std::atan(std::tan(rad(central_lon_deg - lon_deg)) * std::sin(rad(lat_deg))));
}

// Bearing of a short step from a to b on the WGS-84 ellipsoid, clockwise from true north: east
// and north lengths from the radii of curvature in the prime vertical (N) and the meridian (M).
double short_step_bearing_deg(GeoPoint a, GeoPoint b) {
  const double e2 = 6.69437999014e-3, phi = rad(0.5 * (a.lat_deg + b.lat_deg));
  const double w = 1.0 - e2 * std::sin(phi) * std::sin(phi);
  const double n = 1.0 / std::sqrt(w), m = (1.0 - e2) / (w * std::sqrt(w));
  return deg(
      std::atan2(rad(b.lon_deg - a.lon_deg) * std::cos(phi) * n, rad(b.lat_deg - a.lat_deg) * m));
}

}  // namespace

TEST(Geodesy, TrueNorthFollowsTheMeridianConvergence) {
  struct Case {
    int zone;
    double lat_deg, lon_deg;
  };
  // Chesapeake Bay (zone 18, CM 75°W), the demo river (zone 32, CM 9°E), east of a CM, south.
  for (const Case c :
       {Case{18, 37.0, -76.3}, Case{32, 51.0, 6.6}, Case{32, 48.0, 11.5}, Case{33, -33.0, 13.0}}) {
    NetGeoreference geo(utm_location(c.zone));
    const NetPoint p = geo.to_net({c.lat_deg, c.lon_deg});
    const double central = -183.0 + 6.0 * c.zone;
    const double gamma_deg = deg(geo.true_north_grid_rad(p));
    EXPECT_NEAR(gamma_deg, spherical_convergence_deg(c.lat_deg, c.lon_deg, central), 1e-5)
        << c.zone << " " << c.lat_deg;
    // A step along grid north, read back as latitude/longitude, has true bearing −γ.
    const double grid_north_true_deg =
        short_step_bearing_deg(geo.to_geo(p), geo.to_geo({p.x_m, p.y_m + 100.0}));
    EXPECT_NEAR(grid_north_true_deg, -gamma_deg, 1e-4);
  }
}

TEST(Geodesy, ConvergenceChangesAcrossAChart) {
  NetGeoreference geo(utm_location(18));
  const double west = geo.true_north_grid_rad(geo.to_net({37.0, -76.6}));
  const double east = geo.true_north_grid_rad(geo.to_net({37.0, -76.0}));
  EXPECT_NEAR(
      deg(west - east),
      spherical_convergence_deg(37.0, -76.6, -75.0) - spherical_convergence_deg(37.0, -76.0, -75.0),
      1e-5);
  EXPECT_GT(deg(west - east), 0.3);
}

TEST(Geodesy, BearingsAndVectorsBetweenFrames) {
  const double gamma = rad(1.5);
  EXPECT_NEAR(deg(grid_to_true_rad(rad(1.5), gamma)), 0.0, 1e-12);
  EXPECT_NEAR(deg(grid_to_true_rad(rad(0.5), gamma)), 359.0, 1e-9);
  EXPECT_NEAR(deg(true_to_grid_rad(rad(359.0), gamma)), 0.5, 1e-9);
  // A vector pointing at true north is (sin γ, cos γ) in the grid.
  const EastNorth t = grid_to_true({std::sin(gamma), std::cos(gamma)}, gamma);
  EXPECT_NEAR(t.east, 0.0, 1e-12);
  EXPECT_NEAR(t.north, 1.0, 1e-12);
  const EastNorth g = true_to_grid({0.0, 2.0}, gamma);
  EXPECT_NEAR(g.east, 2.0 * std::sin(gamma), 1e-12);
  EXPECT_NEAR(g.north, 2.0 * std::cos(gamma), 1e-12);
  EXPECT_EQ(true_north_grid_rad(nullptr, {1.0, 2.0}), 0.0);
}

TEST(Geodesy, TrueCourseOfAGridVelocity) {
  const double gamma = rad(0.9);
  EXPECT_NEAR(deg(true_course_rad({1.0, 0.0}, gamma)), 89.1, 1e-9);
  EXPECT_EQ(true_course_rad({0.0, 0.0}, gamma), 0.0);  // standing still: no course
}
