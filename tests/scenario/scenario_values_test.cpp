// Nonsense values in a scenario are refused at load time with the file, the JSON path and the fix;
// values that would hang the run (too many sub-steps or truth rows) are refused too.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/config_error.h"
#include "scenario/scenario.h"
#include "scenario/simulation_run.h"

using namespace vw;

namespace {

const std::string kBase = std::string(VW_SOURCE_DIR) + "/scenarios";
const std::string kSumo = R"("sumo": {"config": "../sumo_net/demo/demo.sumocfg"})";

// The message of the ConfigError for a scenario with `fields` besides the demo SUMO config.
std::string error_for(const std::string& fields) {
  try {
    scenario::parse_scenario("{" + kSumo + (fields.empty() ? "" : ", " + fields) + "}", "s.json",
                             kBase);
  } catch (const core::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

bool names(const std::string& message, const std::string& path) {
  return message.find("s.json: " + path + ":") != std::string::npos;
}

}  // namespace

TEST(ScenarioValues, EnvironmentOutsidePhysicalRanges) {
  for (const std::string speed : {"1e6", "1e12", "121"}) {
    const std::string e = error_for(R"("environment": {"wind": {"speed_mps": )" + speed + "}}");
    EXPECT_TRUE(names(e, "/environment/wind/speed_mps")) << e;
    EXPECT_NE(e.find("0…120"), std::string::npos) << e;
  }
  const std::string current = error_for(R"("environment": {"current": {"speed_mps": 500}})");
  EXPECT_TRUE(names(current, "/environment/current/speed_mps")) << current;
  for (const std::string dir : {"1e300", "-1e300"}) {
    const std::string e =
        error_for(R"("environment": {"current": {"speed_mps": 1, "towards_deg": )" + dir + "}}");
    EXPECT_TRUE(names(e, "/environment/current/towards_deg")) << e;
  }
  // Inside the ranges: accepted.
  EXPECT_EQ(error_for(R"("environment": {"wind": {"speed_mps": 30, "towards_deg": -90}})"),
            "no error");
}

TEST(ScenarioValues, TimingBoundsStepCounts) {
  EXPECT_TRUE(names(error_for(R"("time": {"step_length_s": 1e9})"), "/time/step_length_s"));
  EXPECT_TRUE(
      names(error_for(R"("time": {"step_length_s": 10, "duration_s": 5})"), "/time/duration_s"));
  const std::string substep = error_for(R"("time": {"model_substep_s": 1e-7})");
  EXPECT_TRUE(names(substep, "/time/model_substep_s")) << substep;
  const std::string per_step =
      error_for(R"("time": {"step_length_s": 60, "model_substep_s": 0.001})");
  EXPECT_TRUE(names(per_step, "/time/model_substep_s")) << per_step;
  EXPECT_NE(per_step.find("sub-steps per step"), std::string::npos) << per_step;
  EXPECT_TRUE(
      names(error_for(R"("outputs": {"truth_interval_s": 1e-9})"), "/outputs/truth_interval_s"));
}

TEST(ScenarioValues, SumoStepIsAWholeMultipleOfTheModelsStep) {
  for (const std::string bad : {"1.5", "0.5", "0", "61"}) {
    const std::string e = error_for(R"("time": {"sumo_step_s": )" + bad + "}");
    EXPECT_TRUE(names(e, "/time/sumo_step_s")) << e;
  }
  EXPECT_NE(error_for(R"("time": {"sumo_step_s": 2.5})").find("whole multiple of step_length_s"),
            std::string::npos);
  auto multiple = [](const std::string& time) {
    return scenario::parse_scenario("{" + kSumo + R"(, "time": )" + time + "}", "s.json", kBase)
        .sumo_step_multiple;
  };
  EXPECT_EQ(multiple("{}"), 1);
  EXPECT_EQ(multiple(R"({"sumo_step_s": 3})"), 3);
  EXPECT_EQ(multiple(R"({"step_length_s": 0.1, "sumo_step_s": 0.3, "model_substep_s": 0.1})"), 3);
  // SUMO counts time in milliseconds: a coarser SUMO step needs both steps in whole ones.
  const std::string sub_ms = error_for(
      R"("time": {"step_length_s": 0.0015, "sumo_step_s": 0.0045, "model_substep_s": 0.001})");
  EXPECT_TRUE(names(sub_ms, "/time/sumo_step_s")) << sub_ms;
  EXPECT_NE(sub_ms.find("whole milliseconds"), std::string::npos) << sub_ms;
  EXPECT_EQ(error_for(R"("time": {"step_length_s": 0.0015, "model_substep_s": 0.001})"),
            "no error");
}

TEST(ScenarioValues, SumoStepIsSetAsideWithTraciClientsOrTheGui) {
  scenario::Scenario s =
      scenario::parse_scenario("{" + kSumo + R"(, "time": {"sumo_step_s": 2}})", "s.json", kBase);
  auto step_length = [](const scenario::Scenario& sc) {
    const auto args = scenario::sumo_arguments(sc, 1);
    const auto at = std::find(args.begin(), args.end(), "--step-length");
    return at == args.end() ? std::string("none") : *(at + 1);
  };
  EXPECT_EQ(scenario::sumo_step_multiple_of(s), 2);
  EXPECT_EQ(step_length(s), "2.000000");
  s.traci.enabled = true;
  EXPECT_EQ(scenario::sumo_step_multiple_of(s), 1);
  EXPECT_EQ(step_length(s), "1.000000");
  s.traci.enabled = false;
  s.traci.gui = true;
  EXPECT_EQ(scenario::sumo_step_multiple_of(s), 1);
}

TEST(ScenarioValues, StartUtcMustBeARealTime) {
  for (const std::string t :
       {"2026-02-31T00:00:00Z", "-999-01-01T00:00:00Z", "2026-06-10T08:00:00Zjunk",
        "2026-06-10T08:00:00Z ", "1900-01-01T00:00:00Z", "2026-13-01T00:00:00Z"}) {
    const std::string e = error_for(R"("start_utc": ")" + t + "\"");
    EXPECT_TRUE(names(e, "/start_utc")) << t << ": " << e;
  }
  EXPECT_NE(error_for(R"("start_utc": "2026-02-31T00:00:00Z")").find("28 days"), std::string::npos);
  EXPECT_EQ(error_for(R"("start_utc": "2028-02-29T23:59:59.25Z")"), "no error");  // a leap day
}

TEST(ScenarioValues, JsonThatTheLibraryWouldAcceptSilently) {
  const std::string twice = error_for(R"("time": {"duration_s": 60, "duration_s": 120})");
  EXPECT_TRUE(names(twice, "/time/duration_s")) << twice;
  EXPECT_NE(twice.find("twice"), std::string::npos) << twice;
  const std::string nested =
      error_for(R"("radar": {"sites": [{"id": "a"}, {"id": "b", "id": "c"}]})");
  EXPECT_TRUE(names(nested, "/radar/sites/1/id")) << nested;
  const std::string overflow = error_for(R"("seed": 1e999)");
  EXPECT_NE(overflow.find("s.json"), std::string::npos) << overflow;
  EXPECT_NE(overflow.find("must fit a double"), std::string::npos) << overflow;
}

TEST(ScenarioValues, SumoConfigAndNetTogether) {
  const std::string e = error_for(
      R"("sumo": {"config": "../sumo_net/demo/demo.sumocfg", "net": "../sumo_net/demo/demo.net.xml", "routes": ["../sumo_net/demo/demo.rou.xml"]})");
  // error_for already gives a "sumo" key: this one repeats it, so test with a scenario of its own.
  try {
    scenario::parse_scenario(
        R"({"sumo": {"config": "../sumo_net/demo/demo.sumocfg", "net": "../sumo_net/demo/demo.net.xml",
                                          "routes": ["../sumo_net/demo/demo.rou.xml"]}})",
        "s.json", kBase);
    FAIL() << "config with net accepted";
  } catch (const core::ConfigError& err) {
    EXPECT_TRUE(names(err.what(), "/sumo/net")) << err.what();
  }
  EXPECT_TRUE(names(e, "/sumo")) << e;  // the repeated key
}

