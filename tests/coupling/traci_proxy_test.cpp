#include "coupling/traci_proxy.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <thread>

#include "../loopback_socket.h"

using namespace vw::coupling;

namespace {

void put_u32(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8)
    out.push_back(static_cast<char>((v >> shift) & 0xff));
}
void put_text(std::string& out, const std::string& s) {
  put_u32(out, static_cast<std::uint32_t>(s.size()));
  out += s;
}

// vehicle.setParameter(id, key, value) as SUMO's Python client encodes it.
std::string set_parameter_message(const std::string& id, const std::string& key,
                                  const std::string& value) {
  std::string content;
  content.push_back(static_cast<char>(0x7e));
  put_text(content, id);
  content.push_back(static_cast<char>(0x0f));
  put_u32(content, 2);
  content.push_back(static_cast<char>(0x0c));
  put_text(content, key);
  content.push_back(static_cast<char>(0x0c));
  put_text(content, value);
  std::string command;
  command.push_back(static_cast<char>(2 + content.size()));
  command.push_back(static_cast<char>(0xc4));
  command += content;
  std::string message;
  put_u32(message, static_cast<std::uint32_t>(4 + command.size()));
  return message + command;
}

int listen_local(std::uint16_t& port) {
  const int fd = vw::test::bound_loopback_socket(SOCK_STREAM, port);
  ::listen(fd, 4);
  return fd;
}

int connect_local(int port) {
  for (int attempt = 0; attempt < 50; ++attempt) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) return fd;
    ::close(fd);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return -1;
}

std::string receive(int fd, std::size_t n) {
  std::string out;
  char buffer[4096];
  while (out.size() < n) {
    const ssize_t got = ::recv(fd, buffer, std::min(sizeof buffer, n - out.size()), 0);
    if (got <= 0) break;
    out.append(buffer, static_cast<std::size_t>(got));
  }
  return out;
}

}  // namespace

TEST(TraciMessages, ParsesTheOneSetParameterCommandOfAMessage) {
  const auto c =
      parse_vehicle_set_parameter(set_parameter_message("ship_1", "vw.rudder_deg", "20"));
  ASSERT_TRUE(c);
  EXPECT_EQ(c->object_id, "ship_1");
  EXPECT_EQ(c->key, "vw.rudder_deg");
  EXPECT_EQ(c->value, "20");
  // Two commands in one message, or a truncated one: not checked.
  std::string two = set_parameter_message("a", "vw.x", "1");
  EXPECT_FALSE(parse_vehicle_set_parameter(two + two.substr(4)));
  EXPECT_FALSE(parse_vehicle_set_parameter(two.substr(0, two.size() - 1)));
}

TEST(TraciMessages, ErrorStatusLayout) {
  const std::string m = error_status_message(0xc4, "vw.rudder_deg=500 rejected");
  ASSERT_EQ(m.size(), 4u + 7u + 26u);
  EXPECT_EQ(static_cast<unsigned char>(m[3]), m.size());  // whole length
  EXPECT_EQ(static_cast<unsigned char>(m[4]), 7u + 26u);  // status command length
  EXPECT_EQ(static_cast<unsigned char>(m[5]), 0xc4);      // answers the set command
  EXPECT_EQ(static_cast<unsigned char>(m[6]), 0xff);      // RTYPE_ERR
  EXPECT_EQ(m.substr(11), "vw.rudder_deg=500 rejected");
  EXPECT_LT(error_status_message(0xc4, std::string(1000, 'x')).size(), 256u);  // one-byte length
}

TEST(TraciProxy, PassesCommandsThroughAndRefusesRejectedOnes) {
  std::uint16_t sumo_port = 0;
  const int sumo_listen = listen_local(sumo_port);
  const int client_port = free_local_port();
  TraciProxy proxy(
      client_port, sumo_port, [](const std::string&, const std::string& key, const std::string&) {
        return key == "vw.bad" ? std::optional<std::string>("vw.bad is refused") : std::nullopt;
      });
  const int client = connect_local(client_port);
  ASSERT_GE(client, 0);
  const int sumo = ::accept(sumo_listen, nullptr, nullptr);
  ASSERT_GE(sumo, 0);

  const std::string good = set_parameter_message("v1", "vw.rudder_deg", "5");
  ::send(client, good.data(), good.size(), 0);
  EXPECT_EQ(receive(sumo, good.size()), good);  // SUMO got it unchanged
  ::send(sumo, "answer", 6, 0);
  EXPECT_EQ(receive(client, 6), "answer");  // and its answer came back

  const std::string bad = set_parameter_message("v1", "vw.bad", "1");
  ::send(client, bad.data(), bad.size(), 0);
  const std::string expected = error_status_message(0xc4, "vw.bad is refused");
  EXPECT_EQ(receive(client, expected.size()), expected);
  EXPECT_EQ(proxy.rejected_commands(), 1);
  // Nothing of the refused command reached SUMO: the next thing it sees is the next command.
  ::send(client, good.data(), good.size(), 0);
  EXPECT_EQ(receive(sumo, good.size()), good);
  ::close(client);
  ::close(sumo);
  ::close(sumo_listen);
}
