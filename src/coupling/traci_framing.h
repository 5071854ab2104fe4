#pragma once
// The framing of TraCI messages a client sends, checked by vwsim's TraCI port before anything
// reaches SUMO (docs/traci.md, "Faults"). A message is a 4-byte big-endian length (itself
// included) followed by commands; a command is a length byte (itself and the id included; 0: a
// 4-byte length follows, counting the 0 byte and itself too), an id and its content. The
// commands must fill the message exactly. SUMO trusts these lengths (a length prefix of 2 makes
// it abort), so a connection whose bytes do not frame this way is refused.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace vw::coupling {

// The largest message a client may send: far above any standard client's (a vehicle.add with a
// long route, a polygon of thousands of points) and small enough to buffer per client.
inline constexpr std::size_t kMaxClientMessageBytes = 8u << 20;  // 8 MiB

namespace traci_command {
inline constexpr int kGetVersion = 0x00;
inline constexpr int kSimulationStep = 0x02;
inline constexpr int kSetOrder = 0x03;
inline constexpr int kClose = 0x7f;
}  // namespace traci_command

struct FramedMessage {
  enum class Verdict {
    incomplete,  // more bytes needed
    whole,       // one whole, well-framed message at the front of the bytes
    not_traci,   // the bytes cannot be a TraCI message (see reason)
  };
  Verdict verdict = Verdict::incomplete;
  std::size_t length = 0;        // whole: the message's bytes
  std::vector<int> command_ids;  // whole: its commands' ids, in order
  std::string reason;            // not_traci: what is wrong, for the log
};

// Checks the message at the front of `bytes` (a client's stream, possibly with more after it).
FramedMessage frame_client_message(std::string_view bytes);

// Whether a multi-client SUMO takes this command before the client's setOrder (SUMO 1.15:
// getVersion and setOrder only; anything else ends SUMO).
bool is_first_message_command(int command_id);

// Counts the whole messages in a stream of SUMO's answers (each a 4-byte length, itself
// included, and its content), fed in pieces as they arrive. SUMO answers every message of a
// client with exactly one message: the port knows from it whether SUMO waits for the client.
class MessageCounter {
 public:
  // The number of messages that `bytes` completes.
  int feed(std::string_view bytes);

 private:
  unsigned char header_[4] = {};
  std::size_t header_bytes_ = 0;
  std::size_t left_ = 0;  // content bytes of the current message still to come
};

// One command's error status (as SUMO answers a command it refuses), and a whole message of
// such statuses. Clients read a status's length as one byte: the description is cut to fit.
std::string error_status(int command_id, const std::string& description);
std::string whole_message(const std::string& content);

// Whole messages vwsim sends in place of a client that is gone.
std::string set_order_message(int order);
std::string close_message();

}  // namespace vw::coupling