TEST(ScenarioValues, NamesAndOutputFilesStayInsideTheOutputFolder) {
  for (const std::string n : {"../escape", "/tmp/abs", "a/b", ""}) {
    const std::string e = error_for(R"("name": ")" + n + "\"");
    EXPECT_TRUE(names(e, "/name")) << n << ": " << e;
  }
  const std::string longname = error_for(R"("name": ")" + std::string(300, 'x') + "\"");
  EXPECT_TRUE(names(longname, "/name")) << longname;
  EXPECT_NE(longname.find("300 characters"), std::string::npos) << longname;
}

TEST(ScenarioValues, OwnShipAndVesselRadarMustNameAVesselOfTheDemand) {
  const std::string ais = error_for(R"("ais": {"own_ship": {"vessel": "no_such_ship"}})");
  EXPECT_TRUE(names(ais, "/ais/own_ship/vessel")) << ais;
  EXPECT_NE(ais.find("demo.rou.xml"), std::string::npos) << ais;
  const std::string radar = error_for(R"("radar": {"vessels": [{"vessel_id": "ghost"}]})");
  EXPECT_TRUE(names(radar, "/radar/vessels/0/vessel_id")) << radar;
  EXPECT_EQ(error_for(R"("ais": {"own_ship": {"vessel": "start_U_D_inland_motor_cargo.3"}})"),
            "no error");
  // With external TraCI clients the demand is not known before the run: no error at load time.
  EXPECT_EQ(error_for(R"("traci": {}, "ais": {"own_ship": {"vessel": "added_later"}})"),
            "no error");
}

