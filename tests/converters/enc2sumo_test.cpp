// enc2sumo end to end: each chart is converted once per build (the nets are cached beside the
// test executable and redone when the executable or the chart is newer), then the net is checked
// against the source chart, read here with GDAL independently of the converter.
#include <fcntl.h>
#include <gdal_priv.h>
#include <gtest/gtest.h>
#include <ogrsf_frmts.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../temp_path.h"
#include "core/geodesy.h"

namespace fs = std::filesystem;
using vw::core::GeoPoint;
using vw::core::NetGeoreference;
using vw::core::NetPoint;

namespace {

const std::string kCharts = VW_TEST_DATA_DIR "/charts";
const std::string kFixture = VW_CONVERTERS_TEST_DIR "/data/inland_fixture";
const std::string kCoastal = VW_CONVERTERS_TEST_DIR "/data/coastal_fixture";

struct ChartCase {
  std::string key;
  std::vector<std::string> inputs;
  double draft_m;
  std::string structure;
  std::string deep_drafts_m;  // --deep-draft-m, "" for none
};

// GoogleTest finds a printer by this name.
void PrintTo(const ChartCase& c, std::ostream* os) {  // NOLINT(readability-identifier-naming)
  *os << c.key;
}

const std::vector<ChartCase>& cases() {
  static const std::vector<ChartCase> c{
      {"US5MA1BO", {kCharts + "/US5MA1BO.000"}, 2.0, "open_water", ""},
      {"US4MD81M", {kCharts + "/US4MD81M.000"}, 2.5, "tracks_and_fairways", ""},
      {"inland", {kFixture}, 2.0, "waterway_axis", ""},
      {"coastal", {kCoastal}, 2.0, "tracks_and_fairways", ""},
      // The ferry, feeder and tanker draughts: classes in 7.15, 9.35 and 13.42 m of water.
      {"US4MD81M_deep", {kCharts + "/US4MD81M.000"}, 2.5, "tracks_and_fairways", "6.5,8.5,12.2"},
  };
  return c;
}

struct CommandResult {
  int rc;
  std::string out;
};

CommandResult run(const std::string& cmd) {
  static int n = 0;
  const fs::path log = vw::test::process_temp_path("enc2sumo_test_" + std::to_string(n++) + ".log");
  int status = std::system((cmd + " > " + log.string() + " 2>&1").c_str());
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  fs::remove(log);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128, ss.str()};
}

std::string shq(const std::string& s) { return "'" + s + "'"; }

// ---- a small reader for netconvert's output (one element per line) ---------------------------

struct NetEdge {
  std::string id, from, to;
  bool internal = false;
  std::vector<NetPoint> lane;  // first lane's shape
  std::string allow;
  std::map<std::string, std::string> params;
};
struct NetFile {
  std::map<std::string, NetEdge> edges;
  std::map<std::string, std::set<std::string>> next;                  // normal edge -> normal edges
  std::map<std::string, std::pair<NetPoint, std::string>> junctions;  // id -> position, type
};

std::string attr(const std::string& line, const std::string& name) {
  std::smatch m;
  if (std::regex_search(line, m, std::regex("\\s" + name + "=\"([^\"]*)\""))) return m[1];
  return {};
}

std::vector<NetPoint> parse_shape(const std::string& s) {
  std::vector<NetPoint> pts;
  std::istringstream in(s);
  std::string pair;
  while (in >> pair) {
    auto c = pair.find(',');
    pts.push_back({std::stod(pair.substr(0, c)), std::stod(pair.substr(c + 1))});
  }
  return pts;
}

NetFile read_net(const std::string& file) {
  NetFile net;
  std::ifstream in(file);
  std::string line, current;
  while (std::getline(in, line)) {
    if (line.find("<edge ") != std::string::npos) {
      NetEdge e;
      e.id = attr(line, "id");
      e.from = attr(line, "from");
      e.to = attr(line, "to");
      e.internal = attr(line, "function") == "internal";
      current = e.id;
      net.edges[e.id] = e;
    } else if (line.find("<lane ") != std::string::npos && !current.empty() &&
               net.edges[current].lane.empty()) {
      net.edges[current].lane = parse_shape(attr(line, "shape"));
      net.edges[current].allow = attr(line, "allow");
    } else if (line.find("<param ") != std::string::npos && !current.empty()) {
      net.edges[current].params[attr(line, "key")] = attr(line, "value");
    } else if (line.find("</edge>") != std::string::npos) {
      current.clear();
    } else if (line.find("<junction ") != std::string::npos) {
      net.junctions[attr(line, "id")] = {{std::stod(attr(line, "x")), std::stod(attr(line, "y"))},
                                         attr(line, "type")};
    } else if (line.find("<connection ") != std::string::npos) {
      std::string from = attr(line, "from"), to = attr(line, "to");
      if (!from.empty() && from[0] != ':' && to[0] != ':') net.next[from].insert(to);
    }
  }
  return net;
}

// ---- conversions, once per build ---------------------------------------------------------------

struct Converted {
  std::string dir, net_file, world_file, nod_file, summary;
  double seconds = -1.0;  // < 0 when the cached conversion was used
  NetFile net;
  std::unique_ptr<NetGeoreference> geo;
};

