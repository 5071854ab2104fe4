#include "coupling/traci_proxy.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string_view>

#include "coupling/seconds_text.h"
#include "coupling/traci_command_check.h"
#include "coupling/traci_framing.h"
#include "coupling/traffic_backend.h"

namespace vw::coupling {
namespace {

constexpr int kCmdSetVehicleVariable = 0xc4;
constexpr int kVarParameter = 0x7e;
constexpr int kTypeCompound = 0x0f;
constexpr int kTypeString = 0x0c;

// Reads big-endian integers and TraCI strings from a message, failing softly at its end.
class Reader {
 public:
  Reader(const std::string& s, std::size_t at) : s_(s), at_(at) {}
  std::optional<std::uint32_t> u32() {
    if (at_ + 4 > s_.size()) return std::nullopt;
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(s_[at_++]);
    return v;
  }
  std::optional<int> u8() {
    if (at_ >= s_.size()) return std::nullopt;
    return static_cast<unsigned char>(s_[at_++]);
  }
  std::optional<std::string> text() {
    const auto n = u32();
    if (!n || at_ + *n > s_.size()) return std::nullopt;
    std::string v = s_.substr(at_, *n);
    at_ += *n;
    return v;
  }
  std::size_t at() const { return at_; }

 private:
  const std::string& s_;
  std::size_t at_;
};

bool send_all(int fd, const char* data, std::size_t n) {
  while (n > 0) {
    const ssize_t sent = ::send(fd, data, n, MSG_NOSIGNAL);
    if (sent < 0 && errno == EINTR) continue;
    if (sent <= 0) return false;
    data += sent;
    n -= static_cast<std::size_t>(sent);
  }
  return true;
}

int connect_local(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return fd;
}

}  // namespace

std::optional<SetParameterCommand> parse_vehicle_set_parameter(const std::string& message) {
  Reader r(message, 0);
  const auto total = r.u32();
  if (!total || *total != message.size()) return std::nullopt;
  auto length = r.u8();
  if (!length) return std::nullopt;
  std::size_t command_length = *length;
  const std::size_t command_start = 4;
  if (command_length == 0) {
    const auto extended = r.u32();
    if (!extended) return std::nullopt;
    command_length = *extended;
  }
  // Exactly one command in the message.
  if (command_start + command_length != message.size()) return std::nullopt;
  if (r.u8() != kCmdSetVehicleVariable || r.u8() != kVarParameter) return std::nullopt;
  SetParameterCommand c;
  auto id = r.text();
  if (!id || r.u8() != kTypeCompound || r.u32() != 2u || r.u8() != kTypeString) return std::nullopt;
  auto key = r.text();
  if (!key || r.u8() != kTypeString) return std::nullopt;
  auto value = r.text();
  if (!value || r.at() != message.size()) return std::nullopt;
  return SetParameterCommand{*id, *key, *value};
}

std::string error_status_message(int command_id, const std::string& description) {
  return whole_message(error_status(command_id, description));
}

int free_local_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = 0;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t n = sizeof a;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n) != 0) {
    ::close(fd);
    throw BackendError(std::string("no free local TCP port for SUMO: ") + std::strerror(errno));
  }
  ::close(fd);
  return ntohs(a.sin_port);
}

TraciProxy::TraciProxy(int listen_port, int sumo_port, int places, ParameterCheck check,
                       double client_timeout_s)
    : sumo_port_(sumo_port),
      places_(places),
      check_(std::move(check)),
      client_timeout_s_(client_timeout_s) {
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  const int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(listen_port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::listen(listen_fd_, 16) != 0) {
    const std::string reason = std::strerror(errno);
    ::close(listen_fd_);
    throw BackendError("cannot serve TraCI on 127.0.0.1:" + std::to_string(listen_port) + ": " +
                       reason +
                       " (another program on that port? choose another with --traci-port)");
  }
  acceptor_ = std::thread([this] { accept_clients(); });
}

