#include "enc2sumo/network.h"

#include <ogr_api.h>
#include <ogr_geometry.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <set>
#include <sstream>

#include "core/route_clearance.h"
#include "enc2sumo/corner_arcs.h"
#include "enc2sumo/shared_starts.h"

namespace vw::converters {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct PreparedDeleter {
  void operator()(OGRPreparedGeometryH p) const { OGRDestroyPreparedGeometry(p); }
};
using PreparedPtr = std::unique_ptr<std::remove_pointer_t<OGRPreparedGeometryH>, PreparedDeleter>;
OGRPreparedGeometryH prepare(const OGRGeometry* g) {
  return OGRCreatePreparedGeometry(OGRGeometry::ToHandle(const_cast<OGRGeometry*>(g)));
}

bool is_polygonal(const OGRGeometry* g) {
  auto t = wkbFlatten(g->getGeometryType());
  return t == wkbPolygon || t == wkbMultiPolygon || t == wkbCurvePolygon || t == wkbMultiSurface;
}
bool is_linear(const OGRGeometry* g) {
  auto t = wkbFlatten(g->getGeometryType());
  return t == wkbLineString || t == wkbMultiLineString;
}

GeometryPtr valid(GeometryPtr g) {
  if (!g->IsValid()) {
    if (OGRGeometry* v = g->MakeValid()) g.reset(v);
  }
  return g;
}

OGRLineString make_line(const std::vector<XY>& pts) {
  OGRLineString l;
  for (const auto& p : pts) l.addPoint(p.x, p.y);
  return l;
}

double dist(XY a, XY b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Union of many geometries; GEOS's cascaded union is the fast path.
GeometryPtr union_all(std::vector<GeometryPtr>& parts) {
  OGRMultiPolygon mp;
  OGRGeometryCollection other;
  for (auto& g : parts) {
    auto t = wkbFlatten(g->getGeometryType());
    if (t == wkbPolygon) {
      mp.addGeometry(g.get());
    } else if (t == wkbMultiPolygon) {
      for (const auto* p : *g->toMultiPolygon()) mp.addGeometry(p);
    } else {
      other.addGeometry(g.get());
    }
  }
  GeometryPtr u(mp.IsEmpty() ? new OGRMultiPolygon() : mp.UnionCascaded());
  if (!u) u.reset(new OGRMultiPolygon());
  if (!other.IsEmpty()) {
    for (const auto* part : other) {
      if (GeometryPtr v{u->Union(part)}) u = std::move(v);
    }
  }
  return u;
}

// Line parts of a geometry, as point lists.
std::vector<std::vector<XY>> line_parts(const OGRGeometry* g) {
  std::vector<std::vector<XY>> out;
  auto add = [&](const OGRLineString* l) {
    std::vector<XY> pts;
    for (int i = 0; i < l->getNumPoints(); ++i) {
      XY p{l->getX(i), l->getY(i)};
      if (pts.empty() || dist(pts.back(), p) > 0.01) pts.push_back(p);
    }
    if (pts.size() >= 2) out.push_back(std::move(pts));
  };
  auto t = wkbFlatten(g->getGeometryType());
  if (t == wkbLineString) add(g->toLineString());
  if (t == wkbMultiLineString)
    for (const auto* l : *g->toMultiLineString()) add(l);
  return out;
}

struct DepthArea {
  const Feature* f;
  OGREnvelope env;
  double drval1;
};

// Bridges that open (CATBRG opening, swing, lifting, bascule, pontoon, draw, transporter): their
// VERCLR is the closed clearance, ships pass when they open.
bool is_opening_bridge(const Feature& b) {
  std::stringstream cats(b.text("CATBRG"));
  for (std::string c; std::getline(cats, c, ',');) {
    if (c == "2" || c == "3" || c == "4" || c == "5" || c == "6" || c == "7" || c == "8")
      return true;
  }
  return false;
}

// Link attributes that come from the chart: depth, bridges, overhead, locks.
class LinkAttributor {
 public:
  LinkAttributor(const ChartSet& charts) {
    for (const char* cls : {"DEPARE", "DRGARE"}) {
      for (const Feature* f : charts.of_class(cls)) {
        if (!is_polygonal(f->geometry.get())) continue;
        auto d = f->number("DRVAL1");
        if (!d) continue;
        DepthArea a{f, {}, *d};
        f->geometry->getEnvelope(&a.env);
        depth_.push_back(a);
      }
    }
    for (const char* cls : {"OBSTRN", "WRECKS", "UWTROC"}) {
      for (const Feature* f : charts.of_class(cls))
        if (f->number("VALSOU")) soundings_.push_back(f);
    }
    bridges_ = charts.of_class("BRIDGE");
    for (const char* cls : {"CBLOHD", "PIPOHD", "CONVYR"}) {
      auto v = charts.of_class(cls);
      overhead_.insert(overhead_.end(), v.begin(), v.end());
    }
    locks_ = charts.of_class("LOKBSN");
    tss_ = charts.of_class("TSSLPT");
  }

  // Needs the link's lane width (set_width first): the strip both lanes cover is the link line
  // widened by half the gap and one lane width on either side.
  void apply(NetLink& link) const {
    OGRLineString line = make_line(link.shape);
    GeometryPtr strip(line.Buffer(link.half_gap_m + link.lane_width_m, 4));
    OGREnvelope env;
    strip->getEnvelope(&env);
    for (const auto& a : depth_) {
      if (!a.env.Intersects(env) || (link.least_depth_m && a.drval1 >= *link.least_depth_m))
        continue;
      if (!a.f->geometry->Intersects(strip.get())) continue;
      GeometryPtr part(a.f->geometry->Intersection(strip.get()));
      if (part && OGR_G_Area(OGRGeometry::ToHandle(part.get())) > 0.01)
        link.least_depth_m = a.drval1;
    }
    for (const Feature* h : soundings_) {
      const double valsou = *h->number("VALSOU");
      if (link.least_depth_m && valsou >= *link.least_depth_m) continue;
      if (h->geometry->Intersects(strip.get())) link.least_depth_m = valsou;
    }
    for (const Feature* b : bridges_) {
      if (!b->geometry->Intersects(strip.get())) continue;
      const std::optional<double> clearance =
          is_opening_bridge(*b) ? b->number("VERCOP") : b->number("VERCLR");
      if (clearance)
        link.vertical_clearance_m = std::min(link.vertical_clearance_m.value_or(kInf), *clearance);
      if (!b->geometry->Intersects(&line)) continue;
      if (auto v = b->number("VERCLR"))
        link.bridge_verclr_m = std::min(link.bridge_verclr_m.value_or(kInf), *v);
      if (auto h = b->number("HORCLR"))
        link.bridge_horclr_m = std::min(link.bridge_horclr_m.value_or(kInf), *h);
      std::string name = b->text("OBJNAM").empty() ? "BRIDGE" : b->text("OBJNAM");
      if (link.bridge.find(name) == std::string::npos)
        link.bridge += (link.bridge.empty() ? "" : ";") + name;
    }
    for (const Feature* o : overhead_) {
      if (!o->geometry->Intersects(strip.get())) continue;
      auto v = o->number("VERCLR");
      if (!v) continue;
      link.vertical_clearance_m = std::min(link.vertical_clearance_m.value_or(kInf), *v);
      if (o->geometry->Intersects(&line))
        link.overhead_verclr_m = std::min(link.overhead_verclr_m.value_or(kInf), *v);
    }
    for (const Feature* t : tss_) {
      // Traffic separation lane: its direction of traffic, for the writer to mark each way.
      if (!is_polygonal(t->geometry.get()) || !t->number("ORIENT")) continue;
      OGRPoint mid;
      line.Value(0.5 * line.get_Length(), &mid);
      if (t->geometry->Contains(&mid)) link.tss_orient_deg = *t->number("ORIENT");
    }
    if (!locks_.empty()) {
      // The link runs through a lock basin when most of it lies inside.
      for (const Feature* l : locks_) {
        if (!is_polygonal(l->geometry.get()) || !l->geometry->Intersects(&line)) continue;
        GeometryPtr part(l->geometry->Intersection(&line));
        double len = 0.0;
        if (part)
          for (const auto& pts : line_parts(part.get())) len += make_line(pts).get_Length();
        if (len > 0.5 * line.get_Length())
          link.lock = l->text("OBJNAM").empty() ? "LOKBSN" : l->text("OBJNAM");
      }
    }
  }

 private:
  std::vector<DepthArea> depth_;
  std::vector<const Feature*> soundings_;  // hazards with a known least depth (VALSOU)
  std::vector<const Feature*> bridges_, overhead_, locks_, tss_;
};

// Width from the water around the link: its least distance to the edge of navigable water.
// Each direction of a two-way edge lies beside the link line, half the gap to its starboard
// side and then the lane, so a lane of half that distance plus the gap stays inside the water
// with room to spare (the gap shrinks where the water leaves less than a quarter of it).
void set_width(NetLink& link, const OGRGeometry& water_boundary, const NetworkOptions& o) {
  OGRLineString line = make_line(link.shape);
  double clearance = water_boundary.Distance(&line);
  link.water_width_m = 2.0 * clearance;
  link.lane_width_m = std::clamp(0.5 * clearance, 2.0, o.max_lane_width_m);
  link.half_gap_m = std::clamp(0.75 * clearance - link.lane_width_m, 0.0,
                               0.5 * o.lane_gap_fraction * link.lane_width_m);
}

// ---------------------------------------------------------------------------------------------
// Waterway axis network (Inland ENC wtwaxs + dismar)

struct AxisLine {
  std::vector<XY> pts;
  std::string name;
};

// Arc length of the projection of p onto a polyline, and the distance to it.
std::pair<double, double> project(const std::vector<XY>& pts, XY p) {
  double best_d = kInf, best_s = 0.0, s = 0.0;
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    XY a = pts[i], b = pts[i + 1];
    double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy, len = std::sqrt(len2);
    double t = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
    double d = std::hypot(a.x + t * dx - p.x, a.y + t * dy - p.y);
    if (d < best_d) best_d = d, best_s = s + t * len;
    s += len;
  }
  return {best_s, best_d};
}

std::vector<double> chainage(const std::vector<XY>& pts) {
  std::vector<double> s(pts.size(), 0.0);
  for (size_t i = 1; i < pts.size(); ++i) s[i] = s[i - 1] + dist(pts[i - 1], pts[i]);
  return s;
}

// Cuts a polyline at the given arc lengths.
std::vector<std::vector<XY>> cut(const std::vector<XY>& pts, std::vector<double> at) {
  auto s = chainage(pts);
  std::sort(at.begin(), at.end());
  std::vector<std::vector<XY>> out(1);
  out.back().push_back(pts[0]);
  size_t k = 0;
  for (size_t i = 1; i < pts.size(); ++i) {
    while (k < at.size() && at[k] <= s[i] + 1.0) {
      if (std::abs(at[k] - s[i]) <= 1.0) {
        // Cut at the vertex itself (taken below, once the vertex is added).
        if (i + 1 < pts.size()) {
          out.back().push_back(pts[i]);
          out.emplace_back();
        }
      } else if (at[k] > s[i - 1] + 1.0) {
        double t = (at[k] - s[i - 1]) / (s[i] - s[i - 1]);
        XY c{pts[i - 1].x + t * (pts[i].x - pts[i - 1].x),
             pts[i - 1].y + t * (pts[i].y - pts[i - 1].y)};
        out.back().push_back(c);
        out.emplace_back();
        out.back().push_back(c);
      }
      ++k;
    }
    if (out.back().empty() || dist(out.back().back(), pts[i]) > 0.01) out.back().push_back(pts[i]);
  }
  std::erase_if(out, [](const auto& p) { return p.size() < 2 || make_line(p).get_Length() < 1.0; });
  return out;
}

Network build_axis_network(const ChartSet& charts, const OGRGeometry& water,
                           const NetworkOptions& o) {
  Network net;
  net.structure = Structure::kWaterwayAxis;
  std::vector<AxisLine> lines;
  for (const Feature* f : charts.of_class("WTWAXS")) {
    for (auto& pts : line_parts(f->geometry.get()))
      lines.push_back({std::move(pts), f->text("OBJNAM")});
  }
  // Distance marks: river km from WTWDIS (Inland ENC), else from a number in OBJNAM.
  std::vector<std::pair<XY, double>> marks;
  for (const Feature* f : charts.of_class("DISMAR")) {
    auto km = f->number("WTWDIS");
    if (!km) km = f->number("OBJNAM");
    const OGRGeometry* g = f->geometry.get();
    if (!km || wkbFlatten(g->getGeometryType()) != wkbPoint) continue;
    marks.push_back({XY{g->toPoint()->getX(), g->toPoint()->getY()}, *km});
  }

  // Orient every axis line so river km grows along it, and keep its (s, km) pairs.
  std::vector<std::vector<std::pair<double, double>>> line_km(lines.size());
  for (size_t i = 0; i < lines.size(); ++i) {
    for (const auto& [p, km] : marks) {
      auto [s, d] = project(lines[i].pts, p);
      // Marks stand on the bank: take those nearer to this line than to any other.
      bool nearest = d < 500.0;
      for (size_t j = 0; j < lines.size() && nearest; ++j) {
        if (j != i && project(lines[j].pts, p).second < d) nearest = false;
      }
      if (nearest) line_km[i].push_back({s, km});
    }
    std::sort(line_km[i].begin(), line_km[i].end());
    if (line_km[i].size() >= 2 && line_km[i].back().second < line_km[i].front().second) {
      std::reverse(lines[i].pts.begin(), lines[i].pts.end());
      double len = make_line(lines[i].pts).get_Length();
      for (auto& sk : line_km[i]) sk.first = len - sk.first;
      std::sort(line_km[i].begin(), line_km[i].end());
    }
  }
  auto km_at = [&](size_t i, double s) -> std::optional<double> {
    const auto& v = line_km[i];
    if (v.empty()) return std::nullopt;
    if (v.size() == 1) return v[0].second + (s - v[0].first) / 1000.0;
    size_t k = 1;
    while (k + 1 < v.size() && v[k].first < s) ++k;
    const auto& [s0, k0] = v[k - 1];
    const auto& [s1, k1] = v[k];
    return k0 + (k1 - k0) * (s - s0) / (s1 - s0);
  };

  // Split points: other lines' ends touching this line, lock basin boundaries.
  // Links keep a safety margin from the edge of navigable water: boundaries that run along a
  // link would otherwise leave it on the edge of shallower water to rounding.
  GeometryPtr eroded(water.Buffer(-o.safety_margin_m, 4));
  if (!eroded || eroded->IsEmpty()) eroded.reset(water.clone());
  PreparedPtr prepared(prepare(eroded.get()));
  LinkAttributor attributor(charts);
  GeometryPtr boundary(water.Boundary());
  std::map<std::pair<long, long>, size_t> node_index;
  auto node_at = [&](XY p) {
    // Nodes closer than 2 m are one node.
    std::pair<long, long> key{std::lround(p.x / 2.0), std::lround(p.y / 2.0)};
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy) {
        auto it = node_index.find({key.first + dx, key.second + dy});
        if (it != node_index.end() && dist(net.nodes[it->second].p, p) < 2.0) return it->second;
      }
    net.nodes.push_back({"n" + std::to_string(net.nodes.size()), p, "axis"});
    node_index[key] = net.nodes.size() - 1;
    return net.nodes.size() - 1;
  };
  for (size_t i = 0; i < lines.size(); ++i) {
    std::vector<double> at;
    for (size_t j = 0; j < lines.size(); ++j) {
      if (j == i) continue;
      for (XY end : {lines[j].pts.front(), lines[j].pts.back()}) {
        auto [s, d] = project(lines[i].pts, end);
        if (d < 2.0) at.push_back(s);
      }
    }
    OGRLineString line = make_line(lines[i].pts);
    for (const Feature* l : charts.of_class("LOKBSN")) {
      if (!is_polygonal(l->geometry.get())) continue;
      GeometryPtr lock_boundary(l->geometry->Boundary());
      GeometryPtr cross(lock_boundary ? lock_boundary->Intersection(&line) : nullptr);
      if (!cross) continue;
      auto add_point = [&](const OGRPoint* p) {
        at.push_back(project(lines[i].pts, {p->getX(), p->getY()}).first);
      };
      if (wkbFlatten(cross->getGeometryType()) == wkbPoint) add_point(cross->toPoint());
      if (wkbFlatten(cross->getGeometryType()) == wkbMultiPoint)
        for (const auto* p : *cross->toMultiPoint()) add_point(p);
    }
    // One edge per river km: cut where the distance marks project onto the axis. These cuts
    // give way to junction and lock cuts close by (no stub edges).
    const double line_len = line.get_Length();
    const std::vector<double> hard = at;
    for (const auto& sk : line_km[i]) {
      double s_mark = sk.first;
      bool near = s_mark < 100.0 || s_mark > line_len - 100.0;
      for (double h : hard) near = near || std::abs(h - s_mark) < 100.0;
      if (!near) at.push_back(s_mark);
    }
    double s0 = 0.0;
    for (auto& piece : cut(lines[i].pts, at)) {
      NetLink link;
      link.id = "e" + std::to_string(net.links.size());
      link.shape = piece;
      link.name = lines[i].name;
      link.structure = "wtwaxs";
      double len = make_line(piece).get_Length();
      link.km_from = km_at(i, s0);
      link.km_to = km_at(i, s0 + len);
      s0 += len;
      OGRLineString pl = make_line(piece);
      if (!prepared || !OGRPreparedGeometryContains(prepared.get(), OGRGeometry::ToHandle(&pl))) {
        std::ostringstream w;
        w << "waterway axis '" << link.name << "' part at (" << piece[0].x << ", " << piece[0].y
          << ") leaves water of at least " << o.draft_m << " m: left out";
        net.warnings.push_back(w.str());
        continue;
      }
      link.laid_depth_m = o.draft_m;
      set_width(link, *boundary, o);
      attributor.apply(link);
      link.from = node_at(piece.front());
      link.to = node_at(piece.back());
      if (link.from == link.to) continue;
      net.links.push_back(std::move(link));
    }
  }
  return net;
}

