#include "scenario/scenario.h"

#include <gtest/gtest.h>

#include "core/config_error.h"

using namespace vw;

namespace {

const std::string kBase = std::string(VW_SOURCE_DIR) + "/scenarios";

std::string error_for(const std::string& text) {
  try {
    scenario::parse_scenario(text, "s.json", kBase);
  } catch (const core::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(Scenario, EmbeddedDefaultPointsAtTheDemoNet) {
  const auto s = scenario::default_scenario();
  EXPECT_EQ(s.name, "default");
  EXPECT_NE(s.sumo.config_file.find("sumo_net/demo/demo.sumocfg"), std::string::npos);
  EXPECT_DOUBLE_EQ(s.duration_s, 3600.0);
  EXPECT_DOUBLE_EQ(s.step_length_s, 1.0);
}

TEST(Scenario, ReadsAllSections) {
  const auto s = scenario::parse_scenario(R"({
    "name": "x", "sumo": {"config": "../sumo_net/demo/demo.sumocfg", "extra_args": ["--verbose"]},
    "time": {"step_length_s": 0.5, "duration_s": 60, "model_substep_s": 0.05}, "seed": 7,
    "environment": {"current": {"speed_mps": 1.0, "towards_deg": 90}},
    "outputs": {"truth_interval_s": 2}})",
                                          "s.json", kBase);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_DOUBLE_EQ(s.step_length_s, 0.5);
  EXPECT_NEAR(s.current.east_mps, 1.0, 1e-12);
  EXPECT_NEAR(s.current.north_mps, 0.0, 1e-12);
  EXPECT_EQ(s.sumo.extra_args.at(0), "--verbose");
  EXPECT_DOUBLE_EQ(s.truth_interval_s, 2.0);
}

TEST(Scenario, TypoInKeyIsAnErrorWithItsPath) {
  const std::string e = error_for(R"({"sumo": {"config": "../sumo_net/demo/demo.sumocfg"},
                                      "time": {"duraton_s": 5}})");
  EXPECT_NE(e.find("s.json: /time/duraton_s: unknown field"), std::string::npos) << e;
  EXPECT_NE(e.find("duration_s"), std::string::npos) << e;  // the hint lists the right name
}

TEST(Scenario, MissingSumoFileIsNamed) {
  const std::string e = error_for(R"({"sumo": {"config": "nowhere.sumocfg"}})");
  EXPECT_NE(e.find("/sumo/config"), std::string::npos) << e;
  EXPECT_NE(e.find("nowhere.sumocfg"), std::string::npos) << e;
}

TEST(Scenario, MalformedJsonIsReported) {
  const std::string e = error_for(R"({"sumo": )");
  EXPECT_NE(e.find("s.json"), std::string::npos) << e;
  EXPECT_NE(e.find("not valid JSON"), std::string::npos) << e;
}

TEST(Scenario, ImpossibleTimingIsRejected) {
  EXPECT_NE(error_for(R"({"sumo": {"config": "../sumo_net/demo/demo.sumocfg"},
                         "time": {"step_length_s": 1, "model_substep_s": 2}})")
                .find("/time/model_substep_s"),
            std::string::npos);
  EXPECT_NE(error_for(R"({"sumo": {"config": "../sumo_net/demo/demo.sumocfg"}, "seed": -1})")
                .find("/seed"),
            std::string::npos);
}

TEST(Scenario, StartUtcAndSubsystemSections) {
  const auto s = scenario::parse_scenario(R"({
    "sumo": {"config": "../sumo_net/demo/demo.sumocfg"}, "start_utc": "2000-03-01T00:00:01.5Z",
    "sensors": {"anything": 1}})",
                                          "s.json", kBase);
  // 2000-03-01 is day 11017 of the Unix epoch (30 years with 7 leap days + Jan + Feb 2000).
  EXPECT_DOUBLE_EQ(s.start_utc_s, 11017.0 * 86400.0 + 1.5);
  EXPECT_EQ(s.sections.sensors["anything"], 1);
  EXPECT_TRUE(s.sections.radar.is_null());
  EXPECT_NE(error_for(R"({"sumo": {"config": "../sumo_net/demo/demo.sumocfg"},
                         "start_utc": "10:00"})")
                .find("/start_utc"),
            std::string::npos);
}

TEST(Scenario, TheWebStationListensWhereTheScenarioSaysOnAnIpAddressOnly) {
  const std::string demo = R"({"sumo": {"config": "../sumo_net/demo/demo.sumocfg"})";
  EXPECT_EQ(scenario::parse_scenario(demo + "}", "s.json", kBase).web.bind_address, "127.0.0.1");
  EXPECT_EQ(scenario::parse_scenario(demo + R"(, "web": {"bind_address": "::1"}})", "s.json", kBase)
                .web.bind_address,
            "::1");
  const std::string e = error_for(demo + R"(, "web": {"bind_address": "localhost"}})");
  EXPECT_NE(e.find("s.json: /web/bind_address: 'localhost' is not an IP address"),
            std::string::npos)
      << e;
  EXPECT_NE(error_for(demo + R"(, "web": {"port": 80}})").find("/web/port: unknown field"),
            std::string::npos);
}
