#include "ais/ais_output.h"

#include <cmath>
#include <filesystem>

#include "core/config_error.h"
#include "protocols/nmea0183.h"

namespace vw::ais {

AisOutput::AisOutput(const AisOutputConfig& config, const std::string& source_name,
                     const std::string& out_dir, const std::string& scenario_file,
                     const std::string& json_path)
    : source_(source_name), udp_tag_block_(config.udp_tag_block) {
  if (config.udp) {
    io::UdpSenderOptions o;
    o.host = config.host;
    o.port = config.port;
    o.bind_address = config.bind_address;
    try {
      udp_ = std::make_unique<io::UdpSender>(o);
    } catch (const io::UdpSenderError& e) {
      throw core::ConfigError(
          scenario_file, json_path + "/udp", e.what(),
          "give a reachable host and port; bind_address must be an address of this host");
    }
  }
  if (!config.log_file.empty()) {
    const std::filesystem::path p(config.log_file);
    log_path_ = p.is_absolute() ? p.string() : (std::filesystem::path(out_dir) / p).string();
    try {
      log_ = std::make_unique<io::OutputFile>(log_path_);
    } catch (const io::OutputError& e) {
      throw core::ConfigError(scenario_file, json_path + "/log_file", e.what());
    }
  }
}

AisOutput::~AisOutput() = default;

void AisOutput::write(const std::vector<std::string>& sentences, double rx_utc_s,
                      const TimedRelease* release) {
  ++messages_;
  sentences_ += sentences.size();
  const auto second = static_cast<std::int64_t>(std::floor(rx_utc_s));
  const std::string tag =
      (log_ || udp_tag_block_) ? protocols::nmea::tag_block(source_, 'c', second) : std::string();
  // The encoder ends each sentence with CRLF; the tag block goes in front of the '!'.
  auto bare = [](const std::string& s) {
    std::size_t n = s.size();
    while (n > 0 && (s[n - 1] == '\n' || s[n - 1] == '\r')) --n;
    return s.substr(0, n);
  };
  if (udp_) {
    std::string datagram;
    for (const auto& s : sentences)
      datagram += (udp_tag_block_ ? tag : std::string()) + bare(s) + "\r\n";
    if (release) {
      release->queue->post(release->due, *udp_, released_, std::move(datagram));
    } else {
      udp_->send({reinterpret_cast<const std::uint8_t*>(datagram.data()), datagram.size()});
    }
  }
  if (log_ && log_->is_open()) {
    for (const auto& s : sentences) log_->print("%s%s\r\n", tag.c_str(), bare(s).c_str());
  }
}

void AisOutput::finish() {
  if (log_) log_->close();
}

nlohmann::json AisOutput::metrics() const {
  nlohmann::json j{{"messages", messages_}, {"sentences", sentences_}};
  if (udp_) {
    const auto c = udp_->counters();
    j["udp"] = {{"destination", udp_->destination_name()},
                {"sent_datagrams", c.sent_datagrams},
                {"dropped", c.dropped()}};
    if (released_.queued > 0 || released_.dropped_queue_full > 0) {
      // Real time: datagrams queued for their slot's time, refused by a full queue (not sent,
      // not in `dropped`), due after the run's end (not sent), sent more than 10 ms after their
      // slot time, the latest of them.
      j["udp"]["slot_release"] = {
          {"queued", released_.queued.load()},
          {"dropped_queue_full", released_.dropped_queue_full.load()},
          {"unsent_after_end", released_.unsent_after_end.load()},
          {"late", released_.released_late.load()},
          {"max_late_s", static_cast<double>(released_.max_late_us.load()) * 1e-6}};
    }
  }
  if (!log_path_.empty()) j["log_file"] = log_path_;
  return j;
}

}  // namespace vw::ais
