#include "protocols/ais_bits.h"

#include "protocols/nmea0183.h"

namespace vw::protocols::ais {

void BitWriter::put_unsigned(std::uint64_t value, int width) {
  if (width < 1 || width > 64) throw AisError("AIS: field width must be 1..64");
  if (width < 64 && (value >> width) != 0) {
    throw AisError("AIS: value " + std::to_string(value) + " does not fit " +
                   std::to_string(width) + " bits");
  }
  for (int i = width - 1; i >= 0; --i)
    bits_.push_back(static_cast<std::uint8_t>((value >> i) & 1U));
}

void BitWriter::put_signed(std::int64_t value, int width) {
  if (width < 2 || width > 64) throw AisError("AIS: signed field width must be 2..64");
  if (width < 64) {
    const std::int64_t lo = -(std::int64_t{1} << (width - 1));
    const std::int64_t hi = (std::int64_t{1} << (width - 1)) - 1;
    if (value < lo || value > hi) {
      throw AisError("AIS: value " + std::to_string(value) + " does not fit " +
                     std::to_string(width) + " signed bits");
    }
  }
  const std::uint64_t u = static_cast<std::uint64_t>(value);
  for (int i = width - 1; i >= 0; --i) bits_.push_back(static_cast<std::uint8_t>((u >> i) & 1U));
}

void BitWriter::put_zeros(int width) {
  if (width < 0) throw AisError("AIS: negative spare width");
  bits_.insert(bits_.end(), static_cast<std::size_t>(width), 0);
}

std::optional<unsigned> sixbit_text_code(char c) {
  if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  const auto u = static_cast<unsigned char>(c);
  if (u >= 64 && u <= 95) return u - 64;
  if (u >= 32 && u <= 63) return u;
  return std::nullopt;
}

void BitWriter::put_text(std::string_view text, int chars) {
  if (chars < 0 || text.size() > static_cast<std::size_t>(chars)) {
    throw AisError("AIS: text \"" + std::string(text) + "\" longer than " + std::to_string(chars) +
                   " characters");
  }
  for (char c : text) {
    const auto code = sixbit_text_code(c);
    if (!code)
      throw AisError("AIS: character outside the 6-bit alphabet in \"" + std::string(text) + "\"");
    put_unsigned(*code, 6);
  }
  put_zeros(6 * (chars - static_cast<int>(text.size())));
}

char armour_char(unsigned sixbits) {
  if (sixbits > 63) throw AisError("AIS: armour value above 63");
  return static_cast<char>(sixbits < 40 ? sixbits + 48 : sixbits + 56);
}

Armoured armour(const std::vector<std::uint8_t>& bits) {
  Armoured a;
  const std::size_t n = bits.size();
  a.fill_bits = static_cast<int>((6 - n % 6) % 6);
  a.payload.reserve((n + 5) / 6);
  for (std::size_t i = 0; i < n; i += 6) {
    unsigned v = 0;
    for (std::size_t k = 0; k < 6; ++k) v = (v << 1) | (i + k < n ? bits[i + k] : 0U);
    a.payload += armour_char(v);
  }
  return a;
}

std::vector<std::string> vdm_sentences(const std::vector<std::uint8_t>& bits,
                                       const VdmOptions& options, std::optional<int> sequential_id,
                                       std::optional<int> sequential_id_single) {
  if (options.max_payload_chars < 1) throw AisError("AIS: max_payload_chars must be positive");
  const std::string_view channels = "AB12";
  if (options.channel != '\0' && channels.find(options.channel) == std::string_view::npos) {
    throw AisError("AIS: channel must be A, B, 1, 2 or empty");
  }
  const Armoured a = armour(bits);
  const std::size_t per = static_cast<std::size_t>(options.max_payload_chars);
  const std::size_t count = a.payload.empty() ? 1 : (a.payload.size() + per - 1) / per;
  if (count > 9) throw AisError("AIS: message needs more than 9 fragments");
  std::optional<int> seq = count > 1 ? sequential_id : sequential_id_single;
  if (count > 1 && !seq) throw AisError("AIS: multi-fragment message needs a sequential id");
  if (seq && (*seq < 0 || *seq > 9)) throw AisError("AIS: sequential id must be 0..9");
  const std::string formatter = options.own_ship ? "VDO" : "VDM";
  std::vector<std::string> out;
  for (std::size_t i = 0; i < count; ++i) {
    const bool last = i + 1 == count;
    std::vector<std::string> f = {std::to_string(count),
                                  std::to_string(i + 1),
                                  seq ? std::to_string(*seq) : std::string(),
                                  options.channel ? std::string(1, options.channel) : std::string(),
                                  a.payload.substr(i * per, per),
                                  std::to_string(last ? a.fill_bits : 0)};
    try {
      out.push_back(nmea::build_sentence(options.talker, formatter, f, '!'));
    } catch (const nmea::NmeaError& e) {
      throw AisError(std::string("AIS: ") + e.what());
    }
  }
  return out;
}

std::vector<std::string> VdmEncoder::encode(const std::vector<std::uint8_t>& bits) {
  const std::size_t chars = (bits.size() + 5) / 6;
  const bool multi = chars > static_cast<std::size_t>(options_.max_payload_chars);
  std::optional<int> seq;
  if (multi) {
    seq = next_sequential_id_;
    next_sequential_id_ = (next_sequential_id_ + 1) % 10;
  }
  return vdm_sentences(bits, options_, seq);
}

}  // namespace vw::protocols::ais
