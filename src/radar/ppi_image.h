#pragma once
// A plan position indicator picture of one revolution for people to look at: the chart (land
// filled, sea dark) underneath, the video on top in amber, north up, the antenna in the centre.
#include <cstdint>
#include <string>
#include <vector>

#include "radar/radar_parameters.h"
#include "radar/radar_world.h"

namespace vw::radar {

struct PpiMarker {  // true vessel positions, drawn as small rings (to compare with the echoes)
  double x_m = 0, y_m = 0;
};

// `video`: azimuths × range_cells counts, spoke 0 first, spoke 0 at true north, which is
// `true_north_grid_rad` (γ) from the picture's up (grid north of the net). Throws
// io::OutputError naming the file when it cannot be written (PATH.partial until the run ends).
void write_ppi_png(const std::string& path, const RadarParameters& p, double antenna_x_m,
                   double antenna_y_m, const std::vector<std::uint8_t>& video,
                   const RadarWorld& world, const std::vector<PpiMarker>& markers,
                   int size_px = 1024, double true_north_grid_rad = 0.0);

}  // namespace vw::radar
