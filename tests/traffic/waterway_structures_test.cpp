// Locks and movable bridges: strict parsing, net checks, and vessels (real pilots and Nomoto
// model on a hand-made lane) waiting for them.
#include "traffic/waterway_structures.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/config_error.h"
#include "fleet_on_lanes.h"

using namespace vw;

namespace {

std::string error_path(const std::string& json) {
  try {
    traffic::parse_structures(nlohmann::json::parse(json), "s.json");
  } catch (const core::ConfigError& e) {
    return e.json_path();
  }
  return "(no error)";
}

// Times at which each vessel's bow first passes `along_m`, over `duration_s` of simulation.
std::vector<double> bow_crossings(fleet_test::Fleet& fleet, traffic::TrafficBehaviours& behaviours,
                                  double along_m, double duration_s) {
  std::vector<double> when(fleet.size(), -1.0);
  for (double t = 0; t < duration_s; t += 1.0) {
    fleet.step(behaviours, t, 1.0);
    for (std::size_t i = 0; i < fleet.size(); ++i) {
      const auto& v = fleet.at(i);
      if (when[i] < 0.0 && (v.arrived || v.last.along_m + 0.5 * v.type->length_m >= along_m))
        when[i] = t;
    }
  }
  return when;
}

}  // namespace

TEST(WaterwayStructures, ParsesLocksAndBridges) {
  const auto s = traffic::parse_structures(nlohmann::json::parse(R"([
    {"kind": "lock", "name": "L", "edge": "canal", "position_m": 900, "capacity": 2, "cycle_s": 600,
     "doors_s": 90, "chamber_length_m": 190},
    {"kind": "bridge", "edge": "canal", "position_m": 200, "clearance_m": 5.5,
     "schedule": {"period_s": 1800, "open_s": 300, "offset_s": 60}}])"),
                                           "s.json");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].kind, traffic::StructureSpec::Kind::lock);
  EXPECT_EQ(s[0].capacity, 2);
  EXPECT_EQ(s[0].doors_s, 90.0);
  EXPECT_EQ(s[1].name, "bridge_1");
  EXPECT_TRUE(s[1].is_open_at(60.0));
  EXPECT_TRUE(s[1].is_open_at(359.0));
  EXPECT_FALSE(s[1].is_open_at(360.0));
  EXPECT_FALSE(s[1].is_open_at(59.0));
  EXPECT_TRUE(s[1].is_open_at(1800.0 + 100.0));
}

TEST(WaterwayStructures, BadInputNamesTheJsonPath) {
  EXPECT_EQ(error_path(R"({"kind": "lock"})"), "/structures");
  EXPECT_EQ(error_path(R"([{"kind": "weir", "edge": "e", "position_m": 1}])"),
            "/structures/0/kind");
  EXPECT_EQ(
      error_path(
          R"([{"kind": "lock", "edge": "e", "position_m": 300, "cycle_s": 600, "capcity": 2}])"),
      "/structures/0/capcity");
  EXPECT_EQ(
      error_path(
          R"([{"kind": "lock", "edge": "e", "position_m": 300, "cycle_s": 600, "capacity": 1.5}])"),
      "/structures/0/capacity");
  EXPECT_EQ(error_path(R"([{"kind": "lock", "edge": "e", "position_m": 300}])"),
            "/structures/0/cycle_s");
  EXPECT_EQ(error_path(R"([{"kind": "bridge", "edge": "e", "position_m": 300}])"),
            "/structures/0/schedule");
  EXPECT_EQ(error_path(R"([{"kind": "bridge", "edge": "e", "position_m": 3,
                           "schedule": {"period_s": 100, "open_s": 300}}])"),
            "/structures/0/schedule/open_s");
  EXPECT_EQ(error_path(R"([{"kind": "bridge", "edge": "e", "position_m": -3,
                           "schedule": {"period_s": 1000, "open_s": 300}}])"),
            "/structures/0/position_m");
  EXPECT_EQ(error_path(R"([{"kind": "bridge", "edge": "", "position_m": 3,
                           "schedule": {"period_s": 1000, "open_s": 300}}])"),
            "/structures/0/edge");
  EXPECT_EQ(error_path(R"([{"kind": "bridge", "edge": "e", "position_m": 3, "capacity": 2,
                           "schedule": {"period_s": 1000, "open_s": 300}}])"),
            "/structures/0/capacity");  // a lock's field on a bridge
}

