#include "io/nmea_log_writer.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>

namespace vw::io {
namespace {

void date_time_prefix(std::int64_t second, char* out, std::size_t size) {
  const std::time_t t = static_cast<std::time_t>(second);
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  std::strftime(out, size, "%Y-%m-%dT%H:%M:%S", &tm);
}

}  // namespace

std::string iso8601_utc_ms(double utc_s) {
  const double ms_total = std::floor(utc_s * 1000.0 + 1e-6);
  const auto second = static_cast<std::int64_t>(std::floor(ms_total / 1000.0));
  const int ms = static_cast<int>(ms_total - static_cast<double>(second) * 1000.0);
  char buf[40];
  date_time_prefix(second, buf, sizeof buf);
  char out[48];
  std::snprintf(out, sizeof out, "%s.%03dZ", buf, ms);
  return out;
}

NmeaLogWriter::NmeaLogWriter(std::string path, bool timestamps)
    : file_(std::move(path)), timestamps_(timestamps) {}

void NmeaLogWriter::write(double utc_s, std::string_view sentence) {
  if (!file_.is_open()) return;
  if (timestamps_) {
    const double ms_total = std::floor(utc_s * 1000.0 + 1e-6);
    const auto second = static_cast<std::int64_t>(std::floor(ms_total / 1000.0));
    if (second != cached_second_) {
      date_time_prefix(second, prefix_, sizeof prefix_);
      cached_second_ = second;
    }
    const int ms = static_cast<int>(ms_total - static_cast<double>(second) * 1000.0);
    // The line ends with LF only: strip the wire's CR LF.
    std::string_view s = sentence;
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.remove_suffix(1);
    file_.print("%s.%03dZ %.*s\n", prefix_, ms, static_cast<int>(s.size()), s.data());
  } else {
    file_.write(sentence.data(), sentence.size());
  }
  ++lines_;
}

void NmeaLogWriter::finish() { file_.close(); }

}  // namespace vw::io
