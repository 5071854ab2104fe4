#include "score/gated_matching.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <unordered_map>
#include <utility>

#include "core/assignment.h"

namespace vw::score {
namespace {

std::int64_t cell_key(std::int64_t cx, std::int64_t cy) { return (cx << 32) ^ (cy & 0xffffffff); }

int find_root(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    parent[static_cast<std::size_t>(i)] =
        parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    i = parent[static_cast<std::size_t>(i)];
  }
  return i;
}

}  // namespace

std::vector<GatedPair> pairs_within(const std::vector<PlanePoint>& truths,
                                    const std::vector<PlanePoint>& tracks, double gate_m) {
  std::vector<GatedPair> out;
  if (truths.empty() || tracks.empty() || !(gate_m > 0)) return out;
  auto cell_of = [gate_m](double v) { return static_cast<std::int64_t>(std::floor(v / gate_m)); };
  std::int64_t x0 = INT64_MAX, x1 = INT64_MIN, y0 = INT64_MAX, y1 = INT64_MIN;
  for (const PlanePoint& t : tracks) {
    const std::int64_t cx = cell_of(t.x_m), cy = cell_of(t.y_m);
    x0 = std::min(x0, cx), x1 = std::max(x1, cx), y0 = std::min(y0, cy), y1 = std::max(y1, cy);
  }
  const double gate2 = gate_m * gate_m;
  thread_local std::vector<GatedPair> near;
  auto test = [&](std::size_t i, int j) {
    const PlanePoint& t = tracks[static_cast<std::size_t>(j)];
    const double ex = t.x_m - truths[i].x_m, ey = t.y_m - truths[i].y_m;
    const double d2 = ex * ex + ey * ey;
    if (d2 < gate2) near.push_back({static_cast<int>(i), j, std::sqrt(d2)});
  };
  auto flush = [&] {
    std::sort(near.begin(), near.end(),
              [](const GatedPair& a, const GatedPair& b) { return a.track < b.track; });
    out.insert(out.end(), near.begin(), near.end());
  };
  const std::int64_t width = x1 - x0 + 1, height = y1 - y0 + 1;
  if (width * height <= (std::int64_t{1} << 22)) {
    // A flat grid over the tracks' extent: each cell heads a list of its tracks.
    thread_local std::vector<int> head, next;
    head.assign(static_cast<std::size_t>(width * height), -1);
    next.assign(tracks.size(), -1);
    for (std::size_t j = tracks.size(); j-- > 0;) {
      const std::int64_t c = (cell_of(tracks[j].y_m) - y0) * width + (cell_of(tracks[j].x_m) - x0);
      next[j] = head[static_cast<std::size_t>(c)];
      head[static_cast<std::size_t>(c)] = static_cast<int>(j);
    }
    for (std::size_t i = 0; i < truths.size(); ++i) {
      const std::int64_t cx = cell_of(truths[i].x_m) - x0, cy = cell_of(truths[i].y_m) - y0;
      near.clear();
      for (std::int64_t gy = std::max<std::int64_t>(cy - 1, 0); gy <= std::min(cy + 1, height - 1);
           ++gy) {
        for (std::int64_t gx = std::max<std::int64_t>(cx - 1, 0); gx <= std::min(cx + 1, width - 1);
             ++gx) {
          for (int j = head[static_cast<std::size_t>(gy * width + gx)]; j >= 0;
               j = next[static_cast<std::size_t>(j)])
            test(i, j);
        }
      }
      flush();
    }
    return out;
  }
  // Tracks spread too widely for a flat grid: sorted by cell, looked up by binary search.
  thread_local std::vector<std::pair<std::int64_t, int>> cells;
  cells.clear();
  for (std::size_t j = 0; j < tracks.size(); ++j)
    cells.emplace_back(cell_key(cell_of(tracks[j].x_m), cell_of(tracks[j].y_m)),
                       static_cast<int>(j));
  std::sort(cells.begin(), cells.end());
  for (std::size_t i = 0; i < truths.size(); ++i) {
    const std::int64_t cx = cell_of(truths[i].x_m), cy = cell_of(truths[i].y_m);
    near.clear();
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const std::int64_t key = cell_key(cx + dx, cy + dy);
        auto it =
            std::lower_bound(cells.begin(), cells.end(), std::pair<std::int64_t, int>{key, -1});
        for (; it != cells.end() && it->first == key; ++it) test(i, it->second);
      }
    }
    flush();
  }
  return out;
}

