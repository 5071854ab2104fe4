#include "io/truth_csv_writer.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace vw::io {

TruthCsvWriter::TruthCsvWriter(std::string path, bool georeferenced)
    : path_(std::move(path)), partial_path_(path_ + ".partial"), georeferenced_(georeferenced) {
  file_ = std::fopen(partial_path_.c_str(), "w");
  if (!file_) {
    throw std::runtime_error(partial_path_ +
                             ": cannot create the truth log: " + std::strerror(errno));
  }
  std::fputs("t_s,id,type,x_m,y_m,", file_);
  if (georeferenced_) std::fputs("lat_deg,lon_deg,", file_);
  std::fputs("heading_deg,speed_mps,sog_mps,cog_deg,rot_degps,rudder_deg,rpm,cross_track_m,edge\n",
             file_);
}

TruthCsvWriter::~TruthCsvWriter() {
  if (file_) std::fclose(file_);
}

void TruthCsvWriter::write(const TruthRow& r) {
  // Fixed formats keep the file identical between runs of the same scenario and seed.
  std::fprintf(file_, "%.3f,%s,%s,%.3f,%.3f,", r.t_s, r.id.c_str(), r.type.c_str(), r.x_m, r.y_m);
  if (georeferenced_)
    std::fprintf(file_, "%.8f,%.8f,", r.lat_deg.value_or(0.0), r.lon_deg.value_or(0.0));
  std::fprintf(file_, "%.4f,%.4f,%.4f,%.4f,%.5f,%.3f,%.2f,%.3f,%s\n", r.heading_deg, r.speed_mps,
               r.sog_mps, r.cog_deg, r.rot_degps, r.rudder_deg, r.rpm, r.cross_track_m,
               r.edge.c_str());
  ++rows_;
}

void TruthCsvWriter::finish() {
  if (!file_) return;
  const bool ok = std::fflush(file_) == 0;
  std::fclose(file_);
  file_ = nullptr;
  if (!ok) throw std::runtime_error(partial_path_ + ": writing the truth log failed");
  std::filesystem::rename(partial_path_, path_);
}

}  // namespace vw::io
