#include "sensors/chart_file.h"

#include <filesystem>

namespace vw::sensors {

std::string chart_file_path(core::ObjectReader& r, const std::string& scenario_file) {
  const std::string given = r.text("chart", "");
  if (given.empty())
    r.fail(r.at("chart"), "must name a world file", "DIR/NAME.world.json written by enc2sumo");
  namespace fs = std::filesystem;
  const fs::path base =
      scenario_file.empty() ? fs::current_path() : fs::absolute(scenario_file).parent_path();
  const std::string world =
      fs::path(given).is_absolute() ? given : (base / given).lexically_normal().string();
  if (!fs::exists(world)) {
    r.fail(r.at("chart"), "file not found: " + world,
           "paths are relative to the scenario file; enc2sumo writes DIR/NAME.world.json");
  }
  return world;
}

}  // namespace vw::sensors
