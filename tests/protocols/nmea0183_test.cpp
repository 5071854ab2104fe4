// NMEA 0183 encoder: builder rules (checksum, length, reserved characters), field formatting,
// and byte-for-byte reproduction of sentences recorded in the gpsd sample logs.
#include "protocols/nmea0183.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ais_nmea_test_util.h"

using namespace vw::protocols::nmea;
using vw::core::GeoPoint;
using vw::protocols::test::file_has_line;
using vw::protocols::test::samples_dir;
using vw::protocols::test::strip_crlf;
using vw::protocols::test::unix_time;

namespace {

// Checksum computed here, independently: XOR over the characters between '$' and '*'.
std::string expected_with_checksum(const std::string& body) {
  unsigned x = 0;
  for (char c : body) x ^= static_cast<unsigned char>(c);
  char hex[3];
  std::snprintf(hex, sizeof hex, "%02X", x);
  return "$" + body + "*" + hex + "\r\n";
}

}  // namespace

TEST(Nmea0183, ChecksumIsXorBetweenDollarAndStar) {
  // "GPHDT,4.0,T": computed by hand here.
  unsigned x = 0;
  for (char c : std::string("HEHDT,4.0,T")) x ^= static_cast<unsigned char>(c);
  EXPECT_EQ(checksum("HEHDT,4.0,T"), x);
  EXPECT_EQ(checksum(""), 0);
  EXPECT_EQ(checksum("A"), 'A');
  EXPECT_EQ(checksum("AA"), 0);
  // The recorded Saab R4 sentence "$HEHDT,4.0,T*2B".
  EXPECT_EQ(checksum("HEHDT,4.0,T"), 0x2B);
}

TEST(Nmea0183, BuilderAddsChecksumAndCrLf) {
  const std::string s = build_sentence("II", "XYZ", {"1", "", "A"});
  EXPECT_EQ(s, expected_with_checksum("IIXYZ,1,,A"));
  EXPECT_EQ(s.substr(s.size() - 2), "\r\n");
  EXPECT_EQ(build_sentence("AI", "VDM", {"x"}, '!')[0], '!');
}

TEST(Nmea0183, BuilderEnforces82Characters) {
  // '$' + "IIXYZ," + n + "*hh\r\n": 1 + 6 + n + 5 = 82 at n = 70.
  EXPECT_EQ(build_sentence("II", "XYZ", {std::string(70, 'A')}).size(), 82u);
  EXPECT_THROW(build_sentence("II", "XYZ", {std::string(71, 'A')}), NmeaError);
}

TEST(Nmea0183, BuilderRejectsReservedCharactersAndBadIds) {
  for (const char* bad : {"a,b", "a*b", "a$b", "a!b", "a\\b", "a^b", "a~b", "a\rb", "a\nb"}) {
    EXPECT_THROW(build_sentence("II", "TXT", {bad}), NmeaError) << bad;
  }
  EXPECT_THROW(build_sentence("gp", "GGA", {}), NmeaError);
  EXPECT_THROW(build_sentence("GPS", "GGA", {}), NmeaError);
  EXPECT_THROW(build_sentence("GP", "GG", {}), NmeaError);
  EXPECT_NO_THROW(build_sentence("P", "FEC", {"x"}));
}

TEST(Nmea0183, EscapeTextUsesCaretHex) {
  EXPECT_EQ(escape_text("A,B*C"), "A^2CB^2AC");
  EXPECT_EQ(escape_text("^"), "^5E");
  EXPECT_EQ(escape_text("plain text"), "plain text");
  EXPECT_NO_THROW(build_sentence("II", "TXT", {escape_text("1,2*3")}));
}

