#pragma once
// Reading charts: S-57 cells (.000 + updates) and any OGR source whose layer names are S-57
// object class acronyms (GeoJSON, GeoPackage, Shapefile). Every feature is kept with its
// class, attributes and geometry projected to one UTM zone (metres), the frame netconvert
// uses with --proj.utm.
#include <ogr_geometry.h>
#include <ogr_spatialref.h>

#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace vw::converters {

// An error that names the chart (cell or file) it comes from.
class ChartError : public std::runtime_error {
 public:
  ChartError(const std::string& chart, const std::string& what)
      : std::runtime_error(chart + ": " + what), chart_(chart) {}
  const std::string& chart() const { return chart_; }

 private:
  std::string chart_;
};

struct GeometryDeleter {
  void operator()(OGRGeometry* g) const { OGRGeometryFactory::destroyGeometry(g); }
};
using GeometryPtr = std::unique_ptr<OGRGeometry, GeometryDeleter>;

struct Feature {
  std::string object_class;                  // upper-case S-57 acronym, e.g. "DEPARE", "WTWAXS"
  std::map<std::string, std::string> attrs;  // upper-case attribute acronym -> value as text
  GeometryPtr geometry;                      // UTM metres (zone of the chart set)
  std::string source;                        // file the feature came from

  std::optional<double> number(const std::string& attr) const;  // nullopt unless all a number
  std::string text(const std::string& attr) const;
};

struct UtmZone {
  int zone = 0;
  bool north = true;
  std::string proj_string() const;  // as netconvert writes it into projParameter
};

// UTM zone netconvert's --proj.utm picks for a longitude/latitude.
UtmZone utm_zone_for(double lon_deg, double lat_deg);

struct ReadOptions {
  bool apply_updates = true;  // S-57 UPDATES=APPLY (.001... beside the .000)
};

// What was read from one source; for S-57 cells the edition and the last update applied.
struct SourceInfo {
  std::string file;
  std::string edition;  // DSID_EDTN
  std::string update;   // DSID_UPDN after updates ("0": base cell only)
  size_t features = 0;
};

class ChartSet {
 public:
  // Reads and merges the sources; directories are expanded to the chart files in them.
  // Throws ChartError naming the source when one is missing, unreadable or corrupt.
  static ChartSet read(const std::vector<std::string>& paths, const ReadOptions& options = {});

  const std::vector<Feature>& features() const { return features_; }
  std::vector<const Feature*> of_class(const std::string& object_class) const;
  bool has_class(const std::string& object_class) const;
  const UtmZone& zone() const { return zone_; }
  const std::vector<std::string>& sources() const { return sources_; }
  const std::vector<SourceInfo>& source_info() const { return source_info_; }
  // What was repaired or left out while reading (invalid geometries), naming file and feature.
  const std::vector<std::string>& warnings() const { return warnings_; }
  std::string sources_text() const;  // "a.000, b.geojson" for messages
  // Projection between WGS 84 lon/lat and the chart set's UTM frame.
  void to_utm(double& lon_x, double& lat_y) const;
  void to_geo(double& x_lon, double& y_lat) const;
  const OGRSpatialReference& utm_srs() const { return *utm_; }

 private:
  std::vector<Feature> features_;
  std::map<std::string, std::vector<size_t>> by_class_;
  UtmZone zone_;
  std::vector<std::string> sources_;
  std::vector<SourceInfo> source_info_;
  std::vector<std::string> warnings_;
  std::shared_ptr<OGRSpatialReference> utm_;
  std::shared_ptr<OGRCoordinateTransformation> to_utm_, to_geo_;
};

}  // namespace vw::converters
