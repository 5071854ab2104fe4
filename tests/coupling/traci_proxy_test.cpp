#include "coupling/traci_proxy.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <thread>

#include "../loopback_socket.h"
#include "coupling/traci_framing.h"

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

// A message of one command with a one-byte length.
std::string one_command_message(int id, const std::string& content = "") {
  std::string message;
  put_u32(message, static_cast<std::uint32_t>(4 + 2 + content.size()));
  message.push_back(static_cast<char>(2 + content.size()));
  message.push_back(static_cast<char>(id));
  return message + content;
}
const std::string kGetVersion = one_command_message(0x00);
// SUMO's answer to one message (any whole message will do for the port's count).
const std::string kAnswer = one_command_message(0x00, std::string(4, '\0'));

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

// The next connection to a listening socket within `ms`, or -1.
int accept_within(int listen_fd, int ms) {
  pollfd p{listen_fd, POLLIN, 0};
  if (::poll(&p, 1, ms) <= 0) return -1;
  return ::accept(listen_fd, nullptr, nullptr);
}

// Whether the peer closed `fd` within `ms` (EOF or reset), reading anything before it.
bool closed_within(int fd, int ms) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  char buffer[4096];
  while (std::chrono::steady_clock::now() < end) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 50) <= 0) continue;
    if (::recv(fd, buffer, sizeof buffer, 0) <= 0) return true;
  }
  return false;
}

