// AIS bit writer, 6-bit text, armour with fill bits, VDM/VDO fragmentation.
#include "protocols/ais_bits.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace vw::protocols::ais;

namespace {
std::string bit_string(const BitWriter& w) {
  std::string s;
  for (auto b : w.bits()) s += b ? '1' : '0';
  return s;
}
std::string nmea_checksum(const std::string& body) {
  unsigned x = 0;
  for (char c : body) x ^= static_cast<unsigned char>(c);
  char hex[3];
  std::snprintf(hex, sizeof hex, "%02X", x);
  return hex;
}
}  // namespace

TEST(AisBits, UnsignedAndSignedFieldsMsbFirst) {
  BitWriter w;
  w.put_unsigned(5, 4);   // 0101
  w.put_signed(-1, 3);    // 111
  w.put_signed(-128, 8);  // 10000000
  w.put_bool(true);       // 1
  EXPECT_EQ(bit_string(w),
            "0101"
            "111"
            "10000000"
            "1");
  EXPECT_THROW(w.put_unsigned(16, 4), AisError);
  EXPECT_THROW(w.put_signed(8, 4), AisError);
  EXPECT_THROW(w.put_signed(-9, 4), AisError);
  EXPECT_NO_THROW(w.put_signed(-8, 4));
}

TEST(AisBits, SixBitTextAlphabet) {
  EXPECT_EQ(sixbit_text_code('@'), 0u);
  EXPECT_EQ(sixbit_text_code('A'), 1u);
  EXPECT_EQ(sixbit_text_code('_'), 31u);
  EXPECT_EQ(sixbit_text_code(' '), 32u);
  EXPECT_EQ(sixbit_text_code('0'), 48u);
  EXPECT_EQ(sixbit_text_code('?'), 63u);
  EXPECT_EQ(sixbit_text_code('a'), 1u);  // upper-cased
  EXPECT_FALSE(sixbit_text_code('`').has_value());
  BitWriter w;
  w.put_text("AB", 3);  // 000001 000010 000000 ('@' padding)
  EXPECT_EQ(bit_string(w), "000001000010000000");
  EXPECT_THROW(w.put_text("TOO LONG", 3), AisError);
  EXPECT_THROW(w.put_text("{", 1), AisError);
}

TEST(AisBits, ArmourAndFillBits) {
  EXPECT_EQ(armour_char(0), '0');
  EXPECT_EQ(armour_char(39), 'W');
  EXPECT_EQ(armour_char(40), '`');
  EXPECT_EQ(armour_char(63), 'w');
  BitWriter w;
  w.put_unsigned(1, 6);   // '1'
  w.put_unsigned(40, 6);  // '`'
  w.put_unsigned(3, 2);   // 11 + 0000 fill -> 110000 = 48 -> 'h'
  const Armoured a = armour(w.bits());
  EXPECT_EQ(a.payload, "1`h");
  EXPECT_EQ(a.fill_bits, 4);
  EXPECT_EQ(armour({}).payload, "");
}

TEST(AisBits, SingleFragmentSentence) {
  BitWriter w;
  w.put_unsigned(1, 6);
  w.put_spare(162);  // 168 bits
  const auto s = vdm_sentences(w.bits(), VdmOptions{}, std::nullopt);
  ASSERT_EQ(s.size(), 1u);
  const std::string body = "AIVDM,1,1,,A," + std::string("1") + std::string(27, '0') + ",0";
  EXPECT_EQ(s[0], "!" + body + "*" + nmea_checksum(body) + "\r\n");
  VdmOptions own;
  own.own_ship = true;
  own.channel = 'B';
  EXPECT_EQ(vdm_sentences(w.bits(), own, std::nullopt)[0].substr(0, 17), "!AIVDO,1,1,,B,100");
  own.channel = '\0';
  EXPECT_EQ(vdm_sentences(w.bits(), own, std::nullopt)[0].substr(0, 15), "!AIVDO,1,1,,,10");
}

TEST(AisBits, MultiFragmentSplitsAt60CharactersAndCountsIds) {
  BitWriter w;
  w.put_unsigned(5, 6);
  w.put_spare(418);  // 424 bits = 70 chars + 4 bits -> 71 chars, 2 fill bits
  VdmEncoder enc;
  const auto first = enc.encode(w.bits());
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[0].substr(0, 15), "!AIVDM,2,1,0,A,");
  EXPECT_EQ(first[1].substr(0, 15), "!AIVDM,2,2,0,A,");
  EXPECT_NE(first[0].find("," + std::string("5") + std::string(59, '0') + ",0*"),
            std::string::npos);
  EXPECT_NE(first[1].find("," + std::string(11, '0') + ",2*"), std::string::npos);
  for (const auto& s : first) EXPECT_LE(s.size(), 82u);
  // Sequential ids advance 0..9 and wrap.
  for (int i = 1; i < 10; ++i) EXPECT_EQ(enc.encode(w.bits())[0][11], '0' + i);
  EXPECT_EQ(enc.encode(w.bits())[0][11], '0');
  // Single-fragment messages do not consume an id.
  BitWriter small;
  small.put_unsigned(1, 6);
  small.put_spare(162);
  EXPECT_EQ(enc.encode(small.bits())[0].substr(0, 14), "!AIVDM,1,1,,A,");
  EXPECT_EQ(enc.encode(w.bits())[0][11], '1');
  EXPECT_THROW(vdm_sentences(w.bits(), VdmOptions{}, std::nullopt), AisError);
  EXPECT_THROW(vdm_sentences(w.bits(), VdmOptions{}, 10), AisError);
}

TEST(AisBits, LongestPayloadFitsIn82Characters) {
  BitWriter w;
  w.put_spare(6 * 9 * 60);  // nine full fragments
  const auto s = vdm_sentences(w.bits(), VdmOptions{}, 9);
  ASSERT_EQ(s.size(), 9u);
  for (const auto& x : s) EXPECT_EQ(x.size(), 82u);  // 15 + 60 + ",0*hh\r\n"
  w.put_unsigned(0, 6);
  EXPECT_THROW(vdm_sentences(w.bits(), VdmOptions{}, 1), AisError);  // ten fragments
}
