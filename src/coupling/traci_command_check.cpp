#include "coupling/traci_command_check.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "coupling/traci_framing.h"

namespace vw::coupling {
namespace {

// TraCI value types (SUMO's TraCIConstants).
enum Type : int {
  kLonLat = 0x00,
  kPosition2d = 0x01,
  kLonLatAlt = 0x02,
  kPosition3d = 0x03,
  kRoadMap = 0x04,
  kPolygon = 0x06,
  kUbyte = 0x07,
  kByte = 0x08,
  kInteger = 0x09,
  kDouble = 0x0b,
  kString = 0x0c,
  kStringList = 0x0e,
  kCompound = 0x0f,
  kDoubleList = 0x10,
  kColor = 0x11,
};

constexpr int kCmdLoad = 0x01;
constexpr int kCmdSubscriptionFilter = 0x7e;
// Get, set, variable and context subscription of one domain are these offsets apart; the
// domains are 0xa0..0xaf and 0x24..0x2b (parking area and the later ones) as get commands.
constexpr int kSetOffset = 0x20, kSubscribeOffset = 0x30, kContextOffset = -0x20;
constexpr int kGetVehicle = 0xa4, kGetSimulation = 0xab, kGetEdge = 0xaa, kGetLane = 0xa3,
              kGetTrafficLight = 0xa2, kGetPerson = 0xae, kGetGui = 0xac;
constexpr int kVarDistanceRequest = 0x83;  // its compound ends in an untyped byte
constexpr int kVarParameter = 0x7e;

bool is_get_domain(int id) { return (id >= 0xa0 && id <= 0xaf) || (id >= 0x24 && id <= 0x2b); }

std::string hex(int v) {
  char b[8];
  std::snprintf(b, sizeof b, "0x%02x", v);
  return b;
}

// The parameter a get variable takes in SUMO 1.15 (the type of its typed value), -1 for none.
int get_parameter_type(int get_id, int variable) {
  if (variable == kVarParameter || variable == 0x3e) return kString;  // parameter (with key)
  struct Entry {
    int get_id, variable, type;
  };
  static constexpr Entry kTable[] = {
      {kGetEdge, 0x58, kDouble},  // travel time
      {kGetEdge, 0x59, kDouble},  // effort
      {kGetGui, 0xa4, kString},   // selected
      {kGetLane, 0x37, kString},  // foes
      {kGetPerson, 0xc7, kStringList},    {kGetPerson, 0x54, kInteger},
      {kGetPerson, 0xc0, kInteger},       {kGetPerson, 0xc6, kInteger},
      {kGetSimulation, 0x83, kCompound},  {kGetSimulation, 0x86, kCompound},
      {kGetSimulation, 0x87, kCompound},  {kGetSimulation, 0x82, kCompound},
      {kGetTrafficLight, 0x25, kInteger}, {kGetTrafficLight, 0x2f, kString},
      {kGetTrafficLight, 0x34, kString},  {kGetTrafficLight, 0x32, kCompound},
      {kGetTrafficLight, 0x31, kInteger}, {kGetTrafficLight, 0x30, kInteger},
      {kGetTrafficLight, 0x67, kInteger}, {kGetVehicle, 0x13, kInteger},  // wants to change lane
      {kGetVehicle, 0x83, kCompound},                                     // distance
      {kGetVehicle, 0x59, kCompound},     {kGetVehicle, 0x58, kCompound},
      {kGetVehicle, 0x78, kDouble},                                      // follower
      {kGetVehicle, 0x1c, kCompound},     {kGetVehicle, 0x68, kDouble},  // leader
      {kGetVehicle, 0xbf, kUbyte},                                       // neighbours
      {kGetVehicle, 0x74, kInteger},      {kGetVehicle, 0x1e, kCompound},
      {kGetVehicle, 0x55, kCompound},     {kGetVehicle, 0x1d, kCompound},
      {kGetVehicle, 0x20, kInteger},  // taxi fleet
  };
  for (const Entry& e : kTable)
    if (e.get_id == get_id && e.variable == variable) return e.type;
  return -1;
}

// The setters that take no value: gui.removeView (0x81), vehicle.updateBestLanes (0x6a).
bool set_takes_no_value(int get_id, int variable) {
  return (get_id == kGetGui && variable == 0x81) || (get_id == kGetVehicle && variable == 0x6a);
}

// Reads one command's content, never past its end; the first problem sticks.
class Cursor {
 public:
  explicit Cursor(std::string_view content) : s_(content) {}
  bool ok() const { return problem_.empty(); }
  const std::string& problem() const { return problem_; }
  std::size_t left() const { return s_.size() - at_; }
  bool done() const { return at_ == s_.size(); }
  int peek() const { return at_ < s_.size() ? static_cast<unsigned char>(s_[at_]) : -1; }

