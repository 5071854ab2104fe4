#include "enc2sumo/shared_starts.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace vw::converters {

namespace {

constexpr double kSampleStepM = 5.0;

double dist(XY a, XY b) { return std::hypot(a.x - b.x, a.y - b.y); }

double polyline_length_m(const std::vector<XY>& pts) {
  double len = 0.0;
  for (size_t i = 1; i < pts.size(); ++i) len += dist(pts[i - 1], pts[i]);
  return len;
}

// Distance from p to the polyline and the chainage of the nearest point on it.
std::pair<double, double> nearest_on(const std::vector<XY>& pts, XY p) {
  double best = std::numeric_limits<double>::infinity(), best_s = 0.0, s0 = 0.0;
  for (size_t i = 1; i < pts.size(); ++i) {
    const XY a = pts[i - 1], b = pts[i];
    const double len = dist(a, b);
    double t = 0.0;
    if (len > 0.0) {
      t = ((p.x - a.x) * (b.x - a.x) + (p.y - a.y) * (b.y - a.y)) / (len * len);
      t = std::clamp(t, 0.0, 1.0);
    }
    const XY q{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
    const double d = dist(p, q);
    if (d < best) best = d, best_s = s0 + t * len;
    s0 += len;
  }
  return {best, best_s};
}

XY point_at(const std::vector<XY>& pts, double s) {
  for (size_t i = 1; i < pts.size(); ++i) {
    const double len = dist(pts[i - 1], pts[i]);
    if (s <= len && len > 0.0) {
      const double t = s / len;
      return {pts[i - 1].x + t * (pts[i].x - pts[i - 1].x),
              pts[i - 1].y + t * (pts[i].y - pts[i - 1].y)};
    }
    s -= len;
  }
  return pts.back();
}

// The polyline up to chainage s (first: true) or from s on (first: false).
std::vector<XY> cut_at(const std::vector<XY>& pts, double s, bool first) {
  std::vector<XY> head{pts.front()}, tail;
  double s0 = 0.0;
  size_t i = 1;
  for (; i < pts.size(); ++i) {
    const double len = dist(pts[i - 1], pts[i]);
    if (s0 + len >= s) break;
    head.push_back(pts[i]);
    s0 += len;
  }
  const XY cut = point_at(pts, s);
  head.push_back(cut);
  tail.push_back(cut);
  for (; i < pts.size(); ++i) tail.push_back(pts[i]);
  return first ? head : tail;
}

// The link's shape leaving node k.
std::vector<XY> leaving(const NetLink& l, size_t k) {
  std::vector<XY> s = l.shape;
  if (l.from != k) std::reverse(s.begin(), s.end());
  return s;
}

// How far the two shapes (both leaving the same node) run within tolerance_m of each other,
// widened by angle_deg of divergence.
double together_m(const std::vector<XY>& a, const std::vector<XY>& b, double tolerance_m,
                  double angle_deg) {
  const double len = polyline_length_m(a);
  const double spread = std::tan(angle_deg * M_PI / 180.0);
  double s = 0.0;
  while (s + kSampleStepM <= len) {
    const double next = s + kSampleStepM;
    if (nearest_on(b, point_at(a, next)).first > tolerance_m + spread * next) break;
    s = next;
  }
  return s;
}

// Link l, which left node k, now leaves node `split` with `rest` (shape leaving it).
void start_from(NetLink& l, size_t k, size_t split, std::vector<XY> rest) {
  if (l.from == k) {
    l.from = split;
  } else {
    std::reverse(rest.begin(), rest.end());
    l.to = split;
  }
  l.shape = std::move(rest);
}

// Joins one pair at node k; false when there is none left to join there.
bool join_one_at(Network& net, size_t k, const SharedStartOptions& o) {
  for (size_t i = 0; i < net.links.size(); ++i) {
    const NetLink& li = net.links[i];
    if (li.from != k && li.to != k) continue;
    for (size_t j = i + 1; j < net.links.size(); ++j) {
      const NetLink& lj = net.links[j];
      if (lj.from != k && lj.to != k) continue;
      if (li.one_way || lj.one_way) continue;
      const std::vector<XY> a = leaving(li, k), b = leaving(lj, k);
      const double tolerance_m =
          o.together_lane_widths * std::max(li.lane_width_m, lj.lane_width_m);
      const double shared_m = together_m(a, b, tolerance_m, o.together_angle_deg);
      if (shared_m < o.min_shared_m) continue;
      // The shared part follows the link laid in deeper water (its class may use it).
      const bool a_leads = li.laid_depth_m >= lj.laid_depth_m;
      const std::vector<XY>& lead = a_leads ? a : b;
      const std::vector<XY>& other = a_leads ? b : a;
      const double other_s = nearest_on(other, point_at(lead, shared_m)).second;
      if (polyline_length_m(lead) - shared_m < o.min_rest_m ||
          polyline_length_m(other) - other_s < o.min_rest_m) {
        continue;
      }
      const size_t split = net.nodes.size();
      const XY at = point_at(lead, shared_m);
      net.nodes.push_back({"n" + std::to_string(split), at, "junction"});
      NetLink shared = a_leads ? li : lj;
      shared.id = "e" + std::to_string(net.links.size());
      shared.from = k;
      shared.to = split;
      shared.shape = cut_at(lead, shared_m, true);
      std::vector<XY> other_rest = cut_at(other, other_s, false);
      other_rest.front() = at;
      NetLink& lead_link = net.links[a_leads ? i : j];
      NetLink& other_link = net.links[a_leads ? j : i];
      start_from(lead_link, k, split, cut_at(lead, shared_m, false));
      start_from(other_link, k, split, std::move(other_rest));
      net.links.push_back(std::move(shared));
      return true;
    }
  }
  return false;
}

}  // namespace

void join_shared_starts(Network& net, const SharedStartOptions& options) {
  if (net.structure == Structure::kWaterwayAxis) return;
  // Not again at the new nodes: the two part there (a gradual fork would otherwise be cut into
  // a chain of short links).
  const size_t laid_nodes = net.nodes.size();
  for (size_t k = 0; k < laid_nodes; ++k)
    while (join_one_at(net, k, options)) {
    }
}

}  // namespace vw::converters