// ---------------------------------------------------------------------------------------------
// Grid network over navigable water (tracks, fairways, open water)

struct Grid {
  double x0, y0, s;
  int nx, ny;
  std::vector<char> water;
  std::vector<int> clearance;  // cells to the nearest non-water cell (chessboard)
  int idx(int i, int j) const { return j * nx + i; }
  XY at(int k) const { return {x0 + (k % nx) * s, y0 + (k / nx) * s}; }
  int nearest(XY p) const {
    int i = static_cast<int>(std::lround((p.x - x0) / s)),
        j = static_cast<int>(std::lround((p.y - y0) / s));
    if (i < 0 || j < 0 || i >= nx || j >= ny) return -1;
    return idx(i, j);
  }
};

struct Arc {
  int to;
  double cost;
};

// One depth class on the grid: its water, cells, arcs and the connected part the network uses.
// Classes are nested (deeper water lies inside shallower water), so are their cells and arcs.
struct Layer {
  double draft_m = 0.0;
  double depth_m = 0.0;
  const OGRGeometry* water = nullptr;
  Grid g;                // the build's grid with this class's water cells and clearance
  GeometryPtr eroded;    // water less the safety margin
  PreparedPtr prepared;  // of eroded
  GeometryPtr boundary;  // of water, for lane widths
  std::vector<std::vector<Arc>> adj;
  std::vector<int> comp;  // connected component per cell
  int main_comp = -1;
  size_t first_terminal = 0;  // this class's terminals in GridBuild::terminals, from here on
};