TEST(Nmea0183, TimeAndDateFields) {
  const double t = unix_time(2018, 8, 20, 9, 47, 36.0);
  EXPECT_EQ(format_time_hhmmss(t, 0), "094736");
  EXPECT_EQ(format_time_hhmmss(t + 0.124, 2), "094736.12");
  EXPECT_EQ(format_time_hhmmss(t + 0.126, 2), "094736.13");
  EXPECT_EQ(format_time_hhmmss(t + 0.799, 3), "094736.799");
  EXPECT_EQ(format_date_ddmmyy(t), "200818");
  // Rounding carries into the next day: 23:59:59.996 -> 00:00:00.00 on the 21st.
  const double late = unix_time(2018, 8, 20, 23, 59, 59.996);
  EXPECT_EQ(format_time_hhmmss(late, 2), "000000.00");
  const UtcFields u = utc_fields(late, 2);
  EXPECT_EQ(u.day, 21);
  // Leap day and the end of a century.
  EXPECT_EQ(format_date_ddmmyy(unix_time(2024, 2, 29, 12, 0, 0)), "290224");
  EXPECT_EQ(format_date_ddmmyy(unix_time(2000, 12, 31, 0, 0, 0)), "311200");
}

TEST(Nmea0183, LatitudeLongitudeFields) {
  // 52°51.0094' N = 52 + 51.0094/60.
  auto [lat, ns] = format_latitude(52.0 + 51.0094 / 60.0, 4);
  EXPECT_EQ(lat, "5251.0094");
  EXPECT_EQ(ns, "N");
  auto [lon, ew] = format_longitude(-(8.0 + 6.8796 / 60.0), 6);
  EXPECT_EQ(lon, "00806.879600");
  EXPECT_EQ(ew, "W");
  // 59.99999' rounds up into the next degree, not to "60.0000".
  auto [lat2, ns2] = format_latitude(-(10.0 + 59.99999 / 60.0), 4);
  EXPECT_EQ(lat2, "1100.0000");
  EXPECT_EQ(ns2, "S");
  EXPECT_THROW(format_latitude(std::nan(""), 4), NmeaError);
}

TEST(Nmea0183, EveryTypedEncoderStaysWithinLimitsAndChecksums) {
  const double t = unix_time(2026, 12, 13, 8, 30, 15.5);
  const GeoPoint p{38.99, -76.38};
  std::vector<std::string> all = {
      encode_gga({t, p, 2, 9, 0.9, 12.3, -33.1, 3.0, 123}),
      encode_rmc({t, true, p, 7.4, 359.96, -11.2, ModeIndicator::kDifferential}),
      encode_vtg({45.0, 56.0, 7.4, true, ModeIndicator::kAutonomous}),
      encode_gll({t, p, true, ModeIndicator::kAutonomous}),
      encode_zda({t, -5, -30}),
      encode_hdt({-0.04}),
      encode_ths({12.3, 'A'}),
      encode_rot({-35.2, true}),
      encode_rsa({-12.5, std::nullopt}),
      encode_vbw({7.1, -0.2, true, 7.3, -0.4, true, 0.1, true, 0.2, true}),
      encode_vhw({123.4, 120.1, 7.1}),
      encode_dbt({12.34}),
      encode_dpt({12.34, -1.2, 100.0}),
  };
  for (const auto& s : all) {
    EXPECT_LE(s.size(), kMaxSentenceLength) << s;
    ASSERT_GE(s.size(), 6u);
    const auto star = s.rfind('*');
    ASSERT_NE(star, std::string::npos);
    EXPECT_EQ(s, expected_with_checksum(s.substr(1, star - 1))) << s;
  }
  EXPECT_EQ(all[5].substr(0, 13), "$HEHDT,0.0,T*");  // -0.04° wraps to 359.96 -> 0.0
  EXPECT_EQ(strip_crlf(all[1]).substr(0, 7), "$GPRMC,");
  EXPECT_NE(all[1].find(",0.0,131226,11.2,W,D*"), std::string::npos) << all[1];
  EXPECT_NE(all[4].find(",13,12,2026,-05,30*"), std::string::npos) << all[4];
  EXPECT_EQ(all[7].substr(0, 15), "$TIROT,-35.2,A*");
  EXPECT_EQ(all[8].substr(0, 18), "$AGRSA,-12.5,A,,V*");
  // DBT: 12.34 m = 40.49 ft = 6.75 fathoms.
  EXPECT_NE(all[11].find("$SDDBT,40.5,f,12.3,M,6.7,F*"), std::string::npos) << all[11];
  EXPECT_NE(all[12].find("$SDDPT,12.3,-1.2,100*"), std::string::npos) << all[12];
  // Talker configurable (GNSS receiver), absent position gives empty fields.
  EXPECT_EQ(
      strip_crlf(encode_gll({t, std::nullopt, false, ModeIndicator::kNotValid}, talker::kGnss))
          .substr(0, 25),
      "$GNGLL,,,,,083015.50,V,N*");
}

