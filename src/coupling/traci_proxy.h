#pragma once
// The TraCI port external clients connect to, in front of SUMO's own (docs/traci.md). It passes
// every well-framed message through, except a vehicle.setParameter on a "vw." key that the
// simulation rejects (an unknown key, a value out of range): that command never reaches SUMO and
// the client gets a TraCI error naming the key, the value and the allowed range, as from any
// other bad command. A message with several commands is passed through unchecked (the standard
// clients send one command a message; the order then still gets its vw.error reply from the run).
//
// Faults (docs/traci.md, "Faults"): SUMO takes a fixed number of clients and ends on any socket
// error or malformed message, so the port stands between them.
// - A connection becomes a client only with a well-framed first message that SUMO accepts before
//   setOrder (getVersion, setOrder); then it takes one of the `places` and is relayed to SUMO.
//   Bytes that are not TraCI (traci_framing.h), silence for kFirstMessageTimeoutS, a close
//   before a whole message, or no place left: the connection is refused (closed, counted;
//   with no place left the client first gets a TraCI error saying so). SUMO never sees it.
// - A client that goes away without close() (killed, reset, network gone), or sends bytes that
//   are not TraCI later on: the port closes its SUMO connection the proper way (setOrder if it
//   had not, then close), so SUMO and the other clients go on. Counted as lost (or refused).
// - A client the run waits for that sends nothing for `client_timeout_s` (hung, stopped with
//   SIGSTOP, silent after getVersion), or that takes none of the port's answers for that long
//   (it stopped reading) or lets more than kMaxClientBacklogBytes of them pile up: dropped the
//   same way, counted as timed out. The run waits for a client when SUMO has answered all its
//   messages: SUMO answers each message with one, and in lock step reads the client's next one.
//   Writes to a client never block: answers wait in a bounded buffer of the port's.
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "coupling/traffic_backend.h"

namespace vw::coupling {

class TraciProxy {
 public:
  // A connection that has sent no whole TraCI message in this time is refused.
  static constexpr double kFirstMessageTimeoutS = 30.0;
  // Connections still to send their first message; more are refused at once.
  static constexpr int kMaxWaitingConnections = 16;
  // SUMO's answers a client has not taken yet, beyond its socket's buffers: far above one
  // step's answers to a client subscribed to every vessel, and bounded per client.
  static constexpr std::size_t kMaxClientBacklogBytes = 64u << 20;  // 64 MiB

  // Listens on 127.0.0.1:listen_port and relays up to `places` clients to SUMO at
  // 127.0.0.1:sumo_port; drops a client the run has waited for `client_timeout_s`. Throws
  // BackendError when the port cannot be bound.
  TraciProxy(int listen_port, int sumo_port, int places, ParameterCheck check,
             double client_timeout_s);
  ~TraciProxy();
  TraciProxy(const TraciProxy&) = delete;
  TraciProxy& operator=(const TraciProxy&) = delete;

  long rejected_commands() const { return rejected_; }
  TraciPortCounters counters() const;
  // Waits until every place is taken, `keep_waiting` says no, or the deadline passes; returns
  // the number of places taken.
  int wait_for_clients(std::chrono::steady_clock::time_point deadline,
                       const std::function<bool()>& keep_waiting) const;

 private:
  void accept_clients();
  // `client` names the connection in every message about it ("client 3 (127.0.0.1:40512)"),
  // so that a user running several clients knows which one was refused or dropped.
  void serve(int client_fd, const std::string& client);
  // Reads until the client's first whole message is at the front of `pending` (true), or
  // refuses the connection (false).
  bool receive_first_message(int client_fd, const std::string& client, std::string& pending);
  int connect_to_sumo();
  void relay(int client_fd, int sumo_fd, const std::string& client, std::string pending);
  // Sends `rest` (whole messages) to SUMO while reading (and dropping) its answers to a client
  // that is gone, until SUMO closes that connection.
  void leave_sumo(int sumo_fd, std::string rest);
  void refuse(const std::string& client, const std::string& why);

  int listen_fd_ = -1;
  int sumo_port_;
  int places_;
  ParameterCheck check_;
  double client_timeout_s_;
  std::atomic<bool> stop_{false};
  std::atomic<long> rejected_{0};
  std::atomic<int> places_taken_{0};
  std::atomic<int> waiting_connections_{0};
  std::atomic<long> lost_{0};
  std::atomic<long> refused_{0};
  std::atomic<long> timed_out_{0};
  std::atomic<long> malformed_{0};
  // setOrder values for clients gone before their own: far above the orders clients choose.
  static constexpr int kFirstOrderOfReleasedPlaces = 1000000;
  std::atomic<int> released_places_{0};
  long connections_accepted_ = 0;  // the acceptor thread's own count, for the clients' names
  std::mutex threads_mutex_;
  std::vector<std::thread> relays_;
  std::thread acceptor_;
};

// A TCP port on 127.0.0.1 that nothing listens on right now (for SUMO behind the proxy).
int free_local_port();

// The pieces of a TraCI message, for the proxy and its tests (framing: traci_framing.h).
struct SetParameterCommand {
  std::string object_id, key, value;
};
// The one command of a message, if it is a vehicle.setParameter (0xc4, variable 0x7e).
std::optional<SetParameterCommand> parse_vehicle_set_parameter(const std::string& message);
// A whole message carrying one error status for command `command_id`.
std::string error_status_message(int command_id, const std::string& description);

}  // namespace vw::coupling
