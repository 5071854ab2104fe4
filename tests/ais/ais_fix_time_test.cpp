// A report's position is that of the fix its time stamp names (docs/ais.md, "Time stamps and
// positions"): with steps that fall between whole UTC seconds (a real-time run starts at any
// fraction of a second), every position report decoded by libais must be where the vessel was
// at its fix second, and a class A report's fix second is its slot's (the c: tag's) second.
#include <gtest/gtest.h>

#include <map>

#include "ais/ais_system.h"
#include "ais_test_util.h"

using namespace vw::ais;
using Json = nlohmann::json;

namespace {

constexpr double kStart = 1781078400.0 + 0.4;  // steps at .4 of a second
constexpr double kPosTol_deg = 0.5 / 600000.0 + 1e-9;

long fix_second(const Json& m) {
  const long c = m["c"].get<long>();
  const int stamp = m["timestamp"].get<int>();
  return c - ((c % 60 - stamp) % 60 + 60) % 60;
}

}  // namespace

TEST(AisFixTime, PositionsAreThoseOfTheFixSecondBetweenSteps) {
  const std::string dir = test::temp_dir("fix_time");
  AisConfig config;
  config.by_vessel["pleasure"].transponder_class = TransponderClass::kBCs;
  config.by_vessel["sotdma_b"].transponder_class = TransponderClass::kBSo;
  config.by_vessel["extended_b"].transponder_class = TransponderClass::kBCs;
  config.by_vessel["extended_b"].extended_class_b = true;
  ShoreStationConfig st;
  st.name = "vts";
  st.has_ais = true;
  st.position = test::demo_georeference().to_geo({2500.0, 8000.0});
  st.output.udp = false;
  st.output.log_file = "vts.log";
  config.stations.push_back(st);
  std::map<std::uint32_t, std::pair<vw::core::NetPoint, vw::core::NetPoint>> motion;  // p0, v
  {
    AisSystem system(config, {"test.json", dir, 3, &test::demo_georeference()});
    test::FakeTraffic traffic;  // straight lines at constant velocity: p(t) = p0 + v t
    traffic.add("fast", 1500, 8500, 355.0, 9.0);
    traffic.add("cargo", 2300, 9000, 190.0, 4.1);
    traffic.add("pleasure", 2600, 7600, 35.0, 5.5);
    traffic.add("sotdma_b", 2700, 7700, 270.0, 4.0);
    traffic.add("extended_b", 2800, 7800, 90.0, 3.0);
    for (double t = 0; t < 400.0; t += 1.0) {
      system.on_step(traffic.view(t, kStart));
      if (t == 0) {
        for (std::size_t i = 0; i < traffic.ids.size(); ++i) {
          const auto& s = traffic.states[i];
          motion[system.mmsi_of(traffic.ids[i])] = {{s.x_m, s.y_m},
                                                    {s.ground_east_mps, s.ground_north_mps}};
        }
      }
      traffic.advance(1.0);
    }
    system.finish();
  }
  std::map<int, int> checked;
  for (const auto& m : test::libais_decode(dir + "/vts.log")) {
    const int id = m["id"].get<int>();
    if (id != 1 && id != 3 && id != 18 && id != 19) continue;
    const long fix = fix_second(m);
    const long c = m["c"].get<long>();
    if (id == 1 || id == 3) {
      EXPECT_EQ(fix, c) << "a class A report's fix is its slot's second: " << m.dump();
    } else {
      EXPECT_LE(c - fix, id == 19 ? 5 : 2) << m.dump();  // random access may go past the step
    }
    const auto& [p0, v] = motion.at(m["mmsi"].get<std::uint32_t>());
    const double dt = static_cast<double>(fix) - kStart;
    const auto truth = test::demo_georeference().to_geo({p0.x_m + v.x_m * dt, p0.y_m + v.y_m * dt});
    EXPECT_NEAR(m["y"].get<double>(), truth.lat_deg, kPosTol_deg) << m.dump();
    EXPECT_NEAR(m["x"].get<double>(), truth.lon_deg, kPosTol_deg) << m.dump();
    ++checked[id];
  }
  EXPECT_GT(checked[1], 50);
  EXPECT_GT(checked[18], 20);
  EXPECT_GE(checked[19], 1);
}
