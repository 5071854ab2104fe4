#pragma once
// NMEA 0183 (IEC 61162-1) sentence encoders and the IEC 61162-450 UDP datagram wrapper.
// Pure functions: plain structs in, sentence strings (with "*hh" checksum and CRLF) out, either
// as std::string or written into a reusable SentenceBuffer (no heap; the hot path of sensors).
//
// Units are in the field names: _deg (degrees; headings and courses clockwise from north,
// latitude north positive, longitude east positive), _kn (knots), _m (metres), _s (seconds),
// _deg_per_min. Times are UTC seconds since the Unix epoch (1970-01-01T00:00:00Z, no leap
// seconds), the same as POSIX time_t but fractional.
//
// Absent values (std::nullopt) become empty fields, as NMEA 0183 prescribes for null fields.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/geodesy.h"

namespace vw::protocols::nmea {

// Longest sentence IEC 61162-1 allows, counting the leading '$'/'!' and the trailing CR LF.
constexpr std::size_t kMaxSentenceLength = 82;

// A sentence that cannot be built: too long, bad talker/formatter, reserved character, value out
// of the field's range.
class NmeaError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Talker identifiers (IEC 61162-1 Table 7). Every encoder takes the talker as a parameter; these
// are the defaults.
namespace talker {
inline constexpr std::string_view kGps = "GP";         // GPS receiver
inline constexpr std::string_view kGnss = "GN";        // multi-constellation GNSS receiver
inline constexpr std::string_view kGyro = "HE";        // heading, north-seeking gyro
inline constexpr std::string_view kTurnRate = "TI";    // turn rate indicator
inline constexpr std::string_view kAutopilot = "AG";   // autopilot, general (rudder feedback)
inline constexpr std::string_view kIntegrated = "II";  // integrated instrumentation
inline constexpr std::string_view kSounder = "SD";     // depth sounder
inline constexpr std::string_view kSpeedLog = "VW";    // speed log, water, mechanical
inline constexpr std::string_view kDopplerLog = "VD";  // velocity sensor, Doppler
}  // namespace talker

// XOR of every character of `body` (the text between '$'/'!' and '*').
std::uint8_t checksum(std::string_view body);

// True for characters IEC 61162-1 reserves (CR, LF, $, *, ',', !, \, ^, ~, DEL) or that are
// not printable ASCII.
bool is_reserved_char(char c);

// Replaces each reserved character of free text by "^hh" (IEC 61162-1 §5.1.3), for text fields.
std::string escape_text(std::string_view text);

// A finished sentence in fixed storage: encoders write here so a sensor sampling at 10 Hz on
// 5,000 vessels allocates nothing. Reused for the next sentence; copy what you keep.
class SentenceBuffer {
 public:
  std::string_view view() const { return {data_, size_}; }

 private:
  friend class SentenceWriter;
  char data_[kMaxSentenceLength];
  std::size_t size_ = 0;
};

// How numbers are written. The defaults suit most receivers; the other values exist to match
// particular equipment (and to reproduce recorded logs byte for byte).
struct NmeaFormat {
  int time_decimals = 2;    // hhmmss.ss
  int minute_decimals = 4;  // ddmm.mmmm / dddmm.mmmm
  int speed_decimals = 1;   // knots, km/h
  int angle_decimals = 1;   // courses, headings, variation
  int hdop_decimals = 1;
  int altitude_decimals = 1;
  int separation_decimals = 1;  // GGA geoid separation
  int depth_decimals = 1;
};

// Writes one sentence field by field into a SentenceBuffer, the checksum kept as characters go
// in; numbers by integer arithmetic, not printf (the bytes are those of the string helpers
// below). Talker and formatter are checked as build_sentence checks them; finish() appends
// "*hh" CR LF and throws NmeaError beyond kMaxSentenceLength.
class SentenceWriter {
 public:
  SentenceWriter(SentenceBuffer& out, std::string_view talker, std::string_view formatter,
                 char start = '$');
  // Free text: a reserved character throws (escape it with escape_text first).
  SentenceWriter& text(std::string_view field);
  SentenceWriter& character(char c);  // one-letter field
  SentenceWriter& status(bool valid) { return character(valid ? 'A' : 'V'); }
  SentenceWriter& empty(int count = 1);                                     // null fields
  SentenceWriter& fixed(double value, int decimals);                        // as format_fixed
  SentenceWriter& fixed(const std::optional<double>& value, int decimals);  // empty if absent
  // A value and its unit letter; both fields empty when the value is absent.
  SentenceWriter& fixed_with_unit(const std::optional<double>& value, int decimals, char unit);
  // Wrapped to [0, 360); a value that rounds to 360 is written 0. Empty if absent.
  SentenceWriter& angle(const std::optional<double>& value_deg, int decimals);
  SentenceWriter& angle_with_unit(const std::optional<double>& value_deg, int decimals,
                                  char unit);                    // "T", "M"
  SentenceWriter& integer(long long value, int min_digits = 1);  // "%0*lld"
  SentenceWriter& time_hhmmss(double utc_s, int decimals);
  SentenceWriter& date_ddmmyy(double utc_s);
  // "ddmm.mmmm,N,dddmm.mmmm,E", or four empty fields when absent.
  SentenceWriter& position(const std::optional<core::GeoPoint>& p, int minute_decimals);
  std::string_view finish();