// What the stages of a grid network share: the inputs, the grid, the classes' water, the
// terminals, the tree over them, and the network as it is laid.
struct GridBuild {
  GridBuild(const ChartSet& c, const OGRGeometry& w, const NetworkOptions& opt)
      : charts(c), water(w), o(opt) {}
  const ChartSet& charts;
  const OGRGeometry& water;  // the shallow class's
  const NetworkOptions& o;
  Network net;
  OGREnvelope env;
  Grid g;                     // spacing and extent (water cells: the shallow class's)
  int n = 0;                  // cells
  std::vector<Layer> layers;  // shallow first, then deeper; built deepest first
  std::vector<std::vector<XY>> tracks;
  std::vector<char> pref;  // preferred water per cell
  std::vector<std::pair<int, std::string>> terminals;
  std::vector<char> in_tree, attached;              // per cell, per terminal
  std::map<std::pair<int, int>, size_t> tree_arcs;  // arc -> class (layer) that laid it
  std::map<int, std::vector<int>> tree_adj;
  std::map<int, std::string> key_kind;  // cells that become nodes
  std::map<int, size_t> node_of;
};

std::pair<int, int> arc_key(int a, int c) { return {std::min(a, c), std::max(a, c)}; }

// The net's structure, the grid over the water's envelope.
void lay_grid(GridBuild& b) {
  const ChartSet& charts = b.charts;
  const NetworkOptions& o = b.o;
  Network& net = b.net;
  const bool has_tracks =
      charts.has_class("RECTRC") || charts.has_class("NAVLNE") || charts.has_class("TSSLPT");
  const bool has_fairways = charts.has_class("FAIRWY") || charts.has_class("DRGARE");
  net.structure =
      (has_tracks || has_fairways) ? Structure::kTracksAndFairways : Structure::kOpenWater;

  OGREnvelope& env = b.env;
  b.water.getEnvelope(&env);
  double area = (env.MaxX - env.MinX) * (env.MaxY - env.MinY);
  Grid& g = b.g;
  g.s = o.grid_spacing_m > 0 ? o.grid_spacing_m
                             : std::max(o.min_grid_spacing_m, std::sqrt(area / o.max_grid_nodes));
  g.x0 = env.MinX + 0.5 * g.s;
  g.y0 = env.MinY + 0.5 * g.s;
  g.nx = std::max(1, static_cast<int>((env.MaxX - env.MinX) / g.s));
  g.ny = std::max(1, static_cast<int>((env.MaxY - env.MinY) / g.s));
  net.grid_spacing_m = g.s;
  b.n = g.nx * g.ny;
}

