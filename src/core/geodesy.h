#pragma once
// Geographic and projected points are different types; SUMO's network frame is a projected
// frame (usually UTM) shifted by the network offset. Conversion goes through PROJ (GDAL/OSR).
#include <memory>
#include <string>

class OGRCoordinateTransformation;

namespace vw::core {

struct GeoPoint {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
};

// A point in the SUMO network frame: metres east and north of the network origin.
struct NetPoint {
  double x_m = 0.0;
  double y_m = 0.0;
};

// The `<location>` element of a SUMO network.
struct NetLocation {
  double offset_x_m = 0.0;  // netOffset: net = projected + offset
  double offset_y_m = 0.0;
  std::string proj_parameter;  // PROJ string, "!" when the net has no projection
  NetPoint centre;             // of convBoundary (the net's extent), net frame
  bool is_georeferenced() const { return !proj_parameter.empty() && proj_parameter != "!"; }
};

// Reads the `<location>` element of a .net.xml file. Throws std::runtime_error naming the
// file when it cannot be read or has no location element.
NetLocation read_net_location(const std::string& net_file);

class NetGeoreference {
 public:
  // Throws std::invalid_argument when the location is not geo-referenced or PROJ rejects it.
  explicit NetGeoreference(const NetLocation& location);
  ~NetGeoreference();
  NetGeoreference(NetGeoreference&&) noexcept;
  NetGeoreference& operator=(NetGeoreference&&) noexcept;

  GeoPoint to_geo(NetPoint p) const;
  NetPoint to_net(GeoPoint g) const;
  // Grid convergence γ at p: the bearing of true north in the net frame, clockwise from the
  // net's +y axis (grid north), taken from the projected direction of a short northward step.
  // It varies across a chart; a true bearing β is the grid bearing β + γ.
  double true_north_grid_rad(NetPoint p) const;
  const NetLocation& location() const { return location_; }

 private:
  struct TransformDeleter {
    void operator()(OGRCoordinateTransformation* t) const;
  };
  NetLocation location_;
  std::unique_ptr<OGRCoordinateTransformation, TransformDeleter> to_geo_;
  std::unique_ptr<OGRCoordinateTransformation, TransformDeleter> to_projected_;
};

// γ at p, or 0 when the net has no projection (its grid north is taken as true north).
double true_north_grid_rad(const NetGeoreference* georeference, NetPoint p);

// Bearings between the frames, with γ from true_north_grid_rad; results in [0, 2π).
double grid_to_true_rad(double grid_bearing_rad, double true_north_grid_rad);
double true_to_grid_rad(double true_bearing_rad, double true_north_grid_rad);

// A horizontal vector (east, north) turned from the grid frame into the true frame.
struct EastNorth {
  double east = 0.0;
  double north = 0.0;
};
EastNorth grid_to_true(EastNorth grid, double true_north_grid_rad);
EastNorth true_to_grid(EastNorth true_frame, double true_north_grid_rad);
// True course of a velocity given in the grid; 0 when it is zero (no course), as heading_of_rad.
double true_course_rad(EastNorth grid_velocity, double true_north_grid_rad);

}  // namespace vw::core
