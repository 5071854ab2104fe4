#include "protocols/nmea0183.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace vw::protocols::nmea {
namespace {

constexpr double kKmPerNauticalMile = 1.852;
constexpr double kFeetPerMetre = 1.0 / 0.3048;
constexpr double kFathomsPerMetre = 1.0 / 1.8288;
constexpr std::int64_t kPow10[] = {1,      10,      100,      1000,      10000,
                                   100000, 1000000, 10000000, 100000000, 1000000000};

void check_decimals(int decimals) {
  if (decimals < 0 || decimals > 9) throw NmeaError("NMEA: decimals must be in 0..9");
}

std::string hex2(unsigned v) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  return {kHex[(v >> 4) & 0xF], kHex[v & 0xF]};
}

// Decimal digits of v, at least min_digits (zero-padded), at p; returns the end.
char* put_unsigned(char* p, std::uint64_t v, int min_digits) {
  char tmp[24];
  int n = 0;
  do {
    tmp[n++] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0);
  while (n < min_digits) tmp[n++] = '0';
  while (n > 0) *p++ = tmp[--n];
  return p;
}

// Room for any "%.*f" of a double with up to 9 decimals (DBL_MAX has 309 integer digits).
constexpr std::size_t kFixedChars = 330;

// "%.*f" of value with "-0.0" written "0.0", at p (kFixedChars of room); returns the end.
// Integer arithmetic on value·10^decimals; printf only where the product lies so close to a
// rounding tie that its own rounding error could decide the digit (then printf's exact
// decimal expansion decides, as before), and for huge values.
char* put_fixed(char* p, double value, int decimals) {
  check_decimals(decimals);
  if (!std::isfinite(value)) throw NmeaError("NMEA: value is not finite");
  const double scaled = std::fabs(value) * static_cast<double>(kPow10[decimals]);
  if (scaled < 0x1p52) {
    const double whole =
        static_cast<double>(static_cast<std::uint64_t>(scaled));  // floor: scaled ≥ 0
    const double frac = scaled - whole;                           // exact
    // The product is within half an ulp (≤ scaled·2^-53) of the exact one: outside this
    // guard both round to the same integer.
    if (std::fabs(frac - 0.5) > scaled * 0x1p-51 + 0x1p-60) {
      const auto units = static_cast<std::uint64_t>(whole) + (frac > 0.5 ? 1 : 0);
      if (value < 0.0 && units != 0) *p++ = '-';
      const auto scale = static_cast<std::uint64_t>(kPow10[decimals]);
      p = put_unsigned(p, units / scale, 1);
      if (decimals > 0) {
        *p++ = '.';
        p = put_unsigned(p, units % scale, decimals);
      }
      return p;
    }
  }
  char buf[kFixedChars];
  const int n = std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  const std::string_view s(buf, static_cast<std::size_t>(n));
  const bool negative_zero = s[0] == '-' && s.find_first_not_of("-0.") == std::string_view::npos;
  const std::string_view kept = negative_zero ? s.substr(1) : s;
  for (char c : kept) *p++ = c;
  return p;
}

// "%0*lld" of v at p; returns the end.
char* put_integer(char* p, long long v, int min_digits) {
  if (v < 0) {
    *p++ = '-';
    return put_unsigned(p, static_cast<std::uint64_t>(-(v + 1)) + 1, min_digits - 1);
  }
  return put_unsigned(p, static_cast<std::uint64_t>(v), min_digits);
}

// Days since 1970-01-01 to (year, month, day), proleptic Gregorian calendar.
void civil_from_days(std::int64_t z, int& y, int& m, int& d) {
  z += 719468;  // shift the epoch to 0000-03-01
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const std::int64_t doe = z - era * 146097;                                       // [0, 146096]
  const std::int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;  // [0, 399]
  const std::int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);                // [0, 365]
  const std::int64_t mp = (5 * doy + 2) / 153;                                     // [0, 11]
  d = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  m = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  y = static_cast<int>(yoe + era * 400 + (m <= 2 ? 1 : 0));
}

