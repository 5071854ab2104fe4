#include "sensors/depth_lookup.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/json_object_reader.h"
#include "sensors/chart_file.h"

namespace vw::sensors {
namespace {

double segment_distance(core::NetPoint p, core::NetPoint a, core::NetPoint b) {
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
  const double len2 = dx * dx + dy * dy;
  double u = len2 > 0.0 ? ((p.x_m - a.x_m) * dx + (p.y_m - a.y_m) * dy) / len2 : 0.0;
  u = std::clamp(u, 0.0, 1.0);
  return std::hypot(p.x_m - (a.x_m + u * dx), p.y_m - (a.y_m + u * dy));
}

std::vector<core::NetPoint> read_points(const nlohmann::json& j, const core::ObjectReader& r,
                                        const std::string& path, std::size_t min_count) {
  if (!j.is_array() || j.size() < min_count) {
    r.fail(path, "must be an array of at least " + std::to_string(min_count) + " [x_m, y_m] pairs");
  }
  std::vector<core::NetPoint> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const auto& p = j[i];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
      r.fail(path + "/" + std::to_string(i), "must be [x_m, y_m]");
    }
    out.push_back({p[0].get<double>(), p[1].get<double>()});
  }
  return out;
}

}  // namespace

AxisProfileDepth::AxisProfileDepth(std::vector<core::NetPoint> axis, core::LinearTable profile)
    : axis_(std::move(axis)), profile_(std::move(profile)) {}

double AxisProfileDepth::distance_to_axis_m(core::NetPoint p) const {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < axis_.size(); ++i)
    best = std::min(best, segment_distance(p, axis_[i], axis_[i + 1]));
  return best;
}

std::optional<double> AxisProfileDepth::depth_m(core::NetPoint p) const {
  return profile_(distance_to_axis_m(p));
}

std::unique_ptr<DepthLookup> read_depth_lookup(const nlohmann::json& j, const std::string& file,
                                               const std::string& path) {
  core::ObjectReader r(j, file, path);
  std::unique_ptr<DepthLookup> out;
  if (r.optional("constant_m")) {
    const double d = r.positive("constant_m");
    out = std::make_unique<ConstantDepth>(d);
  } else if (r.optional("axis")) {
    auto axis = read_points(r.required("axis"), r, r.at("axis"), 2);
    const auto& prof = r.required("profile");
    const auto pts = read_points(prof, r, r.at("profile"), 1);
    std::vector<double> x, y;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (pts[i].y_m <= 0.0)
        r.fail(r.at("profile") + "/" + std::to_string(i), "depth must be > 0 m");
      if (!x.empty() && pts[i].x_m <= x.back())
        r.fail(r.at("profile") + "/" + std::to_string(i), "distances must increase");
      x.push_back(pts[i].x_m);
      y.push_back(pts[i].y_m);
    }
    out = std::make_unique<AxisProfileDepth>(std::move(axis),
                                             core::LinearTable(x, y, "depth profile"));
  } else if (r.optional("chart")) {
    const std::string world = chart_file_path(r, file);
    try {
      out = std::make_unique<ChartAreaDepth>(world);
    } catch (const std::runtime_error& e) {
      r.fail(r.at("chart"), e.what(),
             "give the NAME.world.json that enc2sumo writes beside NAME.net.xml");
    }
  } else {
    r.fail(path, "needs \"constant_m\", \"axis\" + \"profile\", or \"chart\"",
           "e.g. {\"constant_m\": 8.0} or {\"chart\": \"../sumo_net/charts/US4MD81M.world.json\"}");
  }
  r.reject_unknown_keys();
  return out;
}

}  // namespace vw::sensors
