#include "score/truth_table.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <unordered_map>

#include "score/csv_line.h"
#include "score/local_plane.h"

namespace vw::score {

TruthTable read_truth_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the run's truth (is this a run folder?)");
  TruthTable table;
  table.file = path;
  std::string line;
  std::vector<std::string_view> f;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty, no header line");
  const std::string header_line = line;
  split_csv_line(header_line, f);
  const std::vector<std::string_view> header = f;
  auto need = [&](std::string_view name) {
    const int c = column_index(header, name);
    if (c < 0)
      throw std::runtime_error(path + ": line 1: no column '" + std::string(name) +
                               "' (a truth.csv written by vwsim run has it)");
    return static_cast<std::size_t>(c);
  };
  const std::size_t t_col = need("t_s"), id_col = need("id"), type_col = need("type"),
                    sog_col = need("sog_mps"), cog_col = need("cog_deg"),
                    heading_col = need("heading_deg");
  table.geographic = column_index(header, "lat_deg") >= 0 && column_index(header, "lon_deg") >= 0;
  const std::size_t a_col = table.geographic ? need("lat_deg") : need("x_m");
  const std::size_t b_col = table.geographic ? need("lon_deg") : need("y_m");
  const int net_x_col = column_index(header, "x_m"), net_y_col = column_index(header, "y_m");
  std::unordered_map<std::string, int> vessel_index;
  std::map<long long, std::size_t> step_of_ms;
  long long last_ms = LLONG_MIN;
  std::size_t last_step = 0;
  std::string id;
  std::optional<LocalPlane> plane;
  long line_no = 1;
  bool first = true;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    split_csv_line(line, f);
    if (f.size() != header.size()) {
      throw std::runtime_error(path + ": line " + std::to_string(line_no) + ": " +
                               std::to_string(f.size()) + " fields, the header has " +
                               std::to_string(header.size()));
    }
    double t = 0, a = 0, b = 0, sog = 0, cog = 0, heading = 0;
    auto number = [&](std::size_t col, double& v) {
      if (!read_number(f[col], v))
        throw std::runtime_error(path + ": line " + std::to_string(line_no) + ": column " +
                                 std::string(header[col]) + ": '" + std::string(f[col]) +
                                 "' is not a number");
    };
    number(t_col, t), number(a_col, a), number(b_col, b), number(sog_col, sog),
        number(cog_col, cog), number(heading_col, heading);
    TruthPoint p;
    if (table.geographic) {
      if (!plane) {
        table.reference = {a, b};
        plane.emplace(table.reference);
      }
      plane->to_plane(a, b, p.x_m, p.y_m);
    } else {
      p.x_m = a, p.y_m = b;
    }
    if (net_x_col >= 0 && net_y_col >= 0) {
      number(static_cast<std::size_t>(net_x_col), p.net_x_m);
      number(static_cast<std::size_t>(net_y_col), p.net_y_m);
    }
    id.assign(f[id_col]);
    auto [it, added] = vessel_index.try_emplace(id, static_cast<int>(table.vessels.size()));
    if (added) table.vessels.push_back({id, std::string(f[type_col])});
    p.vessel = it->second;
    const double cog_rad = cog * std::numbers::pi / 180.0;
    p.vx_mps = sog * std::sin(cog_rad);
    p.vy_mps = sog * std::cos(cog_rad);
    p.heading_deg = heading;
    const long long ms = std::llround(t * 1000.0);
    // Rows come step by step: look the step up only when the time changes.
    if (ms != last_ms) {
      auto [step, new_step] = step_of_ms.try_emplace(ms, table.steps.size());
      if (new_step) table.steps.push_back({t, {}});
      last_step = step->second;
      last_ms = ms;
    }
    table.steps[last_step].points.push_back(p);
    if (first) {
      table.min_x_m = table.max_x_m = p.x_m;
      table.min_y_m = table.max_y_m = p.y_m;
      first = false;
    }
    table.min_x_m = std::min(table.min_x_m, p.x_m), table.max_x_m = std::max(table.max_x_m, p.x_m);
    table.min_y_m = std::min(table.min_y_m, p.y_m), table.max_y_m = std::max(table.max_y_m, p.y_m);
  }
  if (table.steps.empty())
    throw std::runtime_error(path + ": no truth rows (the run had no vessel under way)");
  std::sort(table.steps.begin(), table.steps.end(),
            [](const TruthStep& x, const TruthStep& y) { return x.t_s < y.t_s; });
  return table;
}

}  // namespace vw::score
