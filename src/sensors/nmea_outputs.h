#pragma once
// The sinks of the NMEA stream: UDP datagrams (one sentence each, the 10110 convention), a TCP
// server for many consumers, IEC 61162-450 multicast datagrams (UdPbC + tag block with the
// sensor's system function id and a line counter), and time-stamped log files. Sentences of a
// step are collected and handed out at its end; no sink can block the simulation.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sensors/sensor.h"
#include "sensors/sensors_section.h"

namespace vw::sensors {

class NmeaOutputs final : public SentenceSink {
 public:
  // Opens every sink; throws core::ConfigError naming the output's JSON path when a socket
  // cannot be bound or a file created. Relative log paths resolve against out_dir.
  NmeaOutputs(const std::vector<OutputConfig>& outputs, const std::string& scenario_file,
              const std::string& out_dir);
  ~NmeaOutputs() override;

  void emit(const Sentence& s) override;
  // Hands the step's sentences to the sinks.
  void flush();
  void finish();
  nlohmann::json metrics() const;
  std::uint64_t sentences() const { return sentences_; }
  // The TCP server's port (tests ask for port 0); 0 when there is none.
  std::uint16_t tcp_port(std::size_t index = 0) const;

 private:
  struct Sink;
  // A step's sentences: texts back to back in one reused string (no allocation per sentence).
  struct Pending {
    std::string_view platform_id, source;
    double utc_s = 0.0;
    std::size_t offset = 0, size = 0;
  };
  std::vector<std::unique_ptr<Sink>> sinks_;
  std::vector<Pending> pending_;
  std::string pending_text_;
  std::uint64_t sentences_ = 0;
};

}  // namespace vw::sensors