  void fail(const std::string& why) {
    if (problem_.empty()) problem_ = why + " at byte " + std::to_string(at_) + " of its content";
  }
  void skip(std::size_t n, const char* what) {
    if (!ok()) return;
    if (n > left()) {
      fail(std::string(what) + " cut short (" + std::to_string(n) + " bytes needed, " +
           std::to_string(left()) + " left)");
      return;
    }
    at_ += n;
  }
  int u8(const char* what) {
    if (!ok()) return -1;
    if (left() < 1) {
      fail(std::string(what) + " missing");
      return -1;
    }
    return static_cast<unsigned char>(s_[at_++]);
  }
  std::uint32_t u32(const char* what) {
    if (!ok()) return 0;
    if (left() < 4) {
      fail(std::string(what) + " cut short");
      return 0;
    }
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(s_[at_++]);
    return v;
  }
  void string(const char* what) {
    const std::uint32_t n = u32(what);
    if (ok() && n > left()) {
      fail(std::string(what) + ": length " + std::to_string(n) + " beyond the command (" +
           std::to_string(left()) + " bytes left)");
      return;
    }
    skip(n, what);
  }
  // A count of items of at least `item_bytes` each, checked against what is left.
  std::uint32_t count(const char* what, std::size_t item_bytes) {
    const std::uint32_t n = u32(what);
    if (ok() && item_bytes > 0 && n > left() / item_bytes)
      fail(std::string(what) + ": " + std::to_string(n) + " items cannot fit in the command");
    return n;
  }

  // One typed value; in a distance request's compound the last item is an untyped byte.
  void typed_value(int depth = 0, bool raw_last_byte = false) {
    const int type = u8("value type");
    if (!ok()) return;
    switch (type) {
      case kUbyte:
      case kByte:
        skip(1, "byte");
        break;
      case kInteger:
        skip(4, "integer");
        break;
      case kDouble:
        skip(8, "double");
        break;
      case kColor:
        skip(4, "colour");
        break;
      case kLonLat:
      case kPosition2d:
        skip(16, "position");
        break;
      case kLonLatAlt:
      case kPosition3d:
        skip(24, "position");
        break;
      case kRoadMap:
        string("road map position's edge");
        skip(8 + 1, "road map position");
        break;
      case kString:
        string("string");
        break;
      case kStringList: {
        const std::uint32_t n = count("string list", 4);
        for (std::uint32_t k = 0; k < n && ok(); ++k) string("string list item");
        break;
      }
      case kDoubleList:
        skip(std::size_t{8} * count("double list", 8), "double list");
        break;
      case kPolygon: {
        std::size_t n = static_cast<std::size_t>(u8("polygon size"));
        if (ok() && n == 0) n = count("polygon size", 16);
        if (ok() && n > left() / 16) fail("polygon: " + std::to_string(n) + " points cannot fit");
        skip(16 * n, "polygon");
        break;
      }
      case kCompound: {
        if (depth >= 8) {
          fail("compounds nested deeper than 8");
          return;
        }
        const std::uint32_t n = count("compound", 1);
        for (std::uint32_t k = 0; k < n && ok(); ++k) {
          if (raw_last_byte && k + 1 == n) {
            skip(1, "distance type");
          } else {
            typed_value(depth + 1);
          }
        }
        break;
      }
      default:
        fail("unknown value type " + hex(type));
    }
  }