// UTC time rounded to 10^-decimals s: whole days since the epoch and the rest in those units.
struct RoundedTime {
  std::int64_t days = 0;
  std::int64_t units_of_day = 0;
  std::int64_t scale = 1;
};

RoundedTime round_time(double utc_s, int decimals) {
  check_decimals(decimals);
  if (!std::isfinite(utc_s)) throw NmeaError("NMEA: time is not finite");
  RoundedTime r;
  r.scale = kPow10[decimals];
  const std::int64_t total = std::llround(utc_s * static_cast<double>(r.scale));
  const std::int64_t per_day = 86400 * r.scale;
  r.days = total / per_day;
  r.units_of_day = total % per_day;
  if (r.units_of_day < 0) {
    r.units_of_day += per_day;
    --r.days;
  }
  return r;
}

// "hhmmss[.s…]" at p; returns the end.
char* put_time(char* p, double utc_s, int decimals) {
  const RoundedTime r = round_time(utc_s, decimals);
  const std::int64_t secs = r.units_of_day / r.scale;
  p = put_unsigned(p, static_cast<std::uint64_t>(secs / 3600), 2);
  p = put_unsigned(p, static_cast<std::uint64_t>((secs / 60) % 60), 2);
  p = put_unsigned(p, static_cast<std::uint64_t>(secs % 60), 2);
  if (decimals > 0) {
    *p++ = '.';
    p = put_unsigned(p, static_cast<std::uint64_t>(r.units_of_day % r.scale), decimals);
  }
  return p;
}

// "ddmmyy" at p; returns the end.
char* put_date(char* p, double utc_s) {
  const UtcFields u = utc_fields(utc_s, 0);
  p = put_unsigned(p, static_cast<std::uint64_t>(u.day), 2);
  p = put_unsigned(p, static_cast<std::uint64_t>(u.month), 2);
  return put_unsigned(p, static_cast<std::uint64_t>(u.year % 100), 2);
}

// "dddmm.mmmm" at p; returns the end and sets `negative` (the hemisphere letter's choice).
char* put_angle_minutes(char* p, double value_deg, int minute_decimals, int degree_digits,
                        bool& negative) {
  check_decimals(minute_decimals);
  if (!std::isfinite(value_deg)) throw NmeaError("NMEA: position is not finite");
  const std::int64_t scale = kPow10[minute_decimals];
  // Round once, in units of 10^-decimals minutes, so that 59.99995' carries into the degree.
  const std::int64_t total = std::llround(std::fabs(value_deg) * 60.0 * static_cast<double>(scale));
  const std::int64_t deg = total / (60 * scale);
  const std::int64_t rem = total % (60 * scale);
  p = put_unsigned(p, static_cast<std::uint64_t>(deg), degree_digits);
  p = put_unsigned(p, static_cast<std::uint64_t>(rem / scale), 2);
  if (minute_decimals > 0) {
    *p++ = '.';
    p = put_unsigned(p, static_cast<std::uint64_t>(rem % scale), minute_decimals);
  }
  negative = value_deg < 0.0 && total != 0;
  return p;
}

std::pair<std::string, std::string> format_angle_minutes(double value_deg, int minute_decimals,
                                                         int degree_digits, char positive,
                                                         char negative) {
  char buf[48];
  bool neg = false;
  const char* end = put_angle_minutes(buf, value_deg, minute_decimals, degree_digits, neg);
  return {std::string(buf, static_cast<std::size_t>(end - buf)),
          std::string(1, neg ? negative : positive)};
}

double wrap_360(double a) {
  double r = std::fmod(a, 360.0);
  if (r < 0) r += 360.0;
  return r;
}

bool upper_alnum(std::string_view s) {
  for (char c : s) {
    if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'))) return false;
  }
  return true;
}

}  // namespace

