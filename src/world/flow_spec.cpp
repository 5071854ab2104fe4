#include "world/flow_spec.h"

#include <filesystem>

#include "core/config_error.h"
#include "core/json_object_reader.h"
#include "world/grid_flow_field.h"
#include "world/river_current_field.h"
#include "world/true_north_flow_field.h"

namespace vw::world {
namespace {

using core::ObjectReader;

// Physical ranges (docs/scenario.md §environment). The fastest tidal races run about 8 m/s; the
// strongest gust ever measured was 113 m/s. A direction beyond one turn is a typo, not a bearing.
constexpr double kMaxCurrent_mps = 15.0;
constexpr double kMaxWind_mps = 120.0;
constexpr double kMaxDirection_deg = 360.0;
const char* const kCurrentWhy = "m/s of water current: the fastest tidal races run about 8 m/s";
const char* const kWindWhy = "m/s of wind: the strongest gust ever measured was 113 m/s";
const char* const kDirectionWhy = "degrees clockwise from north, −360…360";

std::shared_ptr<const FlowField> read_river(ObjectReader& parent) {
  ObjectReader r = parent.child("river");
  RiverCurrentSettings s;
  const nlohmann::json& axis = r.required("axis");
  if (!axis.is_array() || axis.size() < 2) {
    r.fail(r.at("axis"), "must be an array of at least two [x_m, y_m] points",
           "the waterway axis in the network frame, from upstream to downstream");
  }
  for (std::size_t i = 0; i < axis.size(); ++i) {
    const auto& p = axis[i];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
      r.fail(r.at("axis") + "/" + std::to_string(i), "must be a point [x_m, y_m]");
    }
    s.axis_m.emplace_back(p[0].get<double>(), p[1].get<double>());
    if (i > 0 && s.axis_m[i] == s.axis_m[i - 1]) {
      r.fail(r.at("axis") + "/" + std::to_string(i), "repeats the previous point");
    }
  }
  if (r.optional("km")) {
    s.axis_km = r.numbers("km");
    if (s.axis_km.size() != s.axis_m.size()) {
      r.fail(r.at("km"),
             "needs one river kilometre per axis point (" + std::to_string(s.axis_m.size()) + ")");
    }
    const bool up = s.axis_km[1] > s.axis_km[0];
    for (std::size_t i = 1; i < s.axis_km.size(); ++i) {
      if (up ? !(s.axis_km[i] > s.axis_km[i - 1]) : !(s.axis_km[i] < s.axis_km[i - 1])) {
        r.fail(r.at("km") + "/" + std::to_string(i),
               "must increase strictly or decrease strictly along the axis");
      }
    }
  } else {
    // Kilometres counted along the axis from km_at_start.
    double km = r.number("km_at_start", 0.0);
    s.axis_km.push_back(km);
    for (std::size_t i = 1; i < s.axis_m.size(); ++i) {
      km += std::hypot(s.axis_m[i].first - s.axis_m[i - 1].first,
                       s.axis_m[i].second - s.axis_m[i - 1].second) /
            1000.0;
      s.axis_km.push_back(km);
    }
  }
  ObjectReader m = r.child("speed_by_km");
  const auto km = m.numbers("km");
  const auto speed = m.numbers("speed_mps");
  m.reject_unknown_keys();
  if (km.size() != speed.size()) {
    m.fail(m.at("speed_mps"), "needs one speed per kilometre (" + std::to_string(km.size()) + ")");
  }
  for (std::size_t i = 0; i < km.size(); ++i) {
    if (i > 0 && !(km[i] > km[i - 1])) {
      m.fail(m.at("km") + "/" + std::to_string(i), "must increase strictly");
    }
    m.check_range(m.at("speed_mps") + "/" + std::to_string(i), speed[i], 0.0, kMaxCurrent_mps,
                  kCurrentWhy);
  }
  s.speed_mps_by_km = core::LinearTable(km, speed);
  s.fairway_half_width_m = r.non_negative("fairway_half_width_m", 0.0);
  s.bank_distance_m = r.positive("bank_distance_m");
  if (!(s.bank_distance_m > s.fairway_half_width_m)) {
    r.fail(r.at("bank_distance_m"), "must be larger than fairway_half_width_m");
  }
  s.bank_exponent = r.number("bank_exponent", 1.0 / 7.0);
  if (!(s.bank_exponent > 0.0)) r.fail(r.at("bank_exponent"), "must be > 0");
  r.reject_unknown_keys();
  return std::make_shared<RiverCurrentField>(std::move(s));
}

GustSettings read_gusts(ObjectReader& parent) {
  ObjectReader g = parent.child("gusts");
  GustSettings s;
  s.speed_sigma_mps =
      g.in_range("speed_sigma_mps", 0.0, 0.0, 50.0, "m/s standard deviation of the gust speed");
  s.speed_time_constant_s = g.number("speed_time_constant_s", s.speed_time_constant_s);
  s.direction_sigma_deg = g.in_range("direction_sigma_deg", 0.0, 0.0, 180.0,
                                     "degrees standard deviation of the gust direction");
  s.direction_time_constant_s = g.number("direction_time_constant_s", s.direction_time_constant_s);
  // The gust process advances in steps of step_s: at least 10 ms so a run's step count stays
  // bounded.
  s.step_s = g.in_range("step_s", s.step_s, 0.01, 3600.0, "seconds between gust updates");
  g.reject_unknown_keys();
  for (const char* key : {"speed_time_constant_s", "direction_time_constant_s", "step_s"}) {
    const double v = std::string(key) == "step_s"                  ? s.step_s
                     : std::string(key) == "speed_time_constant_s" ? s.speed_time_constant_s
                                                                   : s.direction_time_constant_s;
    if (!(v > 0.0)) g.fail(g.at(key), "must be > 0");
  }
  return s;
}

}  // namespace

