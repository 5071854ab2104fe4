// The NMEA sinks as the observer drives them: UDP datagrams to a real socket (one sentence
// each, in time order), the source filter, drops counted when nobody listens, and sinks that
// cannot be opened reported with the scenario's JSON path.
#include "sensors/nmea_outputs.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "../loopback_socket.h"
#include "core/config_error.h"
#include "io/tcp_server.h"
#include "sensors/sensors_section.h"

using namespace vw::sensors;

namespace {

int bound_udp(std::uint16_t& port) {
  const int fd = vw::test::bound_loopback_socket(SOCK_DGRAM, port);
  timeval tv{1, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  return fd;
}

OutputConfig udp_to(std::uint16_t port) {
  OutputConfig o;
  o.kind = OutputConfig::Kind::kUdp;
  o.port = port;
  o.json_path = "/sensors/outputs/0";
  return o;
}

}  // namespace

TEST(NmeaOutputs, UdpGetsOneSentencePerDatagramInTimeOrderFilteredBySource) {
  std::uint16_t port = 0;
  const int rx = bound_udp(port);
  OutputConfig o = udp_to(port);
  o.sources = {"own"};
  NmeaOutputs out({o}, "scn.json", ::testing::TempDir());
  out.emit({"own", "GP0001", 10.5, "$GPHDT,2.0,T*00\r\n"});
  out.emit({"other", "GP0002", 10.0, "$GPHDT,9.0,T*00\r\n"});
  out.emit({"own", "GP0001", 10.0, "$GPHDT,1.0,T*00\r\n"});
  out.flush();
  char buf[256];
  ssize_t n = ::recv(rx, buf, sizeof buf, 0);
  EXPECT_EQ(std::string(buf, static_cast<std::size_t>(std::max<ssize_t>(n, 0))),
            "$GPHDT,1.0,T*00\r\n");
  n = ::recv(rx, buf, sizeof buf, 0);
  EXPECT_EQ(std::string(buf, static_cast<std::size_t>(std::max<ssize_t>(n, 0))),
            "$GPHDT,2.0,T*00\r\n");
  EXPECT_LT(::recv(rx, buf, sizeof buf, MSG_DONTWAIT), 0);  // "other" was filtered out
  EXPECT_EQ(out.metrics()[0]["sentences"], 2);
  ::close(rx);
}

TEST(NmeaOutputs, NobodyListeningIsCountedNotFatal) {
  std::uint16_t port = 0;
  ::close(bound_udp(port));  // a port nobody listens on any more
  NmeaOutputs out({udp_to(port)}, "scn.json", ::testing::TempDir());
  for (int step = 0; step < 5; ++step) {
    out.emit({"own", "GP0001", 1.0 * step, "$GPHDT,1.0,T*00\r\n"});
    out.flush();
  }
  const auto m = out.metrics()[0];
  EXPECT_EQ(m["sentences"], 5);
  EXPECT_GE(m["dropped"].get<int>(), 1);  // ICMP port unreachable → ECONNREFUSED on later sends
}

TEST(NmeaOutputs, SinksThatCannotOpenNameTheirJsonPath) {
  vw::io::TcpServer busy({"127.0.0.1", 0, 1, 4096});
  OutputConfig tcp;
  tcp.kind = OutputConfig::Kind::kTcp;
  tcp.port = busy.local_port();
  tcp.json_path = "/sensors/outputs/1";
  OutputConfig bad_bind = udp_to(10110);
  bad_bind.bind_address = "192.0.2.1";  // TEST-NET-1: not an address of this host
  OutputConfig not_multicast = udp_to(10110);
  not_multicast.kind = OutputConfig::Kind::kIec450;
  not_multicast.host = "127.0.0.1";
  not_multicast.json_path = "/sensors/outputs/2";
  OutputConfig no_dir;
  no_dir.kind = OutputConfig::Kind::kLog;
  no_dir.file = "/dev/null/x.log";  // no folder can be made under a device
  no_dir.json_path = "/sensors/outputs/3";
  auto message = [](const OutputConfig& o) {
    try {
      NmeaOutputs out({o}, "scn.json", ::testing::TempDir());
    } catch (const vw::core::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(tcp).find("scn.json: /sensors/outputs/1"), std::string::npos);
  EXPECT_NE(message(bad_bind).find("scn.json: /sensors/outputs/0"), std::string::npos);
  EXPECT_NE(message(not_multicast).find("/sensors/outputs/2/group"), std::string::npos);
  EXPECT_NE(message(no_dir).find("/sensors/outputs/3"), std::string::npos);
}
