// AIS message encoders: field conversions derived here, bit layouts, and byte-for-byte
// re-encoding of real messages from gpsd's test/sample.aivdm, with the input values taken
// from gpsd's reference decode (gpsd_sample.aivdm.js.chk, parsed here line by line).
#include "protocols/ais_messages.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "ais_nmea_test_util.h"

using namespace vw::protocols::ais;
using vw::core::GeoPoint;
using vw::protocols::test::file_has_line;
using vw::protocols::test::read_file;
using vw::protocols::test::samples_dir;
using vw::protocols::test::split_lines;
using vw::protocols::test::strip_crlf;
using Json = nlohmann::json;

namespace {

std::uint64_t field(const Bits& b, std::size_t start, int width) {
  std::uint64_t v = 0;
  for (int i = 0; i < width; ++i) v = (v << 1) | b.at(start + static_cast<std::size_t>(i));
  return v;
}

std::int64_t sfield(const Bits& b, std::size_t start, int width) {
  const std::uint64_t u = field(b, start, width);
  const std::uint64_t sign = std::uint64_t{1} << (width - 1);
  return static_cast<std::int64_t>(u ^ sign) - static_cast<std::int64_t>(sign);
}

}  // namespace

TEST(AisFields, PositionIsTenThousandthsOfAMinute) {
  EXPECT_EQ(longitude_field(1.0), 600000);
  EXPECT_EQ(longitude_field(-123.3953833), -74037230);
  EXPECT_EQ(latitude_field(0.00001 / 60.0 * 0.6), 0);        // 0.6e-5' rounds to 0
  EXPECT_EQ(latitude_field(0.00001 / 60.0 * 0.5000001), 0);  // 0.5 step rounds to 0 (binary)
  EXPECT_EQ(latitude_field(0.0001 / 60.0 * 0.6), 1);         // 0.6 of a step rounds up
  EXPECT_EQ(longitude_field(std::nullopt), 181 * 600000);
  EXPECT_EQ(latitude_field(std::nullopt), 91 * 600000);
  EXPECT_THROW(latitude_field(90.5), AisError);
}

TEST(AisFields, SpeedCourseHeading) {
  EXPECT_EQ(sog_field(12.34), 123u);
  EXPECT_EQ(sog_field(12.36), 124u);
  EXPECT_EQ(sog_field(150.0), 1022u);
  EXPECT_EQ(sog_field(std::nullopt), 1023u);
  EXPECT_EQ(cog_field(359.96), 0u);  // rounds to 360.0 -> 0
  EXPECT_EQ(cog_field(-90.0), 2700u);
  EXPECT_EQ(cog_field(std::nullopt), 3600u);
  EXPECT_EQ(heading_field(359.6), 0u);
  EXPECT_EQ(heading_field(215.4), 215u);
  EXPECT_EQ(heading_field(std::nullopt), 511u);
  EXPECT_EQ(draught_field(12.2), 122u);
  EXPECT_EQ(draught_field(30.0), 255u);
  EXPECT_EQ(draught_field(std::nullopt), 0u);
}

TEST(AisFields, RateOfTurnIs4733TimesSqrt) {
  // 10°/min: 4.733 * sqrt(10) = 14.967 -> 15.
  EXPECT_EQ(rot_field(10.0), 15);
  EXPECT_EQ(rot_field(-10.0), -15);
  EXPECT_EQ(rot_field(0.0), 0);
  EXPECT_EQ(rot_field(708.0), 126);  // 4.733 * sqrt(708) = 125.94
  EXPECT_EQ(rot_field(2000.0), 126);
  EXPECT_EQ(rot_field(std::nullopt), -128);
  EXPECT_EQ(rot_field(30.0, false), 127);
  EXPECT_EQ(rot_field(-30.0, false), -127);
  EXPECT_EQ(rot_field(3.0, false), 0);
}