fs::file_time_type newest_input(const ChartCase& c) {
  auto t = fs::last_write_time("/proc/self/exe");
  for (const auto& in : c.inputs) {
    if (fs::is_directory(in)) {
      for (const auto& e : fs::directory_iterator(in))
        t = std::max(t, fs::last_write_time(e.path()));
    } else {
      t = std::max(t, fs::last_write_time(in));
    }
  }
  t = std::max(t, fs::last_write_time(VW_ENC2SUMO));
  return t;
}

const Converted& converted(const std::string& key) {
  static std::map<std::string, std::unique_ptr<Converted>> cache;
  auto& slot = cache[key];
  if (slot) return *slot;
  const ChartCase& c =
      *std::find_if(cases().begin(), cases().end(), [&](const auto& x) { return x.key == key; });
  slot = std::make_unique<Converted>();
  Converted& r = *slot;
  r.dir = std::string(VW_CONVERTERS_OUT_DIR) + "/" + key;
  r.net_file = r.dir + "/" + key + ".net.xml";
  r.world_file = r.dir + "/" + key + ".world.json";
  r.nod_file = r.dir + "/" + key + ".nod.xml";
  const std::string summary_file = r.dir + "/summary.txt";
  // CTest runs tests in parallel processes: one converts, the others wait for it and reuse.
  fs::create_directories(VW_CONVERTERS_OUT_DIR);
  const std::string lock_file = std::string(VW_CONVERTERS_OUT_DIR) + "/" + key + ".lock";
  int lock_fd = ::open(lock_file.c_str(), O_CREAT | O_RDWR, 0644);
  if (lock_fd < 0 || ::flock(lock_fd, LOCK_EX) != 0)
    throw std::runtime_error("cannot lock " + lock_file);
  struct Unlock {
    int fd;
    ~Unlock() { ::flock(fd, LOCK_UN), ::close(fd); }
  } unlock{lock_fd};
  if (!fs::exists(r.net_file) || !fs::exists(summary_file) ||
      fs::last_write_time(r.net_file) < newest_input(c)) {
    std::string cmd = std::string(VW_ENC2SUMO);
    for (const auto& in : c.inputs) cmd += " " + shq(in);
    std::ostringstream draft;
    draft << c.draft_m;
    cmd += " --out " + shq(r.dir) + " --name " + key + " --draft-m " + draft.str() + " --render " +
           shq(r.dir + "/" + key + ".png");
    if (!c.deep_drafts_m.empty()) cmd += " --deep-draft-m " + c.deep_drafts_m;
    auto t0 = std::chrono::steady_clock::now();
    auto res = run(cmd);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (res.rc != 0) throw std::runtime_error("enc2sumo failed for " + key + ": " + res.out);
    std::ofstream(summary_file) << res.out;
    fs::last_write_time(r.net_file, fs::file_time_type::clock::now());
  }
  std::ifstream s(summary_file);
  std::getline(s, r.summary);
  r.net = read_net(r.net_file);
  r.geo = std::make_unique<NetGeoreference>(vw::core::read_net_location(r.net_file));
  return r;
}

// ---- the source chart, read with GDAL directly (lon/lat) -------------------------------------

struct GeomDeleter {
  void operator()(OGRGeometry* g) const { OGRGeometryFactory::destroyGeometry(g); }
};
using Geom = std::unique_ptr<OGRGeometry, GeomDeleter>;

struct SourceFeature {
  Geom g;
  std::map<std::string, std::string> attrs;
  OGREnvelope env;
};

std::vector<SourceFeature> read_source(const ChartCase& c, const std::string& cls) {
  GDALAllRegister();
  std::vector<SourceFeature> out;
  std::vector<std::string> files;
  for (const auto& in : c.inputs) {
    if (fs::is_directory(in))
      files.push_back(in + "/" + cls + ".geojson");
    else
      files.push_back(in);
  }
  for (const auto& f : files) {
    if (!fs::exists(f)) continue;
    const char* oo[] = {"UPDATES=APPLY", "SPLIT_MULTIPOINT=ON", nullptr};
    bool cell = f.ends_with(".000");
    std::unique_ptr<GDALDataset> ds(
        GDALDataset::Open(f.c_str(), GDAL_OF_VECTOR, nullptr, cell ? oo : nullptr));
    if (!ds) continue;
    OGRLayer* layer = cell ? ds->GetLayerByName(cls.c_str()) : ds->GetLayer(0);
    if (!layer) continue;
    for (auto& feat : *layer) {
      if (!feat->GetGeometryRef()) continue;
      SourceFeature sf;
      sf.g.reset(feat->GetGeometryRef()->clone());
      sf.g->getEnvelope(&sf.env);
      for (int i = 0; i < feat->GetFieldCount(); ++i)
        if (feat->IsFieldSetAndNotNull(i))
          sf.attrs[feat->GetFieldDefnRef(i)->GetNameRef()] = feat->GetFieldAsString(i);
      out.push_back(std::move(sf));
    }
  }
  return out;
}

