#pragma once
// A duration as the coupling's messages print it: the shortest text of the number ("60", "0.5").
#include <cstdio>
#include <string>

namespace vw::coupling {

inline std::string seconds_text(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", s);
  return buffer;
}

}  // namespace vw::coupling
