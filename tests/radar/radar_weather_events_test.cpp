// Weather events reach the radars of a run: a rain cell scheduled at t = 1 s changes the video
// from the second revolution on, and the first revolution is the same as without the event.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "radar/radar_section.h"
#include "radar/radar_system.h"
#include "radar_test_util.h"
#include "world/environment.h"

using namespace vw::radar;

namespace {

struct RadarRun {
  nlohmann::json metrics;
  std::vector<test::Frame> frames;  // one CAT240 datagram a spoke
};

// What a one-site radar sends in 2.2 s with the given environment.
RadarRun run(const vw::world::Environment& environment, const std::string& name) {
  const auto dir = std::filesystem::path(VW_BINARY_DIR) / "test_out" / ("radar_weather_" + name);
  std::filesystem::create_directories(dir);
  const auto section = nlohmann::json::parse(R"({
    "sites": [{ "id": "pier", "x_m": 0, "y_m": 0,
                "parameters": { "range_cells": 256, "max_range_m": 4000, "rotation_period_s": 1.0,
                                "video_bits": 8, "stc_depth_db": 0 },
                "udp": false, "pcap": "pier.pcap" }],
    "effects": { "sea_state": 1 }
  })");
  RadarSystemSetup setup;
  setup.out_dir = dir.string();
  RadarSystem system(read_radar_section(section, "test.json", ".", nullptr), setup);
  for (int k = 0; k <= 22; ++k) {
    vw::vessel::TrafficView view;
    view.t_s = 0.1 * k;
    view.step_s = 0.1;
    view.environment = &environment;
    system.on_step(view);
  }
  system.finish();
  return {system.metrics().at("radars").at("pier"), test::read_pcap((dir / "pier.pcap").string())};
}

double video_sum(const std::vector<test::Frame>& frames, std::size_t from, std::size_t to) {
  double sum = 0;
  for (std::size_t k = from; k < to; ++k) {
    for (const auto b : frames[k].payload) sum += b;
  }
  return sum;
}

}  // namespace

TEST(RadarWeatherEvents, ScheduledRainReachesTheRadarAtItsTime) {
  vw::world::Environment calm;
  vw::world::Environment rainy;
  auto schedule = std::make_shared<vw::world::SeaAndRainSchedule>();
  schedule->add(
      1.0, vw::world::SeaAndRain{std::nullopt, std::vector<vw::world::RainCell>{{0, 2500, 800, 40}},
                                 nullptr});
  rainy.sea_and_rain = schedule;
  const RadarRun before = run(calm, "calm");
  const RadarRun after = run(rainy, "rainy");
  EXPECT_EQ(after.metrics.at("weather_changes"), 1);
  EXPECT_EQ(before.metrics.at("weather_changes"), 0);
  const std::size_t azimuth_count = 4096;
  ASSERT_EQ(before.frames.size(), after.frames.size());
  ASSERT_GE(before.frames.size(), 2 * azimuth_count);
  // Spokes are rendered at each step for the time since the last one: the step at t = 1 s,
  // where the rain begins, renders the last tenth of the first revolution.
  for (std::size_t k = 0; k < 9 * azimuth_count / 10; ++k)
    ASSERT_EQ(before.frames[k].payload, after.frames[k].payload) << k;
  // The rain from t = 1 s: more echo in the second revolution.
  EXPECT_GT(video_sum(after.frames, azimuth_count, 2 * azimuth_count),
            video_sum(before.frames, azimuth_count, 2 * azimuth_count) * 1.01);
}
