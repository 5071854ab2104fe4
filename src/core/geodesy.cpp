#include "core/geodesy.h"

#include <ogr_spatialref.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "core/angles.h"

namespace vw::core {

NetLocation read_net_location(const std::string& net_file) {
  std::ifstream in(net_file);
  if (!in) throw std::runtime_error(net_file + ": cannot open the SUMO network file");
  std::string line;
  // The location element comes within the first lines of a net file.
  for (int n = 0; n < 200 && std::getline(in, line); ++n) {
    if (line.find("<location") == std::string::npos) continue;
    NetLocation location;
    std::smatch m;
    if (std::regex_search(line, m, std::regex(R"re(netOffset="([-0-9.eE+]+),([-0-9.eE+]+)")re"))) {
      location.offset_x_m = std::stod(m[1]);
      location.offset_y_m = std::stod(m[2]);
    }
    const std::string number = "([-0-9.eE+]+)";
    if (std::regex_search(line, m,
                          std::regex("convBoundary=\"" + number + "," + number + "," + number +
                                     "," + number + "\""))) {
      location.centre = {0.5 * (std::stod(m[1]) + std::stod(m[3])),
                         0.5 * (std::stod(m[2]) + std::stod(m[4]))};
    }
    if (std::regex_search(line, m, std::regex(R"re(projParameter="([^"]*)")re"))) {
      location.proj_parameter = m[1];
    }
    return location;
  }
  throw std::runtime_error(net_file +
                           ": no <location> element in the first 200 lines; is this a "
                           "SUMO .net.xml written by netconvert?");
}

void NetGeoreference::TransformDeleter::operator()(OGRCoordinateTransformation* t) const {
  OGRCoordinateTransformation::DestroyCT(t);
}

NetGeoreference::NetGeoreference(const NetLocation& location) : location_(location) {
  if (!location.is_georeferenced()) {
    throw std::invalid_argument("network is not geo-referenced (projParameter is '" +
                                location.proj_parameter + "')");
  }
  OGRSpatialReference projected;
  if (projected.importFromProj4(location.proj_parameter.c_str()) != OGRERR_NONE) {
    throw std::invalid_argument("PROJ cannot read projParameter '" + location.proj_parameter + "'");
  }
  OGRSpatialReference geographic;
  geographic.SetWellKnownGeogCS("WGS84");
  // Traditional GIS order: longitude first, as PROJ strings use.
  projected.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  geographic.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  to_geo_.reset(OGRCreateCoordinateTransformation(&projected, &geographic));
  to_projected_.reset(OGRCreateCoordinateTransformation(&geographic, &projected));
  if (!to_geo_ || !to_projected_) {
    throw std::invalid_argument("PROJ cannot transform '" + location.proj_parameter + "' to WGS84");
  }
}

NetGeoreference::~NetGeoreference() = default;
NetGeoreference::NetGeoreference(NetGeoreference&&) noexcept = default;
NetGeoreference& NetGeoreference::operator=(NetGeoreference&&) noexcept = default;

GeoPoint NetGeoreference::to_geo(NetPoint p) const {
  double x = p.x_m - location_.offset_x_m;
  double y = p.y_m - location_.offset_y_m;
  to_geo_->Transform(1, &x, &y);
  return GeoPoint{y, x};
}

NetPoint NetGeoreference::to_net(GeoPoint g) const {
  double x = g.lon_deg;
  double y = g.lat_deg;
  to_projected_->Transform(1, &x, &y);
  return NetPoint{x + location_.offset_x_m, y + location_.offset_y_m};
}

double NetGeoreference::true_north_grid_rad(NetPoint p) const {
  // 1e-4° of latitude (11 m): far above PROJ's round-off, far below the scale on which the
  // meridian's image bends.
  constexpr double kStepDeg = 1e-4;
  const GeoPoint g = to_geo(p);
  const double step_deg = g.lat_deg + kStepDeg > 90.0 ? -kStepDeg : kStepDeg;
  const NetPoint n = to_net({g.lat_deg + step_deg, g.lon_deg});
  const double a = std::atan2(n.x_m - p.x_m, n.y_m - p.y_m);
  return wrap_pi(step_deg > 0 ? a : a + kPi);
}

double true_north_grid_rad(const NetGeoreference* georeference, NetPoint p) {
  return georeference ? georeference->true_north_grid_rad(p) : 0.0;
}

double grid_to_true_rad(double grid_bearing_rad, double true_north_grid_rad) {
  return wrap_two_pi(grid_bearing_rad - true_north_grid_rad);
}

double true_to_grid_rad(double true_bearing_rad, double true_north_grid_rad) {
  return wrap_two_pi(true_bearing_rad + true_north_grid_rad);
}

EastNorth grid_to_true(EastNorth v, double gamma_rad) {
  // A vector at grid bearing θ has true bearing θ − γ.
  const double c = std::cos(gamma_rad), s = std::sin(gamma_rad);
  return {v.east * c - v.north * s, v.north * c + v.east * s};
}

EastNorth true_to_grid(EastNorth v, double gamma_rad) { return grid_to_true(v, -gamma_rad); }

double true_course_rad(EastNorth v, double gamma_rad) {
  if (v.east == 0.0 && v.north == 0.0) return 0.0;
  return grid_to_true_rad(heading_of_rad(v.east, v.north), gamma_rad);
}

}  // namespace vw::core
