#include "web/run_token.h"

#include <gtest/gtest.h>

#include <cctype>

namespace vw::web {
namespace {

TEST(RunToken, IsThirtyTwoHexDigitsAndDiffersEveryTime) {
  const std::string a = make_run_token();
  const std::string b = make_run_token();
  ASSERT_EQ(a.size(), 32u);
  for (char c : a) EXPECT_TRUE(std::isxdigit(static_cast<unsigned char>(c))) << a;
  EXPECT_NE(a, b);
}

TEST(RunToken, MatchesOnlyItself) {
  const std::string t = make_run_token();
  EXPECT_TRUE(token_matches(t, t));
  std::string other = t;
  other.back() = other.back() == '0' ? '1' : '0';
  EXPECT_FALSE(token_matches(t, other));
  EXPECT_FALSE(token_matches(t, t.substr(1)));
  EXPECT_FALSE(token_matches(t, ""));
  EXPECT_FALSE(token_matches("", ""));  // no token set: nothing is accepted
}

}  // namespace
}  // namespace vw::web
