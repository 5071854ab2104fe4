#pragma once
// The content of each command in a client's well-framed TraCI message (traci_framing.h), checked
// by vwsim's TraCI port before it goes to SUMO (docs/traci.md, "Faults"). SUMO 1.15 trusts a
// command's content: a string length beyond the command, a value cut short, bytes left over
// after what it reads, or a command id it does not know end the whole simulation (measured: it
// quits with "Storage::readChar(): invalid position", or closes every connection after "Wrong
// position in requestMessage"). So every command must have the shape SUMO reads:
// - getVersion, close: nothing; simulationStep: a double; setOrder: an integer; load: a string
//   list; each alone in its message (SUMO sends the answers of a simulationStep's message-mates
//   to the next client, and reads only the first command of a message before the first step);
// - get: variable, object id, and a typed parameter exactly for the variables that take one (of
//   the type they take), nothing else;
// - set: variable, object id, one typed value (none for the two setters that take none);
//   setParameter: a compound of exactly two strings (SUMO ignores the count and reads two);
// - subscribe: begin, end, object id, the variables (each with its parameter as for get);
//   context subscribe: begin, end, object id, domain, range, the variables;
// - subscription filter: its type and what that type takes (lanes: a count and the lane
//   offsets; none, no-opposite, lead/follow: nothing; the others one typed value).
// Typed values are checked down to their last byte (compounds item by item). Whether a value
// makes sense (a vehicle that exists, a speed in range) is SUMO's to answer, with a TraCI error.
#include <optional>
#include <string>
#include <string_view>

namespace vw::coupling {

struct CommandProblem {
  int command_id = 0;
  std::string reason;
};

// The first command of the whole, well-framed `message` (length prefix included) that SUMO
// must not see, and why; nullopt when every command has the shape SUMO reads.
std::optional<CommandProblem> check_client_commands(std::string_view message);

// The port's answer to a message it does not pass on: one TraCI error status for each of its
// commands (a client reads one status a command), saying why.
std::string malformed_message_reply(std::string_view message, const CommandProblem& problem);

}  // namespace vw::coupling
