#include "enc2sumo/chart.h"

#include <cpl_error.h>
#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>

#include "core/strict_number.h"

namespace vw::converters {
namespace fs = std::filesystem;

namespace {

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
  return s;
}
std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool is_s57_cell(const fs::path& p) {
  const std::string ext = p.extension().string();
  return ext.size() == 4 && std::all_of(ext.begin() + 1, ext.end(), ::isdigit) && ext == ".000";
}

bool is_chart_file(const fs::path& p) {
  static const std::set<std::string> exts{".000", ".geojson", ".json", ".gpkg", ".shp", ".gml"};
  return exts.count(lower(p.extension().string())) > 0;
}

// Collects GDAL's failures while one source is read, so they can be reported with its name.
struct ErrorCollector {
  std::vector<std::string> failures;
  static void CPL_STDCALL handler(CPLErr level, CPLErrorNum, const char* msg) {
    auto* self = static_cast<ErrorCollector*>(CPLGetErrorHandlerUserData());
    if (level >= CE_Failure) self->failures.emplace_back(msg);
  }
  ErrorCollector() { CPLPushErrorHandlerEx(&ErrorCollector::handler, this); }
  ~ErrorCollector() { CPLPopErrorHandler(); }
  std::string text() const {
    std::string s;
    for (const auto& f : failures) s += (s.empty() ? "" : "; ") + f;
    return s;
  }
};

struct DatasetCloser {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};

// Classes that carry no geometry of use for the waterway or the world.
bool skipped_class(const std::string& cls) {
  return cls == "DSID" || cls.rfind("C_", 0) == 0 || cls == "M_NPUB" || cls == "M_NSYS" ||
         cls == "M_QUAL" || cls == "M_SREL" || cls == "M_CSCL" || cls == "M_ACCY" ||
         cls == "M_HOPA" || cls == "M_SDAT" || cls == "M_VDAT";
}

struct RawFeature {
  Feature feature;
  std::shared_ptr<OGRCoordinateTransformation> to_wgs84;  // null: already lon/lat
};

}  // namespace

std::optional<double> Feature::number(const std::string& attr) const {
  auto it = attrs.find(attr);
  if (it == attrs.end()) return std::nullopt;
  return core::parse_strict_number(it->second);
}

std::string Feature::text(const std::string& attr) const {
  auto it = attrs.find(attr);
  return it == attrs.end() ? std::string() : it->second;
}

std::string UtmZone::proj_string() const {
  return "+proj=utm +zone=" + std::to_string(zone) + (north ? "" : " +south") +
         " +ellps=WGS84 +datum=WGS84 +units=m +no_defs";
}

UtmZone utm_zone_for(double lon_deg, double lat_deg) {
  UtmZone z;
  z.zone = static_cast<int>(std::floor((lon_deg + 180.0) / 6.0)) % 60 + 1;
  z.north = lat_deg >= 0.0;
  return z;
}

std::vector<const Feature*> ChartSet::of_class(const std::string& object_class) const {
  std::vector<const Feature*> out;
  auto it = by_class_.find(object_class);
  if (it == by_class_.end()) return out;
  for (size_t i : it->second) out.push_back(&features_[i]);
  return out;
}

bool ChartSet::has_class(const std::string& object_class) const {
  return by_class_.count(object_class) > 0;
}

std::string ChartSet::sources_text() const {
  std::string s;
  for (const auto& src : sources_) s += (s.empty() ? "" : ", ") + fs::path(src).filename().string();
  return s;
}

void ChartSet::to_utm(double& x, double& y) const { to_utm_->Transform(1, &x, &y); }
void ChartSet::to_geo(double& x, double& y) const { to_geo_->Transform(1, &x, &y); }

