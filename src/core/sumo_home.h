#pragma once
// SUMO finds its XML schemas, type maps and tools through the environment variable SUMO_HOME.
// vwsim and enc2sumo set it themselves (to the SUMO they were built against) when the user has
// not, so a plain shell needs no setup; a user's own SUMO_HOME wins.
#include <string>

namespace vw::core {

// Where SUMO lived at build time (the CMake cache variable VW_SUMO_HOME).
const char* build_time_sumo_home();

// The SUMO_HOME to use: `user_value` when set and not empty, else `build_time_path`. Throws
// std::runtime_error naming SUMO_HOME and the folder tried when it holds no SUMO data (data/xsd).
std::string resolve_sumo_home(const char* user_value, const std::string& build_time_path);

// Resolves SUMO_HOME from the environment and build_time_sumo_home() and exports it into this
// process's environment, which libsumo reads and every child process (sumo, sumo-gui, duarouter,
// netconvert) inherits. Returns it. Call before starting SUMO, while no other thread reads the
// environment.
std::string ensure_sumo_home();

}  // namespace vw::core