 private:
  std::string_view s_;
  std::size_t at_ = 0;
  std::string problem_;
};

void expect_end(Cursor& c) {
  if (c.ok() && !c.done())
    c.fail(std::to_string(c.left()) + " bytes left over after what SUMO reads");
}

// A variable's parameter, as get and subscribe carry it: SUMO reads it as the type the
// variable takes, so another type byte would be read as content.
void parameter(Cursor& c, int get_id, int variable) {
  const int type = get_parameter_type(get_id, variable);
  if (type < 0 || !c.ok()) return;
  const int given = c.peek();
  if (given < 0) {
    c.fail("variable " + hex(variable) + " needs a parameter");
  } else if (given != type) {
    c.fail("variable " + hex(variable) + " takes a parameter of type " + hex(type) + ", not " +
           hex(given));
  } else {
    c.typed_value(0, variable == kVarDistanceRequest && type == kCompound);
  }
}

}  // namespace

std::optional<CommandProblem> check_client_commands(std::string_view message) {
  // SUMO serves the control commands only alone in a message: with several clients it sends the
  // answers of a simulationStep's message-mates to the next client, and before the first step
  // it reads only the first command of a message.
  const std::vector<int> ids = frame_client_message(message).command_ids;
  if (ids.size() > 1) {
    for (const int id : ids) {
      if (id == traci_command::kGetVersion || id == traci_command::kSimulationStep ||
          id == traci_command::kSetOrder || id == traci_command::kClose || id == kCmdLoad)
        return CommandProblem{id, "command " + hex(id) +
                                      " must be alone in its message, not one of " +
                                      std::to_string(ids.size())};
    }
  }
  std::size_t at = 4;
  while (at < message.size()) {
    const std::size_t start = at;
    std::size_t length = static_cast<unsigned char>(message[at]);
    std::size_t header = 1;
    if (length == 0) {
      length = 0;
      for (std::size_t k = 1; k <= 4; ++k)
        length = (length << 8) | static_cast<unsigned char>(message[at + k]);
      header = 5;
    }
    const int id = static_cast<unsigned char>(message[start + header]);
    Cursor c(message.substr(start + header + 1, length - header - 1));
    at = start + length;
    if (id == traci_command::kGetVersion || id == traci_command::kClose) {
      expect_end(c);
    } else if (id == traci_command::kSimulationStep) {
      c.skip(8, "target time");
      expect_end(c);
    } else if (id == traci_command::kSetOrder) {
      c.skip(4, "order");
      expect_end(c);
    } else if (id == kCmdLoad) {
      if (c.u8("value type") != kStringList && c.ok()) c.fail("load takes a string list");
      const std::uint32_t n = c.count("string list", 4);
      for (std::uint32_t k = 0; k < n && c.ok(); ++k) c.string("string list item");
      expect_end(c);
    } else if (id == kCmdSubscriptionFilter) {
      // Lanes: a count and that many untyped lane offsets; none, no opposite, lead/follow:
      // nothing; the others one typed value (a distance, a list of classes or types).
      const int filter = c.u8("filter type");
      if (filter == 0x01) {
        c.skip(static_cast<std::size_t>(std::max(0, c.u8("number of lanes"))), "lanes");
      } else if (c.ok() && filter != 0x00 && filter != 0x02 && filter != 0x05) {
        c.typed_value();
      }
      expect_end(c);
    } else if (is_get_domain(id)) {
      const int variable = c.u8("variable");
      c.string("object id");
      parameter(c, id, variable);
      expect_end(c);
    } else if (is_get_domain(id - kSetOffset)) {
      const int variable = c.u8("variable");
      c.string("object id");
      if (c.ok() && variable == kVarParameter) {
        // setParameter reads a key and a value and ignores the compound's count (measured: a
        // third item ends SUMO), unlike the other compound setters, which check it.
        if (c.u8("value type") != kCompound || c.u32("compound") != 2) {
          c.fail("setParameter takes a compound of 2 strings (key, value)");
        } else {
          for (int k = 0; k < 2 && c.ok(); ++k) {
            if (c.u8("value type") != kString && c.ok())
              c.fail("setParameter's key and value are strings");
            c.string("string");
          }
        }
      } else if (c.ok() && !(c.done() && set_takes_no_value(id - kSetOffset, variable))) {
        c.typed_value();
      }
      expect_end(c);
    } else if (is_get_domain(id - kSubscribeOffset)) {
      c.skip(16, "begin and end time");
      c.string("object id");
      const int n = c.u8("number of variables");
      for (int k = 0; k < n && c.ok(); ++k) parameter(c, id - kSubscribeOffset, c.u8("variable"));
      expect_end(c);
    } else if (is_get_domain(id - kContextOffset)) {
      c.skip(16, "begin and end time");
      c.string("object id");
      c.u8("context domain");
      c.skip(8, "range");
      const int n = c.u8("number of variables");
      c.skip(n < 0 ? 0 : static_cast<std::size_t>(n), "variables");
      expect_end(c);
    } else {
      c.fail("unknown command id");
    }
    if (!c.ok()) return CommandProblem{id, "command " + hex(id) + ": " + c.problem()};
  }
  return std::nullopt;
}

std::string malformed_message_reply(std::string_view message, const CommandProblem& problem) {
  const std::string text = "vwsim's TraCI port: malformed " + problem.reason + "; not sent to SUMO";
  std::string statuses;
  for (const int id : frame_client_message(message).command_ids) statuses += error_status(id, text);
  return whole_message(statuses);
}

}  // namespace vw::coupling
