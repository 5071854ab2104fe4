#include "score/gated_matching.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

#include "score/hungarian.h"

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
  std::unordered_map<std::int64_t, std::vector<int>> cells;
  cells.reserve(tracks.size() * 2);
  auto cell_of = [gate_m](double v) { return static_cast<std::int64_t>(std::floor(v / gate_m)); };
  for (std::size_t j = 0; j < tracks.size(); ++j) {
    cells[cell_key(cell_of(tracks[j].x_m), cell_of(tracks[j].y_m))].push_back(static_cast<int>(j));
  }
  std::vector<GatedPair> near;
  for (std::size_t i = 0; i < truths.size(); ++i) {
    const std::int64_t cx = cell_of(truths[i].x_m), cy = cell_of(truths[i].y_m);
    near.clear();
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = cells.find(cell_key(cx + dx, cy + dy));
        if (it == cells.end()) continue;
        for (int j : it->second) {
          const double d = std::hypot(tracks[static_cast<std::size_t>(j)].x_m - truths[i].x_m,
                                      tracks[static_cast<std::size_t>(j)].y_m - truths[i].y_m);
          if (d < gate_m) near.push_back({static_cast<int>(i), j, d});
        }
      }
    }
    std::sort(near.begin(), near.end(),
              [](const GatedPair& a, const GatedPair& b) { return a.track < b.track; });
    out.insert(out.end(), near.begin(), near.end());
  }
  return out;
}

std::vector<int> optimal_matching(const std::vector<GatedPair>& pairs, int truth_count,
                                  int track_count, double gate_m, double p) {
  std::vector<int> track_of_truth(static_cast<std::size_t>(truth_count), -1);
  if (pairs.empty()) return track_of_truth;
  // Connected groups: truths are nodes 0..T−1, tracks T..T+N−1.
  std::vector<int> parent(static_cast<std::size_t>(truth_count + track_count));
  std::iota(parent.begin(), parent.end(), 0);
  for (const GatedPair& e : pairs) {
    const int a = find_root(parent, e.truth), b = find_root(parent, truth_count + e.track);
    if (a != b) parent[static_cast<std::size_t>(a)] = b;
  }
  std::unordered_map<int, std::vector<std::size_t>> pairs_of_group;
  for (std::size_t k = 0; k < pairs.size(); ++k)
    pairs_of_group[find_root(parent, pairs[k].truth)].push_back(k);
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
    if (members.size() == 1) {  // the common case: an isolated pair
      const GatedPair& e = pairs[members[0]];
      track_of_truth[static_cast<std::size_t>(e.truth)] = e.track;
      continue;
    }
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
           static_cast<std::size_t>(c)] = std::pow(pairs[k].distance_m, p) - gate_p;
    }
    const std::vector<int> col_of_row = min_cost_assignment(cost, rows, cols);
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
