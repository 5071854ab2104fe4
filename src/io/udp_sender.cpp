#include "io/udp_sender.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace vw::io {
namespace {

std::string errno_text(int err) { return std::strerror(err); }

// IPv4 address of `host` (name or dotted quad) or throws naming `what`.
in_addr resolve_ipv4(const std::string& host, const std::string& what) {
  if (host.empty()) throw UdpSenderError("UDP " + what + ": empty host name");
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const int rc = ::getaddrinfo(host.c_str(), nullptr, &hints, &found);
  if (rc != 0 || found == nullptr) {
    throw UdpSenderError("UDP " + what + ": cannot resolve '" + host + "' to an IPv4 address: " +
                         (rc == EAI_SYSTEM ? errno_text(errno) : std::string(gai_strerror(rc))));
  }
  const in_addr address = reinterpret_cast<const sockaddr_in*>(found->ai_addr)->sin_addr;
  ::freeaddrinfo(found);
  return address;
}

}  // namespace

UdpSender::UdpSender(const UdpSenderOptions& options)
    : destination_name_(options.host + ":" + std::to_string(options.port)) {
  const std::string what = "destination " + destination_name_;
  const in_addr destination = resolve_ipv4(options.host, what);
  const std::string bind_name = options.bind_address + ":" + std::to_string(options.bind_port);
  const in_addr local =
      resolve_ipv4(options.bind_address, what + " (bind address " + bind_name + ")");
  destination_address_ = ntohl(destination.s_addr);
  destination_port_ = options.port;
  multicast_ = IN_MULTICAST(destination_address_);

  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, IPPROTO_UDP);
  if (fd_ < 0) throw UdpSenderError("UDP " + what + ": socket(): " + errno_text(errno));

  // Everything below closes the socket before throwing.
  auto fail = [&](const std::string& step) {
    const int err = errno;
    close_socket();
    throw UdpSenderError("UDP " + what + ": " + step + ": " + errno_text(err));
  };
  if (options.send_buffer_bytes > 0 &&
      ::setsockopt(fd_, SOL_SOCKET, SO_SNDBUF, &options.send_buffer_bytes,
                   sizeof(options.send_buffer_bytes)) != 0) {
    fail("setsockopt(SO_SNDBUF)");
  }
  sockaddr_in local_sa{};
  local_sa.sin_family = AF_INET;
  local_sa.sin_addr = local;
  local_sa.sin_port = htons(options.bind_port);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local_sa), sizeof(local_sa)) != 0) {
    fail("cannot bind " + bind_name);
  }
  if (multicast_) {
    const auto ttl =
        static_cast<unsigned char>(options.multicast_ttl < 0     ? 0
                                   : options.multicast_ttl > 255 ? 255
                                                                 : options.multicast_ttl);
    const unsigned char loop = options.multicast_loopback ? 1 : 0;
    if (::setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof(ttl)) != 0) {
      fail("setsockopt(IP_MULTICAST_TTL)");
    }
    if (::setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof(loop)) != 0) {
      fail("setsockopt(IP_MULTICAST_LOOP)");
    }
    if (local.s_addr != htonl(INADDR_ANY) &&
        ::setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_IF, &local, sizeof(local)) != 0) {
      fail("setsockopt(IP_MULTICAST_IF " + options.bind_address + ")");
    }
  }
  sockaddr_in remote_sa{};
  remote_sa.sin_family = AF_INET;
  remote_sa.sin_addr = destination;
  remote_sa.sin_port = htons(options.port);
  if (::connect(fd_, reinterpret_cast<const sockaddr*>(&remote_sa), sizeof(remote_sa)) != 0) {
    const bool loopback_to_outside = errno == EINVAL && (ntohl(local.s_addr) >> 24) == 127 &&
                                     (destination_address_ >> 24) != 127 && !multicast_;
    fail("connect() from " + bind_name +
         (loopback_to_outside
              ? " (a socket bound to loopback cannot reach another host: set bind_address to an "
                "interface address or 0.0.0.0)"
              : ""));
  }
  sockaddr_in bound{};
  socklen_t bound_size = sizeof(bound);
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &bound_size) != 0) {
    fail("getsockname()");
  }
  local_address_ = ntohl(bound.sin_addr.s_addr);
  local_port_ = ntohs(bound.sin_port);
}

