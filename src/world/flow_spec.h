#pragma once
// What a scenario says about the water current or the wind, read from its "environment"
// section (format: docs/vessel-model.md §Environment), and how the fields are built from it.
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/true_north_plane.h"
#include "world/environment.h"
#include "world/gust_wind_field.h"

namespace vw::world {

struct FlowSpec {
  // The uniform flow, used when `field` is null.
  double east_mps = 0.0;
  double north_mps = 0.0;
  std::shared_ptr<const FlowField> field;  // a river profile or a grid (shared, immutable)
  std::optional<GustSettings> gusts;       // wind only
  // A uniform flow's towards_deg and a grid file's vectors are from true north; a river follows
  // its axis in the net. With a plane (the scenario sets it from a geo-referenced net) the
  // field turns them into the grid; without one the grid is taken as true.
  bool from_true_north = false;
  std::shared_ptr<const core::TrueNorthPlane> true_north;
};

enum class FlowKind { current, wind };

// Parses one of
//   {"speed_mps": S, "towards_deg": D}                      uniform
//   {"river": {...}}                                        current only
//   {"grid_file": "FILE"}                                   relative to base_directory
// plus, for wind, an optional "gusts": {...}. Throws core::ConfigError with file and JSON path.
FlowSpec parse_flow_spec(const nlohmann::json& j, const std::string& file,
                         const std::string& json_path, const std::string& base_directory,
                         FlowKind kind);

// The field of a spec; gusts draw from the stream (seed, stream_name).
std::shared_ptr<const FlowField> build_flow_field(const FlowSpec& spec, std::uint64_t seed,
                                                  const std::string& stream_name);

Environment build_environment(const FlowSpec& current, const FlowSpec& wind, std::uint64_t seed);

}  // namespace vw::world
