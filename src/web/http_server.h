#pragma once
// HTTP and WebSocket on one thread of its own (Boost.Beast over Asio): requests are answered by
// the handler given; a WebSocket client on /ws, or on a channel below it (/ws/radar/ID), gets
// every message broadcast to its channel, the newest only when it falls behind (one message
// waiting per client at most, the ones replaced are counted), so a slow or gone browser costs the
// run nothing.
#include <atomic>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/http.hpp>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <thread>

namespace vw::web {

using HttpRequest = boost::beast::http::request<boost::beast::http::string_body>;
using HttpResponse = boost::beast::http::response<boost::beast::http::string_body>;

class WebSocketClient;

// Written on the server's thread, read from any (summary.json is written while it serves).
struct HttpServerCounters {
  std::atomic<long> messages_sent{0};
  std::atomic<long> messages_dropped{0};  // replaced by a newer one before the client took it
  std::atomic<long> clients_connected{0};
  std::atomic<long> clients_max{0};
  std::atomic<long> requests{0};
};

class HttpServer {
 public:
  using Handler = std::function<HttpResponse(const HttpRequest&)>;
  // The first message a new WebSocket client of a channel (the path it asked for: "/ws",
  // "/ws/radar/ID") gets, may be null; binary: sent as a binary message.
  struct Message {
    std::shared_ptr<const std::string> bytes;
    bool binary = false;
  };
  using Greeting = std::function<Message(const std::string& channel)>;

  // Binds address:port (port 0: one the system picks) and starts the thread. Throws
  // std::runtime_error saying what failed (address in use, not an address).
  HttpServer(const std::string& address, int port, Handler handler, Greeting greeting);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  int port() const { return port_; }
  // Thread-safe: queued onto the server's thread. To the clients of /ws, or of a channel.
  void broadcast(std::shared_ptr<const std::string> message);
  void broadcast(const std::string& channel, Message message);
  // The clients of a channel now (on the server's thread only, e.g. from post()).
  std::size_t clients_on(const std::string& channel) const;
  // Runs f on the server's thread (thread-safe).
  void post(std::function<void()> f);
  const HttpServerCounters& counters() const { return counters_; }
  void stop();

 private:
  friend class HttpSession;
  friend class WebSocketClient;
  void accept();

  boost::asio::io_context io_;
  boost::asio::ip::tcp::acceptor acceptor_;
  Handler handler_;
  Greeting greeting_;
  int port_ = 0;
  std::set<std::shared_ptr<WebSocketClient>> clients_;
  HttpServerCounters counters_;
  std::thread thread_;
  std::atomic<bool> stopped_{false};
};

}  // namespace vw::web
