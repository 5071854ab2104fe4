#include "scenario/web_sensor_link.h"

#include <cmath>

#include "ais/ais_system.h"
#include "core/angles.h"
#include "radar/radar_system.h"
#include "web/sensor_pictures.h"

namespace vw::scenario {
namespace {

web::RadarGeometry geometry_of(const radar::RadarParameters& p) {
  return {p.azimuths,      p.range_cells, p.video_bits,
          p.cell_size_m(), p.max_range_m, p.rotation_period_s};
}

// Net frame → latitude and longitude for the page.
class WebRadarListener final : public radar::RadarListener {
 public:
  WebRadarListener(web::RadarPicture& picture, const core::NetGeoreference& georeference)
      : picture_(picture), geo_(georeference) {}

  void spokes(const std::string& radar_id, const radar::RadarParameters& p, double t_s,
              double antenna_x_m, double antenna_y_m, std::uint64_t first_spoke,
              std::uint32_t count, const std::uint8_t* cells) override {
    const core::GeoPoint antenna = geo_.to_geo({antenna_x_m, antenna_y_m});
    picture_.add_spokes(radar_id, geometry_of(p), antenna.lat_deg, antenna.lon_deg, t_s,
                        first_spoke, count, cells);
  }

  void processed(const std::string& radar_id, const radar::RadarParameters& p, double t_s,
                 double antenna_x_m, double antenna_y_m, double true_north_grid_rad,
                 const std::vector<radar::RadarPlot>& plots,
                 const std::vector<radar::RadarTrack>& tracks) override {
    std::vector<web::RadarPlotPlace> plot_places;
    plot_places.reserve(plots.size());
    for (const auto& plot : plots) {
      const core::GeoPoint g = geo_.to_geo({plot.x_m, plot.y_m});
      plot_places.push_back({plot.t_s, g.lat_deg, g.lon_deg});
    }
    std::vector<web::RadarTrackPlace> track_places;
    for (const auto& t : tracks) {
      const auto& x = t.filter.state();
      const core::GeoPoint g = geo_.to_geo({x[0], x[1]});
      const core::EastNorth v = core::grid_to_true({x[2], x[3]}, true_north_grid_rad);
      track_places.push_back({t.number, t.confirmed, g.lat_deg, g.lon_deg,
                              std::hypot(v.east, v.north),
                              core::rad_to_deg(core::heading_of_rad(v.east, v.north))});
    }
    const core::GeoPoint antenna = geo_.to_geo({antenna_x_m, antenna_y_m});
    picture_.processed(radar_id, geometry_of(p), antenna.lat_deg, antenna.lon_deg, t_s,
                       std::move(plot_places), std::move(track_places));
  }

 private:
  web::RadarPicture& picture_;
  const core::NetGeoreference& geo_;
};

}  // namespace

void connect_sensors_to_web(const std::vector<std::unique_ptr<vessel::StepObserver>>& observers,
                            web::WebStation& station, const core::NetGeoreference* georeference) {
  if (!georeference) return;  // the page places everything by latitude and longitude
  web::SensorPictures& pictures = station.sensor_pictures();
  for (const auto& o : observers) {
    if (auto* ais = dynamic_cast<ais::AisSystem*>(o.get())) {
      std::vector<web::AisStationPlace> places;
      for (const auto& r : ais->receiver_places())
        places.push_back({r.name, r.position.lat_deg, r.position.lon_deg});
      pictures.ais().set_stations(std::move(places));
      ais->add_reception_listener([&pictures](const ais::MessageReceived& m) {
        pictures.ais().receive(m.receiver, m.rx_utc_s, m.bits, m.vessel_id);
      });
    } else if (auto* radar = dynamic_cast<radar::RadarSystem*>(o.get())) {
      radar->set_listener(std::make_shared<WebRadarListener>(pictures.radar(), *georeference));
    }
  }
}

}  // namespace vw::scenario
