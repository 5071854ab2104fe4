#pragma once
// The run's truth (truth.csv, io/truth_csv_writer.h) as the scorer needs it: per output time
// step, every vessel's position and velocity in a local plane (local_plane.h) when the run is
// geo-referenced, else in the network frame.
#include <cstdint>
#include <string>
#include <vector>

#include "core/geodesy.h"

namespace vw::score {

struct TruthPoint {
  int vessel = 0;  // index into TruthTable::vessels
  double x_m = 0.0, y_m = 0.0;
  double vx_mps = 0.0, vy_mps = 0.0;  // over ground
  double heading_deg = 0.0;
  double net_x_m = 0.0, net_y_m = 0.0;  // network frame (x_m, y_m of truth.csv; 0 without them)
};

struct TruthStep {
  double t_s = 0.0;
  std::vector<TruthPoint> points;
};

struct TruthVessel {
  std::string id;
  std::string type;
};

struct TruthTable {
  std::string file;
  bool geographic = false;   // lat_deg/lon_deg present: positions are in the local plane
  core::GeoPoint reference;  // the local plane's origin (the first truth position)
  std::vector<TruthVessel> vessels;
  std::vector<TruthStep> steps;  // by time
  double min_x_m = 0.0, max_x_m = 0.0, min_y_m = 0.0, max_y_m = 0.0;
};

// Throws std::runtime_error naming the file and line on a missing column or a bad number.
TruthTable read_truth_csv(const std::string& path);

}  // namespace vw::score
