#include "coupling/traci_framing.h"

#include <algorithm>
#include <cstdint>

namespace vw::coupling {
namespace {

std::uint32_t read_u32(std::string_view s, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(s[at + k]);
  return v;
}

void put_u32(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8)
    out.push_back(static_cast<char>((v >> shift) & 0xff));
}

FramedMessage refuse(std::string reason) {
  FramedMessage m;
  m.verdict = FramedMessage::Verdict::not_traci;
  m.reason = std::move(reason);
  return m;
}

// The smallest message: the length and one command of a length byte and an id.
constexpr std::size_t kMinMessageBytes = 4 + 2;

}  // namespace

FramedMessage frame_client_message(std::string_view bytes) {
  if (bytes.size() < 4) return {};
  const std::uint32_t length = read_u32(bytes, 0);
  if (length < kMinMessageBytes)
    return refuse("length prefix " + std::to_string(length) + " is below the smallest message (" +
                  std::to_string(kMinMessageBytes) + " bytes)");
  if (length > kMaxClientMessageBytes)
    return refuse("length prefix " + std::to_string(length) + " is above the limit of " +
                  std::to_string(kMaxClientMessageBytes) + " bytes");
  if (bytes.size() < length) return {};
  FramedMessage m;
  std::size_t at = 4;
  while (at < length) {
    const std::size_t start = at;
    std::size_t command_length = static_cast<unsigned char>(bytes[at]);
    std::size_t header = 1;
    if (command_length == 0) {
      if (at + 5 > length)
        return refuse("command at byte " + std::to_string(start) + ": its 4-byte length runs " +
                      "past the message's end");
      command_length = read_u32(bytes, at + 1);
      header = 5;
    }
    if (command_length < header + 1)
      return refuse("command at byte " + std::to_string(start) + ": length " +
                    std::to_string(command_length) + " leaves no room for its id");
    if (command_length > length - start)
      return refuse("command at byte " + std::to_string(start) + ": length " +
                    std::to_string(command_length) + " runs past the message's end (" +
                    std::to_string(length) + " bytes)");
    m.command_ids.push_back(static_cast<unsigned char>(bytes[start + header]));
    at = start + command_length;
  }
  m.verdict = FramedMessage::Verdict::whole;
  m.length = length;
  return m;
}

int MessageCounter::feed(std::string_view bytes) {
  int completed = 0;
  std::size_t at = 0;
  while (at < bytes.size()) {
    if (left_ > 0) {
      const std::size_t take = std::min(left_, bytes.size() - at);
      left_ -= take;
      at += take;
      if (left_ == 0) ++completed;
      continue;
    }
    header_[header_bytes_++] = static_cast<unsigned char>(bytes[at++]);
    if (header_bytes_ < 4) continue;
    header_bytes_ = 0;
    std::uint32_t length = 0;
    for (const unsigned char b : header_) length = (length << 8) | b;
    left_ = length > 4 ? length - 4 : 0;
    if (left_ == 0) ++completed;
  }
  return completed;
}

bool is_first_message_command(int command_id) {
  return command_id == traci_command::kGetVersion || command_id == traci_command::kSetOrder;
}

std::string error_status(int command_id, const std::string& description) {
  constexpr int kResultError = 0xff;
  const std::string text = description.substr(0, 240);
  std::string status;
  status.push_back(static_cast<char>(1 + 1 + 1 + 4 + text.size()));
  status.push_back(static_cast<char>(command_id));
  status.push_back(static_cast<char>(kResultError));
  put_u32(status, static_cast<std::uint32_t>(text.size()));
  return status + text;
}

std::string whole_message(const std::string& content) {
  std::string m;
  put_u32(m, static_cast<std::uint32_t>(4 + content.size()));
  return m + content;
}

std::string set_order_message(int order) {
  std::string m;
  put_u32(m, 4 + 1 + 1 + 4);
  m.push_back(static_cast<char>(1 + 1 + 4));
  m.push_back(static_cast<char>(traci_command::kSetOrder));
  put_u32(m, static_cast<std::uint32_t>(order));
  return m;
}

std::string close_message() {
  std::string m;
  put_u32(m, 4 + 1 + 1);
  m.push_back(static_cast<char>(1 + 1));
  m.push_back(static_cast<char>(traci_command::kClose));
  return m;
}

}  // namespace vw::coupling
