#pragma once
// The live browser station of `vwsim run --web PORT` (docs/web-station.md): an HTTP and
// WebSocket server on a thread of its own that shows the run's picture and takes helm orders.
// The run loop talks to it through two calls that never wait for the network:
//  - publish(): the picture of step t, handed over (a picture the web thread has not taken yet is
//    replaced and counted as dropped);
//  - take_orders(): the checked helm orders that came in since the last step, to be applied in
//    the run loop's decide_serially stage as TraCI's are (one order path).
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "web/helm_order_queue.h"
#include "web/instructor_desk.h"
#include "web/live_picture.h"
#include "web/run_replay.h"

namespace vw::web {

class SensorPictures;  // web/sensor_pictures.h
class SensorReplay;    // web/sensor_replay.h

// Where the build put the page (build/web/root): its own files and OpenLayers from npm.
std::string default_web_root();

struct WebStationSettings {
  std::string address = "127.0.0.1";
  int port = 0;  // 0: one the system picks (printed in the URL)
  std::string web_root = default_web_root();
  std::string scenario_name;  // shown on the page
  std::string chart_geojson;  // world_geojson(), or empty_geojson()
  std::string net_geojson;
  std::string token;            // empty: make_run_token()
  double factor = 1.0;          // the run's real-time factor at the start
  InstructorChecks instructor;  // events and new vessels (POST /api/events, /api/vessels)
  // `vwsim view`: the finished run's pictures, served read-only (null: a live run).
  std::shared_ptr<const RunReplay> replay;
  // `vwsim view`: the finished run's AIS logs and radar pcaps (null: none, or a live run).
  std::shared_ptr<SensorReplay> sensor_replay;
};

class WebStation {
 public:
  // Starts serving. Throws std::runtime_error when the address cannot be bound.
  explicit WebStation(WebStationSettings settings);
  ~WebStation();
  WebStation(const WebStation&) = delete;
  WebStation& operator=(const WebStation&) = delete;

  int port() const;
  const std::string& token() const;
  // http://ADDRESS:PORT/?token=TOKEN
  std::string url() const;

  // From the run loop: never blocks on the network.
  void publish(LivePicture picture);
  std::vector<HelmOrder> take_orders();
  std::vector<EventRequest> take_events();
  std::vector<VesselRequest> take_vessel_requests();
  // What the run made of an event or a new vessel, for the log of GET /api/instructor.
  void report_instructor(nlohmann::json entry);
  // Pause and pace from the page (POST /api/run): blocks while the run is paused (returns
  // whether it was), and the real-time factor asked for.
  bool wait_while_paused();
  double run_factor() const;
  // The AIS and radar pictures the run's sensors feed (thread-safe, never waits).
  SensorPictures& sensor_pictures();
  // Orders the run loop could not apply (their vessel left before the step), counted.
  void count_unapplied(long n);

  // For summary.json "web": pictures published and dropped, WebSocket messages, orders.
  // Call after stop() (or from the run loop, approximately).
  nlohmann::json counters_json() const;
  void stop();

 private:
  struct Impl;  // the server and the web thread's state (web_station.cpp)
  std::unique_ptr<Impl> impl_;
};

}  // namespace vw::web