TEST(AisFields, CommunicationStates) {
  // SOTDMA, time-out 1: UTC hour 13 in bits 13..9, minute 45 in bits 8..2 of the sub message.
  SotdmaState s{SyncState::kUtcIndirect, 1, 0, 0, 13, 45, 0};
  EXPECT_EQ(sotdma_bits(s), (1u << 17) | (1u << 14) | (13u << 9) | (45u << 2));
  s.slot_timeout = 2;
  s.slot_number = 1249;
  EXPECT_EQ(sotdma_bits(s), (1u << 17) | (2u << 14) | 1249u);
  s.slot_timeout = 3;
  s.received_stations = 14199;
  EXPECT_EQ(sotdma_bits(s), (1u << 17) | (3u << 14) | 14199u);
  s.slot_timeout = 0;
  s.slot_offset = 2250;
  EXPECT_EQ(sotdma_bits(s), (1u << 17) | 2250u);
  s.slot_timeout = 8;
  EXPECT_THROW(sotdma_bits(s), AisError);
  // ITDMA: sync 2, slot increment 13 bits, number of slots 3 bits, keep flag.
  EXPECT_EQ(itdma_bits({SyncState::kBaseStation, 1000, 5, true}),
            (2u << 17) | (1000u << 4) | (5u << 1) | 1u);
  // The class B CS fill "1100000000000000110".
  EXPECT_EQ(itdma_bits(kClassBCsCommState), 0b1100000000000000110u);
}

TEST(AisMessages, PositionReportLayout) {
  PositionReportA m;
  m.message_type = 3;
  m.repeat = 2;
  m.mmsi = 211234560;
  m.nav_status = NavStatus::kMoored;
  m.rot_deg_per_min = -10.0;
  m.sog_kn = 7.25;
  m.position_accuracy_high = true;
  m.position = GeoPoint{-33.5, 151.25};
  m.cog_deg = 12.34;
  m.heading_deg = 11.0;
  m.utc_second = 59;
  m.special_manoeuvre = 1;
  m.raim = true;
  m.itdma = {SyncState::kUtcDirect, 100, 1, false};
  const Bits b = encode_position_report_a(m);
  ASSERT_EQ(b.size(), 168u);
  EXPECT_EQ(field(b, 0, 6), 3u);
  EXPECT_EQ(field(b, 6, 2), 2u);
  EXPECT_EQ(field(b, 8, 30), 211234560u);
  EXPECT_EQ(field(b, 38, 4), 5u);
  EXPECT_EQ(sfield(b, 42, 8), -15);
  EXPECT_EQ(field(b, 50, 10), 73u);  // 7.25 kn = 72.5 exactly: ties round away from zero
  EXPECT_EQ(field(b, 60, 1), 1u);
  EXPECT_EQ(sfield(b, 61, 28), 151.25 * 600000);
  EXPECT_EQ(sfield(b, 89, 27), -33.5 * 600000);
  EXPECT_EQ(field(b, 116, 12), 123u);
  EXPECT_EQ(field(b, 128, 9), 11u);
  EXPECT_EQ(field(b, 137, 6), 59u);
  EXPECT_EQ(field(b, 143, 2), 1u);
  EXPECT_EQ(field(b, 145, 3), 0u);
  EXPECT_EQ(field(b, 148, 1), 1u);
  EXPECT_EQ(field(b, 149, 19), (100u << 4) | (1u << 1));
}

TEST(AisMessages, MessageLengths) {
  EXPECT_EQ(encode_base_station_report({}).size(), 168u);
  EXPECT_EQ(encode_static_voyage_data({}).size(), 424u);
  EXPECT_EQ(encode_class_b_position_report({}).size(), 168u);
  EXPECT_EQ(encode_extended_class_b_position_report({}).size(), 312u);
  EXPECT_EQ(encode_static_data_report_a({}).size(), 160u);
  EXPECT_EQ(encode_static_data_report_b({}).size(), 168u);
  EXPECT_EQ(encode_aid_to_navigation_report({}).size(), 272u);
  AidToNavigationReport a;
  a.name = "ABCDEFGHIJKLMNOPQRSTU";  // one extension character: 272 + 6 + 2 spare = 280
  EXPECT_EQ(encode_aid_to_navigation_report(a).size(), 280u);
  a.name = std::string(34, 'X');  // 14 extension characters: 272 + 84 + 4 = 360
  EXPECT_EQ(encode_aid_to_navigation_report(a).size(), 360u);
  a.name = std::string(35, 'X');
  EXPECT_THROW(encode_aid_to_navigation_report(a), AisError);
  // Auxiliary craft send the mother ship MMSI in place of the dimensions (bits 132..161).
  StaticDataReportB b;
  b.mmsi = 981234567;
  b.mothership_mmsi = 211234560;
  EXPECT_EQ(field(encode_static_data_report_b(b), 132, 30), 211234560u);
}

