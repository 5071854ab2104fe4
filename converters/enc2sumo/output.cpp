#include "enc2sumo/output.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/geodesy.h"
#include "core/sumo_home.h"
#include "enc2sumo/starboard_offset.h"

extern char** environ;

namespace vw::converters {

namespace {

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

std::string lonlat(const ChartSet& charts, XY p) {
  double x = p.x, y = p.y;
  charts.to_geo(x, y);
  return fixed(x, 9) + "," + fixed(y, 9);
}

std::string read_tail(const std::string& file, size_t max_chars) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  return s.size() > max_chars ? "..." + s.substr(s.size() - max_chars) : s;
}

}  // namespace

void write_plain_xml(const ChartSet& charts, const Network& net, const NetworkOptions& options,
                     const std::string& nod_file, const std::string& edg_file) {
  std::ofstream nod(nod_file);
  if (!nod) throw std::runtime_error(nod_file + ": cannot write");
  nod << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<!-- enc2sumo from " << xml_escape(charts.sources_text())
      << ": x = longitude, y = latitude (WGS 84);"
      << " netconvert (option proj.utm) projects them -->\n<nodes>\n";
  for (const auto& n : net.nodes) {
    double x = n.p.x, y = n.p.y;
    charts.to_geo(x, y);
    nod << "    <node id=\"" << n.id << "\" x=\"" << fixed(x, 9) << "\" y=\"" << fixed(y, 9)
        << "\" type=\"unregulated\"";
    if (n.junction_radius_m > 0.0) nod << " radius=\"" << fixed(n.junction_radius_m, 1) << "\"";
    nod << ">\n        <param key=\"kind\" value=\"" << xml_escape(n.kind) << "\"/>\n    </node>\n";
  }
  nod << "</nodes>\n";

  std::ofstream edg(edg_file);
  if (!edg) throw std::runtime_error(edg_file + ": cannot write");
  edg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- enc2sumo: every waterway link as a pair "
         "of "
         "opposite edges; shapes in longitude,latitude -->\n<edges>\n";
  for (const auto& l : net.links) {
    for (int dir = 0; dir < 2; ++dir) {
      const bool fwd = dir == 0;
      std::vector<XY> shape = l.shape;
      if (!fwd) std::reverse(shape.begin(), shape.end());
      if (l.one_way && !follows_tss(shape, *l.tss_orient_deg)) continue;
      // The two directions side by side: each shape half the gap to its starboard side, the
      // lane to the right of it (spreadType right); a one-way lane keeps to the link line.
      const std::vector<XY> laid = l.one_way ? shape : offset_to_starboard(shape, l.half_gap_m);
      std::string shape_text;
      for (const auto& p : laid) {
        if (!shape_text.empty()) shape_text += ' ';
        shape_text += lonlat(charts, p);
      }
      edg << "    <edge id=\"" << (fwd ? "" : "-") << l.id << "\" from=\""
          << net.nodes[fwd ? l.from : l.to].id << "\" to=\"" << net.nodes[fwd ? l.to : l.from].id
          << "\" priority=\"1\" numLanes=\"1\" speed=\"" << fixed(options.speed_mps, 2)
          << "\" allow=\"ship\" width=\"" << fixed(l.lane_width_m, 2) << "\" spreadType=\""
          << (l.one_way ? "center" : "right") << "\"";
      if (!l.name.empty()) edg << " name=\"" << xml_escape(l.name) << "\"";
      edg << " shape=\"" << shape_text << "\">\n";
      auto param = [&](const std::string& k, const std::string& v) {
        edg << "        <param key=\"" << k << "\" value=\"" << xml_escape(v) << "\"/>\n";
      };
      param("structure", l.structure);
      param("water_width_m", fixed(l.water_width_m, 1));
      if (l.least_depth_m) param("vw.least_depth_m", fixed(*l.least_depth_m, 2));
      if (l.vertical_clearance_m)
        param("vw.vertical_clearance_m", fixed(*l.vertical_clearance_m, 2));
      if (!l.bridge.empty()) param("bridge", l.bridge);
      if (l.bridge_verclr_m) param("bridge_verclr_m", fixed(*l.bridge_verclr_m, 2));
      if (l.bridge_horclr_m) param("bridge_horclr_m", fixed(*l.bridge_horclr_m, 2));
      if (l.overhead_verclr_m) param("overhead_verclr_m", fixed(*l.overhead_verclr_m, 2));
      auto km_a = fwd ? l.km_from : l.km_to, km_b = fwd ? l.km_to : l.km_from;
      if (km_a) param("km_from", fixed(*km_a, 3));
      if (km_b) param("km_to", fixed(*km_b, 3));
      if (!l.lock.empty()) param("lock", l.lock);
      if (l.tss_orient_deg) {
        param("tss_orient_deg", fixed(*l.tss_orient_deg, 1));
        param("tss_with_traffic", follows_tss(shape, *l.tss_orient_deg) ? "true" : "false");
      }
      edg << "    </edge>\n";
    }
  }
  edg << "</edges>\n";
  if (!nod || !edg) throw std::runtime_error(edg_file + ": write failed");
}

