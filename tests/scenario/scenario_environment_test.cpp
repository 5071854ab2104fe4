// The scenario's "environment" section with the new field kinds, read through the scenario
// reader: unknown keys stay errors with their JSON path.
#include <gtest/gtest.h>

#include "core/config_error.h"
#include "scenario/scenario.h"

using namespace vw;

namespace {

const std::string kBase = std::string(VW_SOURCE_DIR) + "/scenarios";

std::string with_environment(const std::string& environment) {
  return R"({"sumo": {"config": "../sumo_net/demo/demo.sumocfg"}, "environment": )" + environment +
         "}";
}

std::string error_for(const std::string& environment) {
  try {
    scenario::parse_scenario(with_environment(environment), "s.json", kBase);
  } catch (const core::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(ScenarioEnvironment, RiverCurrentAndGustyWindAreRead) {
  const auto s = scenario::parse_scenario(with_environment(R"({
      "current": {"river": {"axis": [[0, 0], [0, 2000]], "km_at_start": 5,
                            "speed_by_km": {"km": [5, 7], "speed_mps": [1, 2]},
                            "fairway_half_width_m": 40, "bank_distance_m": 120}},
      "wind": {"speed_mps": 7, "towards_deg": 45,
               "gusts": {"speed_sigma_mps": 1.2, "speed_time_constant_s": 6}}})"),
                                          "s.json", kBase);
  ASSERT_NE(s.current.field, nullptr);
  EXPECT_NEAR(s.current.field->at(0.0, 1000.0, 0.0).north_mps, 1.5, 1e-12);
  ASSERT_TRUE(s.wind.gusts.has_value());
  EXPECT_DOUBLE_EQ(s.wind.gusts->speed_sigma_mps, 1.2);
  const auto env = world::build_environment(s.current, s.wind, s.seed);
  EXPECT_NE(env.wind->at(0.0, 0.0, 50.0).east_mps, world::flow_towards(7.0, 45.0).east_mps);
}

TEST(ScenarioEnvironment, UnknownKeysAreErrorsWithTheirPath) {
  std::string e = error_for(R"({"tide": {}})");
  EXPECT_NE(e.find("s.json: /environment/tide: unknown field"), std::string::npos) << e;
  e = error_for(R"({"current": {"river": {"axis": [[0, 0], [0, 10]], "bank_distance_m": 50,
      "speed_by_km": {"km": [0], "speed_mps": [1]}, "fairway_m": 3}}})");
  EXPECT_NE(e.find("s.json: /environment/current/river/fairway_m: unknown field"),
            std::string::npos)
      << e;
  e = error_for(R"({"wind": {"speed_mps": 3, "gusts": {"sigma": 1}}})");
  EXPECT_NE(e.find("s.json: /environment/wind/gusts/sigma: unknown field"), std::string::npos) << e;
}

TEST(ScenarioEnvironment, VisibilityIsOptionalAndRangeChecked) {
  const auto clear = scenario::parse_scenario(with_environment("{}"), "s.json", kBase);
  EXPECT_FALSE(clear.visibility_m.has_value());  // unlimited
  const auto fog =
      scenario::parse_scenario(with_environment(R"({"visibility_m": 800})"), "s.json", kBase);
  ASSERT_TRUE(fog.visibility_m.has_value());
  EXPECT_EQ(*fog.visibility_m, 800.0);
  for (const char* bad :
       {R"({"visibility_m": 0})", R"({"visibility_m": 2e5})", R"({"visibility_m": "fog"})"}) {
    const std::string e = error_for(bad);
    EXPECT_NE(e.find("s.json: /environment/visibility_m"), std::string::npos) << e;
  }
  EXPECT_NE(error_for(R"({"visibility_m": 0})").find("leave it out for unlimited"),
            std::string::npos);
}
