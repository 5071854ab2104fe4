#include "sensors/nmea_outputs.h"

#include <algorithm>
#include <filesystem>
#include <optional>

#include "core/config_error.h"
#include "io/nmea_log_writer.h"
#include "io/tcp_server.h"
#include "io/udp_sender.h"
#include "protocols/nmea0183.h"

namespace vw::sensors {

struct NmeaOutputs::Sink {
  OutputConfig config;
  std::optional<io::UdpSender> udp;
  std::unique_ptr<io::TcpServer> tcp;
  std::unique_ptr<io::NmeaLogWriter> log;
  int line_count = 0;  // IEC 61162-450 tag block counter, 1..999
  std::uint64_t sentences = 0;
  std::string batch;

  bool accepts(std::string_view platform) const {
    return config.sources.empty() || std::find(config.sources.begin(), config.sources.end(),
                                               platform) != config.sources.end();
  }
};

NmeaOutputs::NmeaOutputs(const std::vector<OutputConfig>& outputs, const std::string& scenario_file,
                         const std::string& out_dir) {
  for (const auto& o : outputs) {
    auto s = std::make_unique<Sink>();
    s->config = o;
    try {
      switch (o.kind) {
        case OutputConfig::Kind::kUdp:
        case OutputConfig::Kind::kIec450: {
          io::UdpSenderOptions u;
          u.host = o.host;
          u.port = o.port;
          u.bind_address = o.bind_address;
          s->udp.emplace(u);
          if (o.kind == OutputConfig::Kind::kIec450 && !s->udp->is_multicast()) {
            throw core::ConfigError(scenario_file, o.json_path + "/group",
                                    "'" + o.host + "' is not a multicast group",
                                    "IEC 61162-450 uses 239.192.0.x");
          }
          break;
        }
        case OutputConfig::Kind::kTcp:
          s->tcp = std::make_unique<io::TcpServer>(
              io::TcpServerOptions{o.bind_address, o.port, o.max_clients, o.client_buffer_bytes});
          break;
        case OutputConfig::Kind::kLog: {
          std::filesystem::path p(o.file);
          if (p.is_relative()) p = std::filesystem::path(out_dir) / p;
          s->log = std::make_unique<io::NmeaLogWriter>(p.string(), o.timestamps);
          break;
        }
      }
    } catch (const io::UdpSenderError& e) {
      throw core::ConfigError(scenario_file, o.json_path, e.what(),
                              "check host, port and bind_address");
    } catch (const io::TcpServerError& e) {
      throw core::ConfigError(scenario_file, o.json_path, e.what(),
                              "choose a free port or another bind_address");
    } catch (const std::runtime_error& e) {
      if (dynamic_cast<const core::ConfigError*>(&e)) throw;
      throw core::ConfigError(scenario_file, o.json_path, e.what(),
                              "check the log file's directory");
    }
    sinks_.push_back(std::move(s));
  }
}

NmeaOutputs::~NmeaOutputs() = default;

void NmeaOutputs::emit(const Sentence& s) {
  ++sentences_;
  if (sinks_.empty()) return;
  pending_.push_back({s.platform_id, s.source, s.utc_s, pending_text_.size(), s.text.size()});
  pending_text_ += s.text;
}

void NmeaOutputs::flush() {
  // A 10 Hz gyro and a 1 Hz GPS emit their samples of a step one sensor after the other: the
  // stream goes out in time order (stable: equal times keep the sensors' order).
  std::stable_sort(pending_.begin(), pending_.end(),
                   [](const Pending& a, const Pending& b) { return a.utc_s < b.utc_s; });
  for (auto& sink : sinks_) {
    if (sink->tcp) sink->tcp->poll();
    sink->batch.clear();
    for (const Pending& s : pending_) {
      if (!sink->accepts(s.platform_id)) continue;
      const std::string_view text(pending_text_.data() + s.offset, s.size);
      ++sink->sentences;
      const auto bytes = [](std::string_view v) {
        return std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(v.data()),
                                             v.size());
      };
      switch (sink->config.kind) {
        case OutputConfig::Kind::kUdp:
          sink->udp->send(bytes(text));
          break;
        case OutputConfig::Kind::kIec450: {
          sink->line_count = sink->line_count % 999 + 1;
          sink->udp->send(
              bytes(protocols::nmea::iec61162_450_datagram(s.source, sink->line_count, text)));
          break;
        }
        case OutputConfig::Kind::kTcp:
          sink->batch += text;
          break;
        case OutputConfig::Kind::kLog:
          sink->log->write(s.utc_s, text);
          break;
      }
    }
    if (sink->tcp && !sink->batch.empty()) sink->tcp->broadcast(sink->batch);
  }
  pending_.clear();
  pending_text_.clear();
}

void NmeaOutputs::finish() {
  flush();
  for (auto& sink : sinks_) {
    if (sink->log) sink->log->finish();
  }
}

std::uint16_t NmeaOutputs::tcp_port(std::size_t index) const {
  for (const auto& s : sinks_) {
    if (s->tcp && index-- == 0) return s->tcp->local_port();
  }
  return 0;
}

nlohmann::json NmeaOutputs::metrics() const {
  nlohmann::json sinks = nlohmann::json::array();
  for (const auto& s : sinks_) {
    nlohmann::json m;
    m["sentences"] = s->sentences;
    switch (s->config.kind) {
      case OutputConfig::Kind::kUdp:
      case OutputConfig::Kind::kIec450: {
        const auto c = s->udp->counters();
        m["type"] = s->config.kind == OutputConfig::Kind::kUdp ? "udp" : "iec61162_450";
        m["destination"] = s->udp->destination_name();
        m["datagrams_sent"] = c.sent_datagrams;
        m["dropped"] = c.dropped();
        m["dropped_refused"] = c.dropped_refused;
        m["dropped_would_block"] = c.dropped_would_block;
        break;
      }
      case OutputConfig::Kind::kTcp: {
        const auto& c = s->tcp->counters();
        m["type"] = "tcp";
        m["port"] = s->tcp->local_port();
        m["clients_accepted"] = c.clients_accepted;
        m["clients_rejected"] = c.clients_rejected;
        m["clients_dropped_slow"] = c.clients_dropped_slow;
        m["clients_closed"] = c.clients_closed;
        m["bytes_sent"] = c.bytes_sent;
        m["bytes_dropped"] = c.bytes_dropped;
        m["dropped"] = c.clients_dropped_slow;
        break;
      }
      case OutputConfig::Kind::kLog:
        m["type"] = "log";
        m["file"] = s->log->path();
        m["lines"] = s->log->lines();
        m["dropped"] = 0;
        break;
    }
    sinks.push_back(m);
  }
  return sinks;
}

}  // namespace vw::sensors