std::uint8_t checksum(std::string_view body) {
  std::uint8_t x = 0;
  for (char c : body) x ^= static_cast<std::uint8_t>(c);
  return x;
}

bool is_reserved_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u < 0x20 || u > 0x7E) return true;
  switch (c) {
    case '$':
    case '*':
    case ',':
    case '!':
    case '\\':
    case '^':
    case '~':
      return true;
    default:
      return false;
  }
}

std::string escape_text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (is_reserved_char(c)) {
      out += '^';
      out += hex2(static_cast<unsigned char>(c));
    } else {
      out += c;
    }
  }
  return out;
}

SentenceWriter::SentenceWriter(SentenceBuffer& out, std::string_view talker,
                               std::string_view formatter, char start)
    : out_(out), talker_(talker), formatter_(formatter) {
  if (start != '$' && start != '!') throw NmeaError("NMEA: sentence must start with '$' or '!'");
  const bool proprietary = talker == "P";
  if (!upper_alnum(talker) || !(talker.size() == 2 || proprietary)) {
    throw NmeaError("NMEA: talker id must be 2 upper-case characters (or \"P\"): \"" +
                    std::string(talker) + "\"");
  }
  if (!upper_alnum(formatter) || (proprietary ? formatter.empty() : formatter.size() != 3)) {
    throw NmeaError("NMEA: sentence formatter must be 3 upper-case characters: \"" +
                    std::string(formatter) + "\"");
  }
  put(start);
  checksum_ = 0;  // the checksum starts after '$' / '!'
  put(talker.data(), talker.size());
  put(formatter.data(), formatter.size());
}