// A lane as a lon/lat line, densified every 20 m in the net frame so that straight lines in the
// net are followed closely in lon/lat.
OGRLineString geo_line(const Converted& c, const std::vector<NetPoint>& pts) {
  OGRLineString l;
  for (size_t i = 0; i < pts.size(); ++i) {
    int steps = 1;
    if (i + 1 < pts.size())
      steps = std::max(
          1, static_cast<int>(std::hypot(pts[i + 1].x_m - pts[i].x_m, pts[i + 1].y_m - pts[i].y_m) /
                              20.0));
    for (int s = 0; s < (i + 1 < pts.size() ? steps : 1); ++s) {
      double t = static_cast<double>(s) / steps;
      NetPoint p = pts[i];
      if (i + 1 < pts.size())
        p = {pts[i].x_m + t * (pts[i + 1].x_m - pts[i].x_m),
             pts[i].y_m + t * (pts[i + 1].y_m - pts[i].y_m)};
      GeoPoint g = c.geo->to_geo(p);
      l.addPoint(g.lon_deg, g.lat_deg);
    }
  }
  return l;
}

// Metres of a lon/lat line that fall into the given areas.
double metres_inside(const Converted& c, const OGRLineString& line,
                     const std::vector<const SourceFeature*>& areas) {
  OGREnvelope env;
  line.getEnvelope(&env);
  double inside_deg_fraction = 0.0;
  double total_deg = line.get_Length();
  for (const auto* a : areas) {
    if (!a->env.Intersects(env) || !a->g->Intersects(&line)) continue;
    Geom part(a->g->Intersection(&line));
    if (!part) continue;
    OGRwkbGeometryType t = wkbFlatten(part->getGeometryType());
    if (t == wkbLineString) inside_deg_fraction += part->toLineString()->get_Length();
    if (t == wkbMultiLineString) inside_deg_fraction += part->toMultiLineString()->get_Length();
    if (t == wkbGeometryCollection)
      for (const auto* p : *part->toGeometryCollection())
        if (wkbFlatten(p->getGeometryType()) == wkbLineString)
          inside_deg_fraction += p->toLineString()->get_Length();
  }
  // Convert degrees of line length into metres by the line's own ratio.
  double metres = 0.0;
  for (int i = 0; i + 1 < line.getNumPoints(); ++i) {
    NetPoint a = c.geo->to_net({line.getY(i), line.getX(i)}),
             b = c.geo->to_net({line.getY(i + 1), line.getX(i + 1)});
    metres += std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
  }
  return total_deg > 0 ? metres * inside_deg_fraction / total_deg : 0.0;
}

class Enc2sumo : public ::testing::TestWithParam<ChartCase> {};

TEST_P(Enc2sumo, ConvertsWithExpectedStructure) {
  const auto& c = converted(GetParam().key);
  std::cout << "[ summary  ] " << c.summary << "\n";
  if (c.seconds >= 0)
    std::cout << "[ time     ] " << GetParam().key << " converted in " << c.seconds << " s\n";
  EXPECT_NE(c.summary.find("structure " + GetParam().structure), std::string::npos) << c.summary;
  EXPECT_GE(c.net.edges.size(), 4u);
}

TEST_P(Enc2sumo, NetLoadsInSumo) {
  const auto& c = converted(GetParam().key);
  auto r =
      run("sumo --net-file " + shq(c.net_file) + " --end 1 --no-step-log --duration-log.disable");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(r.out.find("Error"), std::string::npos) << r.out;
}

TEST_P(Enc2sumo, EveryEdgeIsTwoWayShipOnlyWithUnregulatedJunctions) {
  const auto& c = converted(GetParam().key);
  for (const auto& [id, e] : c.net.edges) {
    if (e.internal) continue;
    EXPECT_EQ(e.allow, "ship") << id;
    std::string opposite = id[0] == '-' ? id.substr(1) : "-" + id;
    // Only an edge along a traffic separation lane is one way (with its traffic).
    if (!c.net.edges.count(opposite) && e.params.count("tss_with_traffic")) {
      EXPECT_EQ(e.params.at("tss_with_traffic"), "true") << id;
      continue;
    }
    ASSERT_TRUE(c.net.edges.count(opposite)) << id << " has no opposite edge";
    EXPECT_EQ(c.net.edges.at(opposite).from, e.to);
    EXPECT_TRUE(e.params.count("water_width_m")) << id;
    EXPECT_TRUE(e.params.count("vw.least_depth_m")) << id;
  }
  for (const auto& [id, j] : c.net.junctions) {
    if (id[0] != ':') {
      EXPECT_EQ(j.second, "unregulated") << id;
    }
  }
}

TEST_P(Enc2sumo, NetworkIsStronglyConnected) {
  const auto& c = converted(GetParam().key);
  std::vector<std::string> ids;
  for (const auto& [id, e] : c.net.edges) {
    if (!e.internal) ids.push_back(id);
  }
  ASSERT_FALSE(ids.empty());
  auto reach = [&](bool forward) {
    std::map<std::string, std::set<std::string>> adj;
    for (const auto& [from, tos] : c.net.next)
      for (const auto& to : tos) forward ? adj[from].insert(to) : adj[to].insert(from);
    std::set<std::string> seen{ids[0]};
    std::vector<std::string> stack{ids[0]};
    while (!stack.empty()) {
      auto u = stack.back();
      stack.pop_back();
      for (const auto& v : adj[u])
        if (seen.insert(v).second) stack.push_back(v);
    }
    return seen.size();
  };
  EXPECT_EQ(reach(true), ids.size()) << "not every edge is reachable from " << ids[0];
  EXPECT_EQ(reach(false), ids.size()) << "not every edge reaches " << ids[0];
}

