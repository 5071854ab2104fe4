#include "io/udp_sender.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <string>
#include <vector>

using namespace vw::io;

namespace {

// A receiving socket owned by the test, bound to 127.0.0.1 on a free port.
class Receiver {
 public:
  explicit Receiver(std::uint32_t bind_address = INADDR_LOOPBACK, std::uint16_t port = 0) {
    fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    int one = 1;
    ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
    sockaddr_in sa{};
    sa.sin_family = AF_INET;
    sa.sin_addr.s_addr = htonl(bind_address);
    sa.sin_port = htons(port);
    ok_ = ::bind(fd_, reinterpret_cast<sockaddr*>(&sa), sizeof(sa)) == 0;
    socklen_t len = sizeof(sa);
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&sa), &len);
    port_ = ntohs(sa.sin_port);
  }
  ~Receiver() { ::close(fd_); }
  Receiver(const Receiver&) = delete;
  Receiver& operator=(const Receiver&) = delete;
  bool ok() const { return ok_; }
  int fd() const { return fd_; }
  std::uint16_t port() const { return port_; }
  // One datagram, or empty after `timeout_ms`.
  std::vector<std::uint8_t> receive(int timeout_ms = 1000) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) != 1) return {};
    std::vector<std::uint8_t> buf(70000);
    const ssize_t n = ::recv(fd_, buf.data(), buf.size(), 0);
    buf.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
    return buf;
  }

 private:
  int fd_ = -1;
  bool ok_ = false;
  std::uint16_t port_ = 0;
};

// A port on 127.0.0.1 that nobody listens on (bound, read, released).
std::uint16_t free_port() {
  Receiver r;
  return r.port();
}

}  // namespace

TEST(UdpSender, DeliversExactBytesToALocalSocket) {
  Receiver rx;
  ASSERT_TRUE(rx.ok());
  UdpSender tx({.host = "127.0.0.1", .port = rx.port()});
  EXPECT_EQ(tx.local_address(), 0x7F000001u);  // loopback by default
  EXPECT_NE(tx.local_port(), 0);
  EXPECT_EQ(tx.destination_port(), rx.port());
  EXPECT_FALSE(tx.is_multicast());
  std::vector<std::vector<std::uint8_t>> sent;
  for (int i = 0; i < 10; ++i) {
    std::vector<std::uint8_t> d(static_cast<std::size_t>(1 + i * 137));
    for (std::size_t k = 0; k < d.size(); ++k) d[k] = static_cast<std::uint8_t>(k * 31 + i);
    EXPECT_TRUE(tx.send(d));
    sent.push_back(d);
  }
  for (const auto& d : sent) EXPECT_EQ(rx.receive(), d);
  const auto c = tx.counters();
  EXPECT_EQ(c.sent_datagrams, 10u);
  EXPECT_EQ(c.dropped(), 0u);
  std::uint64_t bytes = 0;
  for (const auto& d : sent) bytes += d.size();
  EXPECT_EQ(c.sent_bytes, bytes);
}

TEST(UdpSender, LocalhostNameResolves) {
  Receiver rx;
  UdpSender tx({.host = "localhost", .port = rx.port()});
  const std::vector<std::uint8_t> d = {0xf0, 0x00, 0x03};
  EXPECT_TRUE(tx.send(d));
  EXPECT_EQ(rx.receive(), d);
}

// Linux loopback answers a datagram to a closed port with ICMP port unreachable at once; on a
// connected socket the next send() reports ECONNREFUSED (and that datagram is not sent). So of
// N sends, about half are refused; none blocks.
TEST(UdpSender, NobodyListeningNeverBlocksAndCountsRefusals) {
  UdpSender tx({.host = "127.0.0.1", .port = free_port()});
  const std::vector<std::uint8_t> d(1000, 0x55);
  const int n = 2000;
  const auto start = std::chrono::steady_clock::now();
  int accepted = 0;
  for (int i = 0; i < n; ++i) accepted += tx.send(d) ? 1 : 0;
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto c = tx.counters();
  EXPECT_LT(elapsed_s, 2.0);
  EXPECT_EQ(c.sent_datagrams + c.dropped(), static_cast<std::uint64_t>(n));
  EXPECT_EQ(c.sent_datagrams, static_cast<std::uint64_t>(accepted));
  // Observed on Linux loopback: exactly every second send is refused (1000 of 2000).
  EXPECT_GE(c.dropped_refused, static_cast<std::uint64_t>(n / 4));
  EXPECT_EQ(c.dropped_refused, c.dropped());
  EXPECT_EQ(c.last_errno, ECONNREFUSED);
}

