#include "enc2sumo/s57_cell_files.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include "enc2sumo/chart.h"

namespace vw::converters {
namespace fs = std::filesystem;

std::vector<std::string> cell_update_files(const std::string& cell) {
  const fs::path base(cell);
  const std::string stem = base.stem().string();
  std::map<int, std::string> updates;  // update number -> file
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(
           base.parent_path().empty() ? fs::path(".") : base.parent_path(), ec)) {
    const fs::path p = entry.path();
    const std::string ext = p.extension().string();
    if (p.stem().string() != stem || ext.size() != 4 ||
        !std::all_of(ext.begin() + 1, ext.end(), [](unsigned char c) { return std::isdigit(c); })) {
      continue;
    }
    const int n = std::stoi(ext.substr(1));
    if (n > 0) updates[n] = p.string();
  }
  std::vector<std::string> files;
  int expected = 1;
  for (const auto& [n, file] : updates) {
    if (n != expected) {
      char missing[8];
      std::snprintf(missing, sizeof missing, ".%03d", expected);
      throw ChartError(
          cell, "update " + stem + missing + " is missing but " +
                    fs::path(file).filename().string() +
                    " is there: updates apply in sequence, so none after the gap could be applied "
                    "(fix: put " +
                    stem + missing +
                    " beside the cell, or remove the updates after it "
                    "to use the cell at an earlier update)");
    }
    files.push_back(file);
    ++expected;
  }
  return files;
}

void check_iso8211_records(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  constexpr std::size_t kLeader = 24;
  constexpr char kFieldTerminator = 0x1e;
  std::size_t offset = 0;
  for (std::size_t record = 0; offset < bytes.size(); ++record) {
    const auto damaged = [&](const std::string& what) {
      throw ChartError(file, "damaged at byte " + std::to_string(offset) + " (ISO 8211 record " +
                                 std::to_string(record) + "): " + what +
                                 "; the file is truncated or corrupt: fetch the cell again");
    };
    if (bytes.size() - offset < kLeader) damaged("the file ends inside a record leader");
    const std::string length_text = bytes.substr(offset, 5);
    if (!std::all_of(length_text.begin(), length_text.end(),
                     [](unsigned char c) { return std::isdigit(c); })) {
      const bool zeros = std::all_of(bytes.begin() + static_cast<std::ptrdiff_t>(offset),
                                     bytes.begin() + static_cast<std::ptrdiff_t>(offset + kLeader),
                                     [](char c) { return c == 0; });
      damaged(zeros ? "zero bytes where a record should begin"
                    : "no record length where a record should begin");
    }
    const std::size_t length = std::stoul(length_text);
    if (length < kLeader || offset + length > bytes.size())
      damaged("record length " + length_text + " runs past the end");
    if (bytes[offset + length - 1] != kFieldTerminator)
      damaged("the record does not end with a field terminator");
    offset += length;
  }
  if (bytes.empty()) throw ChartError(file, "is empty");
}

}  // namespace vw::converters
