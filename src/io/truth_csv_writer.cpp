#include "io/truth_csv_writer.h"

#include <utility>

namespace vw::io {

TruthCsvWriter::TruthCsvWriter(std::string path, bool georeferenced)
    : file_(std::move(path)), georeferenced_(georeferenced) {
  file_.write("t_s,id,type,x_m,y_m,");
  if (georeferenced_) file_.write("lat_deg,lon_deg,");
  file_.write(
      "heading_deg,speed_mps,sog_mps,cog_deg,rot_degps,rudder_deg,rpm,cross_track_m,edge\n");
}

void TruthCsvWriter::write(const TruthRow& r) {
  // Fixed formats keep the file identical between runs of the same scenario and seed.
  file_.print("%.3f,%s,%s,%.3f,%.3f,", r.t_s, r.id.c_str(), r.type.c_str(), r.x_m, r.y_m);
  if (georeferenced_) file_.print("%.8f,%.8f,", r.lat_deg.value_or(0.0), r.lon_deg.value_or(0.0));
  file_.print("%.4f,%.4f,%.4f,%.4f,%.5f,%.3f,%.2f,%.3f,%s\n", r.heading_deg, r.speed_mps, r.sog_mps,
              r.cog_deg, r.rot_degps, r.rudder_deg, r.rpm, r.cross_track_m, r.edge.c_str());
  ++rows_;
}

void TruthCsvWriter::finish() { file_.close(); }

}  // namespace vw::io