// Links keep a safety margin from the edge of navigable water: boundaries that run along a
// link would otherwise leave it on the edge of shallower water to rounding.
void mark_water_cells(GridBuild& b, Layer& water_class) {
  water_class.g = b.g;
  Grid& g = water_class.g;
  const int n = b.n;
  water_class.eroded.reset(water_class.water->Buffer(-b.o.safety_margin_m, 4));
  if (!water_class.eroded || water_class.eroded->IsEmpty())
    water_class.eroded.reset(water_class.water->clone());
  water_class.prepared.reset(prepare(water_class.eroded.get()));
  water_class.boundary.reset(water_class.water->Boundary());
  g.water.assign(n, 0);
  for (int k = 0; k < n; ++k) {
    XY p = g.at(k);
    OGRPoint pt(p.x, p.y);
    g.water[k] =
        OGRPreparedGeometryContains(water_class.prepared.get(), OGRGeometry::ToHandle(&pt)) ? 1 : 0;
  }
}

// Distance transform: breadth-first from land/outside cells.
void measure_clearance(Grid& g, int n) {
  g.clearance.assign(n, std::numeric_limits<int>::max());
  std::queue<int> q;
  for (int k = 0; k < n; ++k) {
    int i = k % g.nx, j = k / g.nx;
    if (!g.water[k]) {
      g.clearance[k] = 0, q.push(k);
    } else if (i == 0 || j == 0 || i == g.nx - 1 || j == g.ny - 1) {
      g.clearance[k] = 1, q.push(k);
    }
  }
  while (!q.empty()) {
    int k = q.front();
    q.pop();
    int i = k % g.nx, j = k / g.nx;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        int a = i + di, b = j + dj;
        if (a < 0 || b < 0 || a >= g.nx || b >= g.ny) continue;
        int m = g.idx(a, b);
        if (g.clearance[m] > g.clearance[k] + 1) g.clearance[m] = g.clearance[k] + 1, q.push(m);
      }
  }
}

// Preferred water: fairways, dredged channels, and a corridor along tracks.
void mark_preferred_water(GridBuild& b) {
  const ChartSet& charts = b.charts;
  const Grid& g = b.layers[0].g;
  const int n = b.n;
  std::vector<GeometryPtr> preferred_parts;
  for (const char* cls : {"FAIRWY", "DRGARE"})
    for (const Feature* f : charts.of_class(cls))
      if (is_polygonal(f->geometry.get()))
        preferred_parts.push_back(valid(GeometryPtr(f->geometry->clone())));
  for (const char* cls : {"RECTRC", "NAVLNE", "TSSLPT"}) {
    for (const Feature* f : charts.of_class(cls)) {
      if (is_linear(f->geometry.get())) {
        for (auto& pts : line_parts(f->geometry.get())) b.tracks.push_back(pts);
        preferred_parts.push_back(GeometryPtr(f->geometry->Buffer(g.s)));
      } else if (is_polygonal(f->geometry.get())) {
        preferred_parts.push_back(valid(GeometryPtr(f->geometry->clone())));
      }
    }
  }
  GeometryPtr preferred = preferred_parts.empty() ? nullptr : union_all(preferred_parts);
  PreparedPtr prepared_pref(preferred ? prepare(preferred.get()) : nullptr);
  b.pref.assign(n, 0);
  if (prepared_pref) {
    for (int k = 0; k < n; ++k) {
      if (!g.water[k]) continue;
      XY p = g.at(k);
      OGRPoint pt(p.x, p.y);
      b.pref[k] =
          OGRPreparedGeometryIntersects(prepared_pref.get(), OGRGeometry::ToHandle(&pt)) ? 1 : 0;
    }
  }
}

// 8-connected arcs whose segment stays in the class's water. Cost: length, more near its shore,
// less in fairways and along tracks.
void connect_cells(const GridBuild& b, Layer& water_class) {
  const Grid& g = water_class.g;
  const int n = b.n;
  auto factor = [&](int k) {
    double f = 1.0 + 2.0 / std::max(1, g.clearance[k]);
    return b.pref[k] ? 0.35 * f : f;
  };
  std::vector<std::vector<Arc>>& adj = water_class.adj;
  adj.assign(n, {});
  const int dirs[4][2] = {{1, 0}, {0, 1}, {1, 1}, {-1, 1}};
  for (int k = 0; k < n; ++k) {
    if (!g.water[k]) continue;
    int i = k % g.nx, j = k / g.nx;
    for (const auto& d : dirs) {
      int a = i + d[0], c = j + d[1];
      if (a < 0 || c < 0 || a >= g.nx || c >= g.ny) continue;
      int m = g.idx(a, c);
      if (!g.water[m]) continue;
      XY p = g.at(k), r = g.at(m);
      OGRLineString seg;
      seg.addPoint(p.x, p.y);
      seg.addPoint(r.x, r.y);
      if (!OGRPreparedGeometryContains(water_class.prepared.get(), OGRGeometry::ToHandle(&seg)))
        continue;
      double cost = dist(p, r) * 0.5 * (factor(k) + factor(m));
      adj[k].push_back({m, cost});
      adj[m].push_back({k, cost});
    }
  }
}

// Connected components; the network uses the one the deeper classes' network lies in, else the
// largest. Returns false when the class has no connected water at all.
bool find_main_component(const GridBuild& b, Layer& water_class) {
  const Grid& g = water_class.g;
  const int n = b.n;
  std::vector<int>& comp = water_class.comp;
  comp.assign(n, -1);
  std::vector<int> comp_size;
  for (int k = 0; k < n; ++k) {
    if (!g.water[k] || comp[k] >= 0 || water_class.adj[k].empty()) continue;
    int c = static_cast<int>(comp_size.size());
    comp_size.push_back(0);
    std::vector<int> stack{k};
    comp[k] = c;
    while (!stack.empty()) {
      int u = stack.back();
      stack.pop_back();
      ++comp_size[c];
      for (const auto& arc : water_class.adj[u])
        if (comp[arc.to] < 0) comp[arc.to] = c, stack.push_back(arc.to);
    }
  }
  if (comp_size.empty()) return false;
  water_class.main_comp =
      static_cast<int>(std::max_element(comp_size.begin(), comp_size.end()) - comp_size.begin());
  for (const auto& [arc, layer] : b.tree_arcs) {
    if (comp[arc.first] >= 0) {
      water_class.main_comp = comp[arc.first];
      break;
    }
  }
  return true;
}

