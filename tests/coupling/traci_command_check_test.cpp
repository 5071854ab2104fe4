#include "coupling/traci_command_check.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "coupling/traci_framing.h"

using namespace vw::coupling;

namespace {

std::string u32(std::uint32_t v) {
  std::string out;
  for (int shift = 24; shift >= 0; shift -= 8)
    out.push_back(static_cast<char>((v >> shift) & 0xff));
  return out;
}
std::string text(const std::string& s) { return u32(static_cast<std::uint32_t>(s.size())) + s; }
std::string byte(int b) { return std::string(1, static_cast<char>(b)); }
std::string typed_string(const std::string& s) { return byte(0x0c) + text(s); }
std::string typed_double() { return byte(0x0b) + std::string(8, '\0'); }
std::string typed_int() { return byte(0x09) + u32(7); }

// One message of one command, as the standard clients send it.
std::string message(int id, const std::string& content) {
  std::string command;
  if (content.size() + 2 < 256) {
    command = byte(static_cast<int>(content.size() + 2)) + byte(id) + content;
  } else {
    command = byte(0) + u32(static_cast<std::uint32_t>(content.size() + 6)) + byte(id) + content;
  }
  return whole_message(command);
}

std::string problem_of(const std::string& m) {
  const auto p = check_client_commands(m);
  return p ? p->reason : "";
}

}  // namespace

TEST(TraciCommandCheck, PassesWhatTheStandardClientsSend) {
  const std::string ok[] = {
      message(0x00, ""),                                                      // getVersion
      message(0x02, std::string(8, '\0')),                                    // simulationStep(0)
      message(0x03, u32(2)),                                                  // setOrder(2)
      message(0x7f, ""),                                                      // close
      message(0xa4, byte(0x00) + text("")),                                   // vehicle.getIDList
      message(0xa4, byte(0x7e) + text("v1") + typed_string("vw.rot_degps")),  // getParameter
      message(0xa4, byte(0x68) + text("v1") + typed_double()),                // getLeader(dist)
      message(0xab, byte(0x66) + text("")),                                   // simulation.getTime
      message(0xc4, byte(0x40) + text("v1") + typed_double()),                // setSpeed
      message(0xc4, byte(0x7e) + text("v1") + byte(0x0f) + u32(2) + typed_string("vw.control") +
                        typed_string("external")),  // setParameter
      message(0xc4, byte(0x6a) + text("v1")),       // updateBestLanes: no value
      // vehicle.getDrivingDistance2D: a compound ending in an untyped byte.
      message(0xa4, byte(0x83) + text("v1") + byte(0x0f) + u32(2) + byte(0x01) +
                        std::string(16, '\0') + byte(0x01)),
      // vehicle.subscribe(v1, [speed, parameter "vw.rot_degps"])
      message(0xd4, std::string(16, '\0') + text("v1") + byte(2) + byte(0x40) + byte(0x7e) +
                        typed_string("vw.rot_degps")),
      // vehicle.subscribeContext(v1, vehicle domain, 100 m, [speed])
      message(0x84, std::string(16, '\0') + text("v1") + byte(0xa4) + std::string(8, '\0') +
                        byte(1) + byte(0x40)),
      message(0x7e, byte(0x01) + byte(2) + byte(0) + byte(255)),  // addSubscriptionFilterLanes
      message(0x7e, byte(0x03) + typed_double()),                 // ...DownstreamDistance
      message(0x7e, byte(0x02)),                                  // ...NoOpposite
      message(0xc8, byte(0x06) + text("p") + byte(0x06) + byte(2) + std::string(32, '\0')),
      message(0xc4, byte(0x80) + text("v1") + byte(0x0f) + u32(1) + byte(0x0e) + u32(2) +
                        text("a") + text(std::string(300, 'b'))),  // 4-byte command length
  };
  for (const std::string& m : ok) {
    ASSERT_EQ(frame_client_message(m).verdict, FramedMessage::Verdict::whole);
    EXPECT_EQ(problem_of(m), "") << "message of " << m.size() << " bytes";
  }
}

TEST(TraciCommandCheck, RefusesWhatWouldEndSumo) {
  struct Case {
    std::string message, says;
  };
  const Case bad[] = {
      {message(0x60, ""), "unknown command id"},
      {message(0x02, u32(0)), "target time cut short"},
      {message(0x02, ""), "target time cut short"},
      {message(0x03, ""), "order cut short"},
      {message(0x00, "x"), "1 bytes left over"},
      {message(0xa4, ""), "variable missing"},
      {message(0xa4, byte(0x00) + u32(10)), "length 10 beyond the command"},
      {message(0xa4, byte(0x00) + u32(1000)), "length 1000 beyond the command"},
      {message(0xa4, byte(0x00) + text("") + typed_int()), "5 bytes left over"},
      {message(0xa4, byte(0x7e) + text("v1")), "needs a parameter"},
      {message(0xa4, byte(0x7e) + text("v1") + typed_int()), "type 0x0c, not 0x09"},
      {message(0xa4, byte(0x7e) + text("v1") + byte(0x0c) + u32(50) + "ab"), "beyond the command"},
      {message(0xc4, byte(0x40) + text("v1")), "value type missing"},
      {message(0xc4, byte(0x40) + text("v1") + typed_double() + "x"), "1 bytes left over"},
      {message(0xc4, byte(0x40) + text("v1") + byte(0x42) + "abcd"), "unknown value type 0x42"},
      {message(0xc4, byte(0x7e) + text("v1") + byte(0x0f) + u32(2) + typed_string("k")),
       "value type missing"},
      {message(0xc4, byte(0x40) + text("v1") + byte(0x0f) + u32(0x7fffffff)), "cannot fit"},
      {message(0xc4, byte(0x7e) + text("v1") + byte(0x0f) + u32(3) + typed_string("k") +
                         typed_string("v") + typed_string("w")),
       "compound of 2 strings"},
      {message(0xd4, std::string(16, '\0') + text("v1") + byte(1) + byte(0x7e)),
       "needs a parameter"},
      {message(0xd4, std::string(16, '\0') + text("v1")), "number of variables missing"},
      {whole_message(byte(7) + byte(0xa4) + byte(0x00) + u32(0) + byte(10) + byte(0x02) +
                     std::string(8, '\0')),
       "command 0x02 must be alone in its message, not one of 2"},
  };
  for (const Case& c : bad) {
    ASSERT_EQ(frame_client_message(c.message).verdict, FramedMessage::Verdict::whole);
    const std::string problem = problem_of(c.message);
    EXPECT_NE(problem.find(c.says), std::string::npos) << "got: \"" << problem << "\"";
  }
}

TEST(TraciCommandCheck, AnswersEachCommandOfARefusedMessageWithAnError) {
  const std::string two =
      whole_message(byte(7) + byte(0xa4) + byte(0x00) + u32(0) + byte(3) + byte(0x60) + "x");
  const auto problem = check_client_commands(two);
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(problem->command_id, 0x60);
  const std::string reply = malformed_message_reply(two, *problem);
  ASSERT_EQ(frame_client_message(reply).verdict, FramedMessage::Verdict::whole);
  // Two statuses: for vehicle.getIDList (0xa4) and the unknown 0x60, each an error (0xff).
  const auto ids = frame_client_message(reply).command_ids;
  EXPECT_EQ(ids, (std::vector<int>{0xa4, 0x60}));
  EXPECT_NE(reply.find("malformed command 0x60: unknown command id"), std::string::npos);
  EXPECT_EQ(static_cast<unsigned char>(reply[6]), 0xff);
}
