#pragma once
// The sensors of a finished run for `vwsim view` (docs/web-station.md, "View a finished run"):
// the same read-only API as a live run's SensorPictures (sensor_pictures.h), answered from the
// run's files at the time the page asks for (`t_s=`, simulation seconds; the first logged time
// without it):
//   GET /api/ais[?station=NAME&t_s=T]     from the stations' AIS logs (ais_replay.h)
//   GET /api/radar[?t_s=T]                the radars of the CAT240 pcaps and tracks files
//   GET /api/radar/ID?t_s=T               the revolution complete at T, the tracks as they stood
//   GET /api/radar/ID/video.png?revolution=N (or ?t_s=T)   that revolution, drawn as live
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "web/ais_replay.h"
#include "web/cat240_pcap_index.h"
#include "web/http_server.h"
#include "web/radar_picture.h"

namespace vw::web {

// One report of a radar's track, as its tracks CSV or CAT010 pcap has it.
struct ReplayTrackReport {
  double t_s = 0.0;
  int number = 0;
  double lat_deg = 0.0, lon_deg = 0.0;
  double sog_mps = 0.0, cog_deg = 0.0;
};

struct AntennaPlace {
  double lat_deg = 0.0, lon_deg = 0.0;
};

struct RadarReplaySource {
  std::string id;
  std::shared_ptr<const Cat240PcapIndex> video;  // null: no video (processing in model mode)
  std::vector<ReplayTrackReport> tracks;         // in time order; confirmed reports only
  // Where the antenna was at t_s (a ship's radar moves with its ship); nullopt: not known then.
  std::function<std::optional<AntennaPlace>(double t_s)> antenna_at;
  double max_range_m = 0.0;        // without video: from the scenario
  double rotation_period_s = 0.0;  // without video: from the scenario
};

class SensorReplay {
 public:
  // start_utc_s: UTC of simulation time 0; first_t_s: the time answered without t_s.
  SensorReplay(std::unique_ptr<AisReplay> ais, std::vector<RadarReplaySource> radars,
               double start_utc_s, double first_t_s);

  // The answer for the paths above, nullopt for any other path.
  std::optional<HttpResponse> handle(const std::string& path, const std::string& query);

  std::size_t radar_count() const { return radars_.size(); }

 private:
  struct Radar {
    RadarReplaySource source;
    RadarPicture picture;  // the revolution shown, drawn by the live run's code
    long loaded = -1;
  };
  std::string radar_json(Radar& radar, double t_s) const;
  std::optional<HttpResponse> video_png(Radar& radar, const std::string& query, double t_s);
  std::optional<AntennaPlace> antenna(const Radar& radar, double t_s) const;

  std::unique_ptr<AisReplay> ais_;
  std::map<std::string, std::unique_ptr<Radar>> radars_;
  double start_utc_s_ = 0.0, first_t_s_ = 0.0;
  std::mutex mutex_;
};

}  // namespace vw::web
