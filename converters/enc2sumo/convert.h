#pragma once
// The whole conversion: charts -> network -> plain XML -> netconvert -> .net.xml + world + PNG.
// Everything is written to a temporary folder inside the output folder and moved into place at
// the end, the .net.xml last, so a failed run never leaves a net that looks complete.
#include <string>
#include <vector>

#include "enc2sumo/network.h"

namespace vw::converters {

struct ConvertOptions {
  std::vector<std::string> charts;
  std::string out_dir;
  std::string name;        // empty: the first chart's stem
  std::string render_png;  // empty: no picture
  NetworkOptions network;
};

struct ConvertResult {
  std::string net_file, nod_file, edg_file, world_file, png_file;
  Structure structure = Structure::kOpenWater;
  size_t nodes = 0, links = 0, one_way_links = 0, terminals = 0;
  double total_length_m = 0.0;
  double grid_spacing_m = 0.0;
  std::vector<std::string> warnings;
  double seconds = 0.0;
};

ConvertResult convert(const ConvertOptions& options);

}  // namespace vw::converters
