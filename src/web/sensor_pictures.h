#pragma once
// What the run's sensors give the web station (docs/web-station.md): each shore station's AIS
// picture and each radar's PPI, plots and tracks, fed from the run and served read-only:
//   GET /api/ais                       the stations
//   GET /api/ais?station=NAME          the targets that station received, with their age
//   GET /api/radar                     the radars
//   GET /api/radar/ID                  the latest revolution's place, time, plots and tracks
//   GET /api/radar/ID/video.png        that revolution as a georeferenced PNG
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "web/ais_picture.h"
#include "web/http_server.h"
#include "web/radar_picture.h"

namespace vw::web {

class SensorPictures {
 public:
  AisPicture& ais() { return ais_; }
  RadarPicture& radar() { return radar_; }

  // The answer for the paths above (now_utc_s: the UTC of the latest step), nullopt for any
  // other path.
  std::optional<HttpResponse> handle(const std::string& path, const std::string& query,
                                     double now_utc_s);
  nlohmann::json counters_json() const;

 private:
  AisPicture ais_;
  RadarPicture radar_;
};

}  // namespace vw::web