TEST(WaterwayStructures, NetCheckNamesUnknownEdgesAndPositionsBeyondTheEdge) {
  const auto s = traffic::parse_structures(nlohmann::json::parse(R"([
    {"kind": "bridge", "edge": "canal", "position_m": 200, "schedule": {"period_s": 1800, "open_s": 300}},
    {"kind": "lock", "edge": "canal", "position_m": 900, "cycle_s": 600}])"),
                                           "s.json");
  auto length = [](double canal_m) {
    return [canal_m](const std::string& e) { return e == "canal" ? canal_m : -1.0; };
  };
  EXPECT_NO_THROW(traffic::check_structures_on_net(s, "s.json", length(1000.0)));
  try {
    traffic::check_structures_on_net(s, "s.json", length(500.0));
    FAIL();
  } catch (const core::ConfigError& e) {
    EXPECT_EQ(e.json_path(), "/structures/1/position_m");
  }
  try {
    traffic::check_structures_on_net(s, "s.json", [](const std::string&) { return -1.0; });
    FAIL();
  } catch (const core::ConfigError& e) {
    EXPECT_EQ(e.json_path(), "/structures/0/edge");
    EXPECT_NE(std::string(e.what()).find("'canal'"), std::string::npos);
  }
}

TEST(WaterwayStructures, ClosedBridgeHoldsTallVesselsUntilItOpens) {
  // Closed from t = 0 to 900 s, then open for 300 s of every 1200 s. Clearance 5 m when closed.
  traffic::TrafficBehaviours behaviours(traffic::parse_structures(nlohmann::json::parse(R"([
    {"kind": "bridge", "name": "B", "edge": "canal", "position_m": 3000, "clearance_m": 5.0,
     "schedule": {"period_s": 1200, "open_s": 300, "offset_s": 900}}])"),
                                                                  "s.json"));
  fleet_test::Fleet fleet;
  const auto lane = fleet_test::straight_north("canal", 0.0, 6000.0, 40.0, 3.5);
  fleet.add("cargo_1", "inland_motor_cargo", lane, 2000.0, 3.0);
  fleet.add("cargo_2", "inland_motor_cargo", lane, 1600.0, 3.0);
  fleet.add("yacht", "recreational", lane, 1000.0, 3.5);  // air draught 4 m: passes under
  const auto when = bow_crossings(fleet, behaviours, 3000.0, 2400.0);
  const auto s = behaviours.structures_json()[0];
  // Both cargo ships waited and passed in the first opening (900-1200 s), the yacht queued
  // behind them (one lane, no room to overtake) so it passed then too.
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_GE(when[i], 900.0) << fleet.at(i).id;
    EXPECT_LT(when[i], 1200.0) << fleet.at(i).id;
  }
  EXPECT_GE(when[2], when[1]);
  EXPECT_EQ(s["vessels_passed"], 2);  // the yacht is not held by this bridge
  EXPECT_GT(s["wait_s"]["max"].get<double>(), 200.0);
  EXPECT_GT(s["wait_s"]["mean"].get<double>(), 0.0);
}

TEST(WaterwayStructures, LockPassesAtMostItsCapacityPerCycle) {
  traffic::TrafficBehaviours behaviours(traffic::parse_structures(nlohmann::json::parse(R"([
    {"kind": "lock", "name": "L", "edge": "canal", "position_m": 3000, "capacity": 2,
     "cycle_s": 300, "doors_s": 60, "chamber_length_m": 200}])"),
                                                                  "s.json"));
  fleet_test::Fleet fleet;
  const auto lane = fleet_test::straight_north("canal", 0.0, 5000.0, 40.0, 3.5);
  for (int i = 0; i < 4; ++i) {
    fleet.add("tug_" + std::to_string(i), "tug", lane, 2400.0 - 250.0 * i, 3.0);
  }
  const auto exits = bow_crossings(fleet, behaviours, 3000.0 + 30.0, 6000.0);
  std::vector<double> sorted;
  for (double t : exits) {
    EXPECT_GE(t, 0.0);  // every tug got through
    sorted.push_back(t);
  }
  std::sort(sorted.begin(), sorted.end());
  // A lockage and the return take 2 · (60 + 300 + 60) s: never three tugs out within 500 s.
  for (std::size_t i = 0; i + 2 < sorted.size(); ++i) EXPECT_GT(sorted[i + 2] - sorted[i], 500.0);
  // The first out only after closing, levelling and opening.
  EXPECT_GT(sorted[0], 420.0);
  const auto s = behaviours.structures_json()[0];
  EXPECT_EQ(s["vessels_passed"], 4);
  EXPECT_EQ(s["lock_cycles"], 2);
  EXPECT_EQ(s["max_vessels_per_cycle"], 2);
}