TEST(Iec61162_450, TagBlockAndDatagram) {
  const std::string tb = tag_block("GP0001", 7);
  // Checksum over "s:GP0001,n:7", computed here.
  unsigned x = 0;
  for (char c : std::string("s:GP0001,n:7")) x ^= static_cast<unsigned char>(c);
  char hex[3];
  std::snprintf(hex, sizeof hex, "%02X", x);
  EXPECT_EQ(tb, std::string("\\s:GP0001,n:7*") + hex + "\\");
  const std::string sentence = encode_hdt({4.0}, talker::kGyro);
  const std::string dg = iec61162_450_datagram("GP0001", 7, sentence);
  ASSERT_EQ(dg.size(), 6 + tb.size() + sentence.size());
  EXPECT_EQ(dg.substr(0, 5), "UdPbC");
  EXPECT_EQ(dg[5], '\0');
  EXPECT_EQ(dg.substr(6, tb.size()), tb);
  EXPECT_EQ(dg.substr(6 + tb.size()), sentence);
  EXPECT_THROW(tag_block("GP0001", 0), NmeaError);
  EXPECT_THROW(tag_block("GP0001", 1000), NmeaError);
  EXPECT_THROW(tag_block("GP,001", 1), NmeaError);
}

TEST(TagBlock, SourceAndReceptionTimeAsTheAisLogsWriteThem) {
  const std::string tb = tag_block("calvert_cliffs", 'c', 1700000000);
  unsigned x = 0;
  for (char c : std::string("s:calvert_cliffs,c:1700000000")) x ^= static_cast<unsigned char>(c);
  char hex[3];
  std::snprintf(hex, sizeof hex, "%02X", x);
  EXPECT_EQ(tb, std::string("\\s:calvert_cliffs,c:1700000000*") + hex + "\\");
  // The IEC 61162-450 form is the same writer with the line count.
  EXPECT_EQ(tag_block("GP0001", 'n', 7), tag_block("GP0001", 7));
}

// ---- byte-for-byte reproduction of recorded sentences ------------------------------------

namespace {
const std::string kZeus = samples_dir() + "/gpsd_bundg_zeus_9.log";
const std::string kSaab = samples_dir() + "/gpsd_saab-r4.log";
const std::string kHaicom = samples_dir() + "/gpsd_haicom-305N.log";

void expect_recorded(const std::string& log, const std::string& recorded,
                     const std::string& encoded) {
  EXPECT_TRUE(file_has_line(log, recorded)) << recorded << " not in " << log;
  EXPECT_EQ(encoded, recorded + "\r\n");
}

GeoPoint dm(double lat_d, double lat_m, double lon_d, double lon_m) {
  return GeoPoint{(lat_d < 0 ? -1 : 1) * (std::fabs(lat_d) + lat_m / 60.0),
                  (lon_d < 0 ? -1 : 1) * (std::fabs(lon_d) + lon_m / 60.0)};
}
}  // namespace

