#include "web/run_replay.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace vw::web {
namespace {

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

RunReplay::RunReplay(const std::string& truth_csv, const VesselTypeLookup& type_of,
                     double start_utc_s)
    : start_utc_s_(start_utc_s) {
  std::ifstream in(truth_csv);
  if (!in) throw std::runtime_error(truth_csv + ": cannot be read");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split_csv(line);
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  for (const char* needed : {"t_s", "id", "type", "lat_deg", "lon_deg", "heading_deg", "speed_mps",
                             "sog_mps", "cog_deg", "rot_degps", "rudder_deg", "rpm"}) {
    if (!column.count(needed)) {
      throw std::runtime_error(truth_csv + ": line 1: no column " + needed +
                               (std::string(needed).find("_deg") != std::string::npos
                                    ? " (the run's net has no georeference: nothing to place on a "
                                      "chart)"
                                    : " (not vwsim's truth.csv)"));
    }
  }
  std::map<std::string, std::shared_ptr<const vessel::VesselType>> types;
  std::size_t line_number = 1;
  std::set<std::string> seen;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    const auto f = split_csv(line);
    if (f.size() != header.size()) {
      throw std::runtime_error(truth_csv + ": line " + std::to_string(line_number) + ": " +
                               std::to_string(f.size()) + " fields, the header has " +
                               std::to_string(header.size()));
    }
    try {
      auto number = [&](const char* name) { return std::stod(f[column.at(name)]); };
      const double t_s = number("t_s");
      if (times_s_.empty() || t_s > times_s_.back() + 1e-9) {
        times_s_.push_back(t_s);
        pictures_.emplace_back();
      } else if (t_s < times_s_.back() - 1e-9) {
        throw std::runtime_error("t_s goes back in time");
      }
      LiveVessel v;
      v.id = f[column.at("id")];
      const std::string& type = f[column.at("type")];
      auto& known = types[type];
      if (!known) {
        known = type_of ? type_of(type) : nullptr;
        if (!known) {
          auto unsized = std::make_shared<vessel::VesselType>();
          unsized->name = type;
          known = unsized;
        }
      }
      v.type = known;
      v.lat_deg = number("lat_deg");
      v.lon_deg = number("lon_deg");
      v.heading_deg = number("heading_deg");
      v.speed_mps = number("speed_mps");
      v.sog_mps = number("sog_mps");
      v.cog_deg = number("cog_deg");
      v.rot_degps = number("rot_degps");
      v.rudder_deg = number("rudder_deg");
      v.rpm = number("rpm");
      v.control = "replay";  // truth.csv does not say who had the helm
      if (seen.insert(v.id).second) first_appearances_.push_back(v);
      pictures_.back().push_back(std::move(v));
      ++rows_;
    } catch (const std::exception& e) {
      throw std::runtime_error(truth_csv + ": line " + std::to_string(line_number) + ": " +
                               e.what());
    }
  }
}

std::optional<LiveVessel> RunReplay::vessel_at(const std::string& vessel_id, double t_s) const {
  if (times_s_.empty()) return std::nullopt;
  auto it = std::upper_bound(times_s_.begin(), times_s_.end(), t_s + 1e-9);
  const std::size_t k =
      it == times_s_.begin() ? 0 : static_cast<std::size_t>(it - times_s_.begin()) - 1;
  const auto& vessels = pictures_[k];
  const auto found = std::find_if(vessels.begin(), vessels.end(),
                                  [&](const LiveVessel& v) { return v.id == vessel_id; });
  if (found == vessels.end()) return std::nullopt;
  return *found;
}

LivePicture RunReplay::at(double t_s) const {
  LivePicture p;
  if (times_s_.empty()) return p;
  auto it = std::upper_bound(times_s_.begin(), times_s_.end(), t_s + 1e-9);
  const std::size_t k =
      it == times_s_.begin() ? 0 : static_cast<std::size_t>(it - times_s_.begin()) - 1;
  p.t_s = times_s_[k];
  p.utc_s = start_utc_s_ + p.t_s;
  p.vessels = pictures_[k];
  p.paused = true;
  p.factor = 0.0;
  return p;
}

}  // namespace vw::web