 private:
  void put(char c) {
    if (size_ < sizeof out_.data_) out_.data_[size_] = c;
    ++size_;
    checksum_ ^= static_cast<std::uint8_t>(c);
  }
  void put(const char* s, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) put(s[i]);
  }
  void begin_field() { put(','); }

  SentenceBuffer& out_;
  std::string_view talker_, formatter_;  // for error messages
  std::size_t size_ = 0;  // characters written so far (may exceed the buffer: then finish throws)
  std::uint8_t checksum_ = 0;
};

// '$' + talker + formatter + ',' + fields joined by ',' + '*hh' + CRLF. talker: 2 upper-case
// letters or digits ("P" alone for proprietary); formatter: 3 upper-case letters (or more after
// "P"). Throws NmeaError on a reserved character in a field (use escape_text first) or when the
// sentence would exceed kMaxSentenceLength. start is '$' (parametric) or '!' (encapsulation).
std::string build_sentence(std::string_view talker, std::string_view formatter,
                           const std::vector<std::string>& fields, char start = '$');
// The same for an already joined "TTFFF,f1,f2" body (no '$', no '*').
std::string build_sentence_body(std::string_view body, char start = '$');

// Field formatting helpers (exposed for tests and for other sentence encoders).
std::string format_fixed(double value, int decimals);  // "%.*f", "-0.0" -> "0.0"
std::string format_optional(const std::optional<double>& value, int decimals);  // "" if absent
std::string format_time_hhmmss(double utc_s, int decimals);                     // "hhmmss[.s…]"
std::string format_date_ddmmyy(double utc_s);                                   // "ddmmyy"
// Latitude as {"ddmm.mmmm", "N"|"S"}, longitude as {"dddmm.mmmm", "E"|"W"}.
std::pair<std::string, std::string> format_latitude(double lat_deg, int minute_decimals);
std::pair<std::string, std::string> format_longitude(double lon_deg, int minute_decimals);

// Calendar fields of a UTC time (proleptic Gregorian, valid for any year after 1970).
struct UtcFields {
  int year = 1970, month = 1, day = 1, hour = 0, minute = 0;
  double second = 0.0;  // rounded to `decimals` (carry propagated into minutes/days)
};
UtcFields utc_fields(double utc_s, int decimals = 3);

// FAA mode indicator (NMEA 2.3+): A autonomous, D differential, E estimated (dead reckoning),
// M manual input, S simulator, N data not valid; R RTK, F float RTK, P precise.
enum class ModeIndicator : char {
  kAutonomous = 'A',
  kDifferential = 'D',
  kEstimated = 'E',
  kManual = 'M',
  kSimulator = 'S',
  kNotValid = 'N',
  kPrecise = 'P',
  kRtkFixed = 'R',
  kRtkFloat = 'F',
};

// GGA: GNSS fix data. quality: 0 invalid, 1 GPS/SPS, 2 DGPS, 4 RTK fixed, 5 RTK float,
// 6 estimated, 7 manual, 8 simulator.
struct GgaData {
  double utc_s = 0.0;
  std::optional<core::GeoPoint> position;
  int quality = 1;
  std::optional<int> satellites_used;  // written with 2 digits ("08")
  std::optional<double> hdop;
  std::optional<double> altitude_msl_m;      // antenna altitude above mean sea level (geoid)
  std::optional<double> geoid_separation_m;  // geoid above WGS-84 ellipsoid
  std::optional<double> dgps_age_s;
  std::optional<int> dgps_station_id;  // 0000-1023, written with 4 digits
};
std::string encode_gga(const GgaData& d, std::string_view talker = talker::kGps,
                       const NmeaFormat& fmt = {});
