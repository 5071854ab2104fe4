// The station on a real loopback socket, with a Beast client: what the API answers, what reaches
// the run loop's queue, and that a WebSocket client that never reads does not hold up publish().
#include "web/web_station.h"

#include <gtest/gtest.h>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "vessel/vessel_library.h"

namespace vw::web {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using Tcp = asio::ip::tcp;

struct Answer {
  int status = 0;
  std::string body;
};

Answer call(int port, http::verb verb, const std::string& target, const std::string& body = "",
            const std::string& host = "") {
  asio::io_context io;
  beast::tcp_stream stream(io);
  stream.connect(
      Tcp::endpoint(asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)));
  http::request<http::string_body> request(verb, target, 11);
  request.set(http::field::host, host.empty() ? "127.0.0.1:" + std::to_string(port) : host);
  request.body() = body;
  request.prepare_payload();
  http::write(stream, request);
  beast::flat_buffer buffer;
  http::response<http::string_body> response;
  http::read(stream, buffer, response);
  return {static_cast<int>(response.result_int()), response.body()};
}

LivePicture picture_at(double t_s) {
  vessel::VesselLibrary library;
  library.add_directory(vessel::default_vessel_library_directory());
  LivePicture p;
  p.t_s = t_s;
  LiveVessel v;
  v.id = "v1";
  v.type = library.find("tug");
  v.lat_deg = 51.25;
  v.lon_deg = 6.65;
  v.heading_deg = 90.0;
  v.control = "pilot";
  p.vessels.push_back(v);
  return p;
}

// The state the server gives once it has taken the picture of t (it does so on its own thread).
nlohmann::json state_at(int port, double t_s) {
  for (int i = 0; i < 200; ++i) {
    const auto j = nlohmann::json::parse(call(port, http::verb::get, "/api/state").body);
    if (j["t_s"] == t_s) return j;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return nullptr;
}

TEST(WebStation, ServesTheStateAndQueuesOnlyCheckedOrdersWithTheToken) {
  WebStation station(WebStationSettings{});
  const int port = station.port();
  ASSERT_GT(port, 0);
  EXPECT_EQ(station.url(),
            "http://127.0.0.1:" + std::to_string(port) + "/?token=" + station.token());
  station.publish(picture_at(7.0));
  const auto state = state_at(port, 7.0);
  ASSERT_FALSE(state.is_null());
  EXPECT_EQ(state["vessels"][0]["id"], "v1");
  EXPECT_EQ(state["vessels"][0]["type"], "tug");
  EXPECT_EQ(state["vessels"][0]["heading_deg"], 90.0);

  const std::string helm = "/api/vessels/v1/helm";
  const std::string order = R"({"control": "external", "rudder_deg": 10})";
  EXPECT_EQ(call(port, http::verb::post, helm, order).status, 403);
  EXPECT_EQ(call(port, http::verb::post, helm + "?token=x", order).status, 403);
  EXPECT_EQ(
      call(port, http::verb::post, helm + "?token=" + station.token(), R"({"rudder_deg": 90})")
          .status,
      400);
  EXPECT_EQ(
      call(port, http::verb::post, "/api/vessels/v2/helm?token=" + station.token(), order).status,
      404);
  EXPECT_TRUE(station.take_orders().empty());
  EXPECT_EQ(call(port, http::verb::post, helm + "?token=" + station.token(), order).status, 202);
  const auto orders = station.take_orders();
  ASSERT_EQ(orders.size(), 1u);
  EXPECT_EQ(orders[0].vessel_id, "v1");
  ASSERT_EQ(orders[0].parameters.size(), 2u);
  EXPECT_EQ(orders[0].parameters[0].first, "vw.control");

  // Another site's name for 127.0.0.1 is not served; unknown paths are not found.
  EXPECT_EQ(
      call(port, http::verb::get, "/api/state", "", "evil.example:" + std::to_string(port)).status,
      403);
  EXPECT_EQ(call(port, http::verb::get, "/../CMakeLists.txt").status, 404);
  station.stop();
  const auto counters = station.counters_json();
  EXPECT_EQ(counters["token_refused"], 2);
  EXPECT_EQ(counters["orders_refused"], 2);
  EXPECT_EQ(counters["orders_accepted"], 1);
}

TEST(WebStation, AWebSocketClientGetsThePicturesAndAStalledOneHoldsNothingUp) {
  WebStation station(WebStationSettings{});
  const int port = station.port();
  asio::io_context io;
  auto open = [&] {
    auto ws = std::make_unique<beast::websocket::stream<Tcp::socket>>(io);
    ws->next_layer().connect(
        Tcp::endpoint(asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)));
    ws->handshake("127.0.0.1:" + std::to_string(port), "/ws");
    return ws;
  };
  auto reader = open();
  auto stalled = open();  // never reads: its socket buffers fill up
  beast::flat_buffer greeting;
  reader->read(greeting);  // the state at connection
  // Pictures of many vessels, far more than the stalled client's socket takes.
  LivePicture big = picture_at(0.0);
  big.vessels.resize(2000, big.vessels[0]);
  const int n = 300;
  for (int i = 1; i <= n; ++i) {
    big.t_s = i;
    station.publish(big);
  }
  // The reader sees the last picture (maybe not every one: the newest replaces a waiting one).
  double last_t = 0.0;
  while (last_t < n) {
    beast::flat_buffer buffer;
    reader->read(buffer);
    last_t = nlohmann::json::parse(beast::buffers_to_string(buffer.data()))["t_s"];
  }
  EXPECT_EQ(last_t, n);
  const auto counters = station.counters_json();
  EXPECT_EQ(counters["pictures_published"], n);
  EXPECT_EQ(counters["clients_max"], 2);
  EXPECT_GT(counters["messages_dropped"].get<long>() + counters["pictures_dropped"].get<long>(), 0);
  station.stop();  // returns although the stalled client never read
}

}  // namespace
}  // namespace vw::web
