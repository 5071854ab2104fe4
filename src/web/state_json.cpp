#include "web/state_json.h"

#include <nlohmann/json.hpp>

namespace vw::web {

std::string state_json(const LivePicture& picture) {
  nlohmann::json vessels = nlohmann::json::array();
  for (const LiveVessel& v : picture.vessels) {
    vessels.push_back({{"id", v.id},
                       {"type", v.type ? v.type->name : ""},
                       {"lat_deg", v.lat_deg},
                       {"lon_deg", v.lon_deg},
                       {"heading_deg", v.heading_deg},
                       {"speed_mps", v.speed_mps},
                       {"sog_mps", v.sog_mps},
                       {"cog_deg", v.cog_deg},
                       {"rot_degps", v.rot_degps},
                       {"rudder_deg", v.rudder_deg},
                       {"rpm", v.rpm},
                       {"length_m", v.type ? v.type->length_m : 0.0},
                       {"beam_m", v.type ? v.type->beam_m : 0.0},
                       {"control", v.control}});
  }
  return nlohmann::json{{"t_s", picture.t_s},
                        {"utc_s", picture.utc_s},
                        {"paused", picture.paused},
                        {"factor", picture.factor},
                        {"vessels", vessels}}
      .dump();
}

}  // namespace vw::web
