// A path in the system's temporary folder that belongs to this test process alone. CTest runs
// each test of a binary as a process of its own, two at a time, so a file of a fixed name is
// rewritten by one test while another reads it (a net read back empty in CI that way).
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace vw::test {

// The process id leads, so the name keeps its extension for readers that go by it.
inline std::filesystem::path process_temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("vw_" + std::to_string(::getpid()) + "_" + name);
}

}  // namespace vw::test