TraciProxy::~TraciProxy() {
  stop_ = true;
  acceptor_.join();
  ::close(listen_fd_);
  std::lock_guard lock(threads_mutex_);
  for (auto& t : relays_) t.join();
}

TraciPortCounters TraciProxy::counters() const {
  return {places_taken_.load(), lost_.load(), refused_.load(), timed_out_.load(),
          malformed_.load()};
}

int TraciProxy::wait_for_clients(std::chrono::steady_clock::time_point deadline,
                                 const std::function<bool()>& keep_waiting) const {
  while (places_taken_ < places_ && std::chrono::steady_clock::now() < deadline && keep_waiting()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return places_taken_;
}

void TraciProxy::refuse(const std::string& client, const std::string& why) {
  ++refused_;
  std::fprintf(stderr, "vwsim: TraCI port: connection refused, %s: %s\n", client.c_str(),
               why.c_str());
}

namespace {

// "client 3 (127.0.0.1:40512)": the order of connection and the peer's address and port.
std::string client_name(long number, const sockaddr_storage& peer) {
  std::string name = "client " + std::to_string(number);
  if (peer.ss_family != AF_INET) return name;
  const auto& in = reinterpret_cast<const sockaddr_in&>(peer);
  char address[INET_ADDRSTRLEN] = "";
  if (::inet_ntop(AF_INET, &in.sin_addr, address, sizeof address) == nullptr) return name;
  return name + " (" + address + ":" + std::to_string(ntohs(in.sin_port)) + ")";
}

}  // namespace

void TraciProxy::accept_clients() {
  while (!stop_) {
    pollfd p{listen_fd_, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    sockaddr_storage peer{};
    socklen_t peer_size = sizeof peer;
    const int client =
        ::accept4(listen_fd_, reinterpret_cast<sockaddr*>(&peer), &peer_size, SOCK_CLOEXEC);
    if (client < 0) continue;
    const std::string name = client_name(++connections_accepted_, peer);
    if (waiting_connections_ >= kMaxWaitingConnections) {
      ::close(client);
      refuse(name, "more than " + std::to_string(kMaxWaitingConnections) +
                       " connections waiting to send their first message");
      continue;
    }
    ++waiting_connections_;
    const int one = 1;
    ::setsockopt(client, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    // A peer whose network is gone (no FIN, no reset) is noticed within about 25 s.
    const int idle_s = 10, interval_s = 5, probes = 3;
    ::setsockopt(client, SOL_SOCKET, SO_KEEPALIVE, &one, sizeof one);
    // A bounded socket buffer: what a client does not read waits in the port's own buffer,
    // where its size and age are known (kMaxClientBacklogBytes, the client timeout).
    const int send_buffer_bytes = 1 << 20;
    ::setsockopt(client, SOL_SOCKET, SO_SNDBUF, &send_buffer_bytes, sizeof send_buffer_bytes);
    ::setsockopt(client, IPPROTO_TCP, TCP_KEEPIDLE, &idle_s, sizeof idle_s);
    ::setsockopt(client, IPPROTO_TCP, TCP_KEEPINTVL, &interval_s, sizeof interval_s);
    ::setsockopt(client, IPPROTO_TCP, TCP_KEEPCNT, &probes, sizeof probes);
    std::lock_guard lock(threads_mutex_);
    relays_.emplace_back([this, client, name] { serve(client, name); });
  }
}

bool TraciProxy::receive_first_message(int client_fd, const std::string& client,
                                       std::string& pending) {
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(kFirstMessageTimeoutS);
  char buffer[65536];
  while (!stop_) {
    const FramedMessage m = frame_client_message(pending);
    if (m.verdict == FramedMessage::Verdict::not_traci) {
      refuse(client, "not TraCI: " + m.reason);
      return false;
    }
    if (m.verdict == FramedMessage::Verdict::whole) {
      if (const auto problem =
              check_client_commands(std::string_view(pending).substr(0, m.length))) {
        refuse(client, "malformed first message: " + problem->reason);
        return false;
      }
      for (const int id : m.command_ids) {
        if (is_first_message_command(id)) continue;
        refuse(client, "the first message must be getVersion or setOrder, not command " +
                           std::to_string(id));
        return false;
      }
      return true;
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      refuse(client,
             "no whole TraCI message within " + std::to_string(int(kFirstMessageTimeoutS)) + " s");
      return false;
    }
    pollfd p{client_fd, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    const ssize_t n = ::recv(client_fd, buffer, sizeof buffer, 0);
    if (n <= 0) {
      refuse(client, pending.empty() ? "closed without sending anything"
                                     : "closed after " + std::to_string(pending.size()) +
                                           " bytes, before a whole TraCI message");
      return false;
    }
    pending.append(buffer, static_cast<std::size_t>(n));
  }
  return false;
}

int TraciProxy::connect_to_sumo() {
  // SUMO may still be loading the network when the first client arrives: retry until it
  // listens (or the run ends).
  while (!stop_) {
    const int fd = connect_local(sumo_port_);
    if (fd >= 0) return fd;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return -1;
}

void TraciProxy::serve(int client_fd, const std::string& client) {
  std::string pending;
  const bool traci = receive_first_message(client_fd, client, pending);
  --waiting_connections_;
  if (!traci) {
    ::close(client_fd);
    return;
  }
  if (places_taken_.fetch_add(1) >= places_) {
    --places_taken_;
    const FramedMessage first = frame_client_message(pending);
    const std::string text = "vwsim serves " + std::to_string(places_) +
                             " TraCI client(s) and all have connected (--traci-clients)";
    const std::string reply = error_status_message(first.command_ids.front(), text);
    send_all(client_fd, reply.data(), reply.size());
    refuse(client, text);
    ::close(client_fd);
    return;
  }
  const int sumo_fd = connect_to_sumo();
  if (sumo_fd < 0) {
    ::close(client_fd);
    return;
  }
  relay(client_fd, sumo_fd, client, std::move(pending));
  ::close(client_fd);
  ::close(sumo_fd);
}

namespace {

// Sends what the socket takes now from the front of `out`; false when the peer is gone.
bool send_some(int fd, std::string& out, bool& progressed) {
  progressed = false;
  while (!out.empty()) {
    const ssize_t sent = ::send(fd, out.data(), out.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
    if (sent < 0 && errno == EINTR) continue;
    if (sent < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return true;
    if (sent <= 0) return false;
    out.erase(0, static_cast<std::size_t>(sent));
    progressed = true;
  }
  return true;
}

}  // namespace

void TraciProxy::relay(int client_fd, int sumo_fd, const std::string& client, std::string pending) {
  using Clock = std::chrono::steady_clock;
  enum class Ending { none, client_gone, client_faulty, silent, not_reading, sumo_gone };
  Ending ending = Ending::none;
  bool order_set = false;   // the client's setOrder went to SUMO
  bool close_sent = false;  // the client's close went to SUMO
  int unanswered = 0;       // the client's messages SUMO has not answered yet
  MessageCounter answers;
  std::string to_client, to_sumo;  // bytes on their way, whole messages
  // The port's own answer to a message (a TraCI error) goes to the client after SUMO's answers
  // to the messages it sent before: a client that sends several before reading (pipelining)
  // reads its answers in the order of its messages. Until then the client's next messages wait.
  std::string local_answer_held;
  const auto timeout = std::chrono::duration<double>(client_timeout_s_);
  // Since when SUMO (and so the run) waits for the client's next message, and since when the
  // client has taken none of the bytes waiting for it.
  Clock::time_point waited_for_since = Clock::now();
  Clock::time_point stalled_since = Clock::now();
  char buffer[65536];
  while (!stop_ && ending == Ending::none) {
    // Whole messages only, and one batch at a time: while SUMO has not taken the last ones, the
    // client's further bytes wait in its socket (TraCI clients wait for each answer anyway).
    const auto answer_locally = [&](std::string answer) {
      if (unanswered > 0) {
        local_answer_held = std::move(answer);
        return;
      }
      if (to_client.empty()) stalled_since = Clock::now();
      to_client += answer;
    };
    while (to_sumo.empty() && local_answer_held.empty()) {
      const FramedMessage m = frame_client_message(pending);
      if (m.verdict == FramedMessage::Verdict::incomplete) break;
      if (m.verdict == FramedMessage::Verdict::not_traci) {
        refuse(client, "not TraCI: " + m.reason);
        ending = Ending::client_faulty;
        break;
      }
      std::string message = pending.substr(0, m.length);
      pending.erase(0, m.length);
      if (const auto problem = check_client_commands(message)) {
        // The framing holds, so the client stays in step: it gets a TraCI error instead.
        ++malformed_;
        std::fprintf(stderr, "vwsim: TraCI port: %s: malformed %s; answered with a TraCI error\n",
                     client.c_str(), problem->reason.c_str());
        answer_locally(malformed_message_reply(message, *problem));
        waited_for_since = Clock::now();
        continue;
      }
      const auto set = parse_vehicle_set_parameter(message);
      std::optional<std::string> error;
      if (set && set->key.rfind("vw.", 0) == 0 && check_)
        error = check_(set->object_id, set->key, set->value);
      if (error) {
        ++rejected_;
        answer_locally(error_status_message(kCmdSetVehicleVariable, *error));
        waited_for_since = Clock::now();
        continue;
      }
      to_sumo += message;
      ++unanswered;
      for (const int id : m.command_ids) {
        order_set = order_set || id == traci_command::kSetOrder;
        close_sent = close_sent || id == traci_command::kClose;
      }
    }
    if (ending != Ending::none) break;
    // Send at once what the sockets take (most of the time all of it): a TraCI call is a round
    // trip, and waiting for the next poll would add to every one.
    bool progressed = false;
    if (!send_some(sumo_fd, to_sumo, progressed)) {
      ending = Ending::sumo_gone;
      break;
    }
    if (!send_some(client_fd, to_client, progressed)) {
      ending = Ending::client_gone;
      break;
    }
    if (progressed) stalled_since = Clock::now();
    const auto now = Clock::now();
    // (A client that stopped reading has usually stopped sending too: say the first.)
    if (!to_client.empty() && now - stalled_since > timeout) {
      ending = Ending::not_reading;
      break;
    }
    if (unanswered == 0 && to_sumo.empty() && !close_sent && now - waited_for_since > timeout) {
      ending = Ending::silent;
      break;
    }
    const bool take_more =
        to_sumo.empty() && local_answer_held.empty() && pending.size() <= kMaxClientMessageBytes;
    const short client_events =
        static_cast<short>((take_more ? POLLIN : 0) | (to_client.empty() ? 0 : POLLOUT));
    const short sumo_events = static_cast<short>(POLLIN | (to_sumo.empty() ? 0 : POLLOUT));
    pollfd p[2] = {{client_fd, client_events, 0}, {sumo_fd, sumo_events, 0}};
    if (::poll(p, 2, 100) <= 0) continue;
    if (p[1].revents & (POLLIN | POLLHUP | POLLERR)) {
      const ssize_t n = ::recv(sumo_fd, buffer, sizeof buffer, MSG_DONTWAIT);
      if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) {
        ending = Ending::sumo_gone;  // after the client's close, or SUMO ended
        break;
      }
      if (n > 0) {
        const std::string_view got(buffer, static_cast<std::size_t>(n));
        unanswered = std::max(0, unanswered - answers.feed(got));
        if (unanswered == 0) waited_for_since = Clock::now();
        if (to_client.empty()) stalled_since = Clock::now();
        to_client.append(got);
        if (unanswered == 0 && !local_answer_held.empty()) {
          to_client += local_answer_held;
          local_answer_held.clear();
        }
        if (to_client.size() > kMaxClientBacklogBytes) {
          ending = Ending::not_reading;
          break;
        }
        if (!send_some(client_fd, to_client, progressed)) {
          ending = Ending::client_gone;
          break;
        }
        if (progressed) stalled_since = Clock::now();
      }
    }
    if ((p[1].revents & POLLOUT) && !send_some(sumo_fd, to_sumo, progressed)) {
      ending = Ending::sumo_gone;
      break;
    }
    if (p[0].revents & POLLOUT) {
      if (!send_some(client_fd, to_client, progressed)) {
        ending = Ending::client_gone;
        break;
      }
      if (progressed) stalled_since = Clock::now();
    }
    if (p[0].revents & (POLLIN | POLLHUP | POLLERR)) {
      const ssize_t n = ::recv(client_fd, buffer, sizeof buffer, MSG_DONTWAIT);
      if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) {
        ending = Ending::client_gone;
      } else if (n > 0) {
        pending.append(buffer, static_cast<std::size_t>(n));
        waited_for_since = Clock::now();
      }
    }
  }
  if (stop_) return;
  if (ending == Ending::sumo_gone) {
    // SUMO's last answers (to the client's close, or before SUMO ended) still go to the client,
    // if it takes them soon.
    const auto end = Clock::now() + std::chrono::seconds(1);
    bool progressed = false;
    while (!to_client.empty() && Clock::now() < end) {
      pollfd p{client_fd, POLLOUT, 0};
      if (::poll(&p, 1, 50) > 0 && !send_some(client_fd, to_client, progressed)) break;
    }
    return;
  }
  if (close_sent) {
    leave_sumo(sumo_fd, std::move(to_sumo));  // SUMO has (or gets) the client's close
    return;
  }
  const char* const goes_on =
      "; the run goes on (its vessels return to their pilots when their lease runs out)";
  if (ending == Ending::client_gone) {
    ++lost_;
    std::fprintf(stderr, "vwsim: TraCI port: %s went away without close()%s\n", client.c_str(),
                 goes_on);
  } else if (ending == Ending::silent) {
    ++timed_out_;
    std::fprintf(stderr,
                 "vwsim: TraCI port: %s sent nothing for %s s while the run waited for it "
                 "(hung or stopped?); it is dropped (traci.client_timeout_s)%s\n",
                 client.c_str(), seconds_text(client_timeout_s_).c_str(), goes_on);
  } else if (ending == Ending::not_reading) {
    ++timed_out_;
    std::fprintf(stderr,
                 "vwsim: TraCI port: %s stopped reading its answers (%zu bytes waiting for "
                 "it, none taken for %s s); it is dropped (traci.client_timeout_s)%s\n",
                 client.c_str(), to_client.size(), seconds_text(client_timeout_s_).c_str(),
                 goes_on);
  }
  ::shutdown(client_fd, SHUT_RDWR);  // a dropped client learns it at once
  // Leave SUMO the way a client does. Before the first step SUMO takes nothing but getVersion
  // and setOrder, so a client gone that early first gets an order of its own.
  to_sumo +=
      (order_set ? "" : set_order_message(kFirstOrderOfReleasedPlaces + ++released_places_)) +
      close_message();
  leave_sumo(sumo_fd, std::move(to_sumo));
}

void TraciProxy::leave_sumo(int sumo_fd, std::string rest) {
  char buffer[65536];
  while (!stop_) {
    pollfd p{sumo_fd, static_cast<short>(POLLIN | (rest.empty() ? 0 : POLLOUT)), 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    bool progressed = false;
    if ((p.revents & POLLOUT) && !send_some(sumo_fd, rest, progressed)) return;
    if (p.revents & (POLLIN | POLLHUP | POLLERR)) {
      const ssize_t n = ::recv(sumo_fd, buffer, sizeof buffer, MSG_DONTWAIT);
      if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) return;
    }
  }
}

}  // namespace vw::coupling
