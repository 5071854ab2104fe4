#pragma once
// A gridded flow (water current or wind) read from a file, interpolated bilinearly.
// File format (JSON, documented in docs/vessel-model.md §Environment):
//   {"origin_x_m": X0, "origin_y_m": Y0,        network frame of node (0, 0), the south-west one
//    "spacing_x_m": DX, "spacing_y_m": DY,      node spacing (> 0)
//    "columns": NX, "rows": NY,                 nodes along east and along north (≥ 2 each)
//    "east_mps": [...], "north_mps": [...],     NX·NY values, row by row from the south,
//                                               west to east within a row
//    "outside": "nearest" | "zero"}             beyond the grid: the nearest edge value (default)
//                                               or no flow
#include <string>
#include <vector>

#include "world/environment.h"

namespace vw::world {

struct FlowGrid {
  double origin_x_m = 0.0;
  double origin_y_m = 0.0;
  double spacing_x_m = 1.0;
  double spacing_y_m = 1.0;
  int columns = 0;
  int rows = 0;
  std::vector<double> east_mps;  // index row * columns + column
  std::vector<double> north_mps;
  bool zero_outside = false;
};

class GridFlowField final : public FlowField {
 public:
  // Throws std::invalid_argument when sizes do not match.
  explicit GridFlowField(FlowGrid grid);
  FlowVector at(double x_m, double y_m, double t_s) const override;

 private:
  FlowGrid g_;
};

// Reads a grid file; throws core::ConfigError naming the file, the JSON path and the rule.
FlowGrid read_flow_grid_file(const std::string& file);

}  // namespace vw::world
