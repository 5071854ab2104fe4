#include "scenario/simulation_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "core/config_error.h"

using namespace vw;

namespace {

// A one-lane waterway 3 km north; one vessel departs at t = 1 s.
class FakeBackend final : public coupling::TrafficBackend {
 public:
  std::string vessel_type = "inland_motor_cargo";
  int fail_move_at_step = -1;  // a move that SUMO refuses
  double lane_width_m = 0.0;   // 0: unknown, so every move is near the lane's edge
  std::vector<std::pair<double, double>> moves;
  std::vector<std::string> removed;
  std::vector<std::pair<std::size_t, double>> held_speeds;  // (moves made so far, speed)
  double step_s = 1.0;                                      // SUMO's step (--step-length)
  std::vector<int> move_steps;                              // SUMO's steps so far at each move

  double step() override {
    t_ += step_s;
    ++steps_;
    return t_;
  }
  double time_s() const override { return t_; }
  double step_length_s() const override { return step_s; }
  std::vector<std::string> departed_ids() override {
    if (steps_ == 1) return {"v1"};
    return {};
  }
  std::vector<std::string> arrived_ids() override { return {}; }
  int expected_count() override { return steps_ < 1 ? 1 : 0; }
  std::vector<coupling::RouteLane> route_lanes(const std::string&) override {
    return {coupling::RouteLane{"a", "a_0", 0, 5.0, {{0.0, 0.0}, {0.0, 3000.0}}, lane_width_m}};
  }
  coupling::Placement placement(const std::string&) override { return {0.0, 10.0, 0.0, 3.0}; }
  std::string type_id(const std::string&) override { return vessel_type; }
  std::string type_parameter(const std::string&, const std::string&) override { return ""; }
  // SUMO's size of the one vType; the inland motor cargo vessel of the library is 110 x 11.45 m.
  std::pair<double, double> sumo_length_width_m{110.0, 11.45};
  int dimension_sets = 0;
  std::vector<std::string> type_ids() override { return {vessel_type, "DEFAULT_VEHTYPE"}; }
  std::optional<std::pair<double, double>> type_length_width_m(const std::string& t) override {
    if (t != vessel_type) return std::pair<double, double>{5.0, 1.8};  // SUMO's default car
    return sumo_length_width_m;
  }
  void set_type_length_width_m(const std::string& t, double length_m, double width_m) override {
    EXPECT_EQ(t, vessel_type);
    sumo_length_width_m = {length_m, width_m};
    ++dimension_sets;
  }
  void move(const std::string&, const std::string& edge, int, double x, double y, double) override {
    EXPECT_EQ(edge, "a");
    if (steps_ == fail_move_at_step)
      throw coupling::BackendError("vessel v1: moveToXY failed: test");
    moves.emplace_back(x, y);
    move_steps.push_back(steps_);
  }
  void hold_speed(const std::string&, double speed_mps) override {
    held_speeds.emplace_back(moves.size(), speed_mps);
  }
  void remove(const std::string& id) override { removed.push_back(id); }
  std::string vessel_parameter(const std::string&, const std::string& key) override {
    return parameters[key];
  }
  void set_vessel_parameter(const std::string&, const std::string& key,
                            const std::string& value) override {
    parameters[key] = value;
  }
  void ensure_vessel_type(const coupling::VesselTypeSpec& spec) override {
    defined_types.push_back(spec.name);
  }
  std::map<std::string, std::string> parameters;  // of the one vessel
  std::vector<std::string> defined_types;
  void close() override {}

 private:
  double t_ = 0.0;
  int steps_ = 0;
};

scenario::Scenario fake_scenario() {
  scenario::Scenario s = scenario::default_scenario();
  s.sumo.config_file.clear();  // not read: the fake backend stands in for SUMO
  s.duration_s = 2000.0;
  s.wind = {};
  return s;
}

std::string out_dir(const std::string& name) {
  const auto d = std::filesystem::path(VW_BINARY_DIR) / "test_out" / name;
  std::filesystem::remove_all(d);
  return d.string();
}

}  // namespace

