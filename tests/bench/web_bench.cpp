// The web station's server cost (docs/web-station.md, "Benchmark"): 5,000 vessels published at
// 1 Hz to 0, 1 and 3 WebSocket clients on loopback (Beast clients in a child process, so their
// reading costs the server's process nothing); the server's CPU (the process's, minus the
// publishing thread's own, getrusage) as % of one core over the wall time, side by side; and
// the state's encoding alone (web/state_json.h, text written directly) beside the same state
// built as a nlohmann document and dumped (the encoder it replaced), CPU time per picture.
//   vw_web_bench [VESSELS] [SECONDS]
// Also: `vw_web_bench serve VESSELS HZ SECONDS` serves the page with a synthetic fleet that
// moves (for tests/bench/web_page_bench.js: frames per second in headless chromium).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "vessel/vessel_library.h"
#include "web/state_json.h"
#include "web/web_station.h"

namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
using Tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

double cpu_s(int who) {
  rusage u{};
  getrusage(who, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// A fleet on a grid around the Chesapeake, moving east at 5 m/s.
vw::web::LivePicture fleet_at(int vessels, double t_s, const vw::vessel::VesselLibrary& library) {
  vw::web::LivePicture p;
  p.t_s = t_s;
  p.utc_s = 1.7e9 + t_s;
  const auto type = library.find("coastal_feeder");
  const int side = static_cast<int>(std::ceil(std::sqrt(vessels)));
  for (int i = 0; i < vessels; ++i) {
    vw::web::LiveVessel v;
    v.id = "v" + std::to_string(100000 + i);
    v.type = type;
    v.lat_deg = 38.80 + 0.004 * (i / side);
    v.lon_deg = -76.55 + 0.004 * (i % side) + 5.0 * t_s / (111320.0 * 0.78);
    v.heading_deg = 90.0;
    v.cog_deg = 90.0;
    v.speed_mps = v.sog_mps = 5.0;
    v.rpm = 300;
    v.control = "pilot";
    p.vessels.push_back(std::move(v));
  }
  return p;
}

// Clients that read every message until the server closes; counts them.
void run_clients(int port, int clients) {
  std::vector<std::thread> threads;
  for (int c = 0; c < clients; ++c) {
    threads.emplace_back([port] {
      try {
        asio::io_context io;
        beast::websocket::stream<beast::tcp_stream> ws(io);
        beast::get_lowest_layer(ws).connect(
            Tcp::endpoint(asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)));
        ws.handshake("127.0.0.1:" + std::to_string(port), "/ws");
        beast::flat_buffer buffer;
        while (true) {
          ws.read(buffer);
          buffer.consume(buffer.size());
        }
      } catch (const std::exception&) {
        // the server stopped
      }
    });
  }
  for (auto& t : threads) t.join();
}

struct Figures {
  double server_core_percent = 0.0;
  double publish_ms = 0.0;  // the run loop's side, per picture
  long messages_sent = 0;
  long messages_dropped = 0;
};

Figures measure(int vessels, int clients, double seconds,
                const vw::vessel::VesselLibrary& library) {
  vw::web::WebStationSettings settings;
  settings.chart_geojson = settings.net_geojson = R"({"type":"FeatureCollection","features":[]})";
  vw::web::WebStation station(settings);
  pid_t child = -1;
  if (clients > 0) {
    child = fork();
    if (child == 0) {
      run_clients(station.port(), clients);
      _exit(0);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // connected
  }
  // The pictures are made before the clock starts: the run loop's work, not the server's.
  std::vector<vw::web::LivePicture> pictures;
  for (int k = 0; k < static_cast<int>(seconds); ++k)
    pictures.push_back(fleet_at(vessels, k, library));
  const double self0 = cpu_s(RUSAGE_SELF), main0 = cpu_s(RUSAGE_THREAD);
  const auto t0 = Clock::now();
  for (std::size_t k = 0; k < pictures.size(); ++k) {
    std::this_thread::sleep_until(t0 + std::chrono::milliseconds(static_cast<long>(1000 * k)));
    station.publish(std::move(pictures[k]));
  }
  std::this_thread::sleep_until(t0 + std::chrono::milliseconds(static_cast<long>(1000 * seconds)));
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  const double self1 = cpu_s(RUSAGE_SELF), main1 = cpu_s(RUSAGE_THREAD);
  Figures f;
  f.server_core_percent = 100.0 * ((self1 - self0) - (main1 - main0)) / wall;
  f.publish_ms = 1000.0 * (main1 - main0) / seconds;
  station.stop();
  const auto counters = station.counters_json();
  f.messages_sent = counters["messages_sent"];
  f.messages_dropped = counters["messages_dropped"];
  if (child > 0) waitpid(child, nullptr, 0);
  return f;
}

// The baseline: the state as a document of nlohmann objects, then dumped.
std::string state_as_document(const vw::web::LivePicture& picture) {
  nlohmann::json vessels = nlohmann::json::array();
  for (const vw::web::LiveVessel& v : picture.vessels) {
    vessels.push_back({{"id", v.id},
                       {"type", v.type ? v.type->name : ""},
                       {"lat_deg", v.lat_deg},
                       {"lon_deg", v.lon_deg},
                       {"heading_deg", v.heading_deg},
                       {"speed_mps", v.speed_mps},
                       {"sog_mps", v.sog_mps},
                       {"cog_deg", v.cog_deg},
                       {"rot_degps", v.rot_degps},
                       {"rudder_deg", v.rudder_deg},
                       {"rpm", v.rpm},
                       {"length_m", v.type ? v.type->length_m : 0.0},
                       {"beam_m", v.type ? v.type->beam_m : 0.0},
                       {"control", v.control}});
  }
  return nlohmann::json{{"t_s", picture.t_s},
                        {"utc_s", picture.utc_s},
                        {"paused", picture.paused},
                        {"factor", picture.factor},
                        {"vessels", vessels}}
      .dump();
}

// CPU ms per encoding of one picture, the two encoders alternating (the same load for both).
void compare_encoders(int vessels, const vw::vessel::VesselLibrary& library) {
  const vw::web::LivePicture picture = fleet_at(vessels, 3.0, library);
  const int rounds = 20;
  double direct_s = 0.0, document_s = 0.0;
  std::size_t bytes = 0;
  for (int k = 0; k < rounds; ++k) {
    double t0 = cpu_s(RUSAGE_THREAD);
    bytes += vw::web::state_json(picture).size();
    direct_s += cpu_s(RUSAGE_THREAD) - t0;
    t0 = cpu_s(RUSAGE_THREAD);
    bytes += state_as_document(picture).size();
    document_s += cpu_s(RUSAGE_THREAD) - t0;
  }
  const bool same = nlohmann::json::parse(vw::web::state_json(picture)) ==
                    nlohmann::json::parse(state_as_document(picture));
  std::printf(
      "state encoding, %d vessels: %.2f ms a picture written directly, %.2f ms as a nlohmann "
      "document (baseline): %.1f times faster; %zu bytes; the same document: %s\n",
      vessels, 1000.0 * direct_s / rounds, 1000.0 * document_s / rounds, document_s / direct_s,
      bytes / (2 * rounds), same ? "yes" : "NO");
}

int serve(int vessels, double hz, double seconds, const vw::vessel::VesselLibrary& library) {
  vw::web::WebStationSettings settings;
  settings.chart_geojson = settings.net_geojson = R"({"type":"FeatureCollection","features":[]})";
  settings.scenario_name = "web bench fleet";
  vw::web::WebStation station(settings);
  std::printf("web station at %s\n", station.url().c_str());
  std::fflush(stdout);
  const auto t0 = Clock::now();
  for (long k = 0; k < static_cast<long>(seconds * hz); ++k) {
    std::this_thread::sleep_until(
        t0 + std::chrono::microseconds(static_cast<long>(1e6 * static_cast<double>(k) / hz)));
    station.publish(fleet_at(vessels, static_cast<double>(k) / hz, library));
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  vw::vessel::VesselLibrary library;
  library.add_directory(vw::vessel::default_vessel_library_directory());
  if (argc > 1 && std::string(argv[1]) == "serve") {
    return serve(argc > 2 ? std::atoi(argv[2]) : 1000, argc > 3 ? std::atof(argv[3]) : 1.0,
                 argc > 4 ? std::atof(argv[4]) : 60.0, library);
  }
  const int vessels = argc > 1 ? std::atoi(argv[1]) : 5000;
  const double seconds = argc > 2 ? std::atof(argv[2]) : 20.0;
  compare_encoders(vessels, library);
  std::printf("web station server cost: %d vessels, 1 Hz, %.0f s per case\n", vessels, seconds);
  std::printf("%8s %22s %18s %10s %10s\n", "clients", "server CPU (% core)", "publish (ms)", "sent",
              "dropped");
  double base = 0.0;
  for (int clients : {0, 1, 3}) {
    const Figures f = measure(vessels, clients, seconds, library);
    if (clients == 0) base = f.server_core_percent;
    std::printf("%8d %22.2f %18.2f %10ld %10ld\n", clients, f.server_core_percent, f.publish_ms,
                f.messages_sent, f.messages_dropped);
    if (clients == 3) {
      std::printf("3 clients cost %.2f %% of a core more than none (%.2f %% vs %.2f %%)\n",
                  f.server_core_percent - base, f.server_core_percent, base);
    }
  }
  return 0;
}
