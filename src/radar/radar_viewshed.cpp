#include "radar/radar_viewshed.h"

#include "radar/radar_physics.h"

namespace vw::radar {

bool in_viewshed(const StaticScene* world, const RadarParameters& p, double antenna_x_m,
                 double antenna_y_m, double grid_azimuth_rad, double range_m, double height_m,
                 std::vector<RayHit>& hits) {
  const double kre = p.effective_earth_radius_m();
  if (range_m > radar_horizon_m(p.antenna_height_m, height_m, kre)) return false;
  if (!world) return true;
  const double top = elevation_rad(height_m, p.antenna_height_m, range_m, kre);
  hits.clear();
  world->hits(antenna_x_m, antenna_y_m, grid_azimuth_rad, range_m, hits);
  const auto& walls = world->world().walls;
  for (const RayHit& h : hits) {
    if (h.primitive >= walls.size()) continue;
    const Wall& w = walls[h.primitive];
    if (!w.occludes || !w.reflective) continue;
    if (elevation_rad(w.top_m, p.antenna_height_m, h.range_m, kre) >= top) return false;
  }
  return true;
}

}  // namespace vw::radar