TEST(ScenarioValues, ScenarioFileSizeIsLimited) {
  try {
    scenario::read_scenario_file("/dev/zero");
    FAIL() << "/dev/zero read as a scenario";
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/zero"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("16 MiB"), std::string::npos) << e.what();
  }
}

TEST(ScenarioValues, SumoDemandScaleAndOwnOptions) {
  const std::string sumo = R"("sumo": {"config": "../sumo_net/demo/demo.sumocfg", "extra_args": )";
  auto error_with_args = [&](const std::string& args) {
    try {
      scenario::parse_scenario("{" + sumo + args + "}}", "s.json", kBase);
    } catch (const core::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // SUMO itself takes these and then runs forever (1e12) or with no demand at all (nan).
  for (const std::string bad : {"nan", "1e12", "-1", "101", " 2", "0x10"}) {
    const std::string e = error_with_args(R"(["--scale", ")" + bad + R"("])");
    EXPECT_TRUE(names(e, "/sumo/extra_args/1")) << bad << ": " << e;
  }
  EXPECT_TRUE(names(error_with_args(R"(["--scale"])"), "/sumo/extra_args/0"));
  EXPECT_TRUE(
      names(error_with_args(R"(["--no-warnings", "true", "--seed", "3"])"), "/sumo/extra_args/2"));
  EXPECT_EQ(error_with_args(R"(["--scale", "1.5", "--random-depart-offset", "300"])"), "no error");
}

TEST(ScenarioValues, EventTimesAndAmountsHaveRanges) {
  const std::string failure =
      R"({"vessel": "v", "sensor": "gps", "mode": "step_offset", "offset": OFFSET})";
  auto event = [](const std::string& t, const std::string& kind, const std::string& body) {
    return R"("events": [{"t_s": )" + t + R"(, ")" + kind + R"(": )" + body + "}]";
  };
  const std::string late = error_for(event("1e300", "hand_back", R"({"vessel": "v"})"));
  EXPECT_TRUE(names(late, "/events/0/t_s")) << late;
  std::string huge = failure;
  huge.replace(huge.find("OFFSET"), 6, "-1e300");
  const std::string offset = error_for(event("10", "sensor_failure", huge));
  EXPECT_TRUE(names(offset, "/events/0/sensor_failure/offset")) << offset;
  const std::string ramp = error_for(
      event("10", "weather", R"({"wind": {"speed_mps": 5, "towards_deg": 0}, "ramp_s": 1e300})"));
  EXPECT_TRUE(names(ramp, "/events/0/weather/ramp_s")) << ramp;
  const std::string rain = error_for(
      event("10", "weather",
            R"({"rain_cells": [{"x_m": 7e22, "y_m": 0, "radius_m": 100, "rate_mm_h": 5}]})"));
  EXPECT_TRUE(names(rain, "/events/0/weather/rain_cells/0/x_m")) << rain;
}

TEST(ScenarioValues, TraciClientTimeoutHasARange) {
  for (const std::string timeout : {"0", "0.1", "-5", "1e9", "\"60\""}) {
    const std::string e = error_for(R"("traci": {"client_timeout_s": )" + timeout + "}");
    EXPECT_TRUE(names(e, "/traci/client_timeout_s")) << timeout << ": " << e;
  }
  EXPECT_NE(error_for(R"("traci": {"client_timeout_s": 0.1})").find("from 0.5 to 86400"),
            std::string::npos);
  EXPECT_EQ(error_for(R"("traci": {"client_timeout_s": 0.5})"), "no error");
  const scenario::Scenario s = scenario::parse_scenario(
      "{" + kSumo + R"(, "traci": {"client_timeout_s": 600})" + "}", "s.json", kBase);
  EXPECT_EQ(s.traci.client_timeout_s, 600.0);
  EXPECT_EQ(scenario::parse_scenario("{" + kSumo + R"(, "traci": {}})", "s.json", kBase)
                .traci.client_timeout_s,
            60.0);
}