// The cell of the class's main component nearest to p (cells next to its shore count 1.5 times
// as far) within `radius_m`, or -1.
int snap(const GridBuild& b, const Layer& water_class, XY p, double radius_m) {
  const Grid& g = water_class.g;
  int c = g.nearest(p);
  int ci = c >= 0 ? c % g.nx : static_cast<int>(std::clamp((p.x - g.x0) / g.s, 0.0, g.nx - 1.0));
  int cj = c >= 0 ? c / g.nx : static_cast<int>(std::clamp((p.y - g.y0) / g.s, 0.0, g.ny - 1.0));
  int best = -1;
  double best_d = kInf;
  const int r = std::max(3, static_cast<int>(radius_m / g.s));
  for (int j = std::max(0, cj - r); j <= std::min(g.ny - 1, cj + r); ++j)
    for (int i = std::max(0, ci - r); i <= std::min(g.nx - 1, ci + r); ++i) {
      int k = g.idx(i, j);
      if (water_class.comp[k] != water_class.main_comp) continue;
      double d = dist(g.at(k), p) * (g.clearance[k] >= 2 ? 1.0 : 1.5);
      if (d < best_d) best_d = d, best = k;
    }
  (void)b;
  return best;
}

// Chart features become terminals of the shallow class when they lie within 1.5 km of its water,
// of a deep class only when they lie in its water (a creek's fairway is no deep-water terminal).
void add_terminal(GridBuild& b, const Layer& water_class, XY p, const std::string& kind,
                  bool deep) {
  if (deep) {
    OGRPoint pt(p.x, p.y);
    if (!OGRPreparedGeometryContains(water_class.prepared.get(), OGRGeometry::ToHandle(&pt)))
      return;
  }
  int k = snap(b, water_class, p, deep ? 2.0 * water_class.g.s : 1500.0);
  if (k < 0) return;
  for (const auto& t : b.terminals)
    if (t.first == k) return;
  b.terminals.push_back({k, kind});
}

// Terminals from the chart: fairway ends, track ends, harbours, berths, anchorages.
void place_chart_terminals(GridBuild& b, const Layer& water_class, bool deep) {
  for (const Feature* f : b.charts.of_class("FAIRWY")) {
    // The two farthest-apart vertices of the fairway: its ends; the path between them through
    // the preferred water is the fairway's centreline.
    if (!is_polygonal(f->geometry.get()) || !f->geometry->Intersects(water_class.water)) continue;
    std::vector<XY> v;
    const OGRPolygon* poly = wkbFlatten(f->geometry->getGeometryType()) == wkbPolygon
                                 ? f->geometry->toPolygon()
                                 : f->geometry->toMultiPolygon()->getGeometryRef(0);
    for (const auto& p : *poly->getExteriorRing()) v.push_back({p.getX(), p.getY()});
    size_t step = std::max<size_t>(1, v.size() / 400);
    double best = -1;
    XY a{}, c{};
    for (size_t i = 0; i < v.size(); i += step)
      for (size_t j = i + 1; j < v.size(); j += step)
        if (dist(v[i], v[j]) > best) best = dist(v[i], v[j]), a = v[i], c = v[j];
    add_terminal(b, water_class, a, "terminal:FAIRWY", deep);
    add_terminal(b, water_class, c, "terminal:FAIRWY", deep);
  }
  for (const auto& t : b.tracks) {
    add_terminal(b, water_class, t.front(), "terminal:track", deep);
    add_terminal(b, water_class, t.back(), "terminal:track", deep);
  }
  for (const char* cls : {"HRBFAC", "HRBARE", "HRBBSN", "BERTHS", "ACHARE", "ACHBRT", "SMCFAC"}) {
    for (const Feature* f : b.charts.of_class(cls)) {
      OGRPoint p;
      if (wkbFlatten(f->geometry->getGeometryType()) == wkbPoint) {
        p = *f->geometry->toPoint();
      } else {
        GeometryPtr s(OGRGeometry::FromHandle(
            OGR_G_PointOnSurface(OGRGeometry::ToHandle(f->geometry.get()))));
        if (!s || wkbFlatten(s->getGeometryType()) != wkbPoint) continue;
        p = *s->toPoint();
      }
      add_terminal(b, water_class, {p.getX(), p.getY()}, std::string("terminal:") + cls, deep);
    }
  }
}

// Far-apart points of the class's water (farthest-point sampling), away from every terminal
// placed so far; the first from the centre when there is none.
void place_open_water_terminals(GridBuild& b, const Layer& water_class, const std::string& kind) {
  const Grid& g = water_class.g;
  const int n = b.n;
  const OGREnvelope& env = b.env;
  std::vector<std::pair<int, std::string>>& terminals = b.terminals;
  std::vector<double> dmin(n, kInf);
  auto update = [&](int t) {
    XY pt = g.at(t);
    for (int k = 0; k < n; ++k)
      if (water_class.comp[k] == water_class.main_comp)
        dmin[k] = std::min(dmin[k], dist(g.at(k), pt));
  };
  for (const auto& t : terminals) update(t.first);
  if (terminals.empty()) {
    add_terminal(b, water_class, {0.5 * (env.MinX + env.MaxX), 0.5 * (env.MinY + env.MaxY)}, kind,
                 false);
    if (!terminals.empty()) update(terminals.back().first);
  }
  if (terminals.empty()) {
    int best = -1;
    for (int k = 0; k < n; ++k)
      if (water_class.comp[k] == water_class.main_comp &&
          (best < 0 || g.clearance[k] > g.clearance[best]))
        best = k;
    terminals.push_back({best, kind});
    update(best);
  }
  for (int c = 0; c < b.o.coverage_terminals; ++c) {
    int best = -1;
    for (int k = 0; k < n; ++k)
      if (water_class.comp[k] == water_class.main_comp && g.clearance[k] >= 2 &&
          (best < 0 || dmin[k] > dmin[best]))
        best = k;
    if (best < 0 || dmin[best] < 4 * g.s) break;
    terminals.push_back({best, kind});
    update(best);
  }
  b.net.terminals = terminals.size();
}