SentenceWriter& SentenceWriter::text(std::string_view f) {
  for (std::size_t i = 0; i < f.size(); ++i) {
    // '^' is allowed only as the "^hh" escape that escape_text writes.
    if (f[i] == '^' && i + 2 < f.size() && std::isxdigit(static_cast<unsigned char>(f[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(f[i + 2]))) {
      i += 2;
      continue;
    }
    if (is_reserved_char(f[i])) {
      throw NmeaError("NMEA: reserved character in a field of " + std::string(talker_) +
                      std::string(formatter_) + " (escape free text with escape_text)");
    }
  }
  begin_field();
  put(f.data(), f.size());
  return *this;
}

SentenceWriter& SentenceWriter::character(char c) {
  begin_field();
  put(c);
  return *this;
}

SentenceWriter& SentenceWriter::empty(int count) {
  for (int i = 0; i < count; ++i) begin_field();
  return *this;
}

SentenceWriter& SentenceWriter::fixed(double value, int decimals) {
  char buf[kFixedChars];
  const char* end = put_fixed(buf, value, decimals);
  begin_field();
  put(buf, static_cast<std::size_t>(end - buf));
  return *this;
}

SentenceWriter& SentenceWriter::fixed(const std::optional<double>& value, int decimals) {
  return value ? fixed(*value, decimals) : empty();
}

SentenceWriter& SentenceWriter::fixed_with_unit(const std::optional<double>& value, int decimals,
                                                char unit) {
  return value ? fixed(*value, decimals).character(unit) : empty(2);
}

SentenceWriter& SentenceWriter::angle(const std::optional<double>& a, int decimals) {
  if (!a) return empty();
  check_decimals(decimals);
  const double scale = static_cast<double>(kPow10[decimals]);
  double w = wrap_360(*a);
  if (std::round(w * scale) >= 360.0 * scale) w = 0.0;
  return fixed(w, decimals);
}

SentenceWriter& SentenceWriter::angle_with_unit(const std::optional<double>& a, int decimals,
                                                char unit) {
  return a ? angle(a, decimals).character(unit) : empty(2);
}

SentenceWriter& SentenceWriter::integer(long long value, int min_digits) {
  char buf[32];
  const char* end = put_integer(buf, value, min_digits);
  begin_field();
  put(buf, static_cast<std::size_t>(end - buf));
  return *this;
}

SentenceWriter& SentenceWriter::time_hhmmss(double utc_s, int decimals) {
  char buf[24];
  const char* end = put_time(buf, utc_s, decimals);
  begin_field();
  put(buf, static_cast<std::size_t>(end - buf));
  return *this;
}

SentenceWriter& SentenceWriter::date_ddmmyy(double utc_s) {
  char buf[24];
  const char* end = put_date(buf, utc_s);
  begin_field();
  put(buf, static_cast<std::size_t>(end - buf));
  return *this;
}

SentenceWriter& SentenceWriter::position(const std::optional<core::GeoPoint>& p,
                                         int minute_decimals) {
  if (!p) return empty(4);
  if (std::fabs(p->lat_deg) > 90.0) throw NmeaError("NMEA: latitude outside [-90, 90]");
  if (std::fabs(p->lon_deg) > 180.0) throw NmeaError("NMEA: longitude outside [-180, 180]");
  char lat[48], lon[48];
  bool south = false, west = false;
  const char* lat_end = put_angle_minutes(lat, p->lat_deg, minute_decimals, 2, south);
  const char* lon_end = put_angle_minutes(lon, p->lon_deg, minute_decimals, 3, west);
  begin_field();
  put(lat, static_cast<std::size_t>(lat_end - lat));
  character(south ? 'S' : 'N');
  begin_field();
  put(lon, static_cast<std::size_t>(lon_end - lon));
  return character(west ? 'W' : 'E');
}

std::string_view SentenceWriter::finish() {
  static constexpr char kHex[] = "0123456789ABCDEF";
  const std::uint8_t sum = checksum_;
  put('*');
  put(kHex[(sum >> 4) & 0xF]);
  put(kHex[sum & 0xF]);
  put('\r');
  put('\n');
  if (size_ > kMaxSentenceLength) {
    throw NmeaError("NMEA: sentence of " + std::to_string(size_) +
                    " characters exceeds the 82 allowed: " + std::string(out_.data_, 12) + "...");
  }
  out_.size_ = size_;
  return out_.view();
}

std::string build_sentence_body(std::string_view body, char start) {
  if (start != '$' && start != '!') throw NmeaError("NMEA: sentence must start with '$' or '!'");
  std::string s;
  s.reserve(body.size() + 6);
  s += start;
  s += body;
  s += '*';
  s += hex2(checksum(body));
  s += "\r\n";
  if (s.size() > kMaxSentenceLength) {
    throw NmeaError("NMEA: sentence of " + std::to_string(s.size()) +
                    " characters exceeds the 82 allowed: " + s.substr(0, 12) + "...");
  }
  return s;
}

std::string build_sentence(std::string_view talker, std::string_view formatter,
                           const std::vector<std::string>& fields, char start) {
  SentenceBuffer buf;
  SentenceWriter w(buf, talker, formatter, start);
  for (const auto& f : fields) w.text(f);
  return std::string(w.finish());
}

std::string format_fixed(double value, int decimals) {
  char buf[kFixedChars];
  return std::string(buf, static_cast<std::size_t>(put_fixed(buf, value, decimals) - buf));
}

std::string format_optional(const std::optional<double>& value, int decimals) {
  return value ? format_fixed(*value, decimals) : std::string();
}

UtcFields utc_fields(double utc_s, int decimals) {
  const RoundedTime r = round_time(utc_s, decimals);
  UtcFields u;
  civil_from_days(r.days, u.year, u.month, u.day);
  const std::int64_t secs = r.units_of_day / r.scale;
  u.hour = static_cast<int>(secs / 3600);
  u.minute = static_cast<int>((secs / 60) % 60);
  u.second = static_cast<double>(secs % 60) +
             static_cast<double>(r.units_of_day % r.scale) / static_cast<double>(r.scale);
  return u;
}

std::string format_time_hhmmss(double utc_s, int decimals) {
  char buf[24];
  return std::string(buf, static_cast<std::size_t>(put_time(buf, utc_s, decimals) - buf));
}

std::string format_date_ddmmyy(double utc_s) {
  char buf[24];
  return std::string(buf, static_cast<std::size_t>(put_date(buf, utc_s) - buf));
}

std::pair<std::string, std::string> format_latitude(double lat_deg, int minute_decimals) {
  return format_angle_minutes(lat_deg, minute_decimals, 2, 'N', 'S');
}

std::pair<std::string, std::string> format_longitude(double lon_deg, int minute_decimals) {
  return format_angle_minutes(lon_deg, minute_decimals, 3, 'E', 'W');
}

std::string_view encode_gga(const GgaData& d, SentenceBuffer& out, std::string_view talker,
                            const NmeaFormat& fmt) {
  if (d.quality < 0 || d.quality > 9) throw NmeaError("GGA: quality must be 0..9");
  SentenceWriter w(out, talker, "GGA");
  w.time_hhmmss(d.utc_s, fmt.time_decimals)
      .position(d.position, fmt.minute_decimals)
      .integer(d.quality);
  if (d.satellites_used)
    w.integer(*d.satellites_used, 2);
  else
    w.empty();
  w.fixed(d.hdop, fmt.hdop_decimals)
      .fixed_with_unit(d.altitude_msl_m, fmt.altitude_decimals, 'M')
      .fixed_with_unit(d.geoid_separation_m, fmt.separation_decimals, 'M')
      .fixed(d.dgps_age_s, 1);
  if (d.dgps_station_id)
    w.integer(*d.dgps_station_id, 4);
  else
    w.empty();
  return w.finish();
}

std::string_view encode_rmc(const RmcData& d, SentenceBuffer& out, std::string_view talker,
                            const NmeaFormat& fmt) {
  SentenceWriter w(out, talker, "RMC");
  w.time_hhmmss(d.utc_s, fmt.time_decimals)
      .status(d.valid)
      .position(d.position, fmt.minute_decimals)
      .fixed(d.sog_kn, fmt.speed_decimals)
      .angle(d.cog_true_deg, fmt.angle_decimals)
      .date_ddmmyy(d.utc_s);
  if (d.magnetic_variation_deg) {
    w.fixed(std::fabs(*d.magnetic_variation_deg), fmt.angle_decimals)
        .character(*d.magnetic_variation_deg < 0 ? 'W' : 'E');
  } else {
    w.empty(2);
  }
  return w.character(static_cast<char>(d.mode)).finish();
}

std::string_view encode_vtg(const VtgData& d, SentenceBuffer& out, std::string_view talker,
                            const NmeaFormat& fmt) {
  std::optional<double> kmh;
  if (d.sog_kn && d.write_kmh) kmh = *d.sog_kn * kKmPerNauticalMile;
  return SentenceWriter(out, talker, "VTG")
      .angle_with_unit(d.cog_true_deg, fmt.angle_decimals, 'T')
      .angle_with_unit(d.cog_magnetic_deg, fmt.angle_decimals, 'M')
      .fixed_with_unit(d.sog_kn, fmt.speed_decimals, 'N')
      .fixed_with_unit(kmh, fmt.speed_decimals, 'K')
      .character(static_cast<char>(d.mode))
      .finish();
}

std::string_view encode_gll(const GllData& d, SentenceBuffer& out, std::string_view talker,
                            const NmeaFormat& fmt) {
  return SentenceWriter(out, talker, "GLL")
      .position(d.position, fmt.minute_decimals)
      .time_hhmmss(d.utc_s, fmt.time_decimals)
      .status(d.valid)
      .character(static_cast<char>(d.mode))
      .finish();
}

std::string_view encode_zda(const ZdaData& d, SentenceBuffer& out, std::string_view talker,
                            const NmeaFormat& fmt) {
  if (d.local_zone_hours < -13 || d.local_zone_hours > 13 || d.local_zone_minutes < -59 ||
      d.local_zone_minutes > 59) {
    throw NmeaError("ZDA: local zone must be within ±13 h 59 min");
  }
  const UtcFields u = utc_fields(d.utc_s, 0);
  SentenceWriter w(out, talker, "ZDA");
  w.time_hhmmss(d.utc_s, fmt.time_decimals)
      .integer(u.day, 2)
      .integer(u.month, 2)
      .integer(u.year, 4);
  const bool neg = d.local_zone_hours < 0 || (d.local_zone_hours == 0 && d.local_zone_minutes < 0);
  const int hours = std::abs(d.local_zone_hours);
  // "-00" for a zone of minus minutes only: the sign goes on the hours.
  if (neg) {
    char zone[8] = {'-', static_cast<char>('0' + hours / 10), static_cast<char>('0' + hours % 10)};
    w.text(std::string_view(zone, 3));
  } else {
    w.integer(hours, 2);
  }
  return w.integer(std::abs(d.local_zone_minutes), 2).finish();
}

std::string_view encode_hdt(const HdtData& d, SentenceBuffer& out, std::string_view talker,
                            const NmeaFormat& fmt) {
  return SentenceWriter(out, talker, "HDT")
      .angle(d.heading_true_deg, fmt.angle_decimals)
      .character('T')
      .finish();
}

std::string_view encode_ths(const ThsData& d, SentenceBuffer& out, std::string_view talker,
                            const NmeaFormat& fmt) {
  if (std::string_view("AEMSV").find(d.status) == std::string_view::npos) {
    throw NmeaError("THS: status must be one of A, E, M, S, V");
  }
  return SentenceWriter(out, talker, "THS")
      .angle(d.heading_true_deg, fmt.angle_decimals)
      .character(d.status)
      .finish();
}

std::string_view encode_rot(const RotData& d, SentenceBuffer& out, std::string_view talker,
                            const NmeaFormat& fmt) {
  return SentenceWriter(out, talker, "ROT")
      .fixed(d.rate_of_turn_deg_per_min, fmt.angle_decimals)
      .status(d.valid && d.rate_of_turn_deg_per_min.has_value())
      .finish();
}

std::string_view encode_rsa(const RsaData& d, SentenceBuffer& out, std::string_view talker,
                            const NmeaFormat& fmt) {
  return SentenceWriter(out, talker, "RSA")
      .fixed(d.starboard_or_single_rudder_deg, fmt.angle_decimals)
      .status(d.starboard_or_single_rudder_deg.has_value())
      .fixed(d.port_rudder_deg, fmt.angle_decimals)
      .status(d.port_rudder_deg.has_value())
      .finish();
}

std::string_view encode_vbw(const VbwData& d, SentenceBuffer& out, std::string_view talker,
                            const NmeaFormat& fmt) {
  const int n = fmt.speed_decimals;
  SentenceWriter w(out, talker, "VBW");
  w.fixed(d.water_longitudinal_kn, n)
      .fixed(d.water_transverse_kn, n)
      .status(d.water_valid && (d.water_longitudinal_kn || d.water_transverse_kn))
      .fixed(d.ground_longitudinal_kn, n)
      .fixed(d.ground_transverse_kn, n)
      .status(d.ground_valid && (d.ground_longitudinal_kn || d.ground_transverse_kn));
  if (d.stern_water_transverse_kn || d.stern_ground_transverse_kn) {
    w.fixed(d.stern_water_transverse_kn, n)
        .status(d.stern_water_valid && d.stern_water_transverse_kn.has_value())
        .fixed(d.stern_ground_transverse_kn, n)
        .status(d.stern_ground_valid && d.stern_ground_transverse_kn.has_value());
  }
  return w.finish();
}

std::string_view encode_vhw(const VhwData& d, SentenceBuffer& out, std::string_view talker,
                            const NmeaFormat& fmt) {
  std::optional<double> kmh;
  if (d.speed_water_kn) kmh = *d.speed_water_kn * kKmPerNauticalMile;
  return SentenceWriter(out, talker, "VHW")
      .angle_with_unit(d.heading_true_deg, fmt.angle_decimals, 'T')
      .angle_with_unit(d.heading_magnetic_deg, fmt.angle_decimals, 'M')
      .fixed_with_unit(d.speed_water_kn, fmt.speed_decimals, 'N')
      .fixed_with_unit(kmh, fmt.speed_decimals, 'K')
      .finish();
}

std::string_view encode_dbt(const DbtData& d, SentenceBuffer& out, std::string_view talker,
                            const NmeaFormat& fmt) {
  std::optional<double> ft, fa;
  if (d.depth_below_transducer_m) {
    ft = *d.depth_below_transducer_m * kFeetPerMetre;
    fa = *d.depth_below_transducer_m * kFathomsPerMetre;
  }
  return SentenceWriter(out, talker, "DBT")
      .fixed_with_unit(ft, fmt.depth_decimals, 'f')
      .fixed_with_unit(d.depth_below_transducer_m, fmt.depth_decimals, 'M')
      .fixed_with_unit(fa, fmt.depth_decimals, 'F')
      .finish();
}

std::string_view encode_dpt(const DptData& d, SentenceBuffer& out, std::string_view talker,
                            const NmeaFormat& fmt) {
  return SentenceWriter(out, talker, "DPT")
      .fixed(d.depth_below_transducer_m, fmt.depth_decimals)
      .fixed(d.offset_m, fmt.depth_decimals)
      .fixed(d.max_range_m, 0)
      .finish();
}

// The std::string forms: the same bytes, copied out of a buffer.
#define VW_NMEA_STRING_ENCODER(name, Data)                                          \
  std::string name(const Data& d, std::string_view talker, const NmeaFormat& fmt) { \
    SentenceBuffer buf;                                                             \
    return std::string(name(d, buf, talker, fmt));                                  \
  }
VW_NMEA_STRING_ENCODER(encode_gga, GgaData)
VW_NMEA_STRING_ENCODER(encode_rmc, RmcData)
VW_NMEA_STRING_ENCODER(encode_vtg, VtgData)
VW_NMEA_STRING_ENCODER(encode_gll, GllData)
VW_NMEA_STRING_ENCODER(encode_zda, ZdaData)
VW_NMEA_STRING_ENCODER(encode_hdt, HdtData)
VW_NMEA_STRING_ENCODER(encode_ths, ThsData)
VW_NMEA_STRING_ENCODER(encode_rot, RotData)
VW_NMEA_STRING_ENCODER(encode_rsa, RsaData)
VW_NMEA_STRING_ENCODER(encode_vbw, VbwData)
VW_NMEA_STRING_ENCODER(encode_vhw, VhwData)
VW_NMEA_STRING_ENCODER(encode_dbt, DbtData)
VW_NMEA_STRING_ENCODER(encode_dpt, DptData)
#undef VW_NMEA_STRING_ENCODER

std::string tag_block(std::string_view source, int line_count) {
  if (source.empty() || source.size() > 15) throw NmeaError("IEC 61162-450: bad source id");
  for (char c : source) {
    if (is_reserved_char(c) || c == ':') throw NmeaError("IEC 61162-450: bad source id");
  }
  if (line_count < 1 || line_count > 999) {
    throw NmeaError("IEC 61162-450: line count must be 1..999");
  }
  return tag_block(source, 'n', line_count);
}

std::string tag_block(std::string_view source, char code, std::int64_t value) {
  const std::string body = "s:" + std::string(source) + "," + code + ":" + std::to_string(value);
  return "\\" + body + "*" + hex2(checksum(body)) + "\\";
}

std::string iec61162_450_datagram(std::string_view source, int line_count,
                                  std::string_view sentences) {
  std::string d("UdPbC", 5);
  d += '\0';
  d += tag_block(source, line_count);
  d += sentences;
  return d;
}

}  // namespace vw::protocols::nmea