std::vector<int> optimal_matching(const std::vector<GatedPair>& pairs, int truth_count,
                                  int track_count, double gate_m, double p) {
  std::vector<int> track_of_truth(static_cast<std::size_t>(truth_count), -1);
  if (pairs.empty()) return track_of_truth;
  // Pairs whose truth and track have no other pair are matched directly (the common case);
  // the rest are split into connected groups: truths are nodes 0..T−1, tracks T..T+N−1.
  thread_local std::vector<int> degree;
  degree.assign(static_cast<std::size_t>(truth_count + track_count), 0);
  for (const GatedPair& e : pairs) {
    ++degree[static_cast<std::size_t>(e.truth)];
    ++degree[static_cast<std::size_t>(truth_count + e.track)];
  }
  thread_local std::vector<int> parent;
  parent.resize(static_cast<std::size_t>(truth_count + track_count));
  std::iota(parent.begin(), parent.end(), 0);
  bool any_group = false;
  for (const GatedPair& e : pairs) {
    if (degree[static_cast<std::size_t>(e.truth)] == 1 &&
        degree[static_cast<std::size_t>(truth_count + e.track)] == 1) {
      track_of_truth[static_cast<std::size_t>(e.truth)] = e.track;
      continue;
    }
    any_group = true;
    const int a = find_root(parent, e.truth), b = find_root(parent, truth_count + e.track);
    if (a != b) parent[static_cast<std::size_t>(a)] = b;
  }
  if (!any_group) return track_of_truth;
  std::unordered_map<int, std::vector<std::size_t>> pairs_of_group;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (degree[static_cast<std::size_t>(pairs[k].truth)] == 1 &&
        degree[static_cast<std::size_t>(truth_count + pairs[k].track)] == 1)
      continue;
    pairs_of_group[find_root(parent, pairs[k].truth)].push_back(k);
  }
  // Groups in a fixed order, so that ties are broken the same way every time.
  std::vector<int> groups;
  groups.reserve(pairs_of_group.size());
  for (const auto& [root, members] : pairs_of_group) groups.push_back(root);
  std::sort(groups.begin(), groups.end());
  const double gate_p = std::pow(gate_m, p);
  std::vector<int> truth_local, track_local;
  std::vector<double> cost;
  for (int root : groups) {
    const auto& members = pairs_of_group[root];
    truth_local.clear();
    track_local.clear();
    for (std::size_t k : members) {
      truth_local.push_back(pairs[k].truth);
      track_local.push_back(pairs[k].track);
    }
    for (auto* v : {&truth_local, &track_local}) {
      std::sort(v->begin(), v->end());
      v->erase(std::unique(v->begin(), v->end()), v->end());
    }
    const int rows = static_cast<int>(truth_local.size()),
              cols = static_cast<int>(track_local.size());
    cost.assign(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols), 0.0);
    for (std::size_t k : members) {
      const auto r = std::lower_bound(truth_local.begin(), truth_local.end(), pairs[k].truth) -
                     truth_local.begin();
      const auto c = std::lower_bound(track_local.begin(), track_local.end(), pairs[k].track) -
                     track_local.begin();
      cost[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
           static_cast<std::size_t>(c)] =
          (p == 1.0 ? pairs[k].distance_m : std::pow(pairs[k].distance_m, p)) - gate_p;
    }
    const std::vector<int> col_of_row =
        core::solve_assignment(cost, rows, cols, std::numeric_limits<double>::infinity());
    for (int r = 0; r < rows; ++r) {
      const int c = col_of_row[static_cast<std::size_t>(r)];
      if (c < 0) continue;
      // Only real pairs (negative cost) are matches; a zero cell is "left unmatched".
      if (cost[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
               static_cast<std::size_t>(c)] < 0.0)
        track_of_truth[static_cast<std::size_t>(truth_local[static_cast<std::size_t>(r)])] =
            track_local[static_cast<std::size_t>(c)];
    }
  }
  return track_of_truth;
}

}  // namespace vw::score
