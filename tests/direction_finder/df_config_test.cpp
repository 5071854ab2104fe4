#include "direction_finder/df_config.h"

#include <gtest/gtest.h>

#include "core/config_error.h"

namespace vw::direction_finder {
namespace {

using Json = nlohmann::json;

DirectionFinderSetup parse(const char* dfs, const char* calls = "null") {
  return parse_direction_finders(Json::parse(dfs), Json::parse(calls), "s.json");
}

std::string error_of(const char* dfs, const char* calls = "null") {
  try {
    parse(dfs, calls);
  } catch (const core::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(DfConfig, DefaultsAndGivenValues) {
  const auto s = parse(
      R"([{"id": "kent", "position": {"lat_deg": 51.2, "lon_deg": 6.7}},
          {"id": "b-2", "position": {"lat_deg": -1, "lon_deg": 2}, "sigma_deg": 1.5,
           "bias_deg": -0.5, "range_m": 8000, "log_file": false, "udp": {"port": 10200},
           "report_mmsi": false}])",
      R"({"scheduled": [{"t_s": 90, "vessel": "b"}, {"t_s": 30, "vessel": "a"}],
          "rate_per_vessel_h": 4})");
  ASSERT_EQ(s.stations.size(), 2u);
  EXPECT_EQ(s.stations[0].log_file, "df_kent.log");
  EXPECT_FALSE(s.stations[0].udp);
  EXPECT_TRUE(s.stations[0].report_mmsi);
  EXPECT_EQ(s.stations[0].model.sigma_deg, DfErrorModel{}.sigma_deg);
  EXPECT_EQ(s.stations[1].model.sigma_deg, 1.5);
  EXPECT_EQ(s.stations[1].model.bias_deg, -0.5);
  EXPECT_EQ(s.stations[1].model.max_range_m, 8000.0);
  EXPECT_TRUE(s.stations[1].log_file.empty());
  ASSERT_TRUE(s.stations[1].udp);
  EXPECT_EQ(s.stations[1].udp->port, 10200);
  ASSERT_EQ(s.voice_calls.scheduled.size(), 2u);
  EXPECT_EQ(s.voice_calls.scheduled[0].vessel, "a");  // sorted by time
  EXPECT_EQ(s.voice_calls.rate_per_vessel_h, 4.0);
  EXPECT_EQ(parse("null", R"([{"t_s": 5, "vessel": "x"}])").voice_calls.scheduled.size(), 1u);
}

TEST(DfConfig, BadInputNamesThePath) {
  const auto has = [](const char* dfs, const char* part) {
    return error_of(dfs).find(part) != std::string::npos;
  };
  EXPECT_TRUE(has(R"([{"id": "k", "position": {"lat_deg": 1, "lon_deg": 2}, "sigma_deg": 31}])",
                  "/direction_finders/0/sigma_deg"));
  EXPECT_TRUE(has(R"([{"id": "k", "position": {"lat_deg": 1, "lon_deg": 2}, "range_m": 1e6}])",
                  "/direction_finders/0/range_m"));
  EXPECT_TRUE(has(R"([{"id": "k", "position": {"lat_deg": 1, "lon_deg": 2}, "sigma": 1}])",
                  "unknown field"));
  EXPECT_TRUE(has(R"([{"id": "a*b", "position": {"lat_deg": 1, "lon_deg": 2}}])",
                  "/direction_finders/0/id"));
  EXPECT_TRUE(has(R"([{"id": "k", "position": {"lat_deg": 91, "lon_deg": 2}}])",
                  "/direction_finders/0/position/lat_deg"));
  EXPECT_TRUE(has(R"([{"id": "k", "position": {"lat_deg": 1, "lon_deg": 2}},
                      {"id": "k", "position": {"lat_deg": 1, "lon_deg": 3}}])",
                  "used twice"));
  EXPECT_NE(error_of(R"({"id": "k"})").find("must be an array"), std::string::npos);
  EXPECT_NE(error_of("null", R"([{"t_s": 5}])").find("/voice_calls/0/vessel"), std::string::npos);
  EXPECT_NE(error_of("null", R"({"rate_per_vessel_h": -1})").find("rate_per_vessel_h"),
            std::string::npos);
}

}  // namespace
}  // namespace vw::direction_finder
