#include "scenario/demand_vessel_ids.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace vw::scenario {
namespace {

namespace fs = std::filesystem;

// The value of attribute `name` in the element text `element` ("" when absent).
std::string attribute(const std::string& element, const std::string& name) {
  for (std::size_t at = element.find(name + "="); at != std::string::npos;
       at = element.find(name + "=", at + 1)) {
    const char before = at == 0 ? ' ' : element[at - 1];
    if (!std::isspace(static_cast<unsigned char>(before))) continue;
    const std::size_t open = at + name.size() + 1;
    if (open >= element.size() || (element[open] != '"' && element[open] != '\'')) continue;
    const std::size_t close = element.find(element[open], open + 1);
    if (close == std::string::npos) return "";
    return element.substr(open + 1, close - open - 1);
  }
  return "";
}

// Every start tag <tag ...> of `text`, as the text between '<' and '>'.
std::vector<std::string> elements(const std::string& text, const std::string& tag) {
  std::vector<std::string> out;
  const std::string open = "<" + tag;
  for (std::size_t at = text.find(open); at != std::string::npos; at = text.find(open, at + 1)) {
    const std::size_t after = at + open.size();
    if (after < text.size() && !std::isspace(static_cast<unsigned char>(text[after]))) continue;
    const std::size_t end = text.find('>', after);
    if (end == std::string::npos) break;
    out.push_back(text.substr(after, end - after));
  }
  return out;
}

}  // namespace

bool DemandVesselIds::could_produce(const std::string& id) const {
  if (std::find(vehicles.begin(), vehicles.end(), id) != vehicles.end()) return true;
  return std::any_of(flows.begin(), flows.end(), [&](const std::string& f) {
    return id.size() > f.size() + 1 && id.compare(0, f.size(), f) == 0 && id[f.size()] == '.';
  });
}

DemandVesselIds read_demand_vessel_ids(const std::vector<std::string>& route_files) {
  DemandVesselIds ids;
  for (const auto& file : route_files) {
    std::ifstream in(file);
    if (!in) {
      ids.unread_files.push_back(file);
      continue;
    }
    std::stringstream text;
    text << in.rdbuf();
    for (const char* tag : {"vehicle", "trip"}) {
      for (const auto& e : elements(text.str(), tag)) ids.vehicles.push_back(attribute(e, "id"));
    }
    for (const auto& e : elements(text.str(), "flow")) ids.flows.push_back(attribute(e, "id"));
  }
  return ids;
}

std::vector<std::string> route_files_of_config(const std::string& sumocfg) {
  std::ifstream in(sumocfg);
  std::stringstream text;
  text << in.rdbuf();
  std::vector<std::string> files;
  const auto files_in = [&](const std::string& element) {
    std::stringstream list(attribute(element, "value"));
    for (std::string f; std::getline(list, f, ',');) {
      if (f.empty()) continue;
      fs::path p(f);
      if (p.is_relative()) p = fs::path(sumocfg).parent_path() / p;
      files.push_back(p.lexically_normal().string());
    }
  };
  for (const auto& e : elements(text.str(), "route-files")) files_in(e);
  for (const auto& e : elements(text.str(), "additional-files"))
    files_in(e);  // may hold vehicles too
  return files;
}

}  // namespace vw::scenario
