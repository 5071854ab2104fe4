#include "vessel/vessel_library.h"

#include <algorithm>
#include <filesystem>

#include "core/config_error.h"
#include "vessel/vessel_type_json.h"

namespace vw::vessel {

void VesselLibrary::add_directory(const std::string& directory) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(directory)) {
    throw core::ConfigError(directory, "", "is not a directory of vessel type files");
  }
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(directory)) {
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) add_file(f.string());
}

void VesselLibrary::add_file(const std::string& file) { add(read_vessel_type_file(file)); }

void VesselLibrary::add(VesselType type) {
  std::string name = type.name;
  types_[name] = std::make_shared<const VesselType>(std::move(type));
}

std::shared_ptr<const VesselType> VesselLibrary::find(const std::string& name) const {
  const auto it = types_.find(name);
  if (it != types_.end()) return it->second;
  std::string known;
  for (const auto& [n, t] : types_) known += (known.empty() ? "" : ", ") + n;
  throw core::ConfigError(
      "", "", "unknown vessel type '" + name + "'",
      "known types: " + known + "; add a type file or set the vType parameter vw.type");
}

std::vector<std::string> VesselLibrary::names() const {
  std::vector<std::string> out;
  for (const auto& [n, t] : types_) out.push_back(n);
  return out;
}

std::string default_vessel_library_directory() { return VW_VESSEL_LIBRARY_DIR; }

}  // namespace vw::vessel