TEST_P(Enc2sumo, NoLaneCrossesLand) {
  const auto& c = converted(GetParam().key);
  auto land = read_source(GetParam(), "LNDARE");
  ASSERT_FALSE(land.empty());
  std::vector<const SourceFeature*> polys;
  for (const auto& f : land) {
    auto t = wkbFlatten(f.g->getGeometryType());
    if (t == wkbPolygon || t == wkbMultiPolygon) polys.push_back(&f);
  }
  for (const auto& [id, e] : c.net.edges) {
    OGRLineString l = geo_line(c, e.lane);
    EXPECT_LT(metres_inside(c, l, polys), 1.0)
        << id << (e.internal ? " (internal lane)" : "") << " crosses land";
  }
}

TEST_P(Enc2sumo, EveryLaneLiesInWaterAtLeastAsDeepAsTheDraft) {
  const auto& c = converted(GetParam().key);
  auto depare = read_source(GetParam(), "DEPARE");
  auto drgare = read_source(GetParam(), "DRGARE");
  std::vector<const SourceFeature*> deep;
  for (const auto* v : {&depare, &drgare})
    for (const auto& f : *v) {
      auto it = f.attrs.find("DRVAL1");
      if (it != f.attrs.end() && std::stod(it->second) >= GetParam().draft_m) deep.push_back(&f);
    }
  ASSERT_FALSE(deep.empty());
  for (const auto& [id, e] : c.net.edges) {
    if (e.internal) continue;
    OGRLineString l = geo_line(c, e.lane);
    double total = 0.0;
    for (size_t i = 0; i + 1 < e.lane.size(); ++i)
      total += std::hypot(e.lane[i + 1].x_m - e.lane[i].x_m, e.lane[i + 1].y_m - e.lane[i].y_m);
    EXPECT_GT(metres_inside(c, l, deep), total - 1.0)
        << id << " leaves water of " << GetParam().draft_m << " m";
    EXPECT_GE(std::stod(e.params.at("vw.least_depth_m")), GetParam().draft_m) << id;
  }
}

TEST_P(Enc2sumo, GeoPositionsRoundTripToTheSourceChart) {
  const auto& c = converted(GetParam().key);
  // Nodes: lon/lat in the plain XML -> net frame matches netconvert's junction position.
  std::ifstream nod(c.nod_file);
  std::string line;
  int checked = 0;
  while (std::getline(nod, line)) {
    if (line.find("<node ") == std::string::npos) continue;
    GeoPoint g{std::stod(attr(line, "y")), std::stod(attr(line, "x"))};
    NetPoint p = c.geo->to_net(g);
    const auto& j = c.net.junctions.at(attr(line, "id"));
    EXPECT_NEAR(p.x_m, j.first.x_m, 0.05);
    EXPECT_NEAR(p.y_m, j.first.y_m, 0.05);
    GeoPoint back = c.geo->to_geo(j.first);
    EXPECT_NEAR(back.lat_deg, g.lat_deg, 1e-6);
    EXPECT_NEAR(back.lon_deg, g.lon_deg, 1e-6);
    ++checked;
  }
  EXPECT_GT(checked, 1);
  // World points (aids, hazards) -> lon/lat matches a point of the same class in the chart.
  std::ifstream w(c.world_file);
  auto world = nlohmann::json::parse(w);
  ASSERT_EQ(world["type"], "FeatureCollection");
  int points = 0;
  for (const auto& f : world["features"]) {
    if (f["geometry"]["type"] != "Point" || points >= 20) continue;
    std::string cls = f["properties"]["class"];
    if (cls == "SOUNDG") continue;
    auto src = read_source(GetParam(), cls);
    NetPoint p{f["geometry"]["coordinates"][0].get<double>(),
               f["geometry"]["coordinates"][1].get<double>()};
    GeoPoint g = c.geo->to_geo(p);
    double best = 1e9;
    for (const auto& s : src)
      if (wkbFlatten(s.g->getGeometryType()) == wkbPoint)
        best = std::min(best, std::hypot(s.g->toPoint()->getX() - g.lon_deg,
                                         s.g->toPoint()->getY() - g.lat_deg));
    EXPECT_LT(best, 2e-7) << cls << " at " << p.x_m << "," << p.y_m;  // 2e-7 deg: about 2 cm
    ++points;
  }
  EXPECT_GT(points, 0);
}