TEST(Nmea0183Reproduce, ZeusChartPlotter) {
  // B&G Zeus 9, 2018-08-20, IJsselmeer: whole-second times, 4-decimal minutes.
  NmeaFormat f;
  f.time_decimals = 0;
  f.hdop_decimals = 2;
  f.altitude_decimals = 0;
  GgaData gga{unix_time(2018, 8, 20, 9, 47, 36),
              dm(52, 51.0094, 5, 18.8172),
              1,
              12,
              0.60,
              -4.0,
              46.8,
              std::nullopt,
              std::nullopt};
  expect_recorded(kZeus, "$GPGGA,094736,5251.0094,N,00518.8172,E,1,12,0.60,-4,M,46.8,M,,*4B",
                  encode_gga(gga, talker::kGps, f));
  expect_recorded(kZeus, "$GPGLL,5251.0093,N,00518.8170,E,094736,A,A*43",
                  encode_gll({unix_time(2018, 8, 20, 9, 47, 36), dm(52, 51.0093, 5, 18.8170), true,
                              ModeIndicator::kAutonomous},
                             talker::kGps, f));
  expect_recorded(kZeus, "$GPRMC,094737,A,5251.0093,N,00518.8170,E,5.6,230.5,200818,1.4,E,A*1F",
                  encode_rmc({unix_time(2018, 8, 20, 9, 47, 37), true, dm(52, 51.0093, 5, 18.8170),
                              5.6, 230.5, 1.4, ModeIndicator::kAutonomous},
                             talker::kGps, f));
  expect_recorded(
      kZeus, "$GPVTG,230.5,T,229.1,M,5.6,N,10.4,K,A*19",
      encode_vtg({230.5, 229.1, 5.6, true, ModeIndicator::kAutonomous}, talker::kGps, f));
  expect_recorded(kZeus, "$GPZDA,094737,20,08,2018,-01,00*6B",
                  encode_zda({unix_time(2018, 8, 20, 9, 47, 37), -1, 0}, talker::kGps, f));
  expect_recorded(kZeus, "$SDDPT,5.4,0.4,*7E", encode_dpt({5.4, 0.4, std::nullopt}));
  // 6.64 kn: "6.6" kn and 12.30 km/h "12.3" as recorded.
  expect_recorded(kZeus, "$SDVHW,233.2,T,231.8,M,6.6,N,12.3,K*7A",
                  encode_vhw({233.2, 231.8, 6.64}, talker::kSounder));
}

TEST(Nmea0183Reproduce, SaabR4Transponder) {
  // Saab R4, 2011-06-01: 6-decimal minutes, DGPS mode 'D'.
  NmeaFormat f;
  f.time_decimals = 0;
  f.minute_decimals = 6;
  expect_recorded(kSaab, "$GPGLL,5012.790800,N,00806.879600,W,130711,A,D*5B",
                  encode_gll({unix_time(2011, 6, 1, 13, 7, 11), dm(50, 12.7908, -8, 6.8796), true,
                              ModeIndicator::kDifferential},
                             talker::kGps, f));
  NmeaFormat v;
  v.speed_decimals = 2;
  expect_recorded(
      kSaab, "$GPVTG,3.0,T,,,0.50,N,,,D*16",
      encode_vtg({3.0, std::nullopt, 0.5, false, ModeIndicator::kDifferential}, talker::kGps, v));
  expect_recorded(kSaab, "$GPZDA,130711,01,06,2011,01,00*49",
                  encode_zda({unix_time(2011, 6, 1, 13, 7, 11), 1, 0}, talker::kGps, f));
  expect_recorded(kSaab, "$HEHDT,4.0,T*2B", encode_hdt({4.0}));
  expect_recorded(kSaab, "$HEROT,0.0,A*2B", encode_rot({0.0, true}, talker::kGyro));
}

TEST(Nmea0183Reproduce, HaicomGpsMillisecondTimes) {
  // Haicom 305N (SiRF II), 2007-04-08, 27°S 153°E: millisecond times, 2-decimal speed/course.
  NmeaFormat f;
  f.time_decimals = 3;
  f.speed_decimals = 2;
  f.angle_decimals = 2;
  const double t = unix_time(2007, 4, 8, 9, 53, 18.799);
  expect_recorded(kHaicom, "$GPRMC,095318.799,A,2712.6409,S,15303.1239,E,2.69,129.81,080407,,,A*77",
                  encode_rmc({t, true, dm(-27, 12.6409, 153, 3.1239), 2.69, 129.81, std::nullopt,
                              ModeIndicator::kAutonomous},
                             talker::kGps, f));
  // 2.686 kn -> "2.69" kn and 4.974 km/h "4.97", as recorded.
  expect_recorded(
      kHaicom, "$GPVTG,129.81,T,,,2.69,N,4.97,K,A*74",
      encode_vtg({129.81, std::nullopt, 2.686, true, ModeIndicator::kAutonomous}, talker::kGps, f));
}