namespace {

// Runs a program in the folder `cwd`, its output to log_file (a path relative to cwd).
int spawn_and_wait(const std::vector<std::string>& args, const std::string& cwd,
                   const std::string& log_file) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  // The child inherits SUMO_HOME so netconvert finds its schemas and type maps.
  vw::core::ensure_sumo_home();
  pid_t pid = 0;
  int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0)
    throw std::runtime_error(args[0] + ": cannot start (" + std::strerror(rc) +
                             "); is SUMO installed?");
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) throw std::runtime_error(args[0] + ": waitpid failed");
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

void run_netconvert(const ChartSet& charts, const std::string& nod_file,
                    const std::string& edg_file, const std::string& net_file,
                    const std::string& log_file, bool turn_anywhere) {
  // Run in the output folder with plain file names, so the net's header names no temporary paths.
  const std::string dir = std::filesystem::path(net_file).parent_path().string();
  auto base = [](const std::string& f) { return std::filesystem::path(f).filename().string(); };
  std::vector<std::string> args{"netconvert",
                                "--node-files",
                                base(nod_file),
                                "--edge-files",
                                base(edg_file),
                                "--proj.utm",
                                "--output-file",
                                base(net_file),
                                "--junctions.corner-detail",
                                "3"};
  if (turn_anywhere) {
    args.push_back("--no-turnarounds.geometry");
    args.push_back("false");
  }
  int rc = spawn_and_wait(args, dir.empty() ? "." : dir, base(log_file));
  if (rc != 0)
    throw std::runtime_error("netconvert failed (exit " + std::to_string(rc) + "):\n" +
                             read_tail(log_file, 2000));
  // netconvert picks the zone of the first node; when that differs from the chart set's zone,
  // convert again with the chart set's projection.
  auto loc = core::read_net_location(net_file);
  if (loc.proj_parameter != charts.zone().proj_string()) {
    args[5] = "--proj";
    args.insert(args.begin() + 6, charts.zone().proj_string());
    rc = spawn_and_wait(args, dir.empty() ? "." : dir, base(log_file));
    if (rc != 0)
      throw std::runtime_error("netconvert failed (exit " + std::to_string(rc) + "):\n" +
                               read_tail(log_file, 2000));
  }
}

FrameOffset net_offset_of(const ChartSet& charts, const std::string& net_file) {
  auto loc = core::read_net_location(net_file);
  if (loc.proj_parameter != charts.zone().proj_string()) {
    throw std::runtime_error(net_file + ": projection '" + loc.proj_parameter +
                             "' is not the chart set's '" + charts.zone().proj_string() + "'");
  }
  return {loc.offset_x_m, loc.offset_y_m};
}

// ---------------------------------------------------------------------------------------------
// World geometry

