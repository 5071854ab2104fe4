#include "enc2sumo/convert.h"

#include <chrono>
#include <filesystem>
#include <random>

#include "enc2sumo/output.h"

namespace vw::converters {
namespace fs = std::filesystem;

namespace {
// Removes the temporary folder unless the run succeeded and emptied it.
struct TempDir {
  fs::path path;
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};
}  // namespace

ConvertResult convert(const ConvertOptions& options) {
  auto t0 = std::chrono::steady_clock::now();
  if (options.out_dir.empty()) throw std::invalid_argument("--out DIR is required");
  if (options.charts.empty()) throw std::invalid_argument("no CHART given");
  const std::string name =
      options.name.empty() ? fs::path(options.charts.front()).stem().string() : options.name;

  ChartSet charts = ChartSet::read(options.charts);
  const std::vector<DepthClass> classes = depth_classes(charts, options.network);
  const OGRGeometry& water = *classes[0].water;
  Network net = build_network(charts, classes, options.network);

  fs::create_directories(options.out_dir);
  std::random_device rd;
  TempDir tmp{fs::path(options.out_dir) / (".enc2sumo-" + name + "-" + std::to_string(rd()))};
  fs::create_directories(tmp.path);
  auto in_tmp = [&](const std::string& ext) { return (tmp.path / (name + ext)).string(); };
  write_plain_xml(charts, net, options.network, in_tmp(".nod.xml"), in_tmp(".edg.xml"));
  run_netconvert(charts, in_tmp(".nod.xml"), in_tmp(".edg.xml"), in_tmp(".net.xml"),
                 in_tmp(".netconvert.log"), classes.size() > 1);
  FrameOffset offset = net_offset_of(charts, in_tmp(".net.xml"));
  write_world(charts, classes, net, options.network, offset, name + ".net.xml",
              in_tmp(".world.json"));
  if (!options.render_png.empty()) render_png(charts, water, net, options.render_png + ".tmp");

  ConvertResult r;
  auto place = [&](const std::string& ext) {
    fs::path dst = fs::path(options.out_dir) / (name + ext);
    fs::rename(in_tmp(ext), dst);
    return dst.string();
  };
  r.nod_file = place(".nod.xml");
  r.edg_file = place(".edg.xml");
  place(".netconvert.log");
  r.world_file = place(".world.json");
  if (!options.render_png.empty()) {
    fs::rename(options.render_png + ".tmp", options.render_png);
    r.png_file = options.render_png;
  }
  r.net_file = place(".net.xml");  // last: its presence means the run completed
  r.structure = net.structure;
  r.nodes = net.nodes.size();
  r.links = net.links.size();
  r.terminals = net.terminals;
  r.grid_spacing_m = net.grid_spacing_m;
  for (const auto& l : net.links) r.total_length_m += l.length_m(), r.one_way_links += l.one_way;
  r.warnings = charts.warnings();
  r.warnings.insert(r.warnings.end(), net.warnings.begin(), net.warnings.end());
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace vw::converters