// Steiner tree over the class's terminals (shortest-path heuristic): grow the tree (the deeper
// classes' network, or the first terminal), attach the terminal nearest to it by its shortest
// path, repeat. New arcs are the class's.
void grow_steiner_tree(GridBuild& b, size_t layer) {
  const Layer& water_class = b.layers[layer];
  const int n = b.n;
  const std::vector<std::pair<int, std::string>>& terminals = b.terminals;
  std::vector<char>& in_tree = b.in_tree;
  std::vector<char>& attached = b.attached;
  if (in_tree.empty()) in_tree.assign(n, 0);
  attached.resize(terminals.size(), 0);
  bool any = false;
  for (int k = 0; k < n && !any; ++k) any = in_tree[k] != 0;
  if (!any) {
    if (water_class.first_terminal >= terminals.size()) return;
    in_tree[terminals[water_class.first_terminal].first] = 1;
  }
  for (size_t t = water_class.first_terminal; t < terminals.size(); ++t)
    if (in_tree[terminals[t].first]) attached[t] = 1;
  std::vector<double> d(n);
  std::vector<int> prev(n);
  while (true) {
    std::fill(d.begin(), d.end(), kInf);
    std::fill(prev.begin(), prev.end(), -1);
    using QE = std::pair<double, int>;
    std::priority_queue<QE, std::vector<QE>, std::greater<>> pq;
    for (int k = 0; k < n; ++k)
      if (in_tree[k]) d[k] = 0, pq.push({0.0, k});
    // Stop as soon as an unattached terminal is settled.
    std::vector<int> wanted(n, -1);
    bool left = false;
    for (size_t t = water_class.first_terminal; t < terminals.size(); ++t)
      if (!attached[t]) wanted[terminals[t].first] = static_cast<int>(t), left = true;
    if (!left) break;
    int found = -1;
    while (!pq.empty()) {
      auto [du, u] = pq.top();
      pq.pop();
      if (du > d[u]) continue;
      if (wanted[u] >= 0) {
        found = wanted[u];
        break;
      }
      for (const auto& arc : water_class.adj[u]) {
        if (du + arc.cost < d[arc.to])
          d[arc.to] = du + arc.cost, prev[arc.to] = u, pq.push({d[arc.to], arc.to});
      }
    }
    if (found < 0) break;
    attached[found] = 1;
    for (int k = terminals[found].first; !in_tree[k]; k = prev[k]) {
      in_tree[k] = 1;
      b.tree_arcs.emplace(arc_key(k, prev[k]), layer);
    }
  }
}

// Shortest ways from src over the class's arcs, or (net_only) over the arcs of the tree only.
void shortest_paths(const GridBuild& b, const Layer& water_class, int src, bool net_only,
                    std::vector<double>& dd, std::vector<int>& pp) {
  using QE = std::pair<double, int>;
  auto in_net = [&](int x, int y) { return b.tree_arcs.count(arc_key(x, y)) > 0; };
  std::fill(dd.begin(), dd.end(), kInf);
  std::fill(pp.begin(), pp.end(), -1);
  std::priority_queue<QE, std::vector<QE>, std::greater<>> pq;
  dd[src] = 0.0;
  pq.push({0.0, src});
  while (!pq.empty()) {
    auto [du, u] = pq.top();
    pq.pop();
    if (du > dd[u]) continue;
    for (const auto& arc : water_class.adj[u]) {
      if (net_only && !in_net(u, arc.to)) continue;
      if (du + arc.cost < dd[arc.to])
        dd[arc.to] = du + arc.cost, pp[arc.to] = u, pq.push({dd[arc.to], arc.to});
    }
  }
}

// Alternatives: where the way through the tree between two of the class's terminals is much
// longer than the shortest way over its water, add the shortest way (a greedy spanner with
// stretch max_detour), so islands can be passed on either side.
void add_alternatives(GridBuild& b, size_t layer) {
  const Layer& water_class = b.layers[layer];
  const int n = b.n;
  const std::vector<std::pair<int, std::string>>& terminals = b.terminals;
  std::vector<double> dg(n), dn(n);
  std::vector<int> pg(n), pn(n);
  for (size_t i = water_class.first_terminal; i < terminals.size(); ++i) {
    if (!b.attached[i]) continue;
    shortest_paths(b, water_class, terminals[i].first, false, dg, pg);
    std::vector<size_t> others;
    for (size_t j = i + 1; j < terminals.size(); ++j)
      if (b.attached[j]) others.push_back(j);
    std::sort(others.begin(), others.end(),
              [&](size_t x, size_t y) { return dg[terminals[x].first] < dg[terminals[y].first]; });
    for (size_t j : others) {
      shortest_paths(b, water_class, terminals[i].first, true, dn, pn);
      const int tj = terminals[j].first;
      if (!(dn[tj] > b.o.max_detour * dg[tj])) continue;
      for (int k = tj; k != terminals[i].first; k = pg[k]) {
        b.in_tree[k] = 1;
        b.tree_arcs.emplace(arc_key(k, pg[k]), layer);
      }
    }
  }
}

// Cells that become nodes: terminals on the tree, where the tree branches or ends, and where
// the class of its arcs changes (so that every link is laid in the water of one class).
void find_key_cells(GridBuild& b) {
  for (const auto& [arc, layer] : b.tree_arcs) {
    b.tree_adj[arc.first].push_back(arc.second);
    b.tree_adj[arc.second].push_back(arc.first);
  }
  for (const auto& [k, kind] : b.terminals)
    if (b.tree_adj.count(k)) b.key_kind[k] = kind;
  for (const auto& [k, nb] : b.tree_adj) {
    if (b.key_kind.count(k)) continue;
    if (nb.size() != 2 || b.tree_arcs.at(arc_key(k, nb[0])) != b.tree_arcs.at(arc_key(k, nb[1])))
      b.key_kind[k] = "junction";
  }
}

