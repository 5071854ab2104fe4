#pragma once
// Reading configuration JSON (scenarios, sweeps, vessel types) before any field is looked at: a
// size limit (so /dev/zero or a wrong file cannot eat the memory), and parsing that refuses what
// the JSON library would accept silently (a key given twice keeps only the last) or report without
// the file (a number too large for a double). Errors are core::ConfigError with the file and JSON
// path.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

namespace vw::core {

// A scenario with a large embedded demand is well under a megabyte; 16 MiB leaves room for
// generated files while refusing a device or a binary file given by mistake.
constexpr std::size_t kMaxConfigFileBytes = std::size_t{16} << 20;

// The whole text of a configuration file; throws ConfigError when it cannot be opened or is longer
// than max_bytes.
std::string read_config_file(const std::string& file, std::size_t max_bytes = kMaxConfigFileBytes);

// Parses JSON text; throws ConfigError naming `file` (and the JSON path of a repeated key).
nlohmann::json parse_config_json(const std::string& text, const std::string& file);

}  // namespace vw::core