TEST(AisMessages, UtcFromUnixTime) {
  const AisUtc u = ais_utc_from_unix(1179172659.9);  // 2007-05-14T19:57:39.9Z
  EXPECT_EQ(u.year, 2007);
  EXPECT_EQ(u.month, 5);
  EXPECT_EQ(u.day, 14);
  EXPECT_EQ(u.hour, 19);
  EXPECT_EQ(u.minute, 57);
  EXPECT_EQ(u.second, 39);  // truncated, not rounded
  EXPECT_EQ(utc_second_of(1179172659.9), 39);
}

// ---- re-encoding gpsd's sample.aivdm from its reference decode -----------------------------

namespace {

const std::string kSample = samples_dir() + "/gpsd_sample.aivdm";

// Line `n` (1-based) of gpsd_sample.aivdm.js.chk: one JSON object per message.
Json chk_line(int n) {
  const auto lines = split_lines(read_file(samples_dir() + "/gpsd_sample.aivdm.js.chk"));
  return Json::parse(lines.at(static_cast<std::size_t>(n - 1)));
}

std::optional<GeoPoint> position_of(const Json& j) {
  const double lat = j["lat"], lon = j["lon"];
  if (lat == 91.0 && lon == 181.0) return std::nullopt;
  return GeoPoint{lat, lon};
}
std::optional<double> sog_of(const Json& j) {
  const double v = j["speed"];
  return v >= 102.3 ? std::nullopt : std::optional<double>(v);
}
std::optional<double> cog_of(const Json& j) {
  const double v = j["course"];
  return v >= 360.0 ? std::nullopt : std::optional<double>(v);
}
std::optional<double> heading_of(const Json& j) {
  const int v = j["heading"];
  return v == 511 ? std::nullopt : std::optional<double>(v);
}
SotdmaState sotdma_of(std::uint32_t radio) {
  SotdmaState s;
  s.sync_state = static_cast<SyncState>(radio >> 17);
  s.slot_timeout = static_cast<int>((radio >> 14) & 7);
  const int sub = static_cast<int>(radio & 0x3FFF);
  switch (s.slot_timeout) {
    case 3:
    case 5:
    case 7:
      s.received_stations = sub;
      break;
    case 2:
    case 4:
    case 6:
      s.slot_number = sub;
      break;
    case 1:
      s.utc_hour = sub >> 9;
      s.utc_minute = (sub >> 2) & 0x7F;
      break;
    default:
      s.slot_offset = sub;
  }
  return s;
}
ItdmaState itdma_of(std::uint32_t radio) {
  return {static_cast<SyncState>(radio >> 17), static_cast<int>((radio >> 4) & 0x1FFF),
          static_cast<int>((radio >> 1) & 7), (radio & 1) != 0};
}

PositionReportA position_report_of(const Json& j) {
  PositionReportA m;
  m.message_type = j["type"];
  m.repeat = j["repeat"];
  m.mmsi = j["mmsi"];
  m.nav_status = static_cast<NavStatus>(j["status"].get<int>());
  const Json& turn = j["turn"];
  if (turn.is_string()) {
    // gpsd: "nan" = not available (-128); "fastleft"/"fastright" = ±127 (no turn indicator).
    if (turn == "fastleft") m.rot_deg_per_min = -20.0;
    if (turn == "fastright") m.rot_deg_per_min = 20.0;
    m.rot_from_turn_indicator = false;
  } else {
    m.rot_deg_per_min = turn.get<double>();
  }
  m.sog_kn = sog_of(j);
  m.position_accuracy_high = j["accuracy"];
  m.position = position_of(j);
  m.cog_deg = cog_of(j);
  m.heading_deg = heading_of(j);
  m.utc_second = j["second"];
  m.special_manoeuvre = j["maneuver"];
  m.raim = j["raim"];
  const std::uint32_t radio = j["radio"];
  if (m.message_type == 3) {
    m.itdma = itdma_of(radio);
  } else {
    m.sotdma = sotdma_of(radio);
  }
  return m;
}

std::string pad(std::string s, std::size_t n) {
  s.resize(std::max(n, s.size()), ' ');
  return s;
}

void expect_sentences(const std::vector<std::string>& encoded,
                      const std::vector<std::string>& recorded) {
  ASSERT_EQ(encoded.size(), recorded.size());
  for (std::size_t i = 0; i < recorded.size(); ++i) {
    EXPECT_TRUE(file_has_line(kSample, recorded[i])) << recorded[i] << " not in the sample";
    EXPECT_EQ(strip_crlf(encoded[i]), recorded[i]);
    EXPECT_EQ(encoded[i].substr(encoded[i].size() - 2), "\r\n");
  }
}

VdmOptions channel(char c) {
  VdmOptions o;
  o.channel = c;
  return o;
}

}  // namespace