std::string_view encode_gga(const GgaData& d, SentenceBuffer& out,
                            std::string_view talker = talker::kGps, const NmeaFormat& fmt = {});

// RMC: recommended minimum GNSS data (NMEA 2.3 layout, with mode indicator).
struct RmcData {
  double utc_s = 0.0;
  bool valid = true;  // 'A' / 'V'
  std::optional<core::GeoPoint> position;
  std::optional<double> sog_kn;
  std::optional<double> cog_true_deg;
  std::optional<double> magnetic_variation_deg;  // east positive
  ModeIndicator mode = ModeIndicator::kAutonomous;
};
std::string encode_rmc(const RmcData& d, std::string_view talker = talker::kGps,
                       const NmeaFormat& fmt = {});
std::string_view encode_rmc(const RmcData& d, SentenceBuffer& out,
                            std::string_view talker = talker::kGps, const NmeaFormat& fmt = {});

// VTG: course and speed over ground. The km/h field is derived from sog_kn unless
// write_kmh is false (then it is left empty, as some receivers do).
struct VtgData {
  std::optional<double> cog_true_deg;
  std::optional<double> cog_magnetic_deg;
  std::optional<double> sog_kn;
  bool write_kmh = true;
  ModeIndicator mode = ModeIndicator::kAutonomous;
};
std::string encode_vtg(const VtgData& d, std::string_view talker = talker::kGps,
                       const NmeaFormat& fmt = {});
std::string_view encode_vtg(const VtgData& d, SentenceBuffer& out,
                            std::string_view talker = talker::kGps, const NmeaFormat& fmt = {});

// GLL: geographic position. Time is written with fmt.time_decimals.
struct GllData {
  double utc_s = 0.0;
  std::optional<core::GeoPoint> position;
  bool valid = true;
  ModeIndicator mode = ModeIndicator::kAutonomous;
};
std::string encode_gll(const GllData& d, std::string_view talker = talker::kGps,
                       const NmeaFormat& fmt = {});
std::string_view encode_gll(const GllData& d, SentenceBuffer& out,
                            std::string_view talker = talker::kGps, const NmeaFormat& fmt = {});

// ZDA: time and date, with the local zone (local = UTC + zone; hours carry the sign; written
// "-01", "00"). The zone minutes take the sign of the hours.
struct ZdaData {
  double utc_s = 0.0;
  int local_zone_hours = 0;
  int local_zone_minutes = 0;
};
std::string encode_zda(const ZdaData& d, std::string_view talker = talker::kGps,
                       const NmeaFormat& fmt = {});
std::string_view encode_zda(const ZdaData& d, SentenceBuffer& out,
                            std::string_view talker = talker::kGps, const NmeaFormat& fmt = {});

// HDT: true heading.
struct HdtData {
  double heading_true_deg = 0.0;  // wrapped to [0, 360)
};
std::string encode_hdt(const HdtData& d, std::string_view talker = talker::kGyro,
                       const NmeaFormat& fmt = {});
std::string_view encode_hdt(const HdtData& d, SentenceBuffer& out,
                            std::string_view talker = talker::kGyro, const NmeaFormat& fmt = {});

// THS: true heading and status (A autonomous, E estimated, M manual, S simulator, V not valid).
struct ThsData {
  std::optional<double> heading_true_deg;
  char status = 'A';
};
std::string encode_ths(const ThsData& d, std::string_view talker = talker::kGyro,
                       const NmeaFormat& fmt = {});
std::string_view encode_ths(const ThsData& d, SentenceBuffer& out,
                            std::string_view talker = talker::kGyro, const NmeaFormat& fmt = {});

// ROT: rate of turn, degrees per minute, negative = bow turns to port.
struct RotData {
  std::optional<double> rate_of_turn_deg_per_min;
  bool valid = true;
};
std::string encode_rot(const RotData& d, std::string_view talker = talker::kTurnRate,
                       const NmeaFormat& fmt = {});
