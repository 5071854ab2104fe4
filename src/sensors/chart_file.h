#pragma once
// The world file a sensors entry names with {"chart": "DIR/NAME.world.json"}: resolved against
// the scenario file's folder and checked to exist, or a ConfigError at the entry's path.
#include <string>

#include "core/json_object_reader.h"

namespace vw::sensors {

std::string chart_file_path(core::ObjectReader& r, const std::string& scenario_file);

}  // namespace vw::sensors