TEST(AisReproduce, PositionReportsTypes1To3) {
  // chk lines 1-4 decode sample.aivdm's first four sentences.
  const std::vector<std::pair<int, std::string>> cases = {
      {1, "!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4A"},
      {2, "!AIVDM,1,1,,A,16SteH0P00Jt63hHaa6SagvJ087r,0*42"},
      {3, "!AIVDM,1,1,,B,25Cjtd0Oj;Jp7ilG7=UkKBoB0<06,0*60"},
      {4, "!AIVDM,1,1,,A,38Id705000rRVJhE7cl9n;160000,0*40"},
      {96, "!AIVDM,1,1,,A,13aIkM@P00PJ@qPNL=e@0?wJ28JO,0*66"},
  };
  for (const auto& [line, sentence] : cases) {
    SCOPED_TRACE(sentence);
    const Json j = chk_line(line);
    const char ch = sentence[12];
    if (line == 96) {
      // Two copies of the same report precede it (fill 5, then fill 0); chk line 97 has
      // radio 34463 and is the fill-0 sentence.
      PositionReportA m = position_report_of(chk_line(97));
      expect_sentences(vdm_sentences(encode_position_report_a(m), channel(ch), std::nullopt),
                       {sentence});
      continue;
    }
    expect_sentences(
        vdm_sentences(encode_position_report_a(position_report_of(j)), channel(ch), std::nullopt),
        {sentence});
  }
}

TEST(AisReproduce, BaseStationReportType4) {
  const Json j = chk_line(5);  // 403OviQuMGCqWrRO9>E6fE700@GO
  BaseStationReport m;
  m.repeat = j["repeat"];
  m.mmsi = j["mmsi"];
  int y, mo, d, h, mi, s;
  ASSERT_EQ(std::sscanf(j["timestamp"].get<std::string>().c_str(), "%d-%d-%dT%d:%d:%dZ", &y, &mo,
                        &d, &h, &mi, &s),
            6);
  m.utc = {y, mo, d, h, mi, s};
  m.position_accuracy_high = j["accuracy"];
  m.position = position_of(j);
  m.epfd = static_cast<Epfd>(j["epfd"].get<int>());
  m.raim = j["raim"];
  m.sotdma = sotdma_of(j["radio"]);
  expect_sentences(vdm_sentences(encode_base_station_report(m), channel('A'), std::nullopt),
                   {"!AIVDM,1,1,,A,403OviQuMGCqWrRO9>E6fE700@GO,0*4D"});
  // The same time from a Unix time stamp: 2007-05-14T19:57:39Z.
  const AisUtc u = ais_utc_from_unix(vw::protocols::test::unix_time(2007, 5, 14, 19, 57, 39.4));
  EXPECT_EQ(u.year, y);
  EXPECT_EQ(u.second, s);
}

