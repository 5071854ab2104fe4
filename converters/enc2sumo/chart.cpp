#include "enc2sumo/chart.h"

#include <cpl_error.h>
#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

#include "core/strict_number.h"
#include "enc2sumo/s57_cell_files.h"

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

// Collects every GDAL/GEOS message (warnings too) of one call, e.g. the reason IsValid() gives.
struct MessageCollector {
  std::string text;
  static void CPL_STDCALL handler(CPLErr, CPLErrorNum, const char* msg) {
    auto* self = static_cast<MessageCollector*>(CPLGetErrorHandlerUserData());
    self->text += (self->text.empty() ? "" : "; ") + std::string(msg);
  }
  MessageCollector() { CPLPushErrorHandlerEx(&MessageCollector::handler, this); }
  ~MessageCollector() { CPLPopErrorHandler(); }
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

// The edition and update number an S-57 file (base cell or update) says it is (DSID_EDTN,
// DSID_UPDN).
std::pair<std::string, std::string> dsid_of(const std::string& file) {
  ErrorCollector errors;
  const char* s57_only[] = {"S57", nullptr};
  const char* open_options[] = {"UPDATES=IGNORE", nullptr};
  std::unique_ptr<GDALDataset, DatasetCloser> ds(
      GDALDataset::Open(file.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, s57_only, open_options));
  OGRLayer* layer = ds ? ds->GetLayerByName("DSID") : nullptr;
  if (!layer)
    throw ChartError(file,
                     "GDAL cannot read its data set identification (DSID): the file is corrupt");
  layer->ResetReading();
  std::unique_ptr<OGRFeature> dsid(layer->GetNextFeature());
  if (!dsid)
    throw ChartError(file, "has no data set identification (DSID) record: the file is corrupt");
  return {dsid->GetFieldAsString("DSID_EDTN"), dsid->GetFieldAsString("DSID_UPDN")};
}

// Checks an S-57 cell's files before GDAL applies them: record structure, the update sequence,
// and that each update file holds the update its name says (swapped or misnamed updates).
void check_cell(const std::string& cell, bool apply_updates) {
  check_iso8211_records(cell);
  if (!apply_updates) return;
  const std::string edition = dsid_of(cell).first;
  int number = 0;
  for (const auto& update : cell_update_files(cell)) {
    ++number;
    check_iso8211_records(update);
    const auto [update_edition, update_number] = dsid_of(update);
    if (update_number != std::to_string(number)) {
      throw ChartError(
          update, "holds update " + update_number + " (DSID_UPDN), not update " +
                      std::to_string(number) +
                      " as its name says: the update files are misnamed or swapped (fix: rename "
                      "them after the update number each holds, or fetch them again)");
    }
    if (update_edition != edition) {
      throw ChartError(update, "is an update to edition " + update_edition + " of the cell, but " +
                                   fs::path(cell).filename().string() + " is edition " + edition +
                                   " (fix: use the updates issued for this edition)");
    }
  }
}

std::string feature_name(const std::string& layer, const OGRFeature& f) {
  std::string s = "layer " + layer;
  const int rcid = f.GetFieldIndex("RCID");
  if (rcid >= 0 && f.IsFieldSetAndNotNull(rcid))
    s += ", RCID " + std::string(f.GetFieldAsString(rcid));
  return s + ", FID " + std::to_string(f.GetFID());
}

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
        if (entry.is_regular_file() && is_chart_file(entry.path()))
          in_dir.push_back(entry.path().string());
      }
      std::sort(in_dir.begin(), in_dir.end());
      if (in_dir.empty())
        throw ChartError(p, "directory holds no chart file (.000, .geojson, .gpkg, .shp)");
      files.insert(files.end(), in_dir.begin(), in_dir.end());
    } else if (!fs::exists(p, ec)) {
      throw ChartError(p, "no such file");
    } else {
      files.push_back(p);
    }
  }

  // A cell or file given twice would double every feature (two copies of each depth area).
  std::map<std::string, std::string> seen;  // canonical path, or cell name, -> as given
  for (const auto& f : files) {
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(f, ec);
    const std::string key =
        is_s57_cell(f) ? upper(fs::path(f).filename().string()) : (ec ? f : canonical.string());
    if (const auto [it, fresh] = seen.emplace(key, f); !fresh) {
      throw ChartError(
          f, (it->second == f ? std::string("is given twice")
                              : "is the same " + std::string(is_s57_cell(f) ? "cell" : "file") +
                                    " as " + it->second) +
                 " (fix: give each chart once; a folder includes every chart in it)");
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
    const bool cell = is_s57_cell(file);
    if (cell) check_cell(file, options.apply_updates);
    ErrorCollector errors;
    std::vector<const char*> open_options;
    if (cell) {
      open_options = {options.apply_updates ? "UPDATES=APPLY" : "UPDATES=IGNORE",
                      "SPLIT_MULTIPOINT=ON", "ADD_SOUNDG_DEPTH=ON", "RECODE_BY_DSSI=ON",
                      "LIST_AS_STRING=ON"};
    }
    open_options.push_back(nullptr);
    const char* s57_only[] = {"S57", nullptr};
    std::unique_ptr<GDALDataset, DatasetCloser> ds(
        GDALDataset::Open(file.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY,
                          cell ? s57_only : nullptr, open_options.data()));
    if (!ds) {
      throw ChartError(file,
                       "GDAL cannot read it as a chart" +
                           (errors.failures.empty()
                                ? std::string(" (not an S-57 cell or OGR vector source)")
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
      if (auto pos = cls.find_last_of("_-.");
          !cell && pos != std::string::npos && pos + 1 < cls.size() && cls.rfind("M_", 0) != 0) {
        cls = cls.substr(pos + 1);
      }
      if (skipped_class(cls)) continue;
      std::shared_ptr<OGRCoordinateTransformation> ct;
      if (const OGRSpatialReference* srs = layer->GetSpatialRef(); srs && !srs->IsGeographic()) {
        OGRSpatialReference src(*srs);
        src.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
        ct.reset(OGRCreateCoordinateTransformation(&src, &wgs84),
                 OGRCoordinateTransformation::DestroyCT);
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
        // A damaged coordinate makes a ring cross itself; later unions would fail with a GEOS
        // message and a different network. Repair it here and say so, naming the feature.
        std::string reason;
        const bool valid = [&] {
          MessageCollector messages;  // GEOS says why, e.g. "Self-intersection at or near point …"
          const bool ok = rf.feature.geometry->IsValid();
          reason = messages.text;
          return ok;
        }();
        if (!valid) {
          const std::string what = fs::path(file).filename().string() + ": " +
                                   feature_name(cls, *f) + ": invalid geometry (" +
                                   (reason.empty() ? "GEOS gives no reason" : reason) + ")";
          MessageCollector messages;
          rf.feature.geometry->closeRings();  // a damaged end point leaves a ring open
          GeometryPtr repaired(rf.feature.geometry->IsValid() ? rf.feature.geometry->clone()
                                                              : rf.feature.geometry->MakeValid());
          if (repaired && !repaired->IsEmpty() && repaired->IsValid()) {
            rf.feature.geometry = std::move(repaired);
            set.warnings_.push_back(
                what + "; repaired (rings closed, OGR MakeValid): check the chart there");
          } else {
            set.warnings_.push_back(what + "; left out: it cannot be repaired");
            continue;
          }
        }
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
      throw ChartError(file,
                       "reading failed (" + errors.text() + "); the file is truncated or corrupt");
    }
    if (cell && options.apply_updates) {
      const std::size_t updates = cell_update_files(file).size();
      if (info.update != std::to_string(updates)) {
        throw ChartError(file, "GDAL applied updates up to " + info.update + " of the " +
                                   std::to_string(updates) + " beside it: update " +
                                   std::to_string(std::stoi("0" + info.update) + 1) +
                                   " could not be applied (fix: fetch the updates again)");
      }
    }
    if (count == 0) throw ChartError(file, "holds no feature with a geometry");
    set.sources_.push_back(file);
    info.features = count;
    set.source_info_.push_back(info);
  }
  if (min_lon < -180.5 || max_lon > 180.5 || min_lat < -90.5 || max_lat > 90.5) {
    throw ChartError(set.sources_text(),
                     "coordinates are not longitude/latitude and no CRS is declared");
  }

  // One UTM zone for the whole set, chosen as netconvert --proj.utm does (first node's zone is
  // close to the centre's for any chart smaller than a zone).
  set.zone_ = utm_zone_for(0.5 * (min_lon + max_lon), 0.5 * (min_lat + max_lat));
  set.utm_ = std::make_shared<OGRSpatialReference>();
  set.utm_->importFromProj4(set.zone_.proj_string().c_str());
  set.utm_->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  set.to_utm_.reset(OGRCreateCoordinateTransformation(&wgs84, set.utm_.get()),
                    OGRCoordinateTransformation::DestroyCT);
  set.to_geo_.reset(OGRCreateCoordinateTransformation(set.utm_.get(), &wgs84),
                    OGRCoordinateTransformation::DestroyCT);
  for (auto& rf : raw) {
    rf.feature.geometry->transform(set.to_utm_.get());
    set.by_class_[rf.feature.object_class].push_back(set.features_.size());
    set.features_.push_back(std::move(rf.feature));
  }
  return set;
}

}  // namespace vw::converters