TEST_P(Enc2sumo, ShipRouteExistsBetweenTheTwoFarthestEdges) {
  const auto& c = converted(GetParam().key);
  std::string a, b;
  double best = -1;
  for (const auto& [ia, ea] : c.net.edges)
    for (const auto& [ib, eb] : c.net.edges) {
      if (ea.internal || eb.internal) continue;
      double d = std::hypot(ea.lane.front().x_m - eb.lane.back().x_m,
                            ea.lane.front().y_m - eb.lane.back().y_m);
      if (d > best) best = d, a = ia, b = ib;
    }
  fs::path trips = fs::path(c.dir) / "far.trips.xml", routes = fs::path(c.dir) / "far.rou.xml";
  std::ofstream(trips) << "<routes>\n  <vType id=\"ship\" vClass=\"ship\"/>\n  <trip id=\"far\" "
                          "type=\"ship\" depart=\"0\" from=\""
                       << a << "\" to=\"" << b << "\"/>\n</routes>\n";
  auto r = run("duarouter --net-file " + shq(c.net_file) + " --route-files " + shq(trips.string()) +
               " --output-file " + shq(routes.string()) + " --no-step-log");
  ASSERT_EQ(r.rc, 0) << r.out;
  std::ifstream in(routes);
  std::stringstream ss;
  ss << in.rdbuf();
  std::smatch m;
  std::string text = ss.str();
  ASSERT_TRUE(std::regex_search(text, m, std::regex("<route edges=\"([^\"]*)\""))) << text;
  std::string edges = m[1];
  EXPECT_EQ(edges.rfind(a, 0), 0u) << edges;
  EXPECT_TRUE(edges.ends_with(b)) << edges;
  std::cout << "[ route    ] " << a << " -> " << b << " (" << best / 1000.0
            << " km apart): " << std::count(edges.begin(), edges.end(), ' ') + 1 << " edges\n";
}

TEST_P(Enc2sumo, WorldGeometryHasTheChartLayers) {
  const auto& c = converted(GetParam().key);
  std::ifstream w(c.world_file);
  auto world = nlohmann::json::parse(w);
  std::map<std::string, int> layers;
  for (const auto& f : world["features"]) layers[f["properties"]["layer"]]++;
  for (const char* l : {"land", "depth_area", "navigable_water"}) EXPECT_GT(layers[l], 0) << l;
  EXPECT_EQ(world["vw_world"]["proj"], vw::core::read_net_location(c.net_file).proj_parameter);
  if (GetParam().key != "US5MA1BO") {
    EXPECT_GT(layers["aid"], 0);
  }
  if (GetParam().key == "US4MD81M" || GetParam().key == "inland") {
    EXPECT_GT(layers["bridge"], 0);
  }
  if (GetParam().key == "US4MD81M_deep") {
    EXPECT_EQ(layers["navigable_water"], 4);  // the shallow class and three deep ones
    EXPECT_EQ(world["vw_world"]["deep_draft_classes"].size(), 3u);
  }
  if (GetParam().key == "US4MD81M") {
    EXPECT_GT(layers["sounding"], 0);
    // Updates .001-.003 applied: update number 3, and the wreck that .00x adds (110 -> 111).
    EXPECT_EQ(world["vw_world"]["sources"][0]["update"], "3");
    EXPECT_EQ(world["vw_world"]["sources"][0]["edition"], "31");
    int wrecks = 0;
    for (const auto& f : world["features"]) wrecks += f["properties"]["class"] == "WRECKS";
    EXPECT_EQ(wrecks, 111);
  }
  if (GetParam().key == "inland") {
    EXPECT_GT(layers["lock"], 0);
    EXPECT_GT(layers["waterway_axis"], 0);
    EXPECT_GT(layers["distance_mark"], 0);
  }
}

INSTANTIATE_TEST_SUITE_P(Charts, Enc2sumo, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<ChartCase>& p) { return p.param.key; });

// ---- chart-specific checks ---------------------------------------------------------------------

TEST(Enc2sumoInland, RiverKmIncreasesAlongTheAxisAndMatchesTheDistanceMarks) {
  const auto& c = converted("inland");
  int with_km = 0;
  for (const auto& [id, e] : c.net.edges) {
    if (e.internal || !e.params.count("km_from")) continue;
    double from = std::stod(e.params.at("km_from")), to = std::stod(e.params.at("km_to"));
    if (id[0] != '-') {
      EXPECT_GT(to, from) << id;
      ++with_km;
      // Continuity: the next forward edge starts where this one ends.
      for (const auto& n : c.net.next.at(id)) {
        if (n[0] != '-' && c.net.edges.at(n).params.count("km_from")) {
          EXPECT_NEAR(std::stod(c.net.edges.at(n).params.at("km_from")), to, 1e-3)
              << id << " -> " << n;
        }
      }
      // km per metre of edge: close to 1/1000.
      double len = 0;
      for (size_t i = 0; i + 1 < e.lane.size(); ++i)
        len += std::hypot(e.lane[i + 1].x_m - e.lane[i].x_m, e.lane[i + 1].y_m - e.lane[i].y_m);
      if (len > 200.0) {
        EXPECT_NEAR((to - from) * 1000.0 / len, 1.0, 0.15) << id;
      }
    } else {
      EXPECT_LT(to, from) << id;
    }
  }
  EXPECT_GE(with_km, 10);
  // A junction near a distance mark carries the mark's km, to within 50 m of river.
  auto marks = read_source(cases()[2], "DISMAR");
  ASSERT_EQ(marks.size(), 13u);
  int matched = 0;
  for (const auto& m : marks) {
    double km = std::stod(m.attrs.at("WTWDIS"));
    NetPoint mp = c.geo->to_net({m.g->toPoint()->getY(), m.g->toPoint()->getX()});
    for (const auto& [id, e] : c.net.edges) {
      if (e.internal || id[0] == '-' || !e.params.count("km_to")) continue;
      const auto& j = c.net.junctions.at(e.to).first;
      if (std::hypot(j.x_m - mp.x_m, j.y_m - mp.y_m) < 150.0) {
        EXPECT_NEAR(std::stod(e.params.at("km_to")), km, 0.05) << id;
        ++matched;
      }
    }
  }
  EXPECT_GE(matched, 10);
}

