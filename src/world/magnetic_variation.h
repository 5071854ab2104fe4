#pragma once
// Magnetic variation (declination): the angle from true north to magnetic north, east positive,
// as a chart gives it in its MAGVAR features (S-57: VALMAG in degrees, east positive; RYRMGV the
// reference year; VALACM the annual change in minutes of arc per year, east positive). A
// magnetic bearing is the true bearing minus the variation. docs/frames.md, "Magnetic".
//
// Where the value comes from at a position: the nearest of the chart's compass roses (MAGVAR
// points, the values a navigator reads, with their annual change); a chart without points gives
// the isogonic area (MAGVAR area) that contains the position; elsewhere nothing.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/geodesy.h"

namespace vw::world {

class MagneticVariation {
 public:
  // One value for every position and year.
  static MagneticVariation uniform(double variation_deg);
  // The MAGVAR features (layer "magnetic_variation") of an enc2sumo world file. Throws
  // std::runtime_error naming the file and the feature when VALMAG or RYRMGV is missing or out
  // of range. A chart without MAGVAR gives an empty variation (has_values() false).
  static MagneticVariation from_world(const nlohmann::json& world, const std::string& file);

  bool has_values() const { return uniform_deg_.has_value() || !roses_.empty() || !areas_.empty(); }
  // The variation at p (net frame) in the decimal year `year` (e.g. 2026.44), east positive, or
  // nullopt when nothing covers p.
  std::optional<double> variation_deg(core::NetPoint p, double year) const;
  std::size_t rose_count() const { return roses_.size(); }
  std::size_t area_count() const { return areas_.size(); }

 private:
  struct Value {
    double variation_deg = 0.0;
    double reference_year = 0.0;
    double annual_change_deg = 0.0;
    double at(double year) const {
      return variation_deg + annual_change_deg * (year - reference_year);
    }
  };
  struct Rose {
    core::NetPoint where;
    Value value;
  };
  struct Area {
    std::vector<std::vector<core::NetPoint>> rings;  // outer ring and holes (even-odd rule)
    Value value;
  };
  std::optional<double> uniform_deg_;
  std::vector<Rose> roses_;
  std::vector<Area> areas_;
};

// The decimal year of a UTC instant (seconds since 1970), close enough for an annual change
// (the mean Gregorian year: within a day).
double decimal_year_of_utc(double utc_s);

}  // namespace vw::world