ChartSet ChartSet::read(const std::vector<std::string>& paths, const ReadOptions& options) {
  GDALAllRegister();
  if (paths.empty()) throw ChartError("enc2sumo", "no chart given");

  // Expand directories; every named file must exist.
  std::vector<std::string> files;
  for (const auto& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<std::string> in_dir;
      for (const auto& entry : fs::directory_iterator(p)) {
        if (entry.is_regular_file() && is_chart_file(entry.path())) in_dir.push_back(entry.path().string());
      }
      std::sort(in_dir.begin(), in_dir.end());
      if (in_dir.empty()) throw ChartError(p, "directory holds no chart file (.000, .geojson, .gpkg, .shp)");
      files.insert(files.end(), in_dir.begin(), in_dir.end());
    } else if (!fs::exists(p, ec)) {
      throw ChartError(p, "no such file");
    } else {
      files.push_back(p);
    }
  }

  OGRSpatialReference wgs84;
  wgs84.SetWellKnownGeogCS("WGS84");
  wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);

  std::vector<RawFeature> raw;
  double min_lon = std::numeric_limits<double>::max(), max_lon = -min_lon;
  double min_lat = min_lon, max_lat = -min_lon;
  ChartSet set;
  for (const auto& file : files) {
    ErrorCollector errors;
    const bool cell = is_s57_cell(file);
    std::vector<const char*> open_options;
    if (cell) {
      open_options = {options.apply_updates ? "UPDATES=APPLY" : "UPDATES=IGNORE",
                      "SPLIT_MULTIPOINT=ON", "ADD_SOUNDG_DEPTH=ON", "RECODE_BY_DSSI=ON",
                      "LIST_AS_STRING=ON"};
    }
    open_options.push_back(nullptr);
    const char* s57_only[] = {"S57", nullptr};
    std::unique_ptr<GDALDataset, DatasetCloser> ds(GDALDataset::Open(
        file.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, cell ? s57_only : nullptr, open_options.data()));
    if (!ds) {
      throw ChartError(file, "GDAL cannot read it as a chart" +
                                 (errors.failures.empty() ? std::string(" (not an S-57 cell or OGR vector source)")
                                                          : " (" + errors.text() + "); the file is truncated or corrupt"));
    }
    size_t count = 0;
    SourceInfo info{file, {}, {}, 0};
    for (OGRLayer* layer : ds->GetLayers()) {
      std::string cls = upper(layer->GetName());
      if (cell && cls == "DSID") {
        layer->ResetReading();
        if (auto dsid = std::unique_ptr<OGRFeature>(layer->GetNextFeature())) {
          info.edition = dsid->GetFieldAsString("DSID_EDTN");
          info.update = dsid->GetFieldAsString("DSID_UPDN");
        }
      }
      // GeoJSON files named like "fixture_DEPARE.geojson": the class is the last token.
      if (auto pos = cls.find_last_of("_-."); !cell && pos != std::string::npos && pos + 1 < cls.size() &&
                                              cls.rfind("M_", 0) != 0) {
        cls = cls.substr(pos + 1);
      }
      if (skipped_class(cls)) continue;
      std::shared_ptr<OGRCoordinateTransformation> ct;
      if (const OGRSpatialReference* srs = layer->GetSpatialRef(); srs && !srs->IsGeographic()) {
        OGRSpatialReference src(*srs);
        src.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
        ct.reset(OGRCreateCoordinateTransformation(&src, &wgs84), OGRCoordinateTransformation::DestroyCT);
      }
      OGRFeatureDefn* defn = layer->GetLayerDefn();
      layer->ResetReading();
      for (auto& f : *layer) {
        const OGRGeometry* g = f->GetGeometryRef();
        if (!g || g->IsEmpty()) continue;
        RawFeature rf;
        rf.feature.object_class = cls;
        rf.feature.source = file;
        rf.feature.geometry.reset(g->clone());
        if (ct) rf.feature.geometry->transform(ct.get());
        for (int i = 0; i < defn->GetFieldCount(); ++i) {
          if (!f->IsFieldSetAndNotNull(i)) continue;
          rf.feature.attrs[upper(defn->GetFieldDefn(i)->GetNameRef())] = f->GetFieldAsString(i);
        }
        OGREnvelope env;
        rf.feature.geometry->getEnvelope(&env);
        if (cls != "M_COVR") {
          min_lon = std::min(min_lon, env.MinX), max_lon = std::max(max_lon, env.MaxX);
          min_lat = std::min(min_lat, env.MinY), max_lat = std::max(max_lat, env.MaxY);
        }
        raw.push_back(std::move(rf));
        ++count;
      }
    }
    if (!errors.failures.empty()) {
      throw ChartError(file, "reading failed (" + errors.text() + "); the file is truncated or corrupt");
    }
    if (count == 0) throw ChartError(file, "holds no feature with a geometry");
    set.sources_.push_back(file);
    info.features = count;
    set.source_info_.push_back(info);
  }
  if (min_lon < -180.5 || max_lon > 180.5 || min_lat < -90.5 || max_lat > 90.5) {
    throw ChartError(set.sources_text(), "coordinates are not longitude/latitude and no CRS is declared");
  }

  // One UTM zone for the whole set, chosen as netconvert --proj.utm does (first node's zone is
  // close to the centre's for any chart smaller than a zone).
  set.zone_ = utm_zone_for(0.5 * (min_lon + max_lon), 0.5 * (min_lat + max_lat));
  set.utm_ = std::make_shared<OGRSpatialReference>();
  set.utm_->importFromProj4(set.zone_.proj_string().c_str());
  set.utm_->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  set.to_utm_.reset(OGRCreateCoordinateTransformation(&wgs84, set.utm_.get()), OGRCoordinateTransformation::DestroyCT);
  set.to_geo_.reset(OGRCreateCoordinateTransformation(set.utm_.get(), &wgs84), OGRCoordinateTransformation::DestroyCT);
  for (auto& rf : raw) {
    rf.feature.geometry->transform(set.to_utm_.get());
    set.by_class_[rf.feature.object_class].push_back(set.features_.size());
    set.features_.push_back(std::move(rf.feature));
  }
  return set;
}

}  // namespace vw::converters
