#pragma once
// Where one AIS receiver's sentences go: UDP datagrams (one per message, all its fragments,
// CRLF-terminated) and a log file with an NMEA 4.0 tag block on every line:
//   \s:<station>,c:<unix seconds>*hh\!AIVDM,...
// c: is the UTC second of reception (the slot time). Never blocks; UDP drops are counted.
// In real-time runs the datagram leaves at its slot's wall-clock time (ais_slot_release.h); the
// log line is written at once (files never depend on the clock).
#include <cstdint>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ais/ais_config.h"
#include "ais/ais_slot_release.h"
#include "io/output_file.h"
#include "io/udp_sender.h"

namespace vw::ais {

// When a real-time run's datagram leaves: on `queue`, at `due`.
struct TimedRelease {
  SlotReleaseQueue* queue = nullptr;
  SlotReleaseQueue::Clock::time_point due;
};

class AisOutput {
 public:
  // Throws core::ConfigError (naming `json_path`) when the UDP destination cannot be set up or
  // the log cannot be created. Relative log paths are under out_dir.
  AisOutput(const AisOutputConfig& config, const std::string& source_name,
            const std::string& out_dir, const std::string& scenario_file,
            const std::string& json_path);
  ~AisOutput();
  AisOutput(const AisOutput&) = delete;
  AisOutput& operator=(const AisOutput&) = delete;

  // rx_utc_s: the slot's UTC (the c: tag). release: real-time runs only; null sends at once.
  void write(const std::vector<std::string>& sentences, double rx_utc_s,
             const TimedRelease* release = nullptr);
  void finish();  // closes the log; throws io::OutputError when it could not be written
  nlohmann::json metrics() const;
  const std::string& log_path() const { return log_path_; }

 private:
  std::string source_;
  bool udp_tag_block_ = false;
  std::unique_ptr<io::UdpSender> udp_;
  std::unique_ptr<io::OutputFile> log_;  // NAME.partial until the run completes
  std::string log_path_;
  std::uint64_t messages_ = 0, sentences_ = 0;
  SlotReleaseCounters released_;  // real-time runs
};

}  // namespace vw::ais
