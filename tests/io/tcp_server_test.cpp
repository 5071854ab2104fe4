// The TCP server with real sockets on 127.0.0.1: every consumer gets the same bytes, a consumer
// that stops reading is dropped once its queue is full, one that left is counted, and
// broadcast never blocks the caller.
#include "io/tcp_server.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>

#include "io/nmea_log_writer.h"

using vw::io::TcpServer;

namespace {

int connect_to(std::uint16_t port, int rcvbuf = 0) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (rcvbuf > 0) ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  EXPECT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  return fd;
}

std::string read_some(int fd, std::size_t want) {
  std::string got;
  char buf[4096];
  timeval tv{2, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  while (got.size() < want) {
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n <= 0) break;
    got.append(buf, static_cast<std::size_t>(n));
  }
  return got;
}

void poll_until(TcpServer& s, std::size_t clients) {
  for (int i = 0; i < 200 && s.counters().clients_now < clients; ++i) {
    s.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace

TEST(TcpServer, ManyConsumersGetTheSameStream) {
  TcpServer server({"127.0.0.1", 0, 16, 1 << 20});
  ASSERT_NE(server.local_port(), 0);
  int fds[3];
  for (int& fd : fds) fd = connect_to(server.local_port());
  poll_until(server, 3);
  ASSERT_EQ(server.counters().clients_now, 3u);
  const std::string a = "$GPHDT,1.0,T*00\r\n", b = "$GPHDT,2.0,T*00\r\n";
  server.broadcast(a);
  server.broadcast(b);
  for (int fd : fds) {
    EXPECT_EQ(read_some(fd, a.size() + b.size()), a + b);
    ::close(fd);
  }
  server.poll();
  EXPECT_EQ(server.counters().clients_closed, 3u);
  EXPECT_EQ(server.counters().clients_now, 0u);
  EXPECT_EQ(server.counters().bytes_sent, 3u * (a.size() + b.size()));
}

TEST(TcpServer, SlowConsumerIsDroppedAndTheCallerNeverBlocks) {
  TcpServer server({"127.0.0.1", 0, 16, 64 * 1024});
  const int slow = connect_to(server.local_port(), 4096);  // never reads
  const int fast = connect_to(server.local_port());
  poll_until(server, 2);
  const std::string chunk(8192, 'x');
  std::string got;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 400; ++i) {  // 3.2 MB: far more than the slow consumer's buffers
    server.broadcast(chunk);
    char buf[65536];
    ssize_t n;
    while ((n = ::recv(fast, buf, sizeof buf, MSG_DONTWAIT)) > 0)
      got.append(buf, static_cast<std::size_t>(n));
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(seconds, 2.0);
  EXPECT_EQ(server.counters().clients_dropped_slow, 1u);
  EXPECT_GT(server.counters().bytes_dropped, 0u);
  EXPECT_EQ(server.counters().clients_now, 1u);
  ::close(slow);
  ::close(fast);
}

TEST(TcpServer, ConsumersOverTheLimitAreRejectedAndBusyPortIsAnError) {
  TcpServer server({"127.0.0.1", 0, 1, 4096});
  const int a = connect_to(server.local_port());
  const int b = connect_to(server.local_port());
  for (int i = 0; i < 50 && server.counters().clients_rejected == 0; ++i) {
    server.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(server.counters().clients_now, 1u);
  EXPECT_EQ(server.counters().clients_rejected, 1u);
  ::close(a);
  ::close(b);
  try {
    TcpServer clash({"127.0.0.1", server.local_port(), 1, 4096});
    FAIL() << "a second server on the same port";
  } catch (const vw::io::TcpServerError& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(server.local_port())),
              std::string::npos);
  }
}

TEST(NmeaLogWriter, TimeStampedLinesAndRawMode) {
  const std::string dir = ::testing::TempDir();
  std::remove((dir + "/vw_nmea_stamped.log").c_str());  // from an earlier run
  std::remove((dir + "/vw_nmea_raw.log").c_str());
  {
    vw::io::NmeaLogWriter log(dir + "/vw_nmea_stamped.log", true);
    log.write(1781078400.25, "$GPHDT,1.0,T*00\r\n");
    log.write(1781078461.999, "$GPHDT,2.0,T*00\r\n");
    log.finish();
    EXPECT_EQ(log.lines(), 2u);
  }
  std::FILE* f = std::fopen((dir + "/vw_nmea_stamped.log").c_str(), "rb");
  ASSERT_NE(f, nullptr);
  char buf[256] = {};
  const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  EXPECT_EQ(std::string(buf, n),
            "2026-06-10T08:00:00.250Z $GPHDT,1.0,T*00\n2026-06-10T08:01:01.999Z $GPHDT,2.0,T*00\n");
  EXPECT_EQ(vw::io::iso8601_utc_ms(0.0), "1970-01-01T00:00:00.000Z");
  {
    vw::io::NmeaLogWriter raw(dir + "/vw_nmea_raw.log", false);
    raw.write(0.0, "$GPHDT,1.0,T*00\r\n");
    // Not finished: only the .partial exists.
    EXPECT_EQ(::access((dir + "/vw_nmea_raw.log").c_str(), F_OK), -1);
    raw.finish();
  }
  EXPECT_EQ(::access((dir + "/vw_nmea_raw.log").c_str(), F_OK), 0);
}
