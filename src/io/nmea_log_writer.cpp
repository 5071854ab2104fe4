#include "io/nmea_log_writer.h"

#include <cmath>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <stdexcept>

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
    : path_(std::move(path)), timestamps_(timestamps) {
  file_ = std::fopen((path_ + ".partial").c_str(), "wb");
  if (!file_)
    throw std::runtime_error(path_ + ": cannot create the NMEA log: " + std::strerror(errno));
}

NmeaLogWriter::~NmeaLogWriter() {
  if (file_) std::fclose(file_);
}

void NmeaLogWriter::write(double utc_s, std::string_view sentence) {
  if (!file_) return;
  if (timestamps_) {
    const double ms_total = std::floor(utc_s * 1000.0 + 1e-6);
    const auto second = static_cast<std::int64_t>(std::floor(ms_total / 1000.0));
    if (second != cached_second_) {
      date_time_prefix(second, prefix_, sizeof prefix_);
      cached_second_ = second;
    }
    const int ms = static_cast<int>(ms_total - static_cast<double>(second) * 1000.0);
    std::fprintf(file_, "%s.%03dZ ", prefix_, ms);
    // The line ends with LF only: strip the wire's CR LF.
    std::string_view s = sentence;
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.remove_suffix(1);
    std::fwrite(s.data(), 1, s.size(), file_);
    std::fputc('\n', file_);
  } else {
    std::fwrite(sentence.data(), 1, sentence.size(), file_);
  }
  ++lines_;
}

void NmeaLogWriter::finish() {
  if (!file_) return;
  std::fclose(file_);
  file_ = nullptr;
  std::filesystem::rename(path_ + ".partial", path_);
}

}  // namespace vw::io
