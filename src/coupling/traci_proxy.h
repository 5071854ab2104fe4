#pragma once
// The TraCI port external clients connect to, in front of SUMO's own (docs/traci.md). It passes
// every byte through, except a vehicle.setParameter on a "vw." key that the simulation rejects
// (an unknown key, a value out of range): that command never reaches SUMO and the client gets a
// TraCI error naming the key, the value and the allowed range, as from any other bad command.
// A message with several commands is passed through unchecked (the standard clients send one
// command a message; the order then still gets its vw.error reply from the run).
#include <atomic>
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
  // Listens on 127.0.0.1:listen_port and forwards each client to SUMO at 127.0.0.1:sumo_port.
  // Throws BackendError when the port cannot be bound.
  TraciProxy(int listen_port, int sumo_port, ParameterCheck check);
  ~TraciProxy();
  TraciProxy(const TraciProxy&) = delete;
  TraciProxy& operator=(const TraciProxy&) = delete;

  long rejected_commands() const { return rejected_; }

 private:
  void accept_clients();
  void relay(int client_fd);

  int listen_fd_ = -1;
  int sumo_port_;
  ParameterCheck check_;
  std::atomic<bool> stop_{false};
  std::atomic<long> rejected_{0};
  std::mutex threads_mutex_;
  std::vector<std::thread> relays_;
  std::thread acceptor_;
};

// A TCP port on 127.0.0.1 that nothing listens on right now (for SUMO behind the proxy).
int free_local_port();

// The pieces of a TraCI message, for the proxy and its tests. A message is a 4-byte big-endian
// length (itself included) and commands; a command is a length byte (0: a 4-byte length
// follows), an id and its content.
struct SetParameterCommand {
  std::string object_id, key, value;
};
// The one command of a message, if it is a vehicle.setParameter (0xc4, variable 0x7e).
std::optional<SetParameterCommand> parse_vehicle_set_parameter(const std::string& message);
// A whole message carrying one error status for command `command_id`.
std::string error_status_message(int command_id, const std::string& description);

}  // namespace vw::coupling
