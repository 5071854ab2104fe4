#include "web/instructor_desk.h"

#include <algorithm>

namespace vw::web {
namespace {

constexpr std::size_t kLogEntries = 200;
constexpr std::size_t kMaxIdLength = 100;  // as the scenario's ids

DeskAnswer refused(int status, const std::string& message) {
  return {status, nlohmann::json{{"error", message}}};
}

std::string joined(const std::set<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

DeskAnswer InstructorDesk::post_event(const std::string& body, double now_s) {
  nlohmann::json event = nlohmann::json::parse(body, nullptr, false);
  if (!event.is_object()) {
    return refused(400,
                   "the body must be one event as a JSON object, with the keys of the "
                   "scenario's \"events\" (docs/scenario.md), t_s left out for the next step");
  }
  if (event.contains("take_over") || event.contains("hand_back")) {
    return refused(400,
                   "take_over and hand_back go to POST /api/vessels/{id}/helm (the TraCI "
                   "order path, docs/web-station.md)");
  }
  nlohmann::json checked = event;
  if (!event.contains("t_s")) {
    checked["t_s"] = now_s;
  } else if (event["t_s"].is_number() && event["t_s"].get<double>() <= now_s) {
    return refused(400, "t_s = " + event["t_s"].dump() + " s is not after the run's time (" +
                            nlohmann::json(now_s).dump() + " s): leave t_s out for the next step");
  }
  if (!checks_.check_event) return refused(405, "this station takes no events");
  // Only the web thread posts: the number cannot change while the event is checked unlocked.
  const std::string json_path =
      "/events/" + std::to_string(checks_.scenario_event_count + events_accepted_);
  if (const auto error = checks_.check_event(checked, json_path)) return refused(400, *error);
  std::lock_guard lock(mutex_);
  if (events_.size() >= capacity_)
    return refused(503, "too many events waiting for the next step; send again");
  ++events_accepted_;
  events_.push_back({std::move(event), json_path});
  return {202, {{"queued", true}, {"json_path", json_path}}};
}

DeskAnswer InstructorDesk::post_vessel(const std::string& body,
                                       const std::set<std::string>& vessel_ids) {
  const nlohmann::json j = nlohmann::json::parse(body, nullptr, false);
  if (!j.is_object()) {
    return refused(400,
                   "the body must be a JSON object: {\"type\": T, \"route\": [edges]} or "
                   "{\"type\": T, \"from\": EDGE, \"to\": EDGE}, \"id\" optional");
  }
  for (const auto& [key, value] : j.items()) {
    if (key != "id" && key != "type" && key != "route" && key != "from" && key != "to")
      return refused(400, "unknown key '" + key + "' (known: id, type, route, from, to)");
  }
  VesselRequest v;
  if (!j.contains("type") || !j["type"].is_string())
    return refused(400,
                   "type is missing: a vessel library type (" + joined(checks_.vessel_types) + ")");
  v.type = j["type"].get<std::string>();
  if (!checks_.vessel_types.count(v.type)) {
    return refused(400, "unknown vessel type '" + v.type +
                            "' (the vessel library's types: " + joined(checks_.vessel_types) + ")");
  }
  const bool by_edges = j.contains("route");
  const bool by_ends = j.contains("from") || j.contains("to");
  if (by_edges == by_ends)
    return refused(400, "give either \"route\": [edges] or \"from\" and \"to\" (edge ids)");
  auto edge_known = [&](const std::string& e) {
    return checks_.edges.empty() || checks_.edges.count(e) > 0;
  };
  if (by_edges) {
    if (!j["route"].is_array() || j["route"].empty())
      return refused(400, "route must be a non-empty array of edge ids");
    for (const auto& e : j["route"]) {
      if (!e.is_string()) return refused(400, "route must be a non-empty array of edge ids");
      v.route.push_back(e.get<std::string>());
    }
  } else {
    if (!j.contains("from") || !j["from"].is_string() || !j.contains("to") || !j["to"].is_string())
      return refused(400, "give both \"from\" and \"to\" as edge ids");
    v.from = j["from"].get<std::string>();
    v.to = j["to"].get<std::string>();
  }
  std::vector<std::string> named = v.route;
  if (!by_edges) named = {v.from, v.to};
  for (const auto& e : named) {
    if (!edge_known(e))
      return refused(400, "unknown edge '" + e + "': not a normal edge of the SUMO net");
  }
  std::lock_guard lock(mutex_);
  if (j.contains("id")) {
    if (!j["id"].is_string() || j["id"].get<std::string>().empty() ||
        j["id"].get<std::string>().size() > kMaxIdLength ||
        j["id"].get<std::string>().find_first_of(" \t\r\n") != std::string::npos)
      return refused(400, "id must be a string of 1 to 100 characters without spaces");
    v.id = j["id"].get<std::string>();
  } else {
    v.id = "web." + std::to_string(vessels_accepted_);
    while (vessel_ids.count(v.id) || ids_asked_.count(v.id)) v.id += "_";
  }
  if (vessel_ids.count(v.id) || ids_asked_.count(v.id))
    return refused(400, "vessel id '" + v.id + "' is taken: give another id or none");
  if (vessels_.size() >= capacity_)
    return refused(503, "too many vessels waiting for the next step; send again");
  ++vessels_accepted_;
  ids_asked_.insert(v.id);
  const std::string id = v.id;
  vessels_.push_back(std::move(v));
  return {202, {{"queued", true}, {"id", id}}};
}

nlohmann::json InstructorDesk::log_json() const {
  std::lock_guard lock(mutex_);
  return {{"vessel_types", checks_.vessel_types}, {"log", log_}};
}

std::vector<EventRequest> InstructorDesk::take_events() {
  std::lock_guard lock(mutex_);
  std::vector<EventRequest> out(std::make_move_iterator(events_.begin()),
                                std::make_move_iterator(events_.end()));
  events_.clear();
  return out;
}

std::vector<VesselRequest> InstructorDesk::take_vessels() {
  std::lock_guard lock(mutex_);
  std::vector<VesselRequest> out(std::make_move_iterator(vessels_.begin()),
                                 std::make_move_iterator(vessels_.end()));
  vessels_.clear();
  return out;
}

void InstructorDesk::report(nlohmann::json entry) {
  std::lock_guard lock(mutex_);
  log_.push_back(std::move(entry));
  if (log_.size() > kLogEntries) log_.erase(log_.begin());
}

}  // namespace vw::web