std::string_view encode_rot(const RotData& d, SentenceBuffer& out,
                            std::string_view talker = talker::kTurnRate,
                            const NmeaFormat& fmt = {});

// RSA: rudder sensor angle, degrees, negative = bow turns to port (rudder to port).
// The port field is for twin-rudder vessels only.
struct RsaData {
  std::optional<double> starboard_or_single_rudder_deg;
  std::optional<double> port_rudder_deg;
};
std::string encode_rsa(const RsaData& d, std::string_view talker = talker::kAutopilot,
                       const NmeaFormat& fmt = {});
std::string_view encode_rsa(const RsaData& d, SentenceBuffer& out,
                            std::string_view talker = talker::kAutopilot,
                            const NmeaFormat& fmt = {});

// VBW: dual ground/water speed. Longitudinal positive ahead, transverse positive to starboard.
// Stern transverse speeds (NMEA 3.0 fields) are written only if any of them is given.
struct VbwData {
  std::optional<double> water_longitudinal_kn;
  std::optional<double> water_transverse_kn;
  bool water_valid = true;
  std::optional<double> ground_longitudinal_kn;
  std::optional<double> ground_transverse_kn;
  bool ground_valid = true;
  std::optional<double> stern_water_transverse_kn;
  bool stern_water_valid = true;
  std::optional<double> stern_ground_transverse_kn;
  bool stern_ground_valid = true;
};
std::string encode_vbw(const VbwData& d, std::string_view talker = talker::kSpeedLog,
                       const NmeaFormat& fmt = {});
std::string_view encode_vbw(const VbwData& d, SentenceBuffer& out,
                            std::string_view talker = talker::kSpeedLog,
                            const NmeaFormat& fmt = {});

// VHW: water speed and heading. The km/h field is derived from the knots.
struct VhwData {
  std::optional<double> heading_true_deg;
  std::optional<double> heading_magnetic_deg;
  std::optional<double> speed_water_kn;
};
std::string encode_vhw(const VhwData& d, std::string_view talker = talker::kSpeedLog,
                       const NmeaFormat& fmt = {});
std::string_view encode_vhw(const VhwData& d, SentenceBuffer& out,
                            std::string_view talker = talker::kSpeedLog,
                            const NmeaFormat& fmt = {});

// DBT: depth below transducer, written in feet, metres and fathoms.
struct DbtData {
  std::optional<double> depth_below_transducer_m;
};
std::string encode_dbt(const DbtData& d, std::string_view talker = talker::kSounder,
                       const NmeaFormat& fmt = {});
std::string_view encode_dbt(const DbtData& d, SentenceBuffer& out,
                            std::string_view talker = talker::kSounder, const NmeaFormat& fmt = {});

// DPT: depth below transducer and transducer offset (positive: distance transducer to water
// line; negative: transducer to keel), optional maximum range scale (NMEA 3.0 field, written
// as an empty field when absent, like most sounders do).
struct DptData {
  std::optional<double> depth_below_transducer_m;
  double offset_m = 0.0;
  std::optional<double> max_range_m;
};
std::string encode_dpt(const DptData& d, std::string_view talker = talker::kSounder,
                       const NmeaFormat& fmt = {});
std::string_view encode_dpt(const DptData& d, SentenceBuffer& out,
                            std::string_view talker = talker::kSounder, const NmeaFormat& fmt = {});

// NMEA 4.0 tag block "\s:SOURCE,C:VALUE*hh\" in front of a sentence: the source and one more
// field, code C (e.g. 'n' line count, 'c' UNIX time of reception). hh is the XOR of the characters
// between the first '\' and '*'. Unchecked: the caller gives a source without reserved characters.
std::string tag_block(std::string_view source, char code, std::int64_t value);

// IEC 61162-450: a UDP datagram "UdPbC\0" + tag block "\s:SRC,n:NN*hh\" + sentence(s).
// source: the sender's system function id (SFI), two letters and four digits, e.g. "GP0001";
// line_count: the tag block line counter, 1..999 (the sender counts per datagram). Both are
// checked (NmeaError).
std::string tag_block(std::string_view source, int line_count);
std::string iec61162_450_datagram(std::string_view source, int line_count,
                                  std::string_view sentences);

}  // namespace vw::protocols::nmea
