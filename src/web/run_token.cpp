#include "web/run_token.h"

#include <cstdio>
#include <random>

namespace vw::web {

std::string make_run_token() {
  std::random_device source;
  std::string token;
  char hex[9];
  for (int i = 0; i < 4; ++i) {
    std::snprintf(hex, sizeof hex, "%08x", static_cast<unsigned>(source()));
    token += hex;
  }
  return token;
}

bool token_matches(std::string_view expected, std::string_view given) {
  if (expected.empty() || given.size() != expected.size()) return false;
  unsigned char difference = 0;
  for (std::size_t i = 0; i < expected.size(); ++i)
    difference |= static_cast<unsigned char>(expected[i] ^ given[i]);
  return difference == 0;
}

}  // namespace vw::web
