// enc2sumo CHART... --out DIR [--name NAME] [--draft-m D] [--deep-draft-m D,...] [--render PNG]
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

#include "core/strict_number.h"
#include "enc2sumo/convert.h"

namespace {
void usage(std::ostream& out) {
  out << "usage: enc2sumo CHART... --out DIR [--name NAME] [--draft-m D] [--deep-draft-m D,...]\n"
         "                [--render PNG] [--grid-m M] [--speed-mps V] [--max-lane-width-m W]\n"
         "                [--corner-radius-m R] [--junction-radius-m R] [--lane-gap F]\n"
         "  CHART: S-57 cell (.000, updates .001... beside it are applied), or an OGR source\n"
         "         (GeoJSON, GeoPackage, Shapefile, or a folder of them) whose layer names are\n"
         "         S-57 object classes (DEPARE, LNDARE, WTWAXS, DISMAR, BRIDGE, LOKBSN, ...).\n"
         "  --deep-draft-m: draughts of deep-draught classes, each with a connected network of\n"
         "         its own in water of draught + under-keel clearance (docs/enc2sumo.md).\n"
         "  --corner-radius-m: corners of the waterway become arcs of R (default 400 m, 0: none).\n"
         "  --junction-radius-m: turns through junctions drawn that wide (default 300 m).\n"
         "  --lane-gap: gap between the two directions' lanes, a fraction of a lane (0.5).\n"
         "  Writes DIR/NAME.nod.xml, .edg.xml, .net.xml (netconvert), .world.json.\n";
}
}  // namespace

int main(int argc, char** argv) {
  vw::converters::ConvertOptions o;
  try {
    for (int i = 1; i < argc; ++i) {
      std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      if (a == "--out")
        o.out_dir = value();
      else if (a == "--name")
        o.name = value();
      else if (a == "--draft-m")
        o.network.draft_m = vw::core::parse_cli_number(a, value());
      else if (a == "--deep-draft-m") {
        std::stringstream list(value());
        for (std::string d; std::getline(list, d, ',');) {
          const double draft = vw::core::parse_cli_number(a, d);
          if (!(draft > 0.0)) throw std::invalid_argument(a + " wants draughts > 0 m, got " + d);
          o.network.deep_drafts_m.push_back(draft);
        }
      } else if (a == "--render")
        o.render_png = value();
      else if (a == "--grid-m")
        o.network.grid_spacing_m = vw::core::parse_cli_number(a, value());
      else if (a == "--speed-mps")
        o.network.speed_mps = vw::core::parse_cli_number(a, value());
      else if (a == "--max-lane-width-m")
        o.network.max_lane_width_m = vw::core::parse_cli_number(a, value());
      else if (a == "--corner-radius-m" || a == "--lane-gap" || a == "--junction-radius-m") {
        const std::string text = value();
        const double v = vw::core::parse_cli_number(a, text);
        if (!(v >= 0.0)) throw std::invalid_argument(a + " wants a value >= 0, got " + text);
        (a == "--lane-gap"            ? o.network.lane_gap_fraction
         : a == "--junction-radius-m" ? o.network.junction_radius_m
                                      : o.network.corner_radius_m) = v;
      } else if (a == "-h" || a == "--help") {
        usage(std::cout);
        return 0;
      } else if (a.rfind("--", 0) == 0)
        throw std::invalid_argument("unknown option " + a);
      else
        o.charts.push_back(a);
    }
    if (o.out_dir.empty() || o.charts.empty()) {
      usage(std::cerr);
      return 2;
    }
    auto r = vw::converters::convert(o);
    for (const auto& w : r.warnings) std::cerr << "enc2sumo: warning: " << w << "\n";
    std::printf(
        "enc2sumo: %s: structure %s, %zu nodes, %zu two-way links, %zu one-way (%zu edges), "
        "%.1f km of waterway, %zu terminals%s, %.2f s\n",
        r.net_file.c_str(), vw::converters::to_string(r.structure), r.nodes,
        r.links - r.one_way_links, r.one_way_links, 2 * r.links - r.one_way_links,
        r.total_length_m / 1000.0, r.terminals,
        r.grid_spacing_m > 0
            ? (", grid " + std::to_string(static_cast<int>(r.grid_spacing_m)) + " m").c_str()
            : "",
        r.seconds);
    return 0;
  } catch (const std::invalid_argument& e) {
    std::cerr << "enc2sumo: " << e.what() << "\n";
    usage(std::cerr);
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "enc2sumo: error: " << e.what() << "\n";
    return 1;
  }
}
