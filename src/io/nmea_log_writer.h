#pragma once
// A log of the sentences a run sent: one line per sentence, "YYYY-MM-DDThh:mm:ss.sssZ <sentence>"
// (UTC of sending), or the raw sentences (CR LF) that NMEA replay tools and gpsd read
// (`gpsd -n file` / gpsfake). An output file (io/output_file.h): NAME.partial until the run
// completes, so an interrupted run never leaves a file that looks complete.
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "io/output_file.h"

namespace vw::io {

class NmeaLogWriter {
 public:
  // Throws OutputError naming the file when it cannot be created or written.
  NmeaLogWriter(std::string path, bool timestamps);
  NmeaLogWriter(const NmeaLogWriter&) = delete;
  NmeaLogWriter& operator=(const NmeaLogWriter&) = delete;

  // `sentence` ends with CR LF (as on the wire).
  void write(double utc_s, std::string_view sentence);
  void finish();
  std::uint64_t lines() const { return lines_; }
  const std::string& path() const { return file_.path(); }

 private:
  OutputFile file_;
  bool timestamps_;
  std::uint64_t lines_ = 0;
  std::int64_t cached_second_ = -1;  // the date/time prefix changes once a second
  char prefix_[32] = {};
};

// "YYYY-MM-DDThh:mm:ss.sssZ" of UTC seconds since the epoch (milliseconds truncated).
std::string iso8601_utc_ms(double utc_s);

}  // namespace vw::io
