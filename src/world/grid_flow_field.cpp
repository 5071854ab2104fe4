#include "world/grid_flow_field.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/config_error.h"
#include "core/config_json.h"
#include "core/json_object_reader.h"

namespace vw::world {

GridFlowField::GridFlowField(FlowGrid grid) : g_(std::move(grid)) {
  const auto n = static_cast<std::size_t>(g_.columns) * static_cast<std::size_t>(g_.rows);
  if (g_.columns < 2 || g_.rows < 2) throw std::invalid_argument("flow grid needs 2 x 2 nodes");
  if (g_.east_mps.size() != n || g_.north_mps.size() != n) {
    throw std::invalid_argument("flow grid needs columns x rows values");
  }
  if (!(g_.spacing_x_m > 0.0) || !(g_.spacing_y_m > 0.0)) {
    throw std::invalid_argument("flow grid spacing must be > 0");
  }
}

FlowVector GridFlowField::at(double x_m, double y_m, double) const {
  double u = (x_m - g_.origin_x_m) / g_.spacing_x_m;
  double v = (y_m - g_.origin_y_m) / g_.spacing_y_m;
  const double max_u = g_.columns - 1, max_v = g_.rows - 1;
  if (g_.zero_outside && (u < 0.0 || v < 0.0 || u > max_u || v > max_v)) return {};
  u = std::fmin(std::fmax(u, 0.0), max_u);
  v = std::fmin(std::fmax(v, 0.0), max_v);
  // The cell whose south-west node is (i, j); the last cell takes the far edge.
  const int i = std::min(static_cast<int>(u), g_.columns - 2);
  const int j = std::min(static_cast<int>(v), g_.rows - 2);
  const double fu = u - i, fv = v - j;
  auto bilinear = [&](const std::vector<double>& f) {
    const std::size_t k = static_cast<std::size_t>(j) * g_.columns + i;
    const std::size_t up = k + static_cast<std::size_t>(g_.columns);
    return (1 - fu) * (1 - fv) * f[k] + fu * (1 - fv) * f[k + 1] + (1 - fu) * fv * f[up] +
           fu * fv * f[up + 1];
  };
  return {bilinear(g_.east_mps), bilinear(g_.north_mps)};
}

FlowGrid read_flow_grid_file(const std::string& file) {
  const nlohmann::json j = core::parse_config_json(core::read_config_file(file), file);
  core::ObjectReader r(j, file, "");
  FlowGrid g;
  g.origin_x_m = r.number("origin_x_m");
  g.origin_y_m = r.number("origin_y_m");
  g.spacing_x_m = r.positive("spacing_x_m");
  g.spacing_y_m = r.positive("spacing_y_m");
  auto count = [&](const std::string& key) {
    const double c = r.number(key);
    if (c < 2.0 || c != std::floor(c) || c > 1e6) r.fail(r.at(key), "must be a whole number ≥ 2");
    return static_cast<int>(c);
  };
  g.columns = count("columns");
  g.rows = count("rows");
  g.east_mps = r.numbers("east_mps");
  g.north_mps = r.numbers("north_mps");
  const std::string outside = r.text("outside", "nearest");
  if (outside != "nearest" && outside != "zero") {
    r.fail(r.at("outside"), "must be \"nearest\" or \"zero\"");
  }
  g.zero_outside = outside == "zero";
  r.reject_unknown_keys();
  const auto n = static_cast<std::size_t>(g.columns) * static_cast<std::size_t>(g.rows);
  for (const char* key : {"east_mps", "north_mps"}) {
    const auto& values = std::string(key) == "east_mps" ? g.east_mps : g.north_mps;
    if (values.size() != n) {
      r.fail(
          r.at(key),
          "has " + std::to_string(values.size()) + " values, columns x rows = " + std::to_string(n),
          "give one value per grid node, row by row from the south");
    }
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (!std::isfinite(values[i])) r.fail(r.at(key) + "/" + std::to_string(i), "must be finite");
    }
  }
  return g;
}

}  // namespace vw::world
