#pragma once
// The run's sensors seen from the browser station (docs/web-station.md): each shore station's
// AIS receptions and each radar's video, plots and tracks, handed to the station's
// SensorPictures as they come out of the observers (listeners; the outputs are unchanged).
#include <memory>
#include <vector>

#include "core/geodesy.h"
#include "vessel/traffic_view.h"
#include "web/web_station.h"

namespace vw::scenario {

void connect_sensors_to_web(const std::vector<std::unique_ptr<vessel::StepObserver>>& observers,
                            web::WebStation& station, const core::NetGeoreference* georeference);

}  // namespace vw::scenario
