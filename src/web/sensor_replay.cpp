#include "web/sensor_replay.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/strict_number.h"
#include "web/http_answer.h"

namespace vw::web {
namespace {

namespace http = boost::beast::http;

// A confirmed track is deleted after 3 revolutions without a plot (docs/radar-processing.md):
// a report older than this many revolutions is of a track that is gone.
constexpr double kTrackShownRevolutions = 3.5;

}  // namespace

SensorReplay::SensorReplay(std::unique_ptr<AisReplay> ais, std::vector<RadarReplaySource> radars,
                           double start_utc_s, double first_t_s)
    : ais_(std::move(ais)), start_utc_s_(start_utc_s), first_t_s_(first_t_s) {
  for (RadarReplaySource& s : radars) {
    auto r = std::make_unique<Radar>();
    if (s.video) {
      s.max_range_m = s.video->geometry().max_range_m;
      if (s.video->geometry().rotation_period_s > 0)
        s.rotation_period_s = s.video->geometry().rotation_period_s;
    }
    std::stable_sort(s.tracks.begin(), s.tracks.end(),
                     [](const auto& a, const auto& b) { return a.t_s < b.t_s; });
    r->source = std::move(s);
    const std::string id = r->source.id;
    radars_[id] = std::move(r);
  }
}

std::optional<AntennaPlace> SensorReplay::antenna(const Radar& radar, double t_s) const {
  return radar.source.antenna_at ? radar.source.antenna_at(t_s) : std::nullopt;
}

std::string SensorReplay::radar_json(Radar& radar, double t_s) const {
  const RadarReplaySource& s = radar.source;
  std::optional<std::size_t> k;
  double completed_t_s = t_s;
  if (s.video) {
    k = s.video->complete_at(start_utc_s_ + t_s);
    if (k) completed_t_s = s.video->revolutions()[*k].last_utc_s - start_utc_s_;
  }
  const AntennaPlace place = antenna(radar, completed_t_s).value_or(AntennaPlace{});
  const int range_bins = s.video ? std::min(s.video->geometry().range_cells, kMaxRangeBins) : 0;
  nlohmann::json answer{{"id", s.id},
                        {"video", s.video != nullptr},
                        {"revolution", k ? static_cast<long>(*k) : -1L},
                        {"t_s", k ? completed_t_s : 0.0},
                        // The run's UTC of the revolution's end (a live run's: the wall clock).
                        {"completed_unix_ms", std::llround((start_utc_s_ + completed_t_s) * 1e3)},
                        {"lat_deg", place.lat_deg},
                        {"lon_deg", place.lon_deg},
                        {"max_range_m", s.max_range_m},
                        {"rotation_period_s", s.rotation_period_s},
                        {"image_px", 2 * range_bins},
                        {"plots", nlohmann::json::array()}};
  // The tracks as they stood at t_s: each number's latest report, unless it is too old.
  const double oldest_t_s = t_s - kTrackShownRevolutions * std::max(s.rotation_period_s, 1.0);
  std::map<int, const ReplayTrackReport*> latest;
  const auto end = std::upper_bound(s.tracks.begin(), s.tracks.end(), t_s + 1e-9,
                                    [](double t, const ReplayTrackReport& r) { return t < r.t_s; });
  for (auto it = std::lower_bound(s.tracks.begin(), end, oldest_t_s,
                                  [](const ReplayTrackReport&r, double t) { return r.t_s < t; });
       it != end; ++it) {
    latest[it->number] = &*it;
  }
  nlohmann::json tracks = nlohmann::json::array();
  for (const auto& [number, r] : latest) {
    tracks.push_back({{"number", number},
                      {"confirmed", true},
                      {"lat_deg", r->lat_deg},
                      {"lon_deg", r->lon_deg},
                      {"sog_mps", r->sog_mps},
                      {"cog_deg", r->cog_deg}});
  }
  answer["tracks"] = std::move(tracks);
  return answer.dump();
}

std::optional<HttpResponse> SensorReplay::video_png(Radar& radar, const std::string& query,
                                                    double t_s) {
  const RadarReplaySource& s = radar.source;
  if (!s.video) return error_answer(http::status::not_found, "radar " + s.id + " has no video");
  std::optional<std::size_t> k;
  if (const auto given = query_value(query, "revolution")) {
    const auto n = core::parse_strict_number(*given);
    if (!n || *n < 0 || *n != std::floor(*n) ||
        *n >= static_cast<double>(s.video->revolutions().size())) {
      return error_answer(http::status::not_found,
                          "radar " + s.id + " has no revolution " + *given + " (0 … " +
                              std::to_string(s.video->revolutions().size()) + " − 1)");
    }
    k = static_cast<std::size_t>(*n);
  } else {
    k = s.video->complete_at(start_utc_s_ + t_s);
  }
  if (!k) {
    return error_answer(http::status::not_found,
                        "radar " + s.id + " has no complete revolution by then");
  }
  if (radar.loaded != static_cast<long>(*k)) {
    const Cat240Geometry& g = s.video->geometry();
    const double completed_t_s = s.video->revolutions()[*k].last_utc_s - start_utc_s_;
    const AntennaPlace place = antenna(radar, completed_t_s).value_or(AntennaPlace{});
    const std::vector<std::uint8_t> cells = s.video->cells_of(*k);
    const RadarGeometry geometry{g.azimuths,    g.range_cells, g.video_bits,
                                 g.cell_size_m, g.max_range_m, g.rotation_period_s};
    const auto azimuths = static_cast<std::uint64_t>(g.azimuths);
    radar.picture.add_spokes(s.id, geometry, place.lat_deg, place.lon_deg, completed_t_s,
                             *k * azimuths, static_cast<std::uint32_t>(azimuths), cells.data());
    radar.loaded = static_cast<long>(*k);
  }
  const auto png = radar.picture.png(s.id);
  if (!png) return error_answer(http::status::not_found, "radar " + s.id + ": no picture");
  HttpResponse r = answer(http::status::ok, *png->second, "image/png");
  r.set("X-Revolution", std::to_string(png->first));
  return r;
}

std::optional<HttpResponse> SensorReplay::handle(const std::string& path,
                                                 const std::string& query) {
  const std::string radar_prefix = "/api/radar";
  if (path != "/api/ais" && path != radar_prefix && path.rfind(radar_prefix + "/", 0) != 0)
    return std::nullopt;
  double t_s = first_t_s_;
  if (const auto t = query_value(query, "t_s")) {
    const auto parsed = core::parse_strict_number(*t);
    if (!parsed) {
      return error_answer(http::status::bad_request,
                          "t_s=" + *t + " is not a number of seconds (e.g. " + path + "?t_s=120)");
    }
    t_s = *parsed;
  }
  std::lock_guard lock(mutex_);
  if (path == "/api/ais") {
    const auto station = query_value(query, "station");
    if (!ais_) {
      if (!station) return answer(http::status::ok, R"({"stations":[]})");
      return error_answer(http::status::not_found, "the run has no AIS log to replay");
    }
    if (auto body = ais_->json(station, start_utc_s_ + t_s)) return answer(http::status::ok, *body);
    return error_answer(http::status::not_found,
                        "no AIS shore station " + *station + " (GET /api/ais lists them)");
  }
  if (path == radar_prefix) {
    nlohmann::json list = nlohmann::json::array();
    for (auto& [id, r] : radars_) {
      const nlohmann::json one = nlohmann::json::parse(radar_json(*r, t_s));
      list.push_back({{"id", id},
                      {"lat_deg", one["lat_deg"]},
                      {"lon_deg", one["lon_deg"]},
                      {"max_range_m", one["max_range_m"]},
                      {"video", one["video"]},
                      {"revolution", one["revolution"]}});
    }
    return answer(http::status::ok, nlohmann::json{{"radars", list}}.dump());
  }
  std::string id = path.substr(radar_prefix.size() + 1);
  const std::string video = "/video.png";
  const bool png =
      id.size() > video.size() && id.compare(id.size() - video.size(), video.size(), video) == 0;
  if (png) id.resize(id.size() - video.size());
  const auto it = radars_.find(id);
  if (it == radars_.end())
    return error_answer(http::status::not_found, "no radar " + id + " (GET /api/radar lists them)");
  if (png) return video_png(*it->second, query, t_s);
  return answer(http::status::ok, radar_json(*it->second, t_s));
}

}  // namespace vw::web
