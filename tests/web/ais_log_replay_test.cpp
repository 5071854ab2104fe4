// A receiver's AIS log read back for `vwsim view`: the lines as the run writes them (tag block,
// VDM/VDO, fragments) give back the payloads bit for bit; a damaged line is refused naming the
// file and the line; the replayed picture at a time is the one the station had by then, also
// when the slider goes back.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../temp_path.h"
#include "protocols/ais_bits.h"
#include "protocols/ais_messages.h"
#include "protocols/nmea0183.h"
#include "web/ais_log_reader.h"
#include "web/ais_replay.h"

namespace vw::web {
namespace {

namespace pa = protocols::ais;
namespace fs = std::filesystem;

constexpr double kUtcS = 1781078400.0;

std::vector<std::uint8_t> position(std::uint32_t mmsi, double lat_deg, double lon_deg) {
  pa::PositionReportA m;
  m.message_type = 1;
  m.mmsi = mmsi;
  m.sog_kn = 8.0;
  m.cog_deg = 90.0;
  m.position = core::GeoPoint{lat_deg, lon_deg};
  return pa::encode_position_report_a(m);
}

std::string log_lines(const std::vector<std::uint8_t>& bits, double utc_s, bool own = false,
                      const std::string& station = "annapolis") {
  pa::VdmOptions options;
  options.own_ship = own;
  std::string out;
  const std::string tag =
      protocols::nmea::tag_block(station, 'c', static_cast<std::int64_t>(std::floor(utc_s)));
  for (std::string s : pa::vdm_sentences(bits, options, 3)) {
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    out += tag + s + "\r\n";
  }
  return out;
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = vw::test::process_temp_path(name).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(AisLogReader, GivesBackThePayloadsAsLogged) {
  pa::StaticVoyageData voyage;
  voyage.mmsi = 211000001;
  voyage.name = "VIRTUAL WATERWAY";
  voyage.destination = "BALTIMORE";
  const auto two_fragments = pa::encode_static_voyage_data(voyage);
  const auto report = position(211000001, 38.98, -76.42);
  pa::BaseStationReport base;
  base.mmsi = 2111001;
  base.position = core::GeoPoint{38.99, -76.43};
  const auto own = pa::encode_base_station_report(base);
  const std::string path =
      write_file("vw_ais_log_reader.log", log_lines(report, kUtcS + 1.4) +
                                              log_lines(two_fragments, kUtcS + 2) +
                                              log_lines(own, kUtcS + 3, true));
  EXPECT_TRUE(looks_like_ais_log(path));
  const AisLog log = read_ais_log(path);
  EXPECT_EQ(log.station, "annapolis");
  ASSERT_EQ(log.messages.size(), 3u);
  EXPECT_EQ(log.messages[0].bits, report);
  EXPECT_DOUBLE_EQ(log.messages[0].rx_utc_s, kUtcS + 1);  // c: is the whole second
  EXPECT_FALSE(log.messages[0].own);
  EXPECT_EQ(log.messages[1].bits, two_fragments);
  EXPECT_EQ(log.messages[2].bits, own);
  EXPECT_TRUE(log.messages[2].own);
  fs::remove(path);
}

TEST(AisLogReader, RefusesADamagedLineNamingIt) {
  std::string lines = log_lines(position(211000001, 38.98, -76.42), kUtcS) +
                      log_lines(position(211000002, 38.97, -76.41), kUtcS + 1);
  const std::size_t second_line = lines.find("\r\n") + 2;
  lines[lines.find(",A,", second_line) + 4] ^= 1;  // one payload character changed
  const std::string path = write_file("vw_ais_log_damaged.log", lines);
  try {
    read_ais_log(path);
    ADD_FAILURE() << "a damaged line was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": line 2: the sentence's checksum does not match"),
              std::string::npos)
        << e.what();
  }
  fs::remove(path);
  const std::string other =
      write_file("vw_ais_log_other.log", "2026-06-10T08:00:00.000Z $GPGGA,,,,,,0,,,,,,,,*66\n");
  EXPECT_FALSE(looks_like_ais_log(other));
  fs::remove(other);
}

TEST(AisReplay, ShowsWhatTheStationHadByThen) {
  AisLog log;
  log.station = "annapolis";
  log.messages.push_back({kUtcS + 10, false, position(211000001, 38.980, -76.420)});
  log.messages.push_back({kUtcS + 20, false, position(211000001, 38.981, -76.419)});
  log.messages.push_back({kUtcS + 20, true, position(211999999, 38.0, -76.0)});  // own: left out
  log.messages.push_back({kUtcS + 30, false, position(211000002, 38.970, -76.410)});
  AisReplay replay({{"annapolis", 38.98752, -76.42587}, {"quiet", 39.0, -76.5}}, {log},
                   {{211000001, "ferry_1"}});
  EXPECT_EQ(replay.messages(), 3);
  auto at = [&](double t_s) {
    return nlohmann::json::parse(*replay.json(std::string("annapolis"), kUtcS + t_s));
  };
  EXPECT_TRUE(at(5)["targets"].empty());
  auto j = at(15);
  ASSERT_EQ(j["targets"].size(), 1u);
  EXPECT_EQ(j["targets"][0]["vessel_id"], "ferry_1");
  EXPECT_NEAR(j["targets"][0]["lat_deg"].get<double>(), 38.980, 1e-5);
  EXPECT_DOUBLE_EQ(j["targets"][0]["age_s"].get<double>(), 5.0);
  j = at(35);
  ASSERT_EQ(j["targets"].size(), 2u);
  EXPECT_NEAR(j["targets"][0]["lat_deg"].get<double>(), 38.981, 1e-5);
  EXPECT_EQ(j["targets"][1]["vessel_id"], "");
  EXPECT_EQ(j["targets"][0]["reports"], 2);
  // Back in time: the picture starts again.
  j = at(12);
  ASSERT_EQ(j["targets"].size(), 1u);
  EXPECT_NEAR(j["targets"][0]["lat_deg"].get<double>(), 38.980, 1e-5);
  EXPECT_EQ(j["targets"][0]["reports"], 1);
  // Far later: lost (3.5 intervals of 10 s).
  EXPECT_TRUE(at(80)["targets"][0]["lost"].get<bool>());
  EXPECT_TRUE(nlohmann::json::parse(*replay.json(std::string("quiet"), kUtcS))["targets"].empty());
  EXPECT_FALSE(replay.json(std::string("nowhere"), kUtcS));
  const auto list = nlohmann::json::parse(*replay.json(std::nullopt, kUtcS));
  EXPECT_EQ(list["stations"].size(), 2u);
}

}  // namespace
}  // namespace vw::web
