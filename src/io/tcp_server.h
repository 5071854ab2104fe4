#pragma once
// A TCP server that many consumers (chart plotters, gpsd, loggers) can join to read the same
// byte stream. Everything is non-blocking and driven by the caller (the simulation step): a
// consumer that reads too slowly has its bytes queued up to a limit, then it is dropped; one
// that vanished is dropped on the next send. Both are counted; the caller never blocks.
// Bound to loopback by default; "0.0.0.0" serves every interface.
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace vw::io {

class TcpServerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TcpServerOptions {
  std::string bind_address = "127.0.0.1";
  std::uint16_t port = 10110;                // 0: any free port (see local_port())
  int max_clients = 16;                      // more are accepted and closed at once (counted)
  std::size_t client_buffer_bytes = 262144;  // queued bytes beyond which a client is dropped
};

struct TcpServerCounters {
  std::uint64_t clients_accepted = 0;
  std::uint64_t clients_rejected = 0;      // over max_clients
  std::uint64_t clients_dropped_slow = 0;  // queue over client_buffer_bytes
  std::uint64_t clients_closed = 0;        // the consumer went away (EOF, reset, EPIPE)
  std::uint64_t bytes_sent = 0;
  std::uint64_t bytes_dropped = 0;  // queued for clients that were dropped
  std::size_t clients_now = 0;
};

class TcpServer {
 public:
  // Binds and listens; throws TcpServerError naming address:port and the reason.
  explicit TcpServer(const TcpServerOptions& options);
  ~TcpServer();
  TcpServer(const TcpServer&) = delete;
  TcpServer& operator=(const TcpServer&) = delete;

  // Accepts waiting consumers and notices the ones that left. Never blocks.
  void poll();
  // Queues `bytes` for every consumer and sends what the kernel takes now. Never blocks.
  void broadcast(std::span<const char> bytes);
  std::uint16_t local_port() const { return port_; }
  const TcpServerCounters& counters() const { return counters_; }

 private:
  struct Client {
    int fd = -1;
    std::string queue;
  };
  void drop(std::size_t index, bool slow);
  bool flush(Client& c);  // false: the client is gone

  TcpServerOptions options_;
  int listen_fd_ = -1;
  std::uint16_t port_ = 0;
  std::vector<Client> clients_;
  TcpServerCounters counters_;
};

}  // namespace vw::io
