#include "protocols/nmea_arpa.h"

namespace vw::protocols::nmea {

namespace {

void check_target_number(int n, const char* sentence) {
  if (n < 0 || n > 99)
    throw NmeaError(std::string(sentence) + ": target number must be within 0…99, got " +
                    std::to_string(n));
}

}  // namespace

std::string encode_ttm(const TtmData& d, std::string_view talker, const NmeaFormat& fmt) {
  check_target_number(d.target_number, "TTM");
  if (d.acquisition != 'A' && d.acquisition != 'M' && d.acquisition != 'R')
    throw NmeaError("TTM: acquisition must be A, M or R");
  SentenceBuffer out;
  SentenceWriter w(out, talker, "TTM");
  w.integer(d.target_number, 2)
      .fixed(d.distance_nm, 2)
      .angle(d.bearing_true_deg, fmt.angle_decimals)
      .character('T')
      .fixed(d.speed_kn, fmt.speed_decimals)
      .angle(d.course_true_deg, fmt.angle_decimals)
      .character('T')
      .fixed(d.cpa_nm, 2)
      .fixed(d.tcpa_min, 1)
      .character('N')
      .text(escape_text(d.name))
      .character(static_cast<char>(d.status));
  if (d.reference_target) {
    w.character('R');
  } else {
    w.empty();
  }
  w.time_hhmmss(d.utc_s, fmt.time_decimals).character(d.acquisition);
  return std::string(w.finish());
}

std::string encode_tll(const TllData& d, std::string_view talker, const NmeaFormat& fmt) {
  check_target_number(d.target_number, "TLL");
  SentenceBuffer out;
  SentenceWriter w(out, talker, "TLL");
  w.integer(d.target_number, 2)
      .position(d.position, fmt.minute_decimals)
      .text(escape_text(d.name))
      .time_hhmmss(d.utc_s, fmt.time_decimals)
      .character(static_cast<char>(d.status));
  if (d.reference_target) {
    w.character('R');
  } else {
    w.empty();
  }
  return std::string(w.finish());
}

}  // namespace vw::protocols::nmea
