#include "vessel/vessel_type_json.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "core/angles.h"
#include "core/config_error.h"
#include "core/config_json.h"
#include "core/json_object_reader.h"

namespace vw::vessel {
namespace {

using core::ConfigError;
using core::ObjectReader;
using nlohmann::json;

// A table given as {"<x_key>": [...], "<y_key>": [...]}.
core::LinearTable read_table(ObjectReader& parent, const std::string& key, const std::string& x_key,
                             const std::string& y_key, bool y_positive, bool y_increasing) {
  ObjectReader r = parent.child(key);
  const auto x = r.numbers(x_key);
  const auto y = r.numbers(y_key);
  r.reject_unknown_keys();
  if (x.size() != y.size()) {
    r.fail(parent.at(key),
           std::to_string(x.size()) + " " + x_key + " values but " + std::to_string(y.size()) +
               " " + y_key + " values",
           "give one value of each per table row");
  }
  for (std::size_t i = 1; i < x.size(); ++i) {
    if (!(x[i] > x[i - 1])) {
      r.fail(r.at(x_key) + "/" + std::to_string(i), "must increase strictly along the table");
    }
    if (y_increasing && !(y[i] > y[i - 1])) {
      r.fail(r.at(y_key) + "/" + std::to_string(i),
             "must increase strictly (more revolutions give more speed)");
    }
  }
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (y_positive && !(y[i] > 0.0)) {
      r.fail(r.at(y_key) + "/" + std::to_string(i), "must be > 0 (a time constant)");
    }
  }
  return core::LinearTable(x, y, parent.at(key));
}

}  // namespace

VesselType vessel_type_from_json(const json& j, const std::string& file) {
  ObjectReader root(j, file, "");
  VesselType t;
  t.name = root.required("name").is_string() ? root.required("name").get<std::string>() : "";
  if (t.name.empty()) root.fail("/name", "must be a non-empty string");
  t.description = root.text("description", "");
  t.source = root.text("source", "");
  t.length_m = root.positive("length_m");
  t.beam_m = root.positive("beam_m");
  t.draft_m = root.positive("draft_m");
  t.air_draft_m = root.non_negative("air_draft_m", 0.0);
  t.service_speed_mps = root.positive("service_speed_mps");

  ObjectReader rudder = root.child("rudder");
  t.rudder_max_rad = core::deg_to_rad(rudder.positive("max_deg"));
  t.rudder_rate_radps = core::deg_to_rad(rudder.positive("rate_degps"));
  rudder.reject_unknown_keys();
  if (t.rudder_max_rad > core::deg_to_rad(90.0)) rudder.fail("/rudder/max_deg", "must be ≤ 90");

  ObjectReader engines = root.child("engines");
  const double count = engines.number("count", 1.0);
  if (count != 1.0 && count != 2.0) engines.fail("/engines/count", "must be 1 or 2");
  t.engine_count = static_cast<int>(count);
  t.rpm_min = engines.number("rpm_min");
  t.rpm_max = engines.positive("rpm_max");
  t.rpm_rate_per_s = engines.positive("rpm_rate_per_s");
  engines.reject_unknown_keys();
  if (t.rpm_min > 0.0) engines.fail("/engines/rpm_min", "must be ≤ 0 (astern limit)");

  ObjectReader speed = root.child("speed");
  t.constant_speed = speed.boolean("constant", false);
  t.steady_speed_mps_by_rpm =
      read_table(speed, "steady_speed_by_rpm", "rpm", "speed_mps", false, true);
  t.speed_time_constant_s_by_speed =
      read_table(speed, "time_constant_by_speed", "speed_mps", "time_constant_s", true, false);
  speed.reject_unknown_keys();

  ObjectReader yaw = root.child("yaw");
  t.yaw_gain_per_s_by_speed =
      read_table(yaw, "gain_by_speed", "speed_mps", "gain_per_s", false, false);
  t.yaw_time_constant_s_by_speed =
      read_table(yaw, "time_constant_by_speed", "speed_mps", "time_constant_s", true, false);
  t.norrbin_n3_s2_by_speed =
      yaw.optional("norrbin_n3_by_speed")
          ? read_table(yaw, "norrbin_n3_by_speed", "speed_mps", "n3_s2", false, false)
          : core::LinearTable::constant(0.0);
  t.differential_yaw_radps_per_rpm_by_speed =
      yaw.optional("differential_thrust_by_speed")
          ? read_table(yaw, "differential_thrust_by_speed", "speed_mps", "radps_per_rpm", false,
                       false)
          : core::LinearTable::constant(0.0);
  t.lateral_arm_m = yaw.number("lateral_arm_m", 0.0);
  t.longitudinal_arm_m = yaw.number("longitudinal_arm_m", 0.0);
  yaw.reject_unknown_keys();
  for (double n3 : t.norrbin_n3_s2_by_speed.y()) {
    if (n3 < 0.0) yaw.fail("/yaw/norrbin_n3_by_speed/n3_s2", "must be ≥ 0 (a restoring term)");
  }

  if (const json* drift = root.optional("drift")) {
    ObjectReader d(*drift, file, "/drift");
    t.current_weight = d.non_negative("current_weight", 1.0);
    t.wind_weight = d.non_negative("wind_weight", 0.0);
    d.reject_unknown_keys();
  }
  root.reject_unknown_keys();
  return t;
}

VesselType read_vessel_type_file(const std::string& file) {
  // The strict reader: a size limit, repeated keys and overflowing numbers refused.
  return vessel_type_from_json(core::parse_config_json(core::read_config_file(file), file), file);
}

}  // namespace vw::vessel