TEST(SimulationRun, VesselSailsItsRouteContinuouslyAndArrives) {
  FakeBackend backend;
  scenario::RunOptions options;
  options.out_dir = out_dir("sails");
  options.quiet = true;
  const auto summary = scenario::run_on_backend(fake_scenario(), options, backend);
  EXPECT_TRUE(summary.complete);
  EXPECT_EQ(summary.departed, 1);
  EXPECT_EQ(summary.arrived, 1);
  ASSERT_EQ(backend.removed.size(), 1u);
  ASSERT_GT(backend.moves.size(), 500u);
  // Each move is one step of the model: never more than the top speed times the step.
  for (std::size_t i = 1; i < backend.moves.size(); ++i) {
    const double d = std::hypot(backend.moves[i].first - backend.moves[i - 1].first,
                                backend.moves[i].second - backend.moves[i - 1].second);
    ASSERT_LT(d, 5.1) << "jump at move " << i;
  }
  EXPECT_GT(backend.moves.back().second, 2900.0);
  EXPECT_TRUE(std::filesystem::exists(options.out_dir + "/truth.csv"));
  EXPECT_FALSE(std::filesystem::exists(options.out_dir + "/truth.csv.partial"));
  std::ifstream in(options.out_dir + "/summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["complete"], true);
  EXPECT_EQ(j["vessels_arrived"], 1);
}

// The fake's SUMO never moves the vessel, so it is handed over at every step; away from its
// route's ends SUMO is told to carry it on at the model's speed along the lane (north here).
TEST(SimulationRun, AVesselHandedOverOnItsLaneSailsOnInSumoAtTheModelsSpeed) {
  FakeBackend backend;
  backend.lane_width_m = 100.0;
  scenario::RunOptions options;
  options.out_dir = out_dir("held_speed");
  options.quiet = true;
  scenario::run_on_backend(fake_scenario(), options, backend);
  ASSERT_GT(backend.held_speeds.size(), 300u);
  EXPECT_LT(backend.held_speeds.size(), backend.moves.size());  // not near the route's ends
  for (const auto& [moves_made, speed_mps] : backend.held_speeds) {
    ASSERT_GE(moves_made, 2u);
    const auto& now = backend.moves[moves_made - 1];
    const auto& before = backend.moves[moves_made - 2];
    EXPECT_GT(now.second, 300.0);
    // Steps of 1 s: the bow's last step north is the speed, within the step's change of it.
    EXPECT_NEAR(speed_mps, now.second - before.second, 0.2) << "after move " << moves_made;
  }
  FakeBackend every_step;
  every_step.lane_width_m = 100.0;
  options.hand_over_tolerance_m = 0.0;
  options.out_dir = out_dir("held_speed_every_step");
  scenario::run_on_backend(fake_scenario(), options, every_step);
  EXPECT_TRUE(every_step.held_speeds.empty());
}

TEST(SimulationRun, RefusedMoveIsAWarningAndTheRunGoesOn) {
  FakeBackend backend;
  backend.fail_move_at_step = 5;
  scenario::RunOptions options;
  options.out_dir = out_dir("refused_move");
  options.quiet = true;
  const auto summary = scenario::run_on_backend(fake_scenario(), options, backend);
  EXPECT_TRUE(summary.complete);
  EXPECT_EQ(summary.warnings, 1);
  ASSERT_EQ(summary.warning_messages.size(), 1u);
  EXPECT_NE(summary.warning_messages[0].find("v1"), std::string::npos);
  EXPECT_EQ(summary.arrived, 1);
}

// A route file's vType shorter than its library type: SUMO would insert the next vessel into
// the hull of this one. SUMO gets the library's size before the first step, with a warning.
TEST(SimulationRun, AVTypeOfAnotherSizeThanItsVesselTypeGetsTheVesselTypesSize) {
  FakeBackend backend;
  backend.sumo_length_width_m = {70.0, 8.0};
  scenario::RunOptions options;
  options.out_dir = out_dir("vtype_size");
  options.quiet = true;
  const auto summary = scenario::run_on_backend(fake_scenario(), options, backend);
  EXPECT_EQ(backend.dimension_sets, 1);
  EXPECT_DOUBLE_EQ(backend.sumo_length_width_m.first, 110.0);
  EXPECT_DOUBLE_EQ(backend.sumo_length_width_m.second, 11.45);
  ASSERT_EQ(summary.warning_messages.size(), 1u);
  const std::string& w = summary.warning_messages[0];
  EXPECT_NE(w.find("'inland_motor_cargo' is 70 m long and 8 m wide"), std::string::npos) << w;
  EXPECT_NE(w.find("length=\"110\" width=\"11.45\""), std::string::npos) << w;
}

TEST(SimulationRun, AVTypeWithinAMetreOfItsVesselTypeIsLeftAlone) {
  FakeBackend backend;
  backend.sumo_length_width_m = {110.5, 11.0};
  scenario::RunOptions options;
  options.out_dir = out_dir("vtype_size_kept");
  options.quiet = true;
  const auto summary = scenario::run_on_backend(fake_scenario(), options, backend);
  EXPECT_EQ(backend.dimension_sets, 0);
  EXPECT_TRUE(summary.warning_messages.empty());
}

TEST(SimulationRun, UnknownVesselTypeFailsWithoutCompleteOutputs) {
  FakeBackend backend;
  backend.vessel_type = "submarine";
  scenario::RunOptions options;
  options.out_dir = out_dir("unknown_type");
  options.quiet = true;
  try {
    scenario::run_on_backend(fake_scenario(), options, backend);
    FAIL() << "no error";
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("submarine"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("vw.type"), std::string::npos);
  }
  EXPECT_FALSE(std::filesystem::exists(options.out_dir + "/truth.csv"));
  std::ifstream in(options.out_dir + "/summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["complete"], false);
}

TEST(SimulationRun, SameScenarioGivesIdenticalTruth) {
  auto run = [](const std::string& name) {
    FakeBackend backend;
    scenario::RunOptions options;
    options.out_dir = out_dir(name);
    options.quiet = true;
    scenario::run_on_backend(fake_scenario(), options, backend);
    std::ifstream in(options.out_dir + "/truth.csv");
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string a = run("repeat_a");
  EXPECT_GT(a.size(), 10000u);
  EXPECT_EQ(a, run("repeat_b"));
}

// SUMO at twice the model's step (time.sumo_step_s): the model and truth.csv keep 1 s, SUMO's
// departures are taken once, and each SUMO step gets one hand-over of the vessel, its position
// two model steps on.
TEST(SimulationRun, SumoAtACoarserStepTakesPositionsOncePerSumoStep) {
  FakeBackend backend;
  backend.step_s = 2.0;
  scenario::Scenario s = fake_scenario();
  s.sumo_step_multiple = 2;
  scenario::RunOptions options;
  options.out_dir = out_dir("coarse_sumo_step");
  options.quiet = true;
  const auto summary = scenario::run_on_backend(s, options, backend);
  EXPECT_TRUE(summary.complete);
  EXPECT_EQ(summary.departed, 1);  // SUMO's departures are read after its steps only
  EXPECT_EQ(summary.arrived, 1);
  ASSERT_EQ(backend.removed.size(), 1u);
  EXPECT_EQ(summary.timing.sumo_steps, (summary.steps + 1) / 2);
  ASSERT_GT(backend.moves.size(), 250u);
  for (std::size_t i = 1; i < backend.move_steps.size(); ++i) {
    ASSERT_EQ(backend.move_steps[i], backend.move_steps[i - 1] + 1) << "move " << i;
    const double d = std::hypot(backend.moves[i].first - backend.moves[i - 1].first,
                                backend.moves[i].second - backend.moves[i - 1].second);
    ASSERT_LT(d, 2 * 5.1) << "jump at move " << i;
  }
  std::ifstream in(options.out_dir + "/truth.csv");
  std::string line;
  std::getline(in, line);
  std::vector<double> times;
  while (std::getline(in, line)) times.push_back(std::stod(line.substr(0, line.find(','))));
  ASSERT_GT(times.size(), 500u);
  EXPECT_EQ(times.front(), 2.0);  // admitted after SUMO's first (2 s) step
  for (std::size_t i = 1; i < times.size(); ++i) ASSERT_EQ(times[i] - times[i - 1], 1.0);
  // One hand-over per SUMO step the vessel is under way: half the model's steps.
  EXPECT_NEAR(static_cast<double>(backend.moves.size()), 0.5 * static_cast<double>(times.size()),
              1.5);
}
