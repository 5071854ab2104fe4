#pragma once
// The AIS picture of a finished run's shore stations at any time, for `vwsim view`
// (docs/web-station.md, "View a finished run"): the messages of each station's log, fed in time
// order into the same AisPicture the live run fills, up to the slider's time, so that
// GET /api/ais?station=&t_s= answers as the live run did at that time.
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "web/ais_log_reader.h"
#include "web/ais_picture.h"

namespace vw::web {

class AisReplay {
 public:
  // One log per station (their own reports, !AIVDO, are left out: the live picture never has
  // them). vessel_of_mmsi: the truth's vessel of each ship MMSI the run gave (may be empty).
  AisReplay(std::vector<AisStationPlace> stations, std::vector<AisLog> logs,
            std::map<std::uint32_t, std::string> vessel_of_mmsi);

  // AisPicture::json at utc_s: what the station had received by then.
  std::optional<std::string> json(const std::optional<std::string>& station, double utc_s);
  long messages() const { return messages_; }

 private:
  struct Message {
    double rx_utc_s;
    std::vector<std::uint8_t> bits;
    std::string vessel_id;
  };
  struct Station {
    std::vector<Message> messages;  // in reception order
    // The picture of the last answer: fed on when the slider goes forward, anew when back.
    std::unique_ptr<AisPicture> picture;
    std::size_t fed = 0;
    double fed_to_utc_s = 0.0;
  };
  std::vector<AisStationPlace> places_;
  std::map<std::string, Station> stations_;
  long messages_ = 0;
  std::mutex mutex_;
};

}  // namespace vw::web
