#include "world/grid_flow_field.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/config_error.h"
#include "core/random_stream.h"

using namespace vw;

namespace {

// 4 x 3 nodes, 100 m x 50 m spacing from (1000, 2000), holding a linear field: bilinear
// interpolation reproduces a linear field exactly.
double east_of(double x, double y) { return 0.3 + 0.001 * x - 0.002 * y; }
double north_of(double x, double y) { return -0.1 + 0.0005 * (x - 1000) + 0.004 * (y - 2000); }

world::FlowGrid linear_grid() {
  world::FlowGrid g;
  g.origin_x_m = 1000.0;
  g.origin_y_m = 2000.0;
  g.spacing_x_m = 100.0;
  g.spacing_y_m = 50.0;
  g.columns = 4;
  g.rows = 3;
  for (int j = 0; j < g.rows; ++j) {
    for (int i = 0; i < g.columns; ++i) {
      const double x = 1000.0 + 100.0 * i, y = 2000.0 + 50.0 * j;
      g.east_mps.push_back(east_of(x, y));
      g.north_mps.push_back(north_of(x, y));
    }
  }
  return g;
}

std::string write_file(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::path(VW_BINARY_DIR) / "test_out" / "grid";
  std::filesystem::create_directories(dir);
  const auto path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string error_for(const std::string& text) {
  const std::string path = write_file("bad.json", text);
  try {
    world::read_flow_grid_file(path);
  } catch (const core::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(GridFlowField, BilinearReproducesALinearFieldInsideTheGrid) {
  const world::GridFlowField field(linear_grid());
  core::RandomStream rng(7);
  for (int k = 0; k < 200; ++k) {
    const double x = rng.uniform(1000.0, 1300.0), y = rng.uniform(2000.0, 2100.0);
    const auto v = field.at(x, y, 0.0);
    ASSERT_NEAR(v.east_mps, east_of(x, y), 1e-12);
    ASSERT_NEAR(v.north_mps, north_of(x, y), 1e-12);
  }
}

TEST(GridFlowField, CellCentreIsTheMeanOfItsFourNodes) {
  world::FlowGrid g = linear_grid();
  g.east_mps.assign(12, 0.0);
  g.east_mps[0] = 1.0;  // node (0, 0)
  g.east_mps[1] = 2.0;  // node (1, 0)
  g.east_mps[4] = 3.0;  // node (0, 1)
  g.east_mps[5] = 6.0;  // node (1, 1)
  const world::GridFlowField field(g);
  EXPECT_NEAR(field.at(1050.0, 2025.0, 0.0).east_mps, 3.0, 1e-12);
  EXPECT_NEAR(field.at(1000.0, 2050.0, 0.0).east_mps, 3.0, 1e-12);   // on a node
  EXPECT_NEAR(field.at(1075.0, 2000.0, 0.0).east_mps, 1.75, 1e-12);  // on an edge
}

TEST(GridFlowField, OutsideTheGridNearestEdgeOrZero) {
  world::FlowGrid g = linear_grid();
  const world::GridFlowField nearest(g);
  EXPECT_NEAR(nearest.at(500.0, 2050.0, 0.0).east_mps, east_of(1000.0, 2050.0), 1e-12);
  EXPECT_NEAR(nearest.at(2000.0, 9000.0, 0.0).north_mps, north_of(1300.0, 2100.0), 1e-12);
  g.zero_outside = true;
  const world::GridFlowField zero(g);
  EXPECT_EQ(zero.at(500.0, 2050.0, 0.0).east_mps, 0.0);
  EXPECT_NEAR(zero.at(1300.0, 2100.0, 0.0).east_mps, east_of(1300.0, 2100.0), 1e-12);
}

TEST(GridFlowField, ReadsTheDocumentedFileFormat) {
  const std::string path = write_file("ok.json", R"({
    "origin_x_m": 0, "origin_y_m": 0, "spacing_x_m": 10, "spacing_y_m": 20,
    "columns": 2, "rows": 2, "east_mps": [0, 1, 2, 3], "north_mps": [0, 0, 0, 4],
    "outside": "zero"})");
  const world::GridFlowField field(world::read_flow_grid_file(path));
  EXPECT_NEAR(field.at(5.0, 10.0, 0.0).east_mps, 1.5, 1e-12);
  EXPECT_NEAR(field.at(10.0, 20.0, 0.0).north_mps, 4.0, 1e-12);
  EXPECT_EQ(field.at(-1.0, 10.0, 0.0).east_mps, 0.0);
}

TEST(GridFlowField, BadFilesNameFileFieldAndRule) {
  std::string e = error_for(R"({"origin_x_m": 0, "origin_y_m": 0, "spacing_x_m": 10,
    "spacing_y_m": 20, "columns": 2, "rows": 2, "east_mps": [0, 1, 2], "north_mps": [0, 0, 0, 4]})");
  EXPECT_NE(e.find("bad.json: /east_mps: has 3 values, columns x rows = 4"), std::string::npos)
      << e;
  e = error_for(R"({"origin_x_m": 0, "origin_y_m": 0, "spacing_x_m": 10, "spacing_y_m": 20,
    "columns": 2, "rows": 2, "east_mps": [0, 1, 2, 3], "north_mps": [0, 0, 0, 4], "time_s": 3})");
  EXPECT_NE(e.find("bad.json: /time_s: unknown field"), std::string::npos) << e;
  e = error_for(R"({"origin_x_m": 0, "origin_y_m": 0, "spacing_x_m": -10, "spacing_y_m": 20,
    "columns": 2, "rows": 2, "east_mps": [0, 1, 2, 3], "north_mps": [0, 0, 0, 4]})");
  EXPECT_NE(e.find("/spacing_x_m: must be > 0"), std::string::npos) << e;
  e = error_for(R"({"origin_x_m": 0, "origin_y_m": 0, "spacing_x_m": 10, "spacing_y_m": 20,
    "columns": 1.5, "rows": 2, "east_mps": [0, 1, 2, 3], "north_mps": [0, 0, 0, 4]})");
  EXPECT_NE(e.find("/columns: must be a whole number"), std::string::npos) << e;
}
