#pragma once
// The truth log: one row per vessel per output step. An output file (io/output_file.h): written
// to NAME.partial and renamed when the run completes, so an interrupted run never leaves a file
// that looks complete.
#include <optional>
#include <string>
#include <string_view>

#include "io/output_file.h"

namespace vw::io {

// The texts are views: the caller's strings outlive the write() of the row (no copy per row).
struct TruthRow {
  double t_s = 0.0;
  std::string_view id;
  std::string_view type;
  double x_m = 0.0;
  double y_m = 0.0;
  std::optional<double> lat_deg;
  std::optional<double> lon_deg;
  double heading_deg = 0.0;
  double speed_mps = 0.0;  // through water
  double sog_mps = 0.0;
  double cog_deg = 0.0;
  double rot_degps = 0.0;
  double rudder_deg = 0.0;
  double rpm = 0.0;  // mean of the engines
  double cross_track_m = 0.0;
  std::string_view edge;
};

class TruthCsvWriter {
 public:
  // Throws OutputError naming the file when it cannot be created or written.
  TruthCsvWriter(std::string path, bool georeferenced);
  TruthCsvWriter(const TruthCsvWriter&) = delete;
  TruthCsvWriter& operator=(const TruthCsvWriter&) = delete;

  void write(const TruthRow& row);
  // Flushes and closes (renamed with the run's other outputs).
  void finish();
  const std::string& path() const { return file_.path(); }
  long rows() const { return rows_; }

 private:
  OutputFile file_;
  bool georeferenced_ = false;
  long rows_ = 0;
};

}  // namespace vw::io