FlowSpec parse_flow_spec(const nlohmann::json& j, const std::string& file,
                         const std::string& json_path, const std::string& base_directory,
                         FlowKind kind) {
  ObjectReader r(j, file, json_path);
  FlowSpec spec;
  const bool has_river = j.contains("river");
  const bool has_grid = j.contains("grid_file");
  const bool has_uniform = j.contains("speed_mps") || j.contains("towards_deg");
  if (has_river + has_grid + has_uniform > 1) {
    r.fail(json_path, "give one of speed_mps/towards_deg, river, grid_file");
  }
  if (has_river) {
    if (kind != FlowKind::current) {
      r.fail(r.at("river"), "a river profile is a water current", "use grid_file for wind");
    }
    spec.field = read_river(r);
  } else if (has_grid) {
    const nlohmann::json& g = r.required("grid_file");
    if (!g.is_string()) r.fail(r.at("grid_file"), "must be a file path (string)");
    std::filesystem::path p = g.get<std::string>();
    if (p.is_relative()) p = std::filesystem::path(base_directory) / p;
    const std::string path = p.lexically_normal().string();
    if (!std::filesystem::is_regular_file(path)) {
      r.fail(r.at("grid_file"), "file '" + path + "' does not exist",
             "paths are relative to the scenario file");
    }
    spec.field = std::make_shared<GridFlowField>(read_flow_grid_file(path));
    spec.from_true_north = true;
  } else {
    const double speed = kind == FlowKind::current
                             ? r.in_range("speed_mps", 0.0, 0.0, kMaxCurrent_mps, kCurrentWhy)
                             : r.in_range("speed_mps", 0.0, 0.0, kMaxWind_mps, kWindWhy);
    const double towards =
        r.in_range("towards_deg", 0.0, -kMaxDirection_deg, kMaxDirection_deg, kDirectionWhy);
    const FlowVector v = flow_towards(speed, towards);
    spec.east_mps = v.east_mps;
    spec.north_mps = v.north_mps;
    spec.from_true_north = true;
  }
  if (kind == FlowKind::wind && r.optional("gusts")) spec.gusts = read_gusts(r);
  r.reject_unknown_keys();
  return spec;
}

std::shared_ptr<const FlowField> build_flow_field(const FlowSpec& spec, std::uint64_t seed,
                                                  const std::string& stream_name) {
  std::shared_ptr<const FlowField> base =
      spec.field ? spec.field
                 : std::make_shared<UniformFlowField>(FlowVector{spec.east_mps, spec.north_mps});
  if (spec.gusts)
    base =
        std::make_shared<GustWindField>(base, *spec.gusts, core::RandomStream(seed, stream_name));
  const bool calm = !spec.field && !spec.gusts && spec.east_mps == 0.0 && spec.north_mps == 0.0;
  if (spec.from_true_north && spec.true_north && !calm)
    base = std::make_shared<TrueNorthFlowField>(base, *spec.true_north);
  return base;
}

Environment build_environment(const FlowSpec& current, const FlowSpec& wind, std::uint64_t seed) {
  Environment e;
  e.current = build_flow_field(current, seed, "environment.current");
  e.wind = build_flow_field(wind, seed, "environment.wind.gusts");
  return e;
}

}  // namespace vw::world