TEST(AisReproduce, StaticVoyageDataType5TwoFragments) {
  const Json j = chk_line(6);
  StaticVoyageData m;
  m.repeat = j["repeat"];
  m.mmsi = j["mmsi"];
  m.ais_version = j["ais_version"];
  m.imo = j["imo"];
  // This transponder pads text with spaces (libais shows "3FOF8  ", "EVER DIADEM         ");
  // gpsd trims them in its decode.
  m.callsign = pad(j["callsign"], 7);
  m.name = pad(j["shipname"], 20);
  m.destination = pad(j["destination"], 20);
  m.ship_type = j["shiptype"];
  m.dimensions = {j["to_bow"], j["to_stern"], j["to_port"], j["to_starboard"]};
  m.epfd = static_cast<Epfd>(j["epfd"].get<int>());
  int mo, d, h, mi;
  ASSERT_EQ(std::sscanf(j["eta"].get<std::string>().c_str(), "%d-%dT%d:%dZ", &mo, &d, &h, &mi), 4);
  m.eta = {mo, d, h, mi};
  m.draught_m = j["draught"].get<double>();
  m.dte_ready = j["dte"] == 0;
  const Bits b = encode_static_voyage_data(m);
  EXPECT_EQ(b.size(), 424u);
  expect_sentences(
      vdm_sentences(b, channel('A'), 1),
      {"!AIVDM,2,1,1,A,55?MbV02;H;s<HtKR20EHE:0@T4@Dn2222222216L961O5Gf0NSQEp6ClRp8,0*1C",
       "!AIVDM,2,2,1,A,88888888880,2*25"});
}

TEST(AisReproduce, ClassBPositionReportType18) {
  const std::vector<std::pair<int, std::string>> cases = {
      {45, "!AIVDM,1,1,,A,B52K>;h00Fc>jpUlNV@ikwpUoP06,0*4C"},
      {46, "!AIVDM,1,1,,A,B52KB8h006fu`Q6:g1McCwb5oP06,0*00"},
      {47, "!AIVDM,1,1,,B,B5O6hr00<veEKmUaMFdEow`UWP06,0*4F"},
  };
  for (const auto& [line, sentence] : cases) {
    SCOPED_TRACE(sentence);
    const Json j = chk_line(line);
    ClassBPositionReport m;
    m.repeat = j["repeat"];
    m.mmsi = j["mmsi"];
    m.regional_reserved = j["reserved"];
    m.sog_kn = sog_of(j);
    m.position_accuracy_high = j["accuracy"];
    m.position = position_of(j);
    m.cog_deg = cog_of(j);
    m.heading_deg = heading_of(j);
    m.utc_second = j["second"];
    m.regional_reserved_2 = j["regional"];
    m.cs_unit = j["cs"];
    m.has_display = j["display"];
    m.has_dsc = j["dsc"];
    m.whole_band = j["band"];
    m.accepts_message_22 = j["msg22"];
    m.assigned_mode = j.value("assigned", false);
    m.raim = j["raim"];
    // gpsd's "radio" holds the selector flag and the 19-bit state: 917510 = 1 1100000000000000110.
    const std::uint32_t radio = j["radio"];
    m.itdma_selected = (radio >> 19) != 0;
    EXPECT_TRUE(m.itdma_selected);
    EXPECT_EQ(radio & 0x7FFFF, itdma_bits(kClassBCsCommState));
    expect_sentences(
        vdm_sentences(encode_class_b_position_report(m), channel(sentence[12]), std::nullopt),
        {sentence});
  }
}