TEST(Enc2sumoInland, BridgeClearanceAndLockAreOnTheAxisEdges) {
  const auto& c = converted("inland");
  int bridge = 0, lock = 0, branch = 0;
  for (const auto& [id, e] : c.net.edges) {
    if (e.internal) continue;
    if (e.params.count("bridge_verclr_m")) {
      EXPECT_DOUBLE_EQ(std::stod(e.params.at("bridge_verclr_m")), 9.1);
      EXPECT_DOUBLE_EQ(std::stod(e.params.at("bridge_horclr_m")), 80.0);
      ++bridge;
    }
    if (e.params.count("lock")) {
      EXPECT_EQ(e.params.at("lock"), "Fixture Lock");
      EXPECT_LT(std::stod(e.params.at("water_width_m")), 60.0);
      ++lock;
    }
    if (!e.params.count("km_from")) ++branch;
  }
  EXPECT_EQ(bridge, 2);  // one link, two directions
  EXPECT_EQ(lock, 2);
  EXPECT_EQ(branch, 2);  // the harbour branch has no distance marks
}

TEST(Enc2sumoUS4MD81M, PassesUnderTheBayBridgeWithItsClearances) {
  const auto& c = converted("US4MD81M");
  int under = 0;
  for (const auto& [id, e] : c.net.edges) {
    if (e.internal || !e.params.count("bridge")) continue;
    ++under;
    EXPECT_TRUE(e.params.count("bridge_verclr_m") || e.params.count("bridge_horclr_m")) << id;
  }
  EXPECT_GE(under, 2);
}

// The fixture's scheme has two lanes, ORIENT 90 and 270: the edges along them are one way, in
// their lane's direction, and both lanes are used (the net stays strongly connected, above).
TEST(Enc2sumoCoastal, TrafficSeparationLanesAreOneWayInTheirDirection) {
  const auto& c = converted("coastal");
  std::set<std::string> orients_used;
  int one_way = 0;
  for (const auto& [id, e] : c.net.edges) {
    if (e.internal || !e.params.count("tss_orient_deg")) continue;
    double orient = std::stod(e.params.at("tss_orient_deg"));
    double bearing =
        std::atan2(e.lane.back().x_m - e.lane.front().x_m, e.lane.back().y_m - e.lane.front().y_m) *
        180.0 / M_PI;
    double diff = std::fmod(std::abs(bearing - orient) + 360.0, 360.0);
    diff = std::min(diff, 360.0 - diff);
    bool conform = e.params.at("tss_with_traffic") == "true";
    EXPECT_EQ(conform, diff <= 90.0) << id << " bearing " << bearing << " orient " << orient;
    const std::string opposite = id[0] == '-' ? id.substr(1) : "-" + id;
    if (diff > 30.0 && diff < 150.0) continue;  // across the lane: two-way
    EXPECT_TRUE(conform) << id << " runs against its lane (bearing " << bearing << ")";
    EXPECT_FALSE(c.net.edges.count(opposite)) << id << " along a separation lane is two-way";
    orients_used.insert(e.params.at("tss_orient_deg"));
    ++one_way;
  }
  EXPECT_GE(one_way, 2);
  EXPECT_EQ(orients_used.size(), 2u) << "both lanes of the scheme carry traffic";
}

TEST(Enc2sumoCoastal, ReachesTheHarbourAndFollowsTheTrackAvoidingHazards) {
  const auto& c = converted("coastal");
  std::ifstream nod(c.nod_file);
  std::stringstream ss;
  ss << nod.rdbuf();
  EXPECT_NE(ss.str().find("terminal:HRBFAC"), std::string::npos);
  EXPECT_NE(ss.str().find("terminal:track"), std::string::npos);
  int on_track = 0;
  for (const auto& [id, e] : c.net.edges)
    on_track += !e.internal && e.params.count("structure") &&
                e.params.at("structure") == "fairway_or_track";
  EXPECT_GT(on_track, 0);
  // No lane through the separation zone, none within 25 m of the wreck.
  auto zone = read_source(cases()[3], "TSSEPZ");
  std::vector<const SourceFeature*> zones;
  for (const auto& z : zone) zones.push_back(&z);
  ASSERT_FALSE(zones.empty());
  auto wrecks = read_source(cases()[3], "WRECKS");
  ASSERT_EQ(wrecks.size(), 1u);
  NetPoint wreck = c.geo->to_net({wrecks[0].g->toPoint()->getY(), wrecks[0].g->toPoint()->getX()});
  for (const auto& [id, e] : c.net.edges) {
    OGRLineString l = geo_line(c, e.lane);
    EXPECT_LT(metres_inside(c, l, zones), 1.0) << id << " runs through the separation zone";
    OGRLineString net_line;
    for (const auto& p : e.lane) net_line.addPoint(p.x_m, p.y_m);
    OGRPoint w(wreck.x_m, wreck.y_m);
    EXPECT_GT(net_line.Distance(&w), 25.0) << id << " passes over the wreck";
  }
}

