#include "core/sumo_home.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace vw::core {

const char* build_time_sumo_home() { return VW_SUMO_HOME; }

std::string resolve_sumo_home(const char* user_value, const std::string& build_time_path) {
  const bool from_user = user_value != nullptr && *user_value != '\0';
  const std::string home = from_user ? user_value : build_time_path;
  // SUMO validates every input file against data/xsd; without it, it reports only "invalid
  // document structure".
  std::error_code error;
  if (!std::filesystem::is_directory(std::filesystem::path(home) / "data" / "xsd", error)) {
    throw std::runtime_error(
        "SUMO_HOME: no SUMO data in '" + home + "' (" +
        (from_user ? std::string("the SUMO_HOME environment variable")
                   : "the build-time SUMO location; SUMO_HOME is not set") +
        ", expected " + home +
        "/data/xsd): set SUMO_HOME to the SUMO installation, e.g. /usr/share/sumo");
  }
  return home;
}

std::string ensure_sumo_home() {
  const std::string home = resolve_sumo_home(std::getenv("SUMO_HOME"), build_time_sumo_home());
  setenv("SUMO_HOME", home.c_str(), 1);
  return home;
}

}  // namespace vw::core
