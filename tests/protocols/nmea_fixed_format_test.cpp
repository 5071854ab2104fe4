// The printf-free number formatting of the NMEA encoder gives exactly the bytes of "%.*f"
// (with "-0.0" written "0.0"), including the rounding ties where only printf's exact decimal
// expansion can decide; and the buffer encoders write exactly what the string encoders return.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "core/random_stream.h"
#include "protocols/nmea0183.h"

using namespace vw::protocols::nmea;

namespace {

// The reference: glibc's printf, then the sign of a zero dropped.
std::string printf_fixed(double v, int decimals) {
  char buf[400];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

}  // namespace

TEST(NmeaFixedFormat, EqualsPrintfOverManyMagnitudes) {
  vw::core::RandomStream rng(7, "nmea_fixed_format");
  int checked = 0;
  for (int i = 0; i < 200000; ++i) {
    // Magnitudes 1e-7 .. 1e9, both signs, every decimal count the encoders accept.
    const double v = (rng.uniform() < 0.5 ? -1.0 : 1.0) * std::pow(10.0, rng.uniform(-7.0, 9.0));
    const int d = static_cast<int>(rng.next_u64() % 10);
    ASSERT_EQ(format_fixed(v, d), printf_fixed(v, d)) << v << " with " << d << " decimals";
    ++checked;
  }
  EXPECT_EQ(checked, 200000);
}

TEST(NmeaFixedFormat, EqualsPrintfAtDecimalTiesAndEdges) {
  // Ties that are exact in binary (0.125, 2.5) round to even in printf; ties that are not
  // exact (0.15, 2.675) round by their true binary value.
  for (double v : {0.05,
                   0.15,
                   0.25,
                   0.35,
                   0.45,
                   0.125,
                   0.375,
                   2.5,
                   3.5,
                   2.675,
                   1.0005,
                   1.005,
                   0.5,
                   1.5,
                   10.25,
                   359.95,
                   359.96,
                   0.0,
                   -0.0,
                   -0.04,
                   -0.05,
                   -0.06,
                   -1.25,
                   1e-320,
                   123456789.125,
                   4503599627370495.5,
                   9007199254740993.0,
                   1e300,
                   -1e300}) {
    for (int d = 0; d <= 9; ++d)
      EXPECT_EQ(format_fixed(v, d), printf_fixed(v, d)) << v << " with " << d;
  }
  // Every value k/200 for k < 100000: all ties of one and two decimals in 0..500.
  for (int k = 0; k < 100000; ++k) {
    const double v = k / 200.0;
    for (int d : {1, 2}) ASSERT_EQ(format_fixed(v, d), printf_fixed(v, d)) << v << " with " << d;
  }
  EXPECT_THROW(format_fixed(std::nan(""), 1), NmeaError);
  EXPECT_THROW(format_fixed(1.0, 10), NmeaError);
}

TEST(NmeaFixedFormat, BufferEncodersWriteWhatTheStringEncodersReturn) {
  SentenceBuffer buf;
  const GgaData gga{
      1781078400.25, vw::core::GeoPoint{-38.5, 176.25}, 2, 9, 0.9, 12.3, -33.1, 3.0, 123};
  EXPECT_EQ(std::string(encode_gga(gga, buf)), encode_gga(gga));
  EXPECT_EQ(std::string(encode_rot({-3.25, true}, buf, talker::kGyro)),
            encode_rot({-3.25, true}, talker::kGyro));
  EXPECT_EQ(std::string(encode_zda({1781078400.0, 0, -30}, buf)),
            encode_zda({1781078400.0, 0, -30}));
  EXPECT_EQ(encode_zda({1781078400.0, 0, -30}).substr(0, 35),
            "$GPZDA,080000.00,10,06,2026,-00,30*");
  // The checksum kept while writing equals the XOR over the finished body.
  const std::string s(encode_vbw({7.1, -0.2, true, 7.3, -0.4, true, 0.1, true, 0.2, true}, buf));
  const std::size_t star = s.find('*');
  char hex[3];
  std::snprintf(hex, sizeof hex, "%02X", checksum(std::string_view(s).substr(1, star - 1)));
  EXPECT_EQ(s.substr(star + 1, 2), hex);
}

TEST(NmeaFixedFormat, WriterRejectsWhatTheBuilderRejects) {
  SentenceBuffer buf;
  EXPECT_THROW(SentenceWriter(buf, "gp", "GGA"), NmeaError);
  EXPECT_THROW(SentenceWriter(buf, "GP", "GGA").text("a,b"), NmeaError);
  SentenceWriter w(buf, "II", "XYZ");
  w.text(std::string(71, 'A'));  // '$' + "IIXYZ," + 71 + "*hh\r\n" = 83
  EXPECT_THROW(w.finish(), NmeaError);
  SentenceWriter ok(buf, "II", "XYZ");
  EXPECT_EQ(ok.text(std::string(70, 'A')).finish().size(), kMaxSentenceLength);
}