// Every edge's recorded least depth holds under its lane: the lane lies (to 1 m) in depth areas
// with DRVAL1 at least vw.least_depth_m, read from the chart here with GDAL.
TEST(Enc2sumoUS4MD81MDeep, EveryLaneLiesInWaterOfItsRecordedLeastDepth) {
  const auto& c = converted("US4MD81M_deep");
  const ChartCase& chart = cases()[4];
  auto depare = read_source(chart, "DEPARE");
  auto drgare = read_source(chart, "DRGARE");
  int deep_edges = 0;
  for (const auto& [id, e] : c.net.edges) {
    if (e.internal) continue;
    const double least = std::stod(e.params.at("vw.least_depth_m"));
    std::vector<const SourceFeature*> deep;
    for (const auto* v : {&depare, &drgare})
      for (const auto& f : *v) {
        auto it = f.attrs.find("DRVAL1");
        if (it != f.attrs.end() && std::stod(it->second) >= least) deep.push_back(&f);
      }
    OGRLineString l = geo_line(c, e.lane);
    double total = 0.0;
    for (size_t i = 0; i + 1 < e.lane.size(); ++i)
      total += std::hypot(e.lane[i + 1].x_m - e.lane[i].x_m, e.lane[i + 1].y_m - e.lane[i].y_m);
    EXPECT_GT(metres_inside(c, l, deep), total - 1.0) << id << " leaves water of " << least << " m";
    deep_edges += least >= 9.35;
  }
  EXPECT_GE(deep_edges, 10);
}

// Each deep class has a connected network of its own: the largest connected part of the edges at
// least as deep as the class spans its water from the south end of the chart to the north end.
TEST(Enc2sumoUS4MD81MDeep, EveryDeepClassHasAConnectedNetworkAcrossItsWater) {
  const auto& c = converted("US4MD81M_deep");
  std::ifstream w(c.world_file);
  auto world = nlohmann::json::parse(w);
  for (const auto& cls : world["vw_world"]["deep_draft_classes"]) {
    const double depth = cls["depth_m"].get<double>();
    // The class's water: its navigable_water feature, y extent in the net frame.
    double water_min_y = 1e300, water_max_y = -1e300;
    for (const auto& f : world["features"]) {
      if (f["properties"]["layer"] != "navigable_water" || !f["properties"].contains("depth_m") ||
          f["properties"]["depth_m"].get<double>() != depth)
        continue;
      std::function<void(const nlohmann::json&)> walk = [&](const nlohmann::json& a) {
        if (a.is_array() && a.size() >= 2 && a[0].is_number()) {
          water_min_y = std::min(water_min_y, a[1].get<double>());
          water_max_y = std::max(water_max_y, a[1].get<double>());
        } else if (a.is_array()) {
          for (const auto& x : a) walk(x);
        }
      };
      walk(f["geometry"]["coordinates"]);
    }
    ASSERT_LT(water_min_y, water_max_y) << "no water feature of " << depth << " m";
    // Connected parts of the deep-enough edges (junctions joined by them).
    std::map<std::string, std::string> parent;
    std::function<std::string(const std::string&)> find = [&](const std::string& j) {
      return parent[j] == j ? j : parent[j] = find(parent[j]);
    };
    for (const auto& [id, e] : c.net.edges) {
      if (e.internal || std::stod(e.params.at("vw.least_depth_m")) < depth) continue;
      parent.emplace(e.from, e.from);
      parent.emplace(e.to, e.to);
      parent[find(e.from)] = find(e.to);
    }
    std::map<std::string, std::pair<double, double>> span;  // part -> y range of its junctions
    std::map<std::string, int> size;
    for (const auto& [j, p] : parent) {
      auto& s = span.emplace(find(j), std::pair{1e300, -1e300}).first->second;
      const double y = c.net.junctions.at(j).first.y_m;
      s = {std::min(s.first, y), std::max(s.second, y)};
      ++size[find(j)];
    }
    ASSERT_FALSE(size.empty()) << "no edge of " << depth << " m";
    const auto largest = std::max_element(size.begin(), size.end(), [](auto& a, auto& b) {
                           return a.second < b.second;
                         })->first;
    const auto [low, high] = span.at(largest);
    std::cout << "[ class    ] " << depth << " m: " << size.at(largest) << " junctions over "
              << (high - low) / 1000.0 << " km of " << (water_max_y - water_min_y) / 1000.0
              << " km of water\n";
    EXPECT_GT(high - low, 0.9 * (water_max_y - water_min_y)) << depth << " m";
  }
}

// ---- bad input ---------------------------------------------------------------------------------

struct BadRun {
  CommandResult r;
  fs::path out;
};

