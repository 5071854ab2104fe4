#pragma once
// AIS (ITU-R M.1371) binary payloads and their NMEA encapsulation (IEC 61162-1 VDM/VDO):
// an MSB-first bit writer, the 6-bit text alphabet, the 6-bit ASCII armour with fill bits and
// the fragmentation of a payload into "!AIVDM"/"!AIVDO" sentences of at most 82 characters.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace vw::protocols::ais {

// A value that does not fit its field, a bad character, a bad fragmentation parameter.
class AisError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Appends fields most significant bit first, as M.1371 transmits them.
class BitWriter {
 public:
  // Unsigned field of `width` bits (1..64). Throws AisError if value does not fit.
  void put_unsigned(std::uint64_t value, int width);
  // Two's complement field of `width` bits (2..64). Throws AisError if value does not fit.
  void put_signed(std::int64_t value, int width);
  void put_bool(bool value) { put_unsigned(value ? 1 : 0, 1); }
  // Text in the AIS 6-bit alphabet, exactly `chars` characters: shorter text is padded with
  // '@' (code 0, "no character"), longer text throws. Lower case is upper-cased; characters
  // outside the alphabet (ASCII 32..95) throw.
  void put_text(std::string_view text, int chars);
  // Appends `width` zero bits (spare fields).
  void put_spare(int width) { put_zeros(width); }

  std::size_t size() const { return bits_.size(); }
  const std::vector<std::uint8_t>& bits() const { return bits_; }  // one bit per element

 private:
  void put_zeros(int width);
  std::vector<std::uint8_t> bits_;
};

// The 6-bit code of an ASCII character of the AIS text alphabet ('@' = 0 … '_' = 31,
// ' ' = 32 … '?' = 63), or nullopt if the character is not in the alphabet.
std::optional<unsigned> sixbit_text_code(char c);

// The payload armour: each 6 bits become one character (values 0..39 -> '0'..'W', 40..63 ->
// '`'..'w'); the last group is padded with `fill_bits` zero bits (0..5).
struct Armoured {
  std::string payload;
  int fill_bits = 0;
};
char armour_char(unsigned sixbits);
Armoured armour(const std::vector<std::uint8_t>& bits);

// Fragmentation into VDM (other ships, "!AIVDM") or VDO (own ship, "!AIVDO") sentences.
struct VdmOptions {
  bool own_ship = false;  // VDO instead of VDM
  char channel = 'A';     // 'A', 'B' (also '1', '2'), or '\0' for an empty field
  std::string talker = "AI";
  // Payload characters per fragment. 60 keeps every fragment within 82 characters; real
  // transponders use the same split (gpsd's sample: 60 + 11 characters for a type 5).
  int max_payload_chars = 60;
};

// Produces the sentences of one message. Multi-fragment messages carry sequential_id (0..9);
// single-fragment messages leave the field empty unless sequential_id_single is given.
std::vector<std::string> vdm_sentences(const std::vector<std::uint8_t>& bits,
                                       const VdmOptions& options, std::optional<int> sequential_id,
                                       std::optional<int> sequential_id_single = std::nullopt);

// Hands out sequential message ids 0..9 for multi-fragment messages, one sender at a time.
class VdmEncoder {
 public:
  explicit VdmEncoder(VdmOptions options = {}) : options_(std::move(options)) {}
  std::vector<std::string> encode(const std::vector<std::uint8_t>& bits);
  const VdmOptions& options() const { return options_; }
  void set_channel(char channel) { options_.channel = channel; }

 private:
  VdmOptions options_;
  int next_sequential_id_ = 0;
};

}  // namespace vw::protocols::ais
