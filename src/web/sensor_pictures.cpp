#include "web/sensor_pictures.h"

#include "web/http_answer.h"

namespace vw::web {
namespace {

namespace http = boost::beast::http;

HttpResponse not_found(const std::string& message) {
  return error_answer(http::status::not_found, message);
}

}  // namespace

std::optional<HttpResponse> SensorPictures::handle(const std::string& path,
                                                   const std::string& query, double now_utc_s) {
  if (path == "/api/ais") {
    const auto station = query_value(query, "station");
    if (auto body = ais_.json(station, now_utc_s)) return answer(http::status::ok, *body);
    return not_found("no AIS shore station " + *station + " (GET /api/ais lists them)");
  }
  const std::string radar = "/api/radar";
  if (path == radar) return answer(http::status::ok, radar_.list_json());
  if (path.rfind(radar + "/", 0) != 0) return std::nullopt;
  std::string id = path.substr(radar.size() + 1);
  const std::string video = "/video.png";
  if (id.size() > video.size() && id.compare(id.size() - video.size(), video.size(), video) == 0) {
    id.resize(id.size() - video.size());
    const auto png = radar_.png(id);
    if (!png) return not_found("radar " + id + " has no complete revolution yet");
    HttpResponse r = answer(http::status::ok, *png->second, "image/png");
    r.set("X-Revolution", std::to_string(png->first));
    return r;
  }
  if (auto body = radar_.radar_json(id)) return answer(http::status::ok, *body);
  return not_found("no radar " + id + " (GET /api/radar lists them)");
}

nlohmann::json SensorPictures::counters_json() const {
  const RadarPicture::Counters c = radar_.counters();
  return {{"ais_messages", ais_.messages()},
          {"radar_revolutions", c.revolutions},
          {"radar_revolutions_drawn", c.drawn},
          {"radar_revolutions_unseen", c.unseen}};
}

}  // namespace vw::web