namespace {

using nlohmann::json;

json point_coords(double x, double y, FrameOffset o) {
  return json::array(
      {std::round((x + o.dx_m) * 100.0) / 100.0, std::round((y + o.dy_m) * 100.0) / 100.0});
}
json line_coords(const OGRSimpleCurve* l, FrameOffset o) {
  json a = json::array();
  for (int i = 0; i < l->getNumPoints(); ++i) a.push_back(point_coords(l->getX(i), l->getY(i), o));
  return a;
}
json polygon_coords(const OGRPolygon* p, FrameOffset o) {
  json a = json::array();
  for (const auto* ring : *p) a.push_back(line_coords(ring, o));
  return a;
}

json geometry_json(const OGRGeometry* g, FrameOffset o) {
  switch (wkbFlatten(g->getGeometryType())) {
    case wkbPoint: {
      const auto* p = g->toPoint();
      json c = point_coords(p->getX(), p->getY(), o);
      if (p->Is3D()) c.push_back(p->getZ());
      return {{"type", "Point"}, {"coordinates", c}};
    }
    case wkbLineString:
      return {{"type", "LineString"}, {"coordinates", line_coords(g->toLineString(), o)}};
    case wkbPolygon:
      return {{"type", "Polygon"}, {"coordinates", polygon_coords(g->toPolygon(), o)}};
    case wkbMultiPoint: {
      json a = json::array();
      for (const auto* p : *g->toMultiPoint()) {
        json c = point_coords(p->getX(), p->getY(), o);
        if (p->Is3D()) c.push_back(p->getZ());
        a.push_back(c);
      }
      return {{"type", "MultiPoint"}, {"coordinates", a}};
    }
    case wkbMultiLineString: {
      json a = json::array();
      for (const auto* l : *g->toMultiLineString()) a.push_back(line_coords(l, o));
      return {{"type", "MultiLineString"}, {"coordinates", a}};
    }
    case wkbMultiPolygon: {
      json a = json::array();
      for (const auto* p : *g->toMultiPolygon()) a.push_back(polygon_coords(p, o));
      return {{"type", "MultiPolygon"}, {"coordinates", a}};
    }
    case wkbGeometryCollection: {
      json a = json::array();
      for (const auto* part : *g->toGeometryCollection()) {
        json j = geometry_json(part, o);
        if (!j.is_null()) a.push_back(j);
      }
      return {{"type", "GeometryCollection"}, {"geometries", a}};
    }
    default:
      return nullptr;
  }
}

// World layers: which S-57 classes go where.
const std::vector<std::pair<std::string, std::vector<std::string>>>& world_layers() {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> layers{
      {"land", {"LNDARE"}},
      {"coastline", {"COALNE"}},
      {"shoreline_construction", {"SLCONS", "PONTON", "HULKES", "DAMCON", "GATCON", "DYKCON"}},
      {"bridge", {"BRIDGE"}},
      {"overhead", {"CBLOHD", "PIPOHD", "CONVYR"}},
      {"aid",
       {"BOYLAT", "BOYCAR", "BOYSAW", "BOYSPP", "BOYISD", "BOYSAF", "BCNLAT", "BCNCAR", "BCNSPP",
        "BCNISD", "BCNSAW", "LIGHTS", "DAYMAR", "TOPMAR", "RTPBCN", "FOGSIG", "RDOSTA", "LITFLT",
        "LITVES"}},
      {"depth_area", {"DEPARE", "DRGARE"}},
      {"depth_contour", {"DEPCNT"}},
      {"sounding", {"SOUNDG"}},
      {"hazard", {"OBSTRN", "WRECKS", "UWTROC", "PILPNT", "PYLONS", "OFSPLF"}},
      {"lock", {"LOKBSN"}},
      {"berth", {"BERTHS", "MORFAC", "HRBFAC", "HRBBSN", "ACHARE", "ACHBRT"}},
      {"fairway", {"FAIRWY", "RECTRC", "NAVLNE", "TSSLPT", "TSSEPZ", "TSSBND"}},
      {"waterway_axis", {"WTWAXS"}},
      {"distance_mark", {"DISMAR"}},
      {"magnetic_variation", {"MAGVAR"}},
  };
  return layers;
}

bool numeric_attr(const std::string& a) {
  static const std::set<std::string> n{
      "DRVAL1", "DRVAL2", "VERCLR", "HORCLR", "VERCCL", "VERCOP", "VALSOU", "VALDCO", "WTWDIS",
      "DEPTH",  "HEIGHT", "ORIENT", "SIGPER", "VALNMR", "HORLEN", "HORWID", "CATLAM", "CATCAM",
      "BOYSHP", "BCNSHP", "WATLEV", "CATOBS", "CATWRK", "CATBRG", "VALMAG", "VALACM"};
  return n.count(a) > 0;
}
bool skipped_attr(const std::string& a) {
  static const std::set<std::string> s{
      "RCID",   "PRIM",      "GRUP",      "OBJL",   "RVER",   "AGEN",   "FIDN",   "FIDS",
      "LNAM",   "LNAM_REFS", "FFPT_RIND", "SORDAT", "SORIND", "SCAMIN", "SCAMAX", "RECDAT",
      "RECIND", "NAME_RCNM", "NAME_RCID", "ORNT",   "USAG",   "MASK",   "FID"};
  return s.count(a) > 0;
}

}  // namespace

