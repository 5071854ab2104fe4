#pragma once
// The instructor's requests that change the run beyond one vessel's helm (docs/web-station.md):
// events (POST /api/events: the scenario's event keys, checked by the scenario's own parser) and
// new vessels of a library type on a route (POST /api/vessels: inserted through SUMO). Both are
// checked on the web thread, queued (bounded), and taken by the run loop at its next step; what
// the run made of them comes back to the log of GET /api/instructor.
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace vw::web {

// An event as the scenario's "events" array would hold it, t_s absent for "at the next step".
struct EventRequest {
  nlohmann::json event;
  std::string json_path;  // "/events/N": as if appended to the scenario's events
};

struct VesselRequest {
  std::string id;
  std::string type;                // a vessel library type
  std::vector<std::string> route;  // edges, or empty with from / to
  std::string from, to;
};

// What the desk checks against, from the scenario (app/web_run.cpp).
struct InstructorChecks {
  // The scenario's event parser: an error text when the event is refused (t_s filled in).
  std::function<std::optional<std::string>(const nlohmann::json& event,
                                           const std::string& json_path)>
      check_event;
  int scenario_event_count = 0;        // web events are numbered after the scenario's
  std::set<std::string> vessel_types;  // the vessel library's names
  std::set<std::string> edges;         // the net's normal edges (empty: unknown, SUMO checks)
};

struct DeskAnswer {
  int status = 202;  // HTTP status
  nlohmann::json body;
};

class InstructorDesk {
 public:
  explicit InstructorDesk(InstructorChecks checks, std::size_t capacity = 256)
      : checks_(std::move(checks)), capacity_(capacity) {}

  // On the web thread. `now_s`: the time of the latest picture; `vessel_ids`: under way now.
  DeskAnswer post_event(const std::string& body, double now_s);
  DeskAnswer post_vessel(const std::string& body, const std::set<std::string>& vessel_ids);
  nlohmann::json log_json() const;  // the log and the vessel types, for GET /api/instructor

  // On the run loop's thread, at its decide_serially stage.
  std::vector<EventRequest> take_events();
  std::vector<VesselRequest> take_vessels();
  // What became of a request: {"json_path" or "id", "t_s", "status": "applied"|"refused: …"}.
  void report(nlohmann::json entry);

 private:
  InstructorChecks checks_;
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::deque<EventRequest> events_;
  std::deque<VesselRequest> vessels_;
  int events_accepted_ = 0;
  int vessels_accepted_ = 0;
  std::set<std::string> ids_asked_;
  nlohmann::json log_ = nlohmann::json::array();  // the last 200 outcomes
};

}  // namespace vw::web