UdpSender::~UdpSender() { close_socket(); }

UdpSender::UdpSender(UdpSender&& other) noexcept { *this = std::move(other); }

UdpSender& UdpSender::operator=(UdpSender&& other) noexcept {
  if (this == &other) return *this;
  close_socket();
  fd_ = std::exchange(other.fd_, -1);
  multicast_ = other.multicast_;
  local_address_ = other.local_address_;
  local_port_ = other.local_port_;
  destination_address_ = other.destination_address_;
  destination_port_ = other.destination_port_;
  destination_name_ = std::move(other.destination_name_);
  auto copy = [](auto& to, const auto& from) { to.store(from.load()); };
  copy(counters_.sent_datagrams, other.counters_.sent_datagrams);
  copy(counters_.sent_bytes, other.counters_.sent_bytes);
  copy(counters_.would_block, other.counters_.would_block);
  copy(counters_.no_buffers, other.counters_.no_buffers);
  copy(counters_.refused, other.counters_.refused);
  copy(counters_.too_large, other.counters_.too_large);
  copy(counters_.other, other.counters_.other);
  copy(counters_.last_errno, other.counters_.last_errno);
  return *this;
}

void UdpSender::close_socket() noexcept {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

bool UdpSender::send(std::span<const std::uint8_t> datagram) {
  if (fd_ < 0) {
    counters_.other.fetch_add(1, std::memory_order_relaxed);
    counters_.last_errno.store(EBADF, std::memory_order_relaxed);
    return false;
  }
  ssize_t n = 0;
  do {
    n = ::send(fd_, datagram.data(), datagram.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
  } while (n < 0 && errno == EINTR);
  if (n >= 0) {
    counters_.sent_datagrams.fetch_add(1, std::memory_order_relaxed);
    counters_.sent_bytes.fetch_add(static_cast<std::uint64_t>(n), std::memory_order_relaxed);
    return true;
  }
  const int err = errno;
  counters_.last_errno.store(err, std::memory_order_relaxed);
  switch (err) {
    case EAGAIN:
#if EWOULDBLOCK != EAGAIN
    case EWOULDBLOCK:
#endif
      counters_.would_block.fetch_add(1, std::memory_order_relaxed);
      break;
    case ENOBUFS:
    case ENOMEM:
      counters_.no_buffers.fetch_add(1, std::memory_order_relaxed);
      break;
    case ECONNREFUSED:
      counters_.refused.fetch_add(1, std::memory_order_relaxed);
      break;
    case EMSGSIZE:
      counters_.too_large.fetch_add(1, std::memory_order_relaxed);
      break;
    default:
      counters_.other.fetch_add(1, std::memory_order_relaxed);
      break;
  }
  return false;
}

UdpSenderCounters UdpSender::counters() const {
  UdpSenderCounters c;
  c.sent_datagrams = counters_.sent_datagrams.load(std::memory_order_relaxed);
  c.sent_bytes = counters_.sent_bytes.load(std::memory_order_relaxed);
  c.dropped_would_block = counters_.would_block.load(std::memory_order_relaxed);
  c.dropped_no_buffers = counters_.no_buffers.load(std::memory_order_relaxed);
  c.dropped_refused = counters_.refused.load(std::memory_order_relaxed);
  c.dropped_too_large = counters_.too_large.load(std::memory_order_relaxed);
  c.dropped_other = counters_.other.load(std::memory_order_relaxed);
  c.last_errno = counters_.last_errno.load(std::memory_order_relaxed);
  return c;
}

}  // namespace vw::io
