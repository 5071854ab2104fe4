#pragma once
// GET /api/state and the WebSocket's state messages: a LivePicture as JSON
// (docs/web-station.md, "API").
#include <string>

#include "web/live_picture.h"

namespace vw::web {

std::string state_json(const LivePicture& picture);

}  // namespace vw::web
