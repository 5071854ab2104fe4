#include "io/tcp_server.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace vw::io {
namespace {

void set_non_blocking(int fd) { ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL, 0) | O_NONBLOCK); }

}  // namespace

TcpServer::TcpServer(const TcpServerOptions& o) : options_(o) {
  const std::string where = "TCP server " + o.bind_address + ":" + std::to_string(o.port);
  in_addr addr{};
  if (::inet_pton(AF_INET, o.bind_address.c_str(), &addr) != 1) {
    throw TcpServerError(where + ": bind address must be a dotted IPv4 address");
  }
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) throw TcpServerError(where + ": socket: " + std::strerror(errno));
  const int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_addr = addr;
  sa.sin_port = htons(o.port);
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0 ||
      ::listen(listen_fd_, 16) != 0) {
    const int err = errno;
    ::close(listen_fd_);
    listen_fd_ = -1;
    throw TcpServerError(where + ": cannot bind/listen: " + std::strerror(err));
  }
  set_non_blocking(listen_fd_);
  socklen_t len = sizeof sa;
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&sa), &len);
  port_ = ntohs(sa.sin_port);
}

TcpServer::~TcpServer() {
  for (auto& c : clients_) ::close(c.fd);
  if (listen_fd_ >= 0) ::close(listen_fd_);
}

void TcpServer::drop(std::size_t i, bool slow) {
  (slow ? counters_.clients_dropped_slow : counters_.clients_closed)++;
  counters_.bytes_dropped += clients_[i].queue.size();
  ::close(clients_[i].fd);
  clients_.erase(clients_.begin() + static_cast<std::ptrdiff_t>(i));
  counters_.clients_now = clients_.size();
}

void TcpServer::poll() {
  while (true) {
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) break;  // EAGAIN: nobody waiting (other errors: try again next step)
    if (static_cast<int>(clients_.size()) >= options_.max_clients) {
      ::close(fd);
      ++counters_.clients_rejected;
      continue;
    }
    const int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    clients_.push_back({fd, {}});
    ++counters_.clients_accepted;
  }
  // Consumers only read; anything they send is discarded. EOF means they left.
  char buf[512];
  for (std::size_t i = clients_.size(); i-- > 0;) {
    while (true) {
      const ssize_t n = ::recv(clients_[i].fd, buf, sizeof buf, MSG_DONTWAIT);
      if (n > 0) continue;
      if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) drop(i, false);
      break;
    }
  }
  counters_.clients_now = clients_.size();
}

bool TcpServer::flush(Client& c) {
  while (!c.queue.empty()) {
    const ssize_t n = ::send(c.fd, c.queue.data(), c.queue.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
    if (n > 0) {
      counters_.bytes_sent += static_cast<std::uint64_t>(n);
      c.queue.erase(0, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return true;
    if (n < 0 && errno == EINTR) continue;
    return false;
  }
  return true;
}

void TcpServer::broadcast(std::span<const char> bytes) {
  for (std::size_t i = clients_.size(); i-- > 0;) {
    Client& c = clients_[i];
    c.queue.append(bytes.data(), bytes.size());
    if (!flush(c)) {
      drop(i, false);
    } else if (c.queue.size() > options_.client_buffer_bytes) {
      drop(i, true);
    }
  }
}

}  // namespace vw::io