template <typename Condition>
bool becomes_true_within(int ms, Condition condition) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  while (!condition()) {
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

// A proxy in front of a listening socket that stands for SUMO.
struct ProxyBench {
  explicit ProxyBench(int places = 1, ParameterCheck check = {}, double client_timeout_s = 60.0) {
    sumo_listen = listen_local(sumo_port);
    client_port = free_local_port();
    proxy = std::make_unique<TraciProxy>(client_port, sumo_port, places, std::move(check),
                                         client_timeout_s);
  }
  ~ProxyBench() {
    proxy.reset();
    ::close(sumo_listen);
  }
  std::uint16_t sumo_port = 0;
  int sumo_listen = -1;
  int client_port = 0;
  std::unique_ptr<TraciProxy> proxy;
};

// The run's check of vw. orders, as the tests need it: vw.bad is refused, everything else taken.
std::optional<std::string> refuses_vw_bad(const std::string&, const std::string& key,
                                          const std::string&) {
  return key == "vw.bad" ? std::optional<std::string>("vw.bad is refused") : std::nullopt;
}

// The client's getVersion through the port to the stand-in SUMO and its answer back; the SUMO
// side's socket, or -1.
int accept_after_get_version(const ProxyBench& bench, int client) {
  ::send(client, kGetVersion.data(), kGetVersion.size(), 0);
  const int sumo = accept_within(bench.sumo_listen, 5000);
  if (sumo < 0) return -1;
  EXPECT_EQ(receive(sumo, kGetVersion.size()), kGetVersion);
  ::send(sumo, kAnswer.data(), kAnswer.size(), 0);
  EXPECT_EQ(receive(client, kAnswer.size()), kAnswer);
  return sumo;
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

TEST(TraciFraming, WholeMessagesAndTheirCommands) {
  const std::string set = set_parameter_message("v1", "vw.rudder_deg", "5");
  const FramedMessage m = frame_client_message(set + kGetVersion);  // a second one behind it
  ASSERT_EQ(m.verdict, FramedMessage::Verdict::whole);
  EXPECT_EQ(m.length, set.size());
  EXPECT_EQ(m.command_ids, std::vector<int>{0xc4});
  // Two commands in one message; a command with the 4-byte length (a 0 length byte).
  std::string extended;
  put_u32(extended, 4 + 6 + 2);
  extended.push_back(0);
  put_u32(extended, 6);
  extended.push_back(static_cast<char>(0x02));
  extended += one_command_message(0x7f).substr(4);
  const FramedMessage two = frame_client_message(extended);
  ASSERT_EQ(two.verdict, FramedMessage::Verdict::whole) << two.reason;
  EXPECT_EQ(two.command_ids, (std::vector<int>{0x02, 0x7f}));
  EXPECT_EQ(close_message(), one_command_message(0x7f));
  std::string order;
  put_u32(order, 7);
  EXPECT_EQ(set_order_message(7), one_command_message(0x03, order));
}

TEST(TraciFraming, HalfAMessageWaitsForTheRest) {
  const std::string set = set_parameter_message("v1", "vw.rudder_deg", "5");
  for (std::size_t n : {std::size_t{0}, std::size_t{3}, std::size_t{4}, set.size() - 1}) {
    EXPECT_EQ(frame_client_message(set.substr(0, n)).verdict, FramedMessage::Verdict::incomplete)
        << n << " bytes";
  }
}

TEST(TraciFraming, RefusesWhatIsNotTraci) {
  auto prefix = [](std::uint32_t length) {
    std::string m;
    put_u32(m, length);
    return m + std::string(16, 'x');
  };
  const auto verdict = [](const std::string& bytes) { return frame_client_message(bytes); };
  using V = FramedMessage::Verdict;
  // Length prefixes below the smallest message (2: SUMO aborts on it) or above the limit.
  for (std::uint32_t length :
       {0u, 2u, 4u, 5u, 0x80000000u, static_cast<std::uint32_t>(kMaxClientMessageBytes + 1)}) {
    const FramedMessage m = verdict(prefix(length));
    EXPECT_EQ(m.verdict, V::not_traci) << length;
    EXPECT_NE(m.reason.find("length prefix " + std::to_string(length)), std::string::npos)
        << m.reason;
  }
  // A limit-sized prefix is only waited for, not refused.
  EXPECT_EQ(verdict(prefix(kMaxClientMessageBytes)).verdict, V::incomplete);
  // Commands that do not fill the message exactly: too long, no room for an id, a cut 4-byte
  // length, a command length of 0 in its 4-byte form.
  std::string too_long = one_command_message(0x02);
  too_long[4] = 3;
  EXPECT_EQ(verdict(too_long).verdict, V::not_traci);
  std::string no_id = one_command_message(0x02);
  no_id[4] = 1;
  EXPECT_EQ(verdict(no_id).verdict, V::not_traci);
  std::string cut;
  put_u32(cut, 7);
  cut += std::string("\0\0\0", 3);
  EXPECT_EQ(verdict(cut).verdict, V::not_traci);
  std::string zero_extended;
  put_u32(zero_extended, 10);
  zero_extended += std::string(6, '\0');
  EXPECT_EQ(verdict(zero_extended).verdict, V::not_traci);
  // Random bytes: refused or (rarely) waited for, never taken as a whole message here.
  EXPECT_EQ(verdict("GET / HTTP/1.1\r\nHost: x\r\n\r\n").verdict, V::not_traci);
}

TEST(TraciFraming, OnlyGetVersionAndSetOrderComeFirst) {
  EXPECT_TRUE(is_first_message_command(0x00));
  EXPECT_TRUE(is_first_message_command(0x03));
  EXPECT_FALSE(is_first_message_command(0x02));
  EXPECT_FALSE(is_first_message_command(0xc4));
}

TEST(TraciProxy, PassesCommandsThroughAndRefusesRejectedOnes) {
  ProxyBench bench(1, refuses_vw_bad);
  const int client = connect_local(bench.client_port);
  ASSERT_GE(client, 0);
  const int sumo = accept_after_get_version(bench, client);
  ASSERT_GE(sumo, 0);

  const std::string good = set_parameter_message("v1", "vw.rudder_deg", "5");
  ::send(client, good.data(), good.size(), 0);
  EXPECT_EQ(receive(sumo, good.size()), good);  // SUMO got it unchanged
  ::send(sumo, kAnswer.data(), kAnswer.size(), 0);
  EXPECT_EQ(receive(client, kAnswer.size()), kAnswer);  // and its answer came back

  const std::string bad = set_parameter_message("v1", "vw.bad", "1");
  ::send(client, bad.data(), bad.size(), 0);
  const std::string expected = error_status_message(0xc4, "vw.bad is refused");
  EXPECT_EQ(receive(client, expected.size()), expected);
  EXPECT_EQ(bench.proxy->rejected_commands(), 1);
  // Nothing of the refused command reached SUMO: the next thing it sees is the next command.
  ::send(client, good.data(), good.size(), 0);
  EXPECT_EQ(receive(sumo, good.size()), good);
  const std::string close = close_message();
  ::send(client, close.data(), close.size(), 0);
  EXPECT_EQ(receive(sumo, close.size()), close);
  ::close(sumo);  // SUMO answers a close by hanging up
  EXPECT_TRUE(closed_within(client, 5000));
  ::close(client);
  const TraciPortCounters c = bench.proxy->counters();
  EXPECT_EQ(c.clients_served, 1);
  EXPECT_EQ(c.clients_lost, 0);  // it closed
  EXPECT_EQ(c.connections_refused, 0);
}

TEST(TraciProxy, RefusesBytesThatAreNotTraciBeforeSumoSeesThem) {
  ProxyBench bench;
  std::string length_two;
  put_u32(length_two, 2);
  std::string huge;
  put_u32(huge, 0x80000000u);
  const std::string half = set_parameter_message("v1", "vw.rudder_deg", "5").substr(0, 9);
  const std::string not_first = set_parameter_message("v1", "vw.rudder_deg", "5");
  const std::vector<std::string> faults{
      "\x13\x37garbage bytes here......", length_two + "xx", huge + "xxxx", half, "", not_first};
  for (const std::string& bytes : faults) {
    const int client = connect_local(bench.client_port);
    ASSERT_GE(client, 0);
    if (!bytes.empty()) ::send(client, bytes.data(), bytes.size(), 0);
    // A half message or a silent connection ends with the client's close; the rest at once.
    if (bytes == half || bytes.empty()) ::shutdown(client, SHUT_WR);
    EXPECT_TRUE(closed_within(client, 5000)) << "connection not closed: " << bytes.size();
    ::close(client);
  }
  EXPECT_TRUE(becomes_true_within(
      5000, [&] { return bench.proxy->counters().connections_refused == long(faults.size()); }));
  EXPECT_EQ(accept_within(bench.sumo_listen, 200), -1);  // SUMO saw none of them
  // A proper client after them takes the place.
  const int client = connect_local(bench.client_port);
  ::send(client, kGetVersion.data(), kGetVersion.size(), 0);
  const int sumo = accept_within(bench.sumo_listen, 5000);
  ASSERT_GE(sumo, 0);
  EXPECT_EQ(receive(sumo, kGetVersion.size()), kGetVersion);
  EXPECT_EQ(bench.proxy->wait_for_clients(std::chrono::steady_clock::now(), [] { return true; }),
            1);
  ::close(client);
  ::close(sumo);
}

TEST(TraciProxy, LeavesSumoProperlyForAClientThatVanished) {
  ProxyBench bench;
  const int client = connect_local(bench.client_port);
  std::string order;
  put_u32(order, 2);
  const std::string set_order = one_command_message(0x03, order);
  ::send(client, set_order.data(), set_order.size(), 0);
  const int sumo = accept_within(bench.sumo_listen, 5000);
  ASSERT_GE(sumo, 0);
  EXPECT_EQ(receive(sumo, set_order.size()), set_order);
  // Half a message, then the client is gone without close (a reset, as from a killed process).
  const std::string half = set_parameter_message("v1", "vw.rudder_deg", "5").substr(0, 9);
  ::send(client, half.data(), half.size(), 0);
  linger reset{1, 0};
  ::setsockopt(client, SOL_SOCKET, SO_LINGER, &reset, sizeof reset);
  ::close(client);
  // SUMO gets a proper close in its place, and nothing of the half message.
  const std::string close = close_message();
  EXPECT_EQ(receive(sumo, close.size()), close);
  ::close(sumo);
  EXPECT_TRUE(becomes_true_within(5000, [&] { return bench.proxy->counters().clients_lost == 1; }));
}

TEST(TraciProxy, GivesAClientGoneBeforeSetOrderAnOrderOfItsOwn) {
  ProxyBench bench;
  const int client = connect_local(bench.client_port);
  ::send(client, kGetVersion.data(), kGetVersion.size(), 0);
  const int sumo = accept_within(bench.sumo_listen, 5000);
  ASSERT_GE(sumo, 0);
  EXPECT_EQ(receive(sumo, kGetVersion.size()), kGetVersion);
  ::close(client);
  // Before the first step SUMO takes only getVersion and setOrder: setOrder, then close.
  const std::string expected = set_order_message(1000001) + close_message();
  EXPECT_EQ(receive(sumo, expected.size()), expected);
  ::close(sumo);
}

TEST(TraciProxy, AClientBeyondThePlacesGetsATraciError) {
  ProxyBench bench(1);
  const int first = connect_local(bench.client_port);
  ::send(first, kGetVersion.data(), kGetVersion.size(), 0);
  const int sumo = accept_within(bench.sumo_listen, 5000);
  ASSERT_GE(sumo, 0);
  const int second = connect_local(bench.client_port);
  ::send(second, kGetVersion.data(), kGetVersion.size(), 0);
  const std::string reply = receive(second, 7);  // length, status length, command, RTYPE_ERR
  ASSERT_EQ(reply.size(), 7u);
  EXPECT_EQ(static_cast<unsigned char>(reply[5]), 0x00);
  EXPECT_EQ(static_cast<unsigned char>(reply[6]), 0xff);
  EXPECT_TRUE(closed_within(second, 5000));
  EXPECT_EQ(accept_within(bench.sumo_listen, 200), -1);
  EXPECT_EQ(bench.proxy->counters().connections_refused, 1);
  ::close(second);
  ::close(first);
  ::close(sumo);
}

TEST(TraciProxy, WaitsForItsClientsUntilTheDeadline) {
  ProxyBench bench(2);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(
      bench.proxy->wait_for_clients(start + std::chrono::milliseconds(300), [] { return true; }),
      0);
  EXPECT_GE(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(300));
  // It also stops when told to (SUMO ended).
  EXPECT_EQ(bench.proxy->wait_for_clients(start + std::chrono::hours(1), [] { return false; }), 0);
}

TEST(TraciProxy, DropsAClientThatIsSilentWhileTheRunWaitsForIt) {
  ProxyBench bench(1, {}, 0.5);
  const int client = connect_local(bench.client_port);
  ::send(client, kGetVersion.data(), kGetVersion.size(), 0);
  const int sumo = accept_within(bench.sumo_listen, 5000);
  ASSERT_GE(sumo, 0);
  EXPECT_EQ(receive(sumo, kGetVersion.size()), kGetVersion);
  // While SUMO has not answered, the client waits for SUMO, not the other way round.
  std::this_thread::sleep_for(std::chrono::milliseconds(900));
  EXPECT_EQ(bench.proxy->counters().clients_timed_out, 0);
  ::send(sumo, kAnswer.data(), kAnswer.size(), 0);
  EXPECT_EQ(receive(client, kAnswer.size()), kAnswer);
  // Now SUMO waits for the client's setOrder; it sends nothing: dropped, SUMO left properly.
  const std::string expected = set_order_message(1000001) + close_message();
  EXPECT_EQ(receive(sumo, expected.size()), expected);
  EXPECT_TRUE(closed_within(client, 5000));
  EXPECT_EQ(bench.proxy->counters().clients_timed_out, 1);
  EXPECT_EQ(bench.proxy->counters().clients_lost, 0);
  ::close(client);
  ::close(sumo);
}

TEST(TraciProxy, DropsAClientThatStopsReadingWithoutBlockingSumo) {
  ProxyBench bench(1, {}, 0.5);
  const int client = connect_local(bench.client_port);
  const int small = 4096;
  ::setsockopt(client, SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
  std::string order;
  put_u32(order, 2);
  const std::string set_order = one_command_message(0x03, order);
  ::send(client, set_order.data(), set_order.size(), 0);
  const int sumo = accept_within(bench.sumo_listen, 5000);
  ASSERT_GE(sumo, 0);
  EXPECT_EQ(receive(sumo, set_order.size()), set_order);
  // SUMO sends far more than the client's socket takes; the client reads none of it. The
  // port keeps taking SUMO's bytes (SUMO never blocks on this client) and drops the client.
  std::string flood;
  while (flood.size() < (8u << 20)) flood += kAnswer;
  std::size_t sent = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (sent < flood.size() && std::chrono::steady_clock::now() < end) {
    const ssize_t n = ::send(sumo, flood.data() + sent, flood.size() - sent, MSG_DONTWAIT);
    if (n > 0)
      sent += static_cast<std::size_t>(n);
    else
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(sent, flood.size()) << "SUMO was blocked by a client that does not read";
  const std::string close = close_message();
  EXPECT_EQ(receive(sumo, close.size()), close);  // it had set its order: close only
  EXPECT_TRUE(
      becomes_true_within(5000, [&] { return bench.proxy->counters().clients_timed_out == 1; }));
  ::close(client);
  ::close(sumo);
}

TEST(TraciProxy, AnswersAMalformedCommandWithAnErrorAndKeepsTheClient) {
  ProxyBench bench(1, {}, 60.0);
  const int client = connect_local(bench.client_port);
  const int sumo = accept_after_get_version(bench, client);
  ASSERT_GE(sumo, 0);
  // simulationStep with 4 bytes instead of a double: SUMO would quit reading past the message.
  const std::string short_step = one_command_message(0x02, std::string(4, '\0'));
  ::send(client, short_step.data(), short_step.size(), 0);
  const std::string head = receive(client, 7);
  ASSERT_EQ(head.size(), 7u);
  EXPECT_EQ(static_cast<unsigned char>(head[5]), 0x02);
  EXPECT_EQ(static_cast<unsigned char>(head[6]), 0xff);
  EXPECT_EQ(bench.proxy->counters().commands_refused, 1);
  // SUMO saw nothing of it; the client's next proper message goes through.
  pollfd p{sumo, POLLIN, 0};
  EXPECT_EQ(::poll(&p, 1, 200), 0);
  const std::string step = one_command_message(0x02, std::string(8, '\0'));
  ::send(client, step.data(), step.size(), 0);
  EXPECT_EQ(receive(sumo, step.size()), step);
  ::close(client);
  ::close(sumo);
}

TEST(TraciProxy, APipeliningClientReadsThePortsOwnAnswerAfterSumosAnswersToEarlierMessages) {
  ProxyBench bench(1, refuses_vw_bad);
  const int client = connect_local(bench.client_port);
  const int sumo = accept_after_get_version(bench, client);
  ASSERT_GE(sumo, 0);
  // Three messages before reading any answer: SUMO's, the port's refusal, SUMO's again.
  const std::string good = set_parameter_message("v1", "vw.rudder_deg", "5");
  const std::string bad = set_parameter_message("v1", "vw.bad", "1");
  const std::string later = set_parameter_message("v1", "vw.rudder_deg", "6");
  const std::string three = good + bad + later;
  ::send(client, three.data(), three.size(), 0);
  EXPECT_EQ(receive(sumo, good.size()), good);
  pollfd p{client, POLLIN, 0};
  EXPECT_EQ(::poll(&p, 1, 200), 0) << "the refusal overtook SUMO's answer to the message before";
  ::send(sumo, kAnswer.data(), kAnswer.size(), 0);
  const std::string refusal = error_status_message(0xc4, "vw.bad is refused");
  EXPECT_EQ(receive(client, kAnswer.size() + refusal.size()), kAnswer + refusal);
  EXPECT_EQ(receive(sumo, later.size()), later);  // the message after the refused one goes on
  ::send(sumo, kAnswer.data(), kAnswer.size(), 0);
  EXPECT_EQ(receive(client, kAnswer.size()), kAnswer);
  EXPECT_EQ(bench.proxy->rejected_commands(), 1);
  ::close(client);
  ::close(sumo);
}