// Segment check for string pulling: in the class's water and never closer to its shore than the
// chain was.
bool segment_ok(const Layer& water_class, XY p, XY q, int min_clear) {
  const Grid& g = water_class.g;
  double len = dist(p, q);
  int steps = static_cast<int>(std::ceil(len / (0.5 * g.s)));
  for (int s = 1; s < steps; ++s) {
    double t = static_cast<double>(s) / steps;
    int k = g.nearest({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
    if (k < 0 || !g.water[k] || g.clearance[k] < min_clear) return false;
  }
  OGRLineString seg;
  seg.addPoint(p.x, p.y);
  seg.addPoint(q.x, q.y);
  return OGRPreparedGeometryContains(water_class.prepared.get(), OGRGeometry::ToHandle(&seg)) != 0;
}

size_t node_for(GridBuild& b, int k) {
  auto it = b.node_of.find(k);
  if (it != b.node_of.end()) return it->second;
  b.net.nodes.push_back({"n" + std::to_string(b.net.nodes.size()), b.g.at(k), b.key_kind[k]});
  b.node_of[k] = b.net.nodes.size() - 1;
  return b.net.nodes.size() - 1;
}

// The tree's cells from key cell `start` over `next` to the next key cell.
std::vector<int> walk_chain(GridBuild& b, int start, int next) {
  std::vector<int> chain{start, next};
  while (!b.key_kind.count(chain.back())) {
    const auto& nb = b.tree_adj[chain.back()];
    chain.push_back(nb[0] == chain[chain.size() - 2] ? nb[1] : nb[0]);
  }
  return chain;
}

// A link along a chain, its shape string-pulled in the water of the chain's class: from each
// kept vertex jump as far along the chain as allowed.
void add_chain_link(GridBuild& b, const std::vector<int>& chain, LinkAttributor& attributor) {
  const Layer& water_class = b.layers[b.tree_arcs.at(arc_key(chain[0], chain[1]))];
  const Grid& g = water_class.g;
  Network& net = b.net;
  std::vector<XY> shape{g.at(chain[0])};
  int min_clear = std::numeric_limits<int>::max(), pref_count = 0;
  for (int k : chain) min_clear = std::min(min_clear, g.clearance[k]), pref_count += b.pref[k];
  size_t i = 0;
  while (i + 1 < chain.size()) {
    size_t j = i + 1;
    int seg_clear = std::min(g.clearance[chain[i]], g.clearance[chain[j]]);
    while (j + 1 < chain.size()) {
      int c = std::min(seg_clear, g.clearance[chain[j + 1]]);
      if (!segment_ok(water_class, g.at(chain[i]), g.at(chain[j + 1]), std::min(c, 3))) break;
      seg_clear = c;
      ++j;
    }
    shape.push_back(g.at(chain[j]));
    i = j;
  }
  if (b.o.corner_radius_m > 0.0) {
    // Corners become arcs a hull can sail, no closer to the shore than the link already runs
    // (its lane width, set from that distance, stays).
    const OGRLineString pulled = make_line(shape);
    const double clearance_m = water_class.boundary->Distance(&pulled);
    CornerArcOptions arcs;
    arcs.radius_m = b.o.corner_radius_m;
    shape = round_corners(shape, arcs, [&](const std::vector<XY>& arc) {
      const OGRLineString arc_line = make_line(arc);
      return water_class.boundary->Distance(&arc_line) >= clearance_m - 0.01;
    });
  }
  NetLink link;
  link.id = "e" + std::to_string(net.links.size());
  link.from = node_for(b, chain.front());
  link.to = node_for(b, chain.back());
  link.shape = shape;
  link.structure = pref_count * 2 >= static_cast<int>(chain.size())
                       ? (b.tracks.empty() ? "fairway" : "fairway_or_track")
                       : "open_water";
  link.laid_depth_m = water_class.depth_m;
  set_width(link, *water_class.boundary, b.o);
  attributor.apply(link);
  net.links.push_back(std::move(link));
}

// One link per chain of the tree between key cells.
void lay_links(GridBuild& b) {
  LinkAttributor attributor(b.charts);
  std::set<std::pair<int, int>> walked;
  for (const auto& [start, kind] : b.key_kind) {
    for (int next : b.tree_adj[start]) {
      if (walked.count({start, next})) continue;
      const std::vector<int> chain = walk_chain(b, start, next);
      walked.insert({chain.back(), chain[chain.size() - 2]});
      walked.insert({start, next});
      add_chain_link(b, chain, attributor);
    }
  }
  if (b.net.links.empty()) {
    throw ChartError(b.charts.sources_text(),
                     "no waterway could be laid over the navigable water at draft " +
                         std::to_string(b.o.draft_m) + " m (too small for the grid)");
  }
}

std::string metres_text(double m) {
  std::ostringstream s;
  s << m;
  return s.str();
}

// The deep classes first, each growing the network from the deeper ones, then the shallow
// class wherever its water reaches.
Network build_grid_network(const ChartSet& charts, const std::vector<DepthClass>& classes,
                           const NetworkOptions& o) {
  GridBuild b(charts, *classes[0].water, o);
  lay_grid(b);
  b.layers.resize(classes.size());
  for (size_t c = 0; c < classes.size(); ++c) {
    Layer& water_class = b.layers[c];
    water_class.draft_m = classes[c].draft_m;
    water_class.depth_m = classes[c].depth_m;
    water_class.water = classes[c].water.get();
    mark_water_cells(b, water_class);
    measure_clearance(water_class.g, b.n);
  }
  mark_preferred_water(b);
  for (size_t c = classes.size(); c-- > 0;) {
    Layer& water_class = b.layers[c];
    const bool deep = c > 0;
    connect_cells(b, water_class);
    if (!find_main_component(b, water_class)) {
      if (!deep) {
        throw ChartError(charts.sources_text(),
                         "navigable water at draft " + std::to_string(o.draft_m) +
                             " m is narrower than the grid spacing (" + std::to_string(b.g.s) +
                             " m); try --grid-m smaller");
      }
      b.net.warnings.push_back("deep draft " + metres_text(water_class.draft_m) + " m: water of " +
                               metres_text(water_class.depth_m) +
                               " m is narrower than the grid spacing: no network of its own");
      continue;
    }
    water_class.first_terminal = b.terminals.size();
    place_chart_terminals(b, water_class, deep);
    place_open_water_terminals(b, water_class,
                               deep ? "terminal:deep_water" : "terminal:open_water");
    grow_steiner_tree(b, c);
    if (o.max_detour > 1.0) add_alternatives(b, c);
    if (deep && b.terminals.size() - water_class.first_terminal < 2) {
      b.net.warnings.push_back("deep draft " + metres_text(water_class.draft_m) + " m: water of " +
                               metres_text(water_class.depth_m) +
                               " m holds fewer than two terminals");
    }
  }
  find_key_cells(b);
  lay_links(b);
  return std::move(b.net);
}

}  // namespace

const char* to_string(Structure s) {
  switch (s) {
    case Structure::kWaterwayAxis:
      return "waterway_axis";
    case Structure::kTracksAndFairways:
      return "tracks_and_fairways";
    case Structure::kOpenWater:
      return "open_water";
  }
  return "?";
}

double NetLink::length_m() const { return make_line(shape).get_Length(); }

GeometryPtr navigable_water(const ChartSet& charts, const NetworkOptions& o) {
  std::vector<GeometryPtr> deep;
  double deepest = -kInf;
  for (const char* cls : {"DEPARE", "DRGARE"}) {
    for (const Feature* f : charts.of_class(cls)) {
      if (!is_polygonal(f->geometry.get())) continue;
      auto d = f->number("DRVAL1");
      if (!d) continue;
      deepest = std::max(deepest, f->number("DRVAL2").value_or(*d));
      if (*d >= o.draft_m) deep.push_back(valid(GeometryPtr(f->geometry->clone())));
    }
  }
  if (deep.empty()) {
    std::ostringstream m;
    m << "no navigable water at draft " << o.draft_m
      << " m: no depth area (DEPARE/DRGARE) has DRVAL1 >= " << o.draft_m << " m";
    if (deepest > -kInf)
      m << " (the deepest reaches " << deepest << " m)";
    else
      m << " (the chart has no depth areas with DRVAL1)";
    throw ChartError(charts.sources_text(), m.str());
  }
  GeometryPtr water = union_all(deep);

  // Hazards: land, shoreline constructions, piles and pylons, and obstructions, wrecks and
  // rocks that are not known to be deeper than the draft.
  std::vector<GeometryPtr> hazards;
  auto add_hazard = [&](const OGRGeometry* g, double radius) {
    if (is_polygonal(g))
      hazards.push_back(valid(GeometryPtr(g->clone())));
    else
      hazards.push_back(GeometryPtr(g->Buffer(radius, 8)));
  };
  for (const char* cls : {"LNDARE", "SLCONS", "PONTON", "HULKES", "DAMCON", "GATCON", "OFSPLF",
                          "PILPNT", "PYLONS", "TSSEPZ"}) {
    for (const Feature* f : charts.of_class(cls))
      add_hazard(f->geometry.get(), cls[0] == 'L' ? 10.0 : 0.5 * o.hazard_radius_m);
  }
  for (const char* cls : {"OBSTRN", "WRECKS", "UWTROC"}) {
    for (const Feature* f : charts.of_class(cls)) {
      auto valsou = f->number("VALSOU");
      if (valsou && *valsou >= o.draft_m + 1.0) continue;
      add_hazard(f->geometry.get(), o.hazard_radius_m);
    }
  }
  if (!hazards.empty()) {
    GeometryPtr h = union_all(hazards);
    if (GeometryPtr diff{water->Difference(h.get())}) water = std::move(diff);
  }
  if (water->IsEmpty()) {
    throw ChartError(charts.sources_text(), "no navigable water at draft " +
                                                std::to_string(o.draft_m) +
                                                " m once land and obstructions are removed");
  }
  return water;
}

std::vector<DepthClass> depth_classes(const ChartSet& charts, const NetworkOptions& options) {
  std::vector<DepthClass> classes;
  classes.push_back({options.draft_m, options.draft_m, navigable_water(charts, options)});
  std::vector<double> drafts = options.deep_drafts_m;
  std::sort(drafts.begin(), drafts.end());
  for (double draft : drafts) {
    const double depth = core::depth_needed_m(draft);
    if (depth <= classes.back().depth_m) continue;  // no deeper than a class already laid
    NetworkOptions at_depth = options;
    at_depth.draft_m = depth;
    try {
      classes.push_back({draft, depth, navigable_water(charts, at_depth)});
    } catch (const ChartError& e) {
      throw ChartError(e.chart(), "--deep-draft-m " + metres_text(draft) + " (needs " +
                                      metres_text(depth) +
                                      " m with under-keel clearance): " + e.what());
    }
  }
  return classes;
}

namespace {

// The network of the structure the chart has (Structure).
Network build_any_network(const ChartSet& charts, const std::vector<DepthClass>& classes,
                          const NetworkOptions& options) {
  if (charts.has_class("WTWAXS")) {
    Network net = build_axis_network(charts, *classes[0].water, options);
    if (!net.links.empty()) {
      if (classes.size() > 1) {
        net.warnings.push_back(
            "deep-draught classes are laid on grid networks only: the waterway axis carries "
            "its least depths for routing");
      }
      return net;
    }
    Network grid = build_grid_network(charts, classes, options);
    grid.warnings.insert(grid.warnings.begin(), net.warnings.begin(), net.warnings.end());
    grid.warnings.push_back(
        "no waterway axis part lies in navigable water: fell back to a grid network");
    return grid;
  }
  return build_grid_network(charts, classes, options);
}

// Whether every node reaches every other over the links, one-way links in their direction only.
bool strongly_connected(const Network& net) {
  const size_t n = net.nodes.size();
  std::vector<std::vector<size_t>> out(n), in(n);
  std::vector<char> used(n, 0);
  for (const auto& l : net.links) {
    const bool forward = !l.one_way || follows_tss(l.shape, *l.tss_orient_deg);
    const bool backward = !l.one_way || !forward;
    if (forward) out[l.from].push_back(l.to), in[l.to].push_back(l.from);
    if (backward) out[l.to].push_back(l.from), in[l.from].push_back(l.to);
    used[l.from] = used[l.to] = 1;
  }
  auto reaches_all = [&](const std::vector<std::vector<size_t>>& adj, size_t start) {
    std::vector<char> seen(n, 0);
    std::vector<size_t> todo{start};
    seen[start] = 1;
    while (!todo.empty()) {
      const size_t k = todo.back();
      todo.pop_back();
      for (size_t m : adj[k])
        if (!seen[m]) seen[m] = 1, todo.push_back(m);
    }
    for (size_t k = 0; k < n; ++k)
      if (used[k] && !seen[k]) return false;
    return true;
  };
  const size_t start = std::find(used.begin(), used.end(), 1) - used.begin();
  return start == n || (reaches_all(out, start) && reaches_all(in, start));
}

// A link runs along a traffic separation lane when its bearing is within this of the lane's.
constexpr double kAlongTssDeg = 30.0;

// Links along a traffic separation lane become one-way in its direction, each as long as every
// node still reaches every other (a lane that is the only way somewhere stays two-way).
void make_separation_lanes_one_way(Network& net) {
  for (auto& l : net.links) {
    if (!l.tss_orient_deg) continue;
    // Along the lane, one way or the other; a link across it stays two-way.
    const double angle_deg = angle_to_tss_deg(l.shape, *l.tss_orient_deg);
    if (angle_deg > kAlongTssDeg && angle_deg < 180.0 - kAlongTssDeg) continue;
    l.one_way = true;
    if (strongly_connected(net)) continue;
    l.one_way = false;
    net.warnings.push_back("link " + l.id +
                           " runs along a traffic separation lane but is the only way between "
                           "parts of the network: left two-way");
  }
}

// A junction's turning radius: the option's, but no wider than half the node's distance to the
// edge of the (shallow class's) water, so that the curves through it cut across no shore, and
// than a third of its shortest link, so that junctions leave every link a length of its own.
void set_junction_radii(Network& net, const OGRGeometry& water, const NetworkOptions& o) {
  if (o.junction_radius_m <= 0.0) return;
  const GeometryPtr boundary(water.Boundary());
  for (auto& n : net.nodes) {
    const OGRPoint p(n.p.x, n.p.y);
    n.junction_radius_m = std::min(o.junction_radius_m, 0.5 * boundary->Distance(&p));
  }
  for (const auto& l : net.links) {
    for (size_t k : {l.from, l.to})
      net.nodes[k].junction_radius_m = std::min(net.nodes[k].junction_radius_m, l.length_m() / 3.0);
  }
}

}  // namespace

double angle_to_tss_deg(const std::vector<XY>& shape, double orient_deg) {
  const double bearing_deg =
      std::atan2(shape.back().x - shape.front().x, shape.back().y - shape.front().y) * 180.0 / M_PI;
  const double diff = std::fmod(std::abs(bearing_deg - orient_deg) + 360.0, 360.0);
  return std::min(diff, 360.0 - diff);
}

bool follows_tss(const std::vector<XY>& shape, double orient_deg) {
  return angle_to_tss_deg(shape, orient_deg) <= 90.0;
}

Network build_network(const ChartSet& charts, const std::vector<DepthClass>& classes,
                      const NetworkOptions& options) {
  Network net = build_any_network(charts, classes, options);
  join_shared_starts(net, SharedStartOptions{});
  make_separation_lanes_one_way(net);
  set_junction_radii(net, *classes[0].water, options);
  return net;
}

}  // namespace vw::converters
