#include "core/strict_number.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

using vw::core::parse_strict_number;

TEST(StrictNumber, ReadsWholeDecimalNumbers) {
  EXPECT_EQ(parse_strict_number("20"), 20.0);
  EXPECT_EQ(parse_strict_number("-3"), -3.0);
  EXPECT_EQ(parse_strict_number("+4"), 4.0);
  EXPECT_EQ(parse_strict_number("1e-3"), 1e-3);
  EXPECT_EQ(parse_strict_number("2.5"), 2.5);
  EXPECT_EQ(parse_strict_number(".5"), 0.5);
  EXPECT_EQ(parse_strict_number("-1e9"), -1e9);
  EXPECT_EQ(parse_strict_number("1.5E2"), 150.0);
  EXPECT_EQ(parse_strict_number("0"), 0.0);
}

TEST(StrictNumber, RefusesEmptyBlanksAndTrailingText) {
  EXPECT_FALSE(parse_strict_number(""));
  EXPECT_FALSE(parse_strict_number(" 20"));
  EXPECT_FALSE(parse_strict_number("20 "));
  EXPECT_FALSE(parse_strict_number("\t20"));
  EXPECT_FALSE(parse_strict_number("20\n"));
  EXPECT_FALSE(parse_strict_number("2.5x"));
  EXPECT_FALSE(parse_strict_number("1e"));
  EXPECT_FALSE(parse_strict_number("1,5"));
  EXPECT_FALSE(parse_strict_number("hard a-port"));
}

TEST(StrictNumber, RefusesSignsWithoutADigit) {
  EXPECT_FALSE(parse_strict_number("+"));
  EXPECT_FALSE(parse_strict_number("-"));
  EXPECT_FALSE(parse_strict_number("+-4"));
  EXPECT_FALSE(parse_strict_number("++4"));
  EXPECT_FALSE(parse_strict_number("--4"));
  EXPECT_FALSE(parse_strict_number("."));
}

TEST(StrictNumber, RefusesHexInfinityNanAndOverflow) {
  EXPECT_FALSE(parse_strict_number("0x10"));
  EXPECT_FALSE(parse_strict_number("0X10"));
  EXPECT_FALSE(parse_strict_number("inf"));
  EXPECT_FALSE(parse_strict_number("-inf"));
  EXPECT_FALSE(parse_strict_number("+inf"));
  EXPECT_FALSE(parse_strict_number("infinity"));
  EXPECT_FALSE(parse_strict_number("nan"));
  EXPECT_FALSE(parse_strict_number("NaN"));
  EXPECT_FALSE(parse_strict_number("1e999"));
  EXPECT_FALSE(parse_strict_number("-1e999"));
  EXPECT_FALSE(parse_strict_number("1e-400"));     // would silently become 0
  EXPECT_EQ(parse_strict_number("1e308"), 1e308);  // the largest decade still fits
}

TEST(StrictNumber, ReadsOnlyTheViewGiven) {
  const std::string_view part = std::string_view("12.5x").substr(0, 4);
  EXPECT_EQ(parse_strict_number(part), 12.5);
}

TEST(CliNumber, NamesTheFlagAndTheTextWhenNotANumber) {
  EXPECT_EQ(vw::core::parse_cli_number("--duration", "120"), 120.0);
  try {
    vw::core::parse_cli_number("--duration", "2.5x");
    FAIL() << "2.5x was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "--duration needs a number, got '2.5x'");
  }
  EXPECT_THROW(vw::core::parse_cli_number("--seed", "0x10"), std::invalid_argument);
  EXPECT_THROW(vw::core::parse_cli_number("--seed", ""), std::invalid_argument);
}