// A receiver that never reads: loopback drops at the receiver once its buffer fills; the sender
// still never blocks, whatever the kernel reports.
TEST(UdpSender, SlowReceiverNeverBlocksTheSender) {
  Receiver rx;
  int small = 4096;
  ::setsockopt(rx.fd(), SOL_SOCKET, SO_RCVBUF, &small, sizeof(small));
  UdpSender tx({.host = "127.0.0.1", .port = rx.port(), .send_buffer_bytes = 4096});
  const std::vector<std::uint8_t> d(1400, 0x77);
  const int n = 5000;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) tx.send(d);
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto c = tx.counters();
  EXPECT_LT(elapsed_s, 2.0);
  EXPECT_EQ(c.sent_datagrams + c.dropped(), static_cast<std::uint64_t>(n));
  // Observed on Linux: the kernel takes every datagram; the receiver's socket drops them.
  EXPECT_EQ(c.dropped(), 0u);
}

TEST(UdpSender, LoopbackBoundSocketCannotReachAnotherHost) {
  try {
    UdpSender tx({.host = "192.0.2.10", .port = 8600});  // default bind 127.0.0.1
    FAIL() << "expected UdpSenderError";
  } catch (const UdpSenderError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("192.0.2.10:8600"), std::string::npos) << what;
    EXPECT_NE(what.find("bind_address"), std::string::npos) << what;
  }
}

TEST(UdpSender, OversizedDatagramIsCountedTooLarge) {
  Receiver rx;
  UdpSender tx({.host = "127.0.0.1", .port = rx.port()});
  const std::vector<std::uint8_t> d(70000, 0);
  EXPECT_FALSE(tx.send(d));
  EXPECT_EQ(tx.counters().dropped_too_large, 1u);
  EXPECT_EQ(tx.counters().last_errno, EMSGSIZE);
}

TEST(UdpSender, MulticastOnLoopbackWithTtl) {
  const std::uint32_t group = 0xEFFF00FE;  // 239.255.0.254, administratively scoped
  Receiver rx(INADDR_ANY);
  ip_mreq mreq{};
  mreq.imr_multiaddr.s_addr = htonl(group);
  mreq.imr_interface.s_addr = htonl(INADDR_LOOPBACK);
  if (::setsockopt(rx.fd(), IPPROTO_IP, IP_ADD_MEMBERSHIP, &mreq, sizeof(mreq)) != 0) {
    GTEST_SKIP() << "cannot join a multicast group on loopback here: " << std::strerror(errno);
  }
  UdpSender tx({.host = "239.255.0.254", .port = rx.port(), .multicast_ttl = 3});
  EXPECT_TRUE(tx.is_multicast());
  const std::vector<std::uint8_t> d = {1, 2, 3, 4};
  EXPECT_TRUE(tx.send(d));
  EXPECT_EQ(rx.receive(), d);
}

TEST(UdpSender, UnresolvableHostNamesHostAndPort) {
  try {
    UdpSender tx({.host = "no-such-host.invalid", .port = 8600});
    FAIL() << "expected UdpSenderError";
  } catch (const UdpSenderError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-host.invalid:8600"), std::string::npos)
        << e.what();
  }
}

TEST(UdpSender, UnbindableAddressNamesBothEnds) {
  try {
    // 192.0.2.1 (TEST-NET-1) is on no local interface: EADDRNOTAVAIL.
    UdpSender tx({.host = "127.0.0.1", .port = 8600, .bind_address = "192.0.2.1"});
    FAIL() << "expected UdpSenderError";
  } catch (const UdpSenderError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("127.0.0.1:8600"), std::string::npos) << what;
    EXPECT_NE(what.find("192.0.2.1:0"), std::string::npos) << what;
  }
}

TEST(UdpSender, MovedSenderKeepsSocketAndCounters) {
  Receiver rx;
  UdpSender a({.host = "127.0.0.1", .port = rx.port()});
  const std::vector<std::uint8_t> d = {9, 8, 7};
  a.send(d);
  UdpSender b(std::move(a));
  EXPECT_TRUE(b.send(d));
  EXPECT_EQ(b.counters().sent_datagrams, 2u);
  EXPECT_EQ(rx.receive(), d);
  EXPECT_EQ(rx.receive(), d);
}
