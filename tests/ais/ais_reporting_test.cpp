// Reporting intervals against ITU-R M.1371-5 Annex 1 Tables 1 and 2, the course-change rule and
// the 3-minute rule, checked on the tables themselves and on a running AIS system.
#include "ais/ais_reporting.h"

#include <gtest/gtest.h>

#include "ais/ais_config.h"
#include "ais/ais_system.h"
#include "ais_test_util.h"

using namespace vw::ais;
using vw::protocols::ais::NavStatus;

TEST(AisReporting, ClassATable1SpeedBands) {
  const NavStatus way = NavStatus::kUnderWayUsingEngine;
  EXPECT_DOUBLE_EQ(class_a_interval_s(0.0, false, way), 10.0);
  EXPECT_DOUBLE_EQ(class_a_interval_s(13.9, false, way), 10.0);
  EXPECT_DOUBLE_EQ(class_a_interval_s(14.1, false, way), 6.0);
  EXPECT_DOUBLE_EQ(class_a_interval_s(22.9, false, way), 6.0);
  EXPECT_DOUBLE_EQ(class_a_interval_s(23.1, false, way), 2.0);
  EXPECT_DOUBLE_EQ(class_a_interval_s(30.0, true, way), 2.0);
}

TEST(AisReporting, ClassATable1ChangingCourse) {
  const NavStatus way = NavStatus::kUnderWayUsingEngine;
  EXPECT_NEAR(class_a_interval_s(8.0, true, way), 10.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(class_a_interval_s(18.0, true, way), 2.0);
  EXPECT_FALSE(is_changing_course(9.9));
  EXPECT_TRUE(is_changing_course(10.1));   // > 5° in 30 s
  EXPECT_TRUE(is_changing_course(-20.0));  // either way
}

TEST(AisReporting, ClassATable1AnchoredAndMoored) {
  EXPECT_DOUBLE_EQ(class_a_interval_s(0.5, false, NavStatus::kMoored), 180.0);
  EXPECT_DOUBLE_EQ(class_a_interval_s(3.0, false, NavStatus::kAtAnchor), 180.0);
  EXPECT_DOUBLE_EQ(class_a_interval_s(3.5, false, NavStatus::kAtAnchor), 10.0);
  EXPECT_EQ(nav_status_from_motion(0.1), NavStatus::kMoored);
  EXPECT_EQ(nav_status_from_motion(0.3), NavStatus::kUnderWayUsingEngine);
}

TEST(AisReporting, ClassBTable2) {
  EXPECT_DOUBLE_EQ(class_b_interval_s(1.9, true), 180.0);
  EXPECT_DOUBLE_EQ(class_b_interval_s(2.1, true), 30.0);
  EXPECT_DOUBLE_EQ(class_b_interval_s(25.0, true), 30.0);  // CS: 30 s at any speed above 2 kn
  EXPECT_DOUBLE_EQ(class_b_interval_s(1.0, false), 180.0);
  EXPECT_DOUBLE_EQ(class_b_interval_s(10.0, false), 30.0);
  EXPECT_DOUBLE_EQ(class_b_interval_s(20.0, false), 15.0);
  EXPECT_DOUBLE_EQ(class_b_interval_s(25.0, false), 5.0);
}

TEST(AisReporting, ThreeMinuteRuleWhenSlowingDown) {
  ReportingRateGovernor g;
  EXPECT_DOUBLE_EQ(g.update(0.0, 6.0), 6.0);
  EXPECT_DOUBLE_EQ(g.update(1.0, 2.0), 2.0);  // faster: at once
  // Slower again: the higher rate is kept for 3 minutes.
  for (double t = 2.0; t < 2.0 + 179.0; t += 1.0) ASSERT_DOUBLE_EQ(g.update(t, 10.0), 2.0) << t;
  EXPECT_DOUBLE_EQ(g.update(182.0, 10.0), 10.0);
  // A short spell of the longer interval does not count: the timer restarts.
  EXPECT_DOUBLE_EQ(g.update(183.0, 2.0), 2.0);
  EXPECT_DOUBLE_EQ(g.update(184.0, 10.0), 2.0);
  EXPECT_DOUBLE_EQ(g.update(250.0, 2.0), 2.0);
  EXPECT_DOUBLE_EQ(g.update(251.0, 10.0), 2.0);
  EXPECT_DOUBLE_EQ(g.update(431.0, 10.0), 10.0);
}

namespace {

// Report times of one MMSI in a log written by the AIS system (tag block c: + slot order).
std::vector<double> report_times(const std::vector<nlohmann::json>& messages, std::uint32_t mmsi) {
  std::vector<double> t;
  for (const auto& m : messages) {
    const int id = m["id"].get<int>();
    if (m["mmsi"].get<std::uint32_t>() == mmsi && (id == 1 || id == 2 || id == 3 || id == 18))
      t.push_back(m["c"].get<double>());
  }
  return t;
}

}  // namespace

// A running system: reports received by a shore station come at the table intervals for
// slow, fast, turning and moored vessels, and a class B at its own.
TEST(AisReporting, SystemReportsAtTableIntervals) {
  const std::string dir = test::temp_dir("intervals");
  AisConfig config;
  config.by_vessel["b"].transponder_class = TransponderClass::kBCs;
  ShoreStationConfig st;
  st.name = "shore";
  st.has_ais = true;
  st.position = test::demo_georeference().to_geo({2500.0, 8000.0});
  st.output.udp = false;
  st.output.log_file = "shore.log";
  config.stations.push_back(st);
  AisSystem system(config, {"test.json", dir, 3, &test::demo_georeference()});

  test::FakeTraffic traffic;
  traffic.add("slow", 2000, 7000, 0.0, vw::core::kn_to_mps(8.0));
  traffic.add("fast", 2200, 7000, 0.0, vw::core::kn_to_mps(18.0));
  traffic.add("turn", 2400, 7000, 0.0, vw::core::kn_to_mps(8.0), 0.5);  // 30°/min
  traffic.add("moored", 2600, 7000, 0.0, 0.0);
  traffic.add("b", 2800, 7000, 0.0, vw::core::kn_to_mps(6.0));
  const double duration = 1200.0;
  for (double t = 0; t < duration; t += 1.0) {
    system.on_step(traffic.view(t));
    traffic.advance(1.0);
  }
  system.finish();
  const auto messages = test::libais_decode(dir + "/shore.log");
  auto expect_rate = [&](const char* id, double interval_s) {
    const auto times = report_times(messages, system.mmsi_of(id));
    ASSERT_GT(times.size(), 3u) << id;
    // Reports over the run after the first: (n - 1) intervals span last - first.
    const double mean = (times.back() - times.front()) / static_cast<double>(times.size() - 1);
    EXPECT_NEAR(mean, interval_s, 0.06 * interval_s + 1.0) << id << " reports " << times.size();
  };
  expect_rate("slow", 10.0);
  expect_rate("fast", 6.0);
  expect_rate("turn", 10.0 / 3.0);
  expect_rate("moored", 180.0);
  expect_rate("b", 30.0);
}

// The 3-minute rule in the running system: a vessel slowing from 18 kn to 8 kn keeps its
// 6-s reports for 3 minutes, then reports every 10 s.
TEST(AisReporting, SystemKeepsHigherRateThreeMinutesAfterSlowingDown) {
  const std::string dir = test::temp_dir("slowdown");
  AisConfig config;
  AisSystem system(config, {"test.json", dir, 3, &test::demo_georeference()});
  test::FakeTraffic traffic;
  traffic.add("v", 2000, 7000, 0.0, vw::core::kn_to_mps(18.0));
  double t = 0.0;
  for (; t < 100.0; t += 1.0) system.on_step(traffic.view(t));
  EXPECT_DOUBLE_EQ(system.interval_of("v"), 6.0);
  traffic.states[0].ground_north_mps = vw::core::kn_to_mps(8.0);
  for (; t < 100.0 + 179.0; t += 1.0) {
    system.on_step(traffic.view(t));
    ASSERT_DOUBLE_EQ(system.interval_of("v"), 6.0) << t;
  }
  for (; t < 100.0 + 182.0; t += 1.0) system.on_step(traffic.view(t));
  EXPECT_DOUBLE_EQ(system.interval_of("v"), 10.0);
}
