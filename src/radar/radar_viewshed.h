#pragma once
// Whether a radar can see a target (docs/radar.md §3, the viewshed): the target's top is inside
// the radar horizon (4/3-earth refraction by default) and above the elevation of every wall in
// front of it along the line of sight (land, shore constructions; bridges have water under
// the deck and do not occlude). Model-mode plots and the scorer's radar coverage use it.
#include <vector>

#include "radar/radar_parameters.h"
#include "radar/radar_scene.h"

namespace vw::radar {

// `world` may be null (open water: only the horizon counts). `hits` is scratch space.
bool in_viewshed(const StaticScene* world, const RadarParameters& p, double antenna_x_m,
                 double antenna_y_m, double grid_azimuth_rad, double range_m, double height_m,
                 std::vector<RayHit>& hits);

}  // namespace vw::radar
