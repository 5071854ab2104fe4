#include "world/magnetic_variation.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/strict_number.h"
#include "world/world_file.h"

namespace vw::world {
namespace {

// A property as a number: enc2sumo writes VALMAG and VALACM as numbers and RYRMGV (a year,
// "2021") as text.
std::optional<double> number_of(const nlohmann::json& props, const char* key) {
  if (!props.contains(key)) return std::nullopt;
  const auto& v = props.at(key);
  if (v.is_number()) return v.get<double>();
  if (v.is_string()) return core::parse_strict_number(v.get<std::string>());
  return std::nullopt;
}

bool inside(const std::vector<std::vector<core::NetPoint>>& rings, core::NetPoint p) {
  bool in = false;
  for (const auto& ring : rings) {
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
      const auto& a = ring[i];
      const auto& b = ring[j];
      if ((a.y_m > p.y_m) != (b.y_m > p.y_m) &&
          p.x_m < (b.x_m - a.x_m) * (p.y_m - a.y_m) / (b.y_m - a.y_m) + a.x_m)
        in = !in;
    }
  }
  return in;
}

}  // namespace

MagneticVariation MagneticVariation::uniform(double variation_deg) {
  MagneticVariation m;
  m.uniform_deg_ = variation_deg;
  return m;
}

MagneticVariation MagneticVariation::from_world(const nlohmann::json& world,
                                                const std::string& file) {
  MagneticVariation m;
  const auto& features = world.at("features");
  for (std::size_t i = 0; i < features.size(); ++i) {
    const auto& f = features[i];
    if (!f.contains("properties") || f.at("properties").value("class", "") != "MAGVAR") continue;
    const auto& props = f.at("properties");
    const std::string where = file + ": feature " + std::to_string(i) + " (MAGVAR)";
    const auto valmag = number_of(props, "VALMAG");
    const auto year = number_of(props, "RYRMGV");
    if (!valmag || std::abs(*valmag) > 180.0)
      throw std::runtime_error(where + ": VALMAG must be the variation in degrees, -180 … 180");
    if (!year || *year < 1800.0 || *year > 2200.0)
      throw std::runtime_error(where + ": RYRMGV must be the reference year (e.g. 2021)");
    const double change_min = number_of(props, "VALACM").value_or(0.0);
    if (std::abs(change_min) > 600.0)
      throw std::runtime_error(where + ": VALACM must be the annual change in minutes of arc");
    const Value value{*valmag, *year, change_min / 60.0};
    if (!f.contains("geometry") || f.at("geometry").is_null()) continue;
    const auto& g = f.at("geometry");
    const std::string type = g.value("type", "");
    if (type == "Point") {
      m.roses_.push_back(
          {{g.at("coordinates").at(0).get<double>(), g.at("coordinates").at(1).get<double>()},
           value});
    } else if (type == "MultiPoint") {
      for (const auto& c : g.at("coordinates"))
        m.roses_.push_back({{c.at(0).get<double>(), c.at(1).get<double>()}, value});
    } else if (type == "Polygon" || type == "MultiPolygon") {
      m.areas_.push_back({polylines_of(g), value});
    }
  }
  return m;
}

std::optional<double> MagneticVariation::variation_deg(core::NetPoint p, double year) const {
  if (uniform_deg_) return uniform_deg_;
  if (!roses_.empty()) {
    const Rose* nearest = nullptr;
    double best = std::numeric_limits<double>::max();
    for (const auto& r : roses_) {
      const double d = std::hypot(r.where.x_m - p.x_m, r.where.y_m - p.y_m);
      if (d < best) best = d, nearest = &r;
    }
    return nearest->value.at(year);
  }
  for (const auto& a : areas_) {
    if (inside(a.rings, p)) return a.value.at(year);
  }
  return std::nullopt;
}

double decimal_year_of_utc(double utc_s) { return 1970.0 + utc_s / (365.2425 * 86400.0); }

}  // namespace vw::world
