#include "app/maneuver_command.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/angles.h"
#include "core/strict_number.h"
#include "vessel/maneuvers.h"
#include "vessel/vessel_library.h"
#include "vessel/vessel_type_json.h"
#include "world/environment.h"

namespace vw::app {

const char* const kManeuverUsage =
    "usage: vwsim maneuver (--vessel NAME | --vessel-file FILE) [--test turn|zigzag|step]\n"
    "                      [--rudder-deg D] [--heading-change-deg H] [--speed-mps U]\n"
    "                      [--duration-s T] [--out FILE.csv]\n"
    "                      [--current-mps S --current-towards-deg C]\n"
    "  Runs an IMO standard manoeuvre (rudder ordered at t = 10 s after a steady straight\n"
    "  approach, heading north) and prints a JSON summary with the IMO MSC.137(76) verdicts.\n"
    "  Defaults: --test turn, --rudder-deg 35 (turn, step) or 10 (zigzag), --heading-change-deg\n"
    "  equal to the rudder angle, --speed-mps the type's service speed, --duration-s long\n"
    "  enough for every figure. CSV columns: t_s,x_m,y_m,psi_deg,r_degps,delta_deg,v_mps.\n";

namespace {

void write_csv(const std::string& path, const std::vector<vessel::ManeuverSample>& samples) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "t_s,x_m,y_m,psi_deg,r_degps,delta_deg,v_mps\n";
  char line[256];
  for (const auto& s : samples) {
    std::snprintf(line, sizeof line, "%.3f,%.4f,%.4f,%.6f,%.8f,%.6f,%.6f\n", s.t_s, s.x_m, s.y_m,
                  s.psi_deg, s.r_degps, s.delta_deg, s.v_mps);
    out << line;
  }
  if (!out) throw std::runtime_error("writing " + path + " failed");
}

}  // namespace

int maneuver_command(const std::vector<std::string>& args) {
  std::string vessel_name, vessel_file, out_file;
  vessel::ManeuverSettings settings;
  bool rudder_given = false, heading_given = false;
  double current_mps = 0.0, current_towards_deg = 0.0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw std::invalid_argument(a + " needs a value");
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kManeuverUsage, stdout);
      return 0;
    }
    if (a == "--vessel") {
      vessel_name = value();
    } else if (a == "--vessel-file") {
      vessel_file = value();
    } else if (a == "--test") {
      const std::string t = value();
      if (t == "turn")
        settings.test = vessel::ManeuverTest::turn;
      else if (t == "zigzag")
        settings.test = vessel::ManeuverTest::zigzag;
      else if (t == "step")
        settings.test = vessel::ManeuverTest::step;
      else
        throw std::invalid_argument("--test must be turn, zigzag or step, got '" + t + "'");
    } else if (a == "--rudder-deg") {
      settings.rudder_deg = vw::core::parse_cli_number(a, value());
      rudder_given = true;
    } else if (a == "--heading-change-deg") {
      settings.heading_change_deg = vw::core::parse_cli_number(a, value());
      if (!(settings.heading_change_deg > 0.0)) throw std::invalid_argument(a + " must be > 0");
      heading_given = true;
    } else if (a == "--speed-mps") {
      settings.speed_mps = vw::core::parse_cli_number(a, value());
      if (!(settings.speed_mps > 0.0)) throw std::invalid_argument(a + " must be > 0");
    } else if (a == "--duration-s") {
      settings.duration_s = vw::core::parse_cli_number(a, value());
      if (!(settings.duration_s > settings.order_time_s)) {
        throw std::invalid_argument(a + " must be > 10 (the rudder is ordered at t = 10 s)");
      }
    } else if (a == "--out") {
      out_file = value();
    } else if (a == "--current-mps") {
      current_mps = vw::core::parse_cli_number(a, value());
      if (current_mps < 0.0) throw std::invalid_argument(a + " must be >= 0");
    } else if (a == "--current-towards-deg") {
      current_towards_deg = vw::core::parse_cli_number(a, value());
    } else {
      throw std::invalid_argument("maneuver: unknown argument '" + a + "'");
    }
  }
  if (vessel_name.empty() == vessel_file.empty()) {
    throw std::invalid_argument("maneuver needs exactly one of --vessel NAME, --vessel-file FILE");
  }
  if (!rudder_given)
    settings.rudder_deg = settings.test == vessel::ManeuverTest::zigzag ? 10.0 : 35.0;
  if (!heading_given) settings.heading_change_deg = std::abs(settings.rudder_deg);
  if (settings.test == vessel::ManeuverTest::zigzag && settings.rudder_deg == 0.0) {
    throw std::invalid_argument("--test zigzag needs --rudder-deg != 0");
  }

  std::shared_ptr<const vessel::VesselType> type;
  if (!vessel_file.empty()) {
    type = std::make_shared<const vessel::VesselType>(vessel::read_vessel_type_file(vessel_file));
  } else {
    vessel::VesselLibrary library;
    library.add_directory(vessel::default_vessel_library_directory());
    type = library.find(vessel_name);
  }
  world::Environment environment;
  environment.current = std::make_shared<world::UniformFlowField>(
      world::flow_towards(current_mps, current_towards_deg));

  const vessel::ManeuverResult r = vessel::run_maneuver(*type, settings, environment);
  if (!out_file.empty()) write_csv(out_file, r.samples);

  nlohmann::ordered_json j;
  j["vessel"] = type->name;
  j["test"] = vessel::maneuver_test_name(settings.test);
  j["rudder_deg"] = r.rudder_deg;
  if (settings.test == vessel::ManeuverTest::zigzag)
    j["heading_change_deg"] = settings.heading_change_deg;
  j["speed_mps"] = r.approach_speed_mps;
  j["length_m"] = type->length_m;
  j["duration_s"] = r.samples.back().t_s;
  auto put = [&](const char* key, const std::optional<double>& v) {
    if (v) j[key] = *v;
  };
  put("advance_m", r.advance_m);
  put("transfer_m", r.transfer_m);
  put("tactical_diameter_m", r.tactical_diameter_m);
  put("steady_radius_m", r.steady_radius_m);
  put("steady_rot_degps", r.steady_rot_degps);
  put("overshoot1_deg", r.overshoot1_deg);
  put("overshoot2_deg", r.overshoot2_deg);
  put("initial_turning_m", r.initial_turning_m);
  nlohmann::ordered_json criteria = nlohmann::ordered_json::object();
  bool all_met = true, any_standard = false;
  for (const auto& c : r.criteria) {
    nlohmann::ordered_json e;
    e["value"] = c.value ? nlohmann::ordered_json(*c.value) : nlohmann::ordered_json(nullptr);
    e["limit"] = c.limit;
    e["unit"] = c.unit;
    e["met"] = c.met;
    e["standard_conditions"] = c.standard_conditions;
    e["rule"] = c.rule;
    criteria[c.name] = e;
    if (c.standard_conditions) all_met = all_met && c.met, any_standard = true;
  }
  j["imo_msc137"] = criteria;
  // Over the criteria run under their standard conditions; null when there were none.
  j["imo_msc137_met"] =
      any_standard ? nlohmann::ordered_json(all_met) : nlohmann::ordered_json(nullptr);
  j["model_step_failures"] = r.failed_steps;
  if (!out_file.empty()) j["csv"] = out_file;
  std::printf("%s\n", j.dump(2).c_str());
  return r.failed_steps == 0 ? 0 : 1;
}

}  // namespace vw::app
