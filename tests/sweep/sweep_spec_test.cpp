// Sweep files: expansion of lists, grids and seeded random samples into cases, and the errors
// for bad input (each names the sweep file and the JSON path).
#include "sweep/sweep_spec.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/config_error.h"

namespace vw::sweep {
namespace {

namespace fs = std::filesystem;

class SweepSpecTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(VW_BINARY_DIR) / "tests" / "sweep" / "spec_test" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // A base scenario in its own folder, pointing at the demo network by a relative path.
    fs::create_directories(dir_ / "base");
    const std::string config = (fs::path(VW_SOURCE_DIR) / "sumo_net/demo/demo.sumocfg").string();
    write("base/base.json", R"({"name": "b", "sumo": {"config": ")" +
                                fs::relative(config, dir_ / "base").string() +
                                R"(", "extra_args": ["--scale", "1"]}, "seed": 1,
           "time": {"duration_s": 100}, "environment": {"wind": {"speed_mps": 2, "towards_deg": 0}}})");
  }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  SweepSpec sweep(const std::string& body) {
    write("sweep.json", R"({"base": "base/base.json", )" + body + "}");
    return read_sweep_file((dir_ / "sweep.json").string());
  }
  std::string error_of(const std::string& body) {
    try {
      expand_sweep(sweep(body));
    } catch (const core::ConfigError& e) {
      return e.what();
    }
    return "no error";
  }
  fs::path dir_;
};

TEST_F(SweepSpecTest, GridTimesListGivesTheProductLastParameterFastest) {
  const auto spec = sweep(R"("parameters": [
      {"name": "wind", "pointer": "/environment/wind/speed_mps", "grid": {"from": 0.1, "to": 0.3, "step": 0.1}},
      {"pointer": "/seed", "values": [5, 6]}])");
  const auto cases = expand_sweep(spec);
  ASSERT_EQ(cases.size(), 6u);
  EXPECT_EQ(spec.parameters[1].name, "/seed");
  EXPECT_EQ(cases[0].id, "run_0000");
  EXPECT_EQ(cases[5].id, "run_0005");
  // 0.1 + 2·0.1 is written as 0.3, not 0.30000000000000004.
  EXPECT_EQ(sweep_value_text(cases[4].values[0]), "0.3");
  EXPECT_EQ(cases[4].scenario["environment"]["wind"]["speed_mps"].get<double>(), 0.3);
  EXPECT_EQ(cases[0].scenario["seed"], 5);
  EXPECT_EQ(cases[1].scenario["seed"], 6);
  EXPECT_EQ(cases[2].scenario["seed"], 5);
  EXPECT_EQ(sweep_value_text(cases[2].values[0]), "0.2");
}

TEST_F(SweepSpecTest, NumberIntoAStringSlotBecomesTextAndPathsBecomeAbsolute) {
  const auto cases = expand_sweep(sweep(R"("set": {"/time/duration_s": 42},
      "parameters": [{"name": "scale", "pointer": "/sumo/extra_args/1", "values": [0.5, 2]}])"));
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_EQ(cases[0].scenario["sumo"]["extra_args"][1], "0.5");
  EXPECT_EQ(cases[1].scenario["sumo"]["extra_args"][1], "2");
  EXPECT_EQ(cases[1].scenario["time"]["duration_s"], 42);
  const std::string config = cases[0].scenario["sumo"]["config"].get<std::string>();
  EXPECT_TRUE(fs::path(config).is_absolute()) << config;
  EXPECT_TRUE(fs::exists(config)) << config;
}

TEST_F(SweepSpecTest, RandomSamplesAreSeededAndWithinBounds) {
  auto values = [&](int seed) {
    const auto spec = sweep(R"("parameters": [{"pointer": "/environment/wind/speed_mps",
        "random": {"min": 2, "max": 9, "count": 20, "seed": )" +
                            std::to_string(seed) + "}}]");
    return spec.parameters[0].values;
  };
  const auto a = values(3), b = values(3), c = values(4);
  ASSERT_EQ(a.size(), 20u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  for (const auto& v : a) {
    EXPECT_GE(v.get<double>(), 2.0);
    EXPECT_LT(v.get<double>(), 9.0);
  }
  const auto seeds = sweep(R"("parameters": [{"pointer": "/seed",
      "random": {"min": 1, "max": 3, "count": 50, "seed": 1, "integer": true}}])");
  std::set<std::int64_t> seen;
  for (const auto& v : seeds.parameters[0].values) seen.insert(v.get<std::int64_t>());
  EXPECT_EQ(seen, (std::set<std::int64_t>{1, 2, 3}));
}

TEST_F(SweepSpecTest, BadInputNamesTheSweepFileAndTheJsonPath) {
  const std::string file = (dir_ / "sweep.json").string();
  const std::string nowhere = error_of(R"("parameters": [{"pointer": "/environment/rain/rate"}])");
  EXPECT_NE(nowhere.find(file), std::string::npos) << nowhere;
  // The pointer is checked before the values: the user learns the real problem first.
  EXPECT_NE(nowhere.find("/parameters/0/pointer"), std::string::npos) << nowhere;
  EXPECT_NE(nowhere.find("points nowhere"), std::string::npos) << nowhere;

  const std::string grid =
      error_of(R"("parameters": [{"pointer": "/seed", "grid": {"from": 4, "to": 1, "step": 1}}])");
  EXPECT_NE(grid.find(file + ": /parameters/0/grid/to"), std::string::npos) << grid;
  EXPECT_NE(grid.find("empty"), std::string::npos) << grid;

  const std::string list = error_of(R"("parameters": [{"pointer": "/seed", "values": []}])");
  EXPECT_NE(list.find("/parameters/0/values"), std::string::npos) << list;

  const std::string set = error_of(
      R"("set": {"/time/begin_s": 3}, "parameters": [{"pointer": "/seed", "values": [1]}])");
  EXPECT_NE(set.find("/set/~1time~1begin_s"), std::string::npos) << set;

  const std::string typo = error_of(R"("parameters": [{"pointer": "/seed", "valeus": [1]}])");
  EXPECT_NE(typo.find("/parameters/0"), std::string::npos) << typo;

  // A swept value the scenario format rejects: named with the case.
  const std::string invalid =
      error_of(R"("parameters": [{"pointer": "/time/duration_s", "values": [10, -5]}])");
  EXPECT_NE(invalid.find("run_0001"), std::string::npos) << invalid;
  EXPECT_NE(invalid.find("/time/duration_s"), std::string::npos) << invalid;
}

}  // namespace
}  // namespace vw::sweep