void write_world(const ChartSet& charts, const std::vector<DepthClass>& class_waters,
                 const Network& net, const NetworkOptions& options, FrameOffset offset,
                 const std::string& net_file_name, const std::string& world_file) {
  json features = json::array();
  for (const auto& [layer, classes] : world_layers()) {
    for (const auto& cls : classes) {
      for (const Feature* f : charts.of_class(cls)) {
        json props{{"layer", layer}, {"class", cls}};
        for (const auto& [k, v] : f->attrs) {
          if (skipped_attr(k) || v.empty()) continue;
          auto num = numeric_attr(k) ? f->number(k) : std::nullopt;
          if (num)
            props[k] = *num;
          else
            props[k] = v;
        }
        json g = geometry_json(f->geometry.get(), offset);
        if (g.is_null()) continue;
        features.push_back({{"type", "Feature"}, {"properties", props}, {"geometry", g}});
      }
    }
  }
  const auto& classes = class_waters;
  for (size_t c = 0; c < classes.size(); ++c) {
    json props{
        {"layer", "navigable_water"}, {"class", "enc2sumo"}, {"draft_m", classes[c].draft_m}};
    if (c > 0)
      props["depth_m"] = classes[c].depth_m;  // deep classes: draught + under-keel clearance
    features.push_back({{"type", "Feature"},
                        {"properties", props},
                        {"geometry", geometry_json(classes[c].water.get(), offset)}});
  }
  json sources = json::array();
  for (const auto& si : charts.source_info()) {
    json j{{"file", si.file}, {"features", si.features}};
    if (!si.edition.empty()) j["edition"] = si.edition, j["update"] = si.update;
    sources.push_back(j);
  }
  json meta{{"format", "vw-world-geojson"},
            {"version", 1},
            {"frame", "SUMO network frame: x east, y north, metres (UTM + netOffset)"},
            {"net_file", net_file_name},
            {"proj", charts.zone().proj_string()},
            {"net_offset_m", {offset.dx_m, offset.dy_m}},
            {"draft_m", options.draft_m},
            {"structure", to_string(net.structure)},
            {"sources", sources}};
  if (classes.size() > 1) {
    json deep = json::array();
    for (size_t c = 1; c < classes.size(); ++c)
      deep.push_back({{"draft_m", classes[c].draft_m}, {"depth_m", classes[c].depth_m}});
    meta["deep_draft_classes"] = deep;
  }
  json world{{"type", "FeatureCollection"}, {"vw_world", meta}, {"features", features}};
  std::ofstream out(world_file);
  if (!out) throw std::runtime_error(world_file + ": cannot write");
  out << world.dump() << "\n";
  if (!out) throw std::runtime_error(world_file + ": write failed");
}

}  // namespace vw::converters