BadRun run_bad(const std::string& name, const std::string& args) {
  fs::path out = fs::path(VW_CONVERTERS_OUT_DIR) / ("bad_" + name);
  fs::remove_all(out);
  return {
      run(std::string(VW_ENC2SUMO) + " " + args + " --out " + shq(out.string()) + " --name bad"),
      out};
}

void expect_nothing_presented(const fs::path& out) {
  EXPECT_FALSE(fs::exists(out / "bad.net.xml"));
  if (fs::exists(out))
    for (const auto& e : fs::directory_iterator(out)) ADD_FAILURE() << "left behind: " << e.path();
}

TEST(Enc2sumoBadInput, MissingFileIsNamed) {
  auto b = run_bad("missing", "/nonexistent/NOPE0000.000");
  EXPECT_NE(b.r.rc, 0);
  EXPECT_NE(b.r.out.find("NOPE0000.000"), std::string::npos) << b.r.out;
  EXPECT_NE(b.r.out.find("no such file"), std::string::npos) << b.r.out;
  expect_nothing_presented(b.out);
}

TEST(Enc2sumoBadInput, TruncatedCellIsNamed) {
  fs::path dir = fs::path(VW_CONVERTERS_OUT_DIR) / "bad_input_files";
  fs::create_directories(dir);
  fs::path cell = dir / "TRUNC01.000";
  {
    std::ifstream in(kCharts + "/US5MA1BO.000", std::ios::binary);
    std::vector<char> buf(40000);
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    std::ofstream(cell, std::ios::binary)
        .write(buf.data(), static_cast<std::streamsize>(buf.size()));
  }
  auto b = run_bad("truncated", shq(cell.string()));
  EXPECT_NE(b.r.rc, 0);
  EXPECT_NE(b.r.out.find("TRUNC01.000"), std::string::npos) << b.r.out;
  EXPECT_NE(b.r.out.find("truncated or corrupt"), std::string::npos) << b.r.out;
  expect_nothing_presented(b.out);
}

TEST(Enc2sumoBadInput, GarbageCellIsNamed) {
  fs::path dir = fs::path(VW_CONVERTERS_OUT_DIR) / "bad_input_files";
  fs::create_directories(dir);
  fs::path cell = dir / "GARBAGE1.000";
  {
    std::ofstream f(cell, std::ios::binary);
    for (int i = 0; i < 5000; ++i) f << "not an ISO 8211 record ";
  }
  auto b = run_bad("garbage", shq(cell.string()));
  EXPECT_NE(b.r.rc, 0);
  EXPECT_NE(b.r.out.find("GARBAGE1.000"), std::string::npos) << b.r.out;
  expect_nothing_presented(b.out);
}

TEST(Enc2sumoBadInput, NoNavigableWaterAtTheDraftIsNamed) {
  auto b = run_bad("too_deep", shq(kCharts + "/US5MA1BO.000") + " --draft-m 150");
  EXPECT_NE(b.r.rc, 0);
  EXPECT_NE(b.r.out.find("US5MA1BO.000"), std::string::npos) << b.r.out;
  EXPECT_NE(b.r.out.find("no navigable water at draft 150"), std::string::npos) << b.r.out;
  expect_nothing_presented(b.out);
}

TEST(Enc2sumoBadInput, UnknownOptionIsRefused) {
  auto b = run_bad("option", shq(kCharts + "/US5MA1BO.000") + " --frobnicate");
  EXPECT_EQ(b.r.rc, 2);
  EXPECT_NE(b.r.out.find("--frobnicate"), std::string::npos) << b.r.out;
}

}  // namespace

namespace {

TEST(Enc2sumoBadInput, FailingNetconvertLeavesNoNet) {
  // A netconvert that fails, first on PATH.
  fs::path bin = fs::path(VW_CONVERTERS_OUT_DIR) / "bad_input_files" / "failing_bin";
  fs::create_directories(bin);
  {
    std::ofstream f(bin / "netconvert");
    f << "#!/bin/sh\necho 'Error: simulated netconvert failure' >&2\nexit 3\n";
  }
  fs::permissions(bin / "netconvert", fs::perms::owner_all, fs::perm_options::add);
  fs::path out = fs::path(VW_CONVERTERS_OUT_DIR) / "bad_netconvert";
  fs::remove_all(out);
  auto r = run("PATH=" + shq(bin.string()) + ":\"$PATH\" " + std::string(VW_ENC2SUMO) + " " +
               shq(kFixture) + " --out " + shq(out.string()) + " --name bad");
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_NE(r.out.find("netconvert failed (exit 3)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("simulated netconvert failure"), std::string::npos) << r.out;
  expect_nothing_presented(out);
}

TEST(Enc2sumoBadInput, DirectoryWithoutChartsIsNamed) {
  fs::path empty = fs::path(VW_CONVERTERS_OUT_DIR) / "bad_input_files" / "no_charts_here";
  fs::create_directories(empty);
  auto b = run_bad("empty_dir", shq(empty.string()));
  EXPECT_EQ(b.r.rc, 1);
  EXPECT_NE(b.r.out.find("no_charts_here: directory holds no chart file"), std::string::npos)
      << b.r.out;
  expect_nothing_presented(b.out);
}

}  // namespace
