#include "web/ais_log_reader.h"

#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "core/strict_number.h"

namespace vw::web {
namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(text);
  while (std::getline(in, field, separator)) out.push_back(field);
  if (!text.empty() && text.back() == separator) out.emplace_back();
  return out;
}

// XOR of the characters between the start mark and '*', compared with the two hex digits after.
bool checksum_matches(const std::string& body, const std::string& hex) {
  if (hex.size() != 2) return false;
  unsigned sum = 0;
  for (char c : body) sum ^= static_cast<unsigned char>(c);
  unsigned given = 0;
  for (char c : hex) {
    given <<= 4;
    if (c >= '0' && c <= '9') {
      given |= static_cast<unsigned>(c - '0');
    } else if (c >= 'A' && c <= 'F') {
      given |= static_cast<unsigned>(c - 'A' + 10);
    } else if (c >= 'a' && c <= 'f') {
      given |= static_cast<unsigned>(c - 'a' + 10);
    } else {
      return false;
    }
  }
  return given == sum;
}

struct TaggedSentence {
  std::string station;
  double rx_utc_s = 0.0;
  bool own = false;
  int fragments = 1, fragment = 1;
  std::string sequence;
  std::string payload;
  int fill_bits = 0;
};

// One line, or the reason it is not a tagged AIS sentence.
TaggedSentence parse_line(const std::string& line) {
  if (line.size() < 2 || line[0] != '\\') throw std::runtime_error("no tag block (\\s:…,c:…*hh\\)");
  const std::size_t tag_end = line.find('\\', 1);
  if (tag_end == std::string::npos) throw std::runtime_error("the tag block is not closed by \\");
  const std::string tag = line.substr(1, tag_end - 1);
  const std::size_t tag_star = tag.rfind('*');
  if (tag_star == std::string::npos ||
      !checksum_matches(tag.substr(0, tag_star), tag.substr(tag_star + 1)))
    throw std::runtime_error("the tag block's checksum does not match");
  TaggedSentence out;
  bool have_time = false;
  for (const std::string& field : split(tag.substr(0, tag_star), ',')) {
    if (field.rfind("s:", 0) == 0) out.station = field.substr(2);
    if (field.rfind("c:", 0) == 0) {
      const auto t = core::parse_strict_number(field.substr(2));
      if (!t) throw std::runtime_error("c:" + field.substr(2) + " is not a number of seconds");
      out.rx_utc_s = *t;
      have_time = true;
    }
  }
  if (out.station.empty() || !have_time)
    throw std::runtime_error("the tag block lacks s: (station) or c: (time)");
  const std::string sentence = line.substr(tag_end + 1);
  const std::size_t star = sentence.rfind('*');
  if (sentence.size() < 7 || sentence[0] != '!' || star == std::string::npos)
    throw std::runtime_error("no !AIVDM or !AIVDO sentence after the tag block");
  if (!checksum_matches(sentence.substr(1, star - 1), sentence.substr(star + 1)))
    throw std::runtime_error("the sentence's checksum does not match");
  const std::vector<std::string> f = split(sentence.substr(1, star - 1), ',');
  if (f.size() != 7 || f[0].size() != 5 || (f[0].substr(2) != "VDM" && f[0].substr(2) != "VDO"))
    throw std::runtime_error("not a VDM or VDO sentence of 7 fields");
  out.own = f[0].substr(2) == "VDO";
  const auto count = core::parse_strict_number(f[1]);
  const auto number = core::parse_strict_number(f[2]);
  const auto fill = core::parse_strict_number(f[6]);
  if (!count || !number || !fill || *count < 1 || *count > 9 || *number < 1 || *number > *count ||
      *fill < 0 || *fill > 5)
    throw std::runtime_error("bad fragment count, fragment number or fill bits");
  out.fragments = static_cast<int>(*count);
  out.fragment = static_cast<int>(*number);
  out.sequence = f[3];
  out.payload = f[5];
  out.fill_bits = static_cast<int>(*fill);
  return out;
}

std::string first_line(std::ifstream& in) {
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return line;
}

}  // namespace

bool dearmour(const std::string& payload, int fill_bits, std::vector<std::uint8_t>& bits) {
  for (char c : payload) {
    int v = static_cast<unsigned char>(c) - 48;
    if (v > 40) v -= 8;
    if (v < 0 || v > 63 || (c > 'W' && c < '`')) return false;
    for (int b = 5; b >= 0; --b) bits.push_back(static_cast<std::uint8_t>((v >> b) & 1));
  }
  if (static_cast<int>(bits.size()) < fill_bits) return false;
  bits.resize(bits.size() - static_cast<std::size_t>(fill_bits));
  return true;
}

bool looks_like_ais_log(const std::string& path) {
  std::ifstream in(path);
  if (!in) return false;
  try {
    parse_line(first_line(in));
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

AisLog read_ais_log(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  AisLog log;
  log.file = path;
  std::string line;
  long line_number = 0;
  std::optional<TaggedSentence> open;  // the first fragments of a message
  std::vector<std::uint8_t> bits;
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(path + ": line " + std::to_string(line_number) + ": " + what +
                             " (not a receiver's AIS log as vwsim writes it, docs/ais.md)");
  };
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    TaggedSentence s;
    try {
      s = parse_line(line);
    } catch (const std::exception& e) {
      fail(e.what());
    }
    if (log.station.empty()) log.station = s.station;
    if (s.station != log.station)
      fail("station " + s.station + ", the lines before are " + log.station + "'s");
    if (s.fragment == 1) {
      if (open) fail("a new message before the last fragment of the one before");
      bits.clear();
    } else if (!open || open->fragments != s.fragments || open->sequence != s.sequence ||
               open->fragment + 1 != s.fragment) {
      fail("fragment " + std::to_string(s.fragment) + " of " + std::to_string(s.fragments) +
           " out of order");
    }
    // Fill bits count only in the last fragment.
    if (!dearmour(s.payload, s.fragment == s.fragments ? s.fill_bits : 0, bits))
      fail("a payload character outside the six-bit armour");
    if (s.fragment < s.fragments) {
      open = s;
      continue;
    }
    open.reset();
    log.messages.push_back({s.rx_utc_s, s.own, bits});
  }
  if (open) {
    throw std::runtime_error(path + ": ends within a message (fragment " +
                             std::to_string(open->fragment) + " of " +
                             std::to_string(open->fragments) + ")");
  }
  return log;
}

}  // namespace vw::web
