#include "world/flow_spec.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/config_error.h"
#include "world/gust_wind_field.h"

using namespace vw;
using nlohmann::json;

namespace {

const std::string kDir = (std::filesystem::path(VW_BINARY_DIR) / "test_out" / "flow_spec").string();

world::FlowSpec parse(const std::string& text, world::FlowKind kind = world::FlowKind::current) {
  return world::parse_flow_spec(json::parse(text), "s.json", "/environment/current", kDir, kind);
}

std::string error_for(const std::string& text, world::FlowKind kind = world::FlowKind::current) {
  try {
    parse(text, kind);
  } catch (const core::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

const char* const kRiver = R"({"river": {"axis": [[0, 0], [0, 1000]], "km_at_start": 20,
  "speed_by_km": {"km": [20, 21], "speed_mps": [1.0, 3.0]},
  "fairway_half_width_m": 30, "bank_distance_m": 80}})";

}  // namespace

TEST(FlowSpec, UniformFlowTowardsADirection) {
  const auto s = parse(R"({"speed_mps": 2.0, "towards_deg": 90})");
  EXPECT_NEAR(s.east_mps, 2.0, 1e-12);
  EXPECT_NEAR(s.north_mps, 0.0, 1e-12);
  EXPECT_EQ(s.field, nullptr);
  const auto field = world::build_flow_field(s, 1, "x");
  EXPECT_NEAR(field->at(5.0, 5.0, 0.0).east_mps, 2.0, 1e-12);
}

TEST(FlowSpec, RiverWithKilometresAlongTheAxis) {
  const auto s = parse(kRiver);
  ASSERT_NE(s.field, nullptr);
  // km 20.5 (counted from km_at_start along the axis): 2 m/s, north, on the axis.
  EXPECT_NEAR(s.field->at(0.0, 500.0, 0.0).north_mps, 2.0, 1e-12);
  EXPECT_EQ(s.field->at(80.0, 500.0, 0.0).north_mps, 0.0);
}

TEST(FlowSpec, GridFileIsResolvedAgainstTheScenarioDirectory) {
  std::filesystem::create_directories(kDir);
  std::ofstream(kDir + "/grid.json") << R"({"origin_x_m": 0, "origin_y_m": 0, "spacing_x_m": 10,
    "spacing_y_m": 10, "columns": 2, "rows": 2, "east_mps": [1, 1, 1, 1], "north_mps": [0, 0, 2, 2]})";
  const auto s = parse(R"({"grid_file": "grid.json"})", world::FlowKind::wind);
  EXPECT_NEAR(s.field->at(5.0, 5.0, 0.0).north_mps, 1.0, 1e-12);
  const std::string e = error_for(R"({"grid_file": "nowhere.json"})");
  EXPECT_NE(e.find("/environment/current/grid_file: file"), std::string::npos) << e;
}

TEST(FlowSpec, GustsOnWindAreSeeded) {
  const auto s = parse(R"({"speed_mps": 8, "towards_deg": 0,
    "gusts": {"speed_sigma_mps": 2, "speed_time_constant_s": 5, "direction_sigma_deg": 10}})",
                       world::FlowKind::wind);
  ASSERT_TRUE(s.gusts.has_value());
  EXPECT_DOUBLE_EQ(s.gusts->direction_time_constant_s, 30.0);  // the default
  const auto a = world::build_environment({}, s, 11);
  const auto b = world::build_environment({}, s, 11);
  const auto c = world::build_environment({}, s, 12);
  EXPECT_EQ(a.wind->at(0, 0, 100.0).north_mps, b.wind->at(0, 0, 100.0).north_mps);
  EXPECT_NE(a.wind->at(0, 0, 100.0).north_mps, c.wind->at(0, 0, 100.0).north_mps);
  EXPECT_NE(a.wind->at(0, 0, 100.0).north_mps, 8.0);
}

TEST(FlowSpec, BadInputNamesTheJsonPathAndTheRule) {
  std::string e = error_for(R"({"speed_mps": 1, "towrds_deg": 3})");
  EXPECT_NE(e.find("s.json: /environment/current/towrds_deg: unknown field"), std::string::npos)
      << e;
  e = error_for(R"({"speed_mps": 1, "river": {}})");
  EXPECT_NE(e.find("give one of"), std::string::npos) << e;
  e = error_for(kRiver, world::FlowKind::wind);
  EXPECT_NE(e.find("/environment/current/river: a river profile is a water current"),
            std::string::npos)
      << e;
  e = error_for(R"({"speed_mps": 1, "gusts": {"speed_sigma_mps": 1}})");
  EXPECT_NE(e.find("/environment/current/gusts: unknown field"), std::string::npos) << e;
  e = error_for(R"({"river": {"axis": [[0, 0], [0, 1000]], "bank_distance_m": 80,
    "speed_by_km": {"km": [2, 1], "speed_mps": [1, 1]}}})");
  EXPECT_NE(e.find("/environment/current/river/speed_by_km/km/1: must increase strictly"),
            std::string::npos)
      << e;
  e = error_for(R"({"river": {"axis": [[0, 0], [0, 1000]], "bank_distance_m": 20,
    "fairway_half_width_m": 30, "speed_by_km": {"km": [0], "speed_mps": [1]}}})");
  EXPECT_NE(e.find("/environment/current/river/bank_distance_m: must be larger"), std::string::npos)
      << e;
  e = error_for(R"({"river": {"axis": [[0, 0]], "bank_distance_m": 20,
    "speed_by_km": {"km": [0], "speed_mps": [1]}}})");
  EXPECT_NE(e.find("/environment/current/river/axis: must be an array of at least two"),
            std::string::npos)
      << e;
  e = error_for(R"({"speed_mps": 1, "gusts": {"step_s": 0}})", world::FlowKind::wind);
  EXPECT_NE(e.find("/environment/current/gusts/step_s: must be within 0.01…3600, got 0"),
            std::string::npos)
      << e;
}