TEST(AisReproduce, ExtendedClassBType19) {
  const Json j = chk_line(48);
  ExtendedClassBPositionReport m;
  m.repeat = j["repeat"];
  m.mmsi = j["mmsi"];
  m.regional_reserved = j["reserved"];
  m.sog_kn = sog_of(j);
  m.position_accuracy_high = j["accuracy"];
  m.position = position_of(j);
  m.cog_deg = cog_of(j);
  m.heading_deg = heading_of(j);
  m.utc_second = j["second"];
  m.regional_reserved_4 = j["regional"];
  m.name = j["shipname"];
  m.ship_type = j["shiptype"];
  m.dimensions = {j["to_bow"], j["to_stern"], j["to_port"], j["to_starboard"]};
  m.epfd = static_cast<Epfd>(j["epfd"].get<int>());
  m.raim = j["raim"];
  m.dte_ready = j["dte"] == 0;
  m.assigned_mode = j["assigned"];
  expect_sentences(
      vdm_sentences(encode_extended_class_b_position_report(m), channel('B'), std::nullopt),
      {"!AIVDM,1,1,,B,C5N3SRgPEnJGEBT>NhWAwwo862PaLELTBJ:V00000000S0D:R220,0*0B"});
}

TEST(AisReproduce, StaticDataReportType24PartsAB) {
  const Json j = chk_line(55);  // gpsd merges part A and part B into one line
  StaticDataReportA a;
  a.repeat = j["repeat"];
  a.mmsi = j["mmsi"];
  a.name = j["shipname"];
  expect_sentences(vdm_sentences(encode_static_data_report_a(a), channel('A'), std::nullopt),
                   {"!AIVDM,1,1,,A,H42O55i18tMET00000000000000,2*6D"});
  StaticDataReportB b;
  b.repeat = j["repeat"];
  b.mmsi = j["mmsi"];
  b.ship_type = j["shiptype"];
  // gpsd prints the 42 vendor bits as 7 characters and again as model/serial; the
  // manufacturer is the first 3 characters.
  b.vendor_id = j["vendorid"].get<std::string>().substr(0, 3);
  b.unit_model = j["model"];
  b.serial_number = j["serial"];
  b.callsign = j["callsign"];
  b.dimensions = {j["to_bow"], j["to_stern"], j["to_port"], j["to_starboard"]};
  expect_sentences(vdm_sentences(encode_static_data_report_b(b), channel('A'), std::nullopt),
                   {"!AIVDM,1,1,,A,H42O55lti4hhhilD3nink000?050,0*40"});
}

TEST(AisReproduce, AidToNavigationType21) {
  const Json j = chk_line(51);
  AidToNavigationReport m;
  m.repeat = j["repeat"];
  m.mmsi = j["mmsi"];
  m.aid_type = j["aid_type"];
  m.name = j["name"];  // 31 characters: 20 + 11 in the extension
  m.position_accuracy_high = j["accuracy"];
  m.position = position_of(j);
  m.dimensions = {j["to_bow"], j["to_stern"], j["to_port"], j["to_starboard"]};
  m.epfd = static_cast<Epfd>(j["epfd"].get<int>());
  m.utc_second = j["second"];
  m.off_position = j["off_position"];
  m.regional_reserved = j["regional"];
  m.raim = j["raim"];
  m.virtual_aid = j["virtual_aid"];
  VdmOptions o = channel('B');
  o.max_payload_chars = 43;  // this transmitter split after 43 characters
  const auto s = vdm_sentences(encode_aid_to_navigation_report(m), o, 5);
  ASSERT_EQ(s.size(), 2u);
  expect_sentences({s[0]}, {"!AIVDM,2,1,5,B,E1mg=5J1T4W0h97aRh6ba84<h2d;W:Te=eLvH50```q,0*46"});
  // Known difference: the recorded message carries 8 zero bits after the extension
  // (346 bits, fill 2); M.1371 asks for spare bits up to a byte boundary (344 bits, fill 4).
  // The payload characters are the same.
  const std::string recorded2 = "!AIVDM,2,2,5,B,:D44QDlp0C1DU00,2*36";
  EXPECT_TRUE(file_has_line(kSample, recorded2));
  EXPECT_EQ(strip_crlf(s[1]).substr(0, 31), recorded2.substr(0, 31));
  EXPECT_EQ(strip_crlf(s[1]).substr(30, 2), ",4");
}
