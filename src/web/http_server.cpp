#include "web/http_server.h"

#include <boost/asio/post.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <stdexcept>
#include <utility>

namespace vw::web {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using Tcp = asio::ip::tcp;

class WebSocketClient : public std::enable_shared_from_this<WebSocketClient> {
 public:
  WebSocketClient(Tcp::socket socket, HttpServer& server, std::string channel)
      : ws_(std::move(socket)), server_(server), channel_(std::move(channel)) {}

  const std::string& channel() const { return channel_; }

  void start(HttpRequest request) {
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.async_accept(request, [self = shared_from_this()](beast::error_code ec) {
      if (ec) return;
      self->server_.clients_.insert(self);
      auto& c = self->server_.counters_;
      c.clients_max = std::max(c.clients_max.load(), ++c.clients_connected);
      self->send(self->server_.greeting_(self->channel_));
      self->read();
    });
  }

  // The newest message goes out once the one on the wire is written; a message still waiting
  // is replaced (counted as dropped).
  void send(HttpServer::Message message) {
    if (!message.bytes) return;
    if (writing_.bytes) {
      if (waiting_.bytes) ++server_.counters_.messages_dropped;
      waiting_ = std::move(message);
      return;
    }
    writing_ = std::move(message);
    ws_.binary(writing_.binary);
    ws_.async_write(asio::buffer(*writing_.bytes),
                    [self = shared_from_this()](beast::error_code ec, std::size_t) {
                      self->writing_ = {};
                      if (ec) return self->leave();
                      ++self->server_.counters_.messages_sent;
                      if (self->waiting_.bytes) self->send(std::exchange(self->waiting_, {}));
                    });
  }

  void close() {
    beast::error_code ignored;
    beast::get_lowest_layer(ws_).socket().close(ignored);
  }

 private:
  // The page sends nothing we need; reading keeps control frames (ping, close) answered.
  void read() {
    ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t n) {
      if (ec) return self->leave();
      self->buffer_.consume(n);
      self->read();
    });
  }

  void leave() {
    if (server_.clients_.erase(shared_from_this())) --server_.counters_.clients_connected;
  }

  websocket::stream<beast::tcp_stream> ws_;
  HttpServer& server_;
  std::string channel_;
  beast::flat_buffer buffer_;
  HttpServer::Message writing_;
  HttpServer::Message waiting_;
};

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(Tcp::socket socket, HttpServer& server)
      : stream_(std::move(socket)), server_(server) {}

  void read() {
    request_ = {};
    stream_.expires_after(std::chrono::seconds(30));
    http::async_read(stream_, buffer_, request_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) {
                       if (ec) return self->shut_down();
                       self->answer();
                     });
  }

 private:
  void answer() {
    ++server_.counters_.requests;
    if (websocket::is_upgrade(request_)) {
      const std::string target(request_.target());
      const std::string channel = target.substr(0, target.find('?'));
      if (channel == "/ws" || channel.rfind("/ws/", 0) == 0) {
        stream_.expires_never();
        std::make_shared<WebSocketClient>(stream_.release_socket(), server_, channel)
            ->start(std::move(request_));
        return;
      }
    }
    auto response = std::make_shared<HttpResponse>(server_.handler_(request_));
    response->version(request_.version());
    response->keep_alive(request_.keep_alive());
    response->prepare_payload();
    http::async_write(stream_, *response,
                      [self = shared_from_this(), response](beast::error_code ec, std::size_t) {
                        if (ec || response->need_eof()) return self->shut_down();
                        self->read();
                      });
  }

  void shut_down() {
    beast::error_code ignored;
    stream_.socket().shutdown(Tcp::socket::shutdown_send, ignored);
  }

  beast::tcp_stream stream_;
  HttpServer& server_;
  beast::flat_buffer buffer_;
  HttpRequest request_;
};

HttpServer::HttpServer(const std::string& address, int port, Handler handler, Greeting greeting)
    : acceptor_(io_), handler_(std::move(handler)), greeting_(std::move(greeting)) {
  beast::error_code ec;
  const auto ip = asio::ip::make_address(address, ec);
  if (ec) throw std::runtime_error("web station: '" + address + "' is not an IP address");
  const Tcp::endpoint endpoint(ip, static_cast<unsigned short>(port));
  acceptor_.open(endpoint.protocol(), ec);
  if (!ec) acceptor_.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) acceptor_.bind(endpoint, ec);
  if (!ec) acceptor_.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) {
    throw std::runtime_error("web station: cannot listen on " + address + ":" +
                             std::to_string(port) + ": " + ec.message());
  }
  port_ = acceptor_.local_endpoint().port();
  accept();
  thread_ = std::thread([this] { io_.run(); });
}

HttpServer::~HttpServer() { stop(); }

void HttpServer::stop() {
  if (stopped_.exchange(true)) return;
  asio::post(io_, [this] {
    beast::error_code ignored;
    acceptor_.close(ignored);
    for (const auto& c : clients_) c->close();
    io_.stop();
  });
  if (thread_.joinable()) thread_.join();
  clients_.clear();
}

void HttpServer::accept() {
  acceptor_.async_accept([this](beast::error_code ec, Tcp::socket socket) {
    if (ec) return;  // closed: the server stops
    std::make_shared<HttpSession>(std::move(socket), *this)->read();
    accept();
  });
}

void HttpServer::broadcast(std::shared_ptr<const std::string> message) {
  broadcast("/ws", Message{std::move(message), false});
}

void HttpServer::broadcast(const std::string& channel, Message message) {
  asio::post(io_, [this, channel, message = std::move(message)] {
    for (const auto& c : clients_) {
      if (c->channel() == channel) c->send(message);
    }
  });
}

std::size_t HttpServer::clients_on(const std::string& channel) const {
  std::size_t n = 0;
  for (const auto& c : clients_) n += c->channel() == channel ? 1 : 0;
  return n;
}

void HttpServer::post(std::function<void()> f) { asio::post(io_, std::move(f)); }

}  // namespace vw::web
