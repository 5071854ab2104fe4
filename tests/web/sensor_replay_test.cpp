// The replay's sensor API (vwsim view): the same answers as a live run's at the time asked for
// (t_s=): the revolution complete by then, drawn as a PNG of the announced size, the tracks of
// the last rotations; refusals of a bad t_s, an unknown radar or revolution; the AIS routes.
#include "web/sensor_replay.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "test_cat240_pcap.h"

namespace vw::web {
namespace {

using namespace test_pcap;  // the pcap written as the run writes it
namespace http = boost::beast::http;

SensorReplay replay_of(const std::string& pcap) {
  RadarReplaySource radar;
  radar.id = "west";
  radar.video = std::make_shared<const Cat240PcapIndex>(pcap);
  radar.antenna_at = [](double) { return AntennaPlace{38.98, -76.42}; };
  radar.tracks = {{3.0, 7, 38.99, -76.41, 2.0, 90.0},
                  {5.0, 7, 38.991, -76.409, 2.0, 90.0},
                  {5.0, 9, 38.97, -76.43, 1.0, 180.0}};
  std::vector<RadarReplaySource> radars;
  radars.push_back(std::move(radar));
  return SensorReplay(nullptr, std::move(radars), kStartUtcS, 1.0);
}

TEST(SensorReplay, AnswersAtTheTimeAskedFor) {
  const std::string pcap = write_pcap("vw_sensor_replay.pcap", 3 * kAzimuths);
  SensorReplay replay = replay_of(pcap);
  auto json_at = [&](const std::string& target) {
    const auto q = target.find('?');
    const auto r =
        replay.handle(target.substr(0, q), q == std::string::npos ? "" : target.substr(q + 1));
    EXPECT_TRUE(r && r->result() == http::status::ok) << target;
    return nlohmann::json::parse(r ? r->body() : "null");
  };
  EXPECT_EQ(json_at("/api/radar/west?t_s=1.5")["revolution"], -1);
  auto j = json_at("/api/radar/west?t_s=2.5");
  EXPECT_EQ(j["revolution"], 0);
  EXPECT_NEAR(j["t_s"].get<double>(), spoke_utc_s(0, kAzimuths - 1) - kStartUtcS, 1e-6);
  EXPECT_EQ(j["image_px"], 2 * kCells);
  EXPECT_NEAR(j["max_range_m"].get<double>(), 1000.0, 1e-3);
  EXPECT_DOUBLE_EQ(j["lat_deg"].get<double>(), 38.98);
  EXPECT_TRUE(j["tracks"].empty());  // the first report is at 3 s
  j = json_at("/api/radar/west?t_s=5.5");
  EXPECT_EQ(j["revolution"], 1);
  ASSERT_EQ(j["tracks"].size(), 2u);
  EXPECT_NEAR(j["tracks"][0]["lat_deg"].get<double>(), 38.991, 1e-9);  // track 7's latest
  EXPECT_TRUE(json_at("/api/radar/west?t_s=60")["tracks"].empty());    // gone after 3.5 rotations
  EXPECT_EQ(json_at("/api/radar?t_s=9")["radars"][0]["revolution"], 2);
  EXPECT_TRUE(json_at("/api/ais")["stations"].empty());

  const auto png = replay.handle("/api/radar/west/video.png", "revolution=1");
  ASSERT_TRUE(png && png->result() == http::status::ok);
  EXPECT_EQ(png->body().substr(1, 3), "PNG");
  EXPECT_EQ(std::string((*png)["X-Revolution"]), "1");
  const auto by_time = replay.handle("/api/radar/west/video.png", "t_s=9");
  ASSERT_TRUE(by_time);
  EXPECT_EQ(std::string((*by_time)["X-Revolution"]), "2");

  EXPECT_EQ(replay.handle("/api/radar/west", "t_s=abc")->result(), http::status::bad_request);
  EXPECT_EQ(replay.handle("/api/radar/east", "")->result(), http::status::not_found);
  EXPECT_EQ(replay.handle("/api/radar/west/video.png", "revolution=3")->result(),
            http::status::not_found);
  EXPECT_EQ(replay.handle("/api/radar/west/video.png", "t_s=1")->result(), http::status::not_found);
  EXPECT_EQ(replay.handle("/api/ais", "station=annapolis")->result(), http::status::not_found);
  EXPECT_FALSE(replay.handle("/api/state", "t_s=1"));
  std::filesystem::remove(pcap);
}

}  // namespace
}  // namespace vw::web
