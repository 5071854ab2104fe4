#include "direction_finder/df_sentence.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace vw::direction_finder {
namespace {

TEST(DfSentence, FieldsAndChecksum) {
  DfReport r;
  r.station = "kent";
  r.utc_s = 1781078400.0 + 3723.25;  // 09:02:03.25
  r.bearing_deg = 123.456;
  r.sigma_deg = 2.0;
  r.mmsi = 211123456;
  r.channel = 'B';
  const std::string s = df_sentence(r);
  const std::string body = "PVWDB,kent,090203.25,123.5,T,2.0,211123456,B";
  unsigned sum = 0;
  for (char c : body) sum ^= static_cast<unsigned char>(c);
  char tail[8];
  std::snprintf(tail, sizeof tail, "*%02X\r\n", sum);
  EXPECT_EQ(s, "$" + body + tail);
  r.mmsi.reset();
  r.channel = 'V';
  EXPECT_NE(df_sentence(r).find(",2.0,,V*"), std::string::npos);
}

}  // namespace
}  // namespace vw::direction_finder
