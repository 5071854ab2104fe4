#include "scenario/waterway_net.h"

#include <algorithm>
#include <fstream>
#include <queue>
#include <regex>
#include <set>
#include <stdexcept>

#include "core/strict_number.h"

namespace vw::scenario {

bool WaterwayNet::may_sail(const WaterwayEdge& edge, const ClearanceNeeded& needed) {
  if (edge.least_depth_m && *edge.least_depth_m < needed.depth_m) return false;
  return !(edge.vertical_clearance_m && *edge.vertical_clearance_m < needed.height_m);
}

std::vector<std::string> WaterwayNet::usable_junctions(const ClearanceNeeded& needed) const {
  // Connected parts of the sailable edges, joined at junctions (the nets are two-way).
  std::map<std::string, std::string> parent;
  auto find = [&](std::string j) {
    while (parent.at(j) != j) j = parent.at(j) = parent.at(parent.at(j));
    return j;
  };
  for (const auto& [id, e] : edges) {
    if (!may_sail(e, needed)) continue;
    parent.emplace(e.from, e.from);
    parent.emplace(e.to, e.to);
    const std::string a = find(e.from), b = find(e.to);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  std::map<std::string, int> edges_in_part;
  for (const auto& [id, e] : edges)
    if (may_sail(e, needed)) ++edges_in_part[find(e.from)];
  if (edges_in_part.empty()) return {};
  const auto largest =
      std::max_element(edges_in_part.begin(), edges_in_part.end(),
                       [](const auto& a, const auto& b) { return a.second < b.second; });
  std::vector<std::string> out;
  for (const auto& [j, p] : parent)
    if (find(j) == largest->first) out.push_back(j);
  return out;
}

std::optional<std::pair<std::string, std::string>> WaterwayNet::end_edges(
    const std::string& from, const std::string& to, const ClearanceNeeded& needed) const {
  std::map<std::string, std::vector<const std::pair<const std::string, WaterwayEdge>*>> leaving;
  for (const auto& entry : edges)
    if (may_sail(entry.second, needed)) leaving[entry.second.from].push_back(&entry);
  // Dijkstra over the junctions; ties go to the smaller edge id (deterministic).
  std::map<std::string, double> dist{{from, 0.0}};
  std::map<std::string, std::string> via;  // junction → edge that reached it
  using Item = std::pair<double, std::string>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  queue.push({0.0, from});
  while (!queue.empty()) {
    const auto [d, j] = queue.top();
    queue.pop();
    if (d > dist.at(j)) continue;
    if (j == to) break;
    for (const auto* entry : leaving[j]) {
      const double nd = d + entry->second.length_m;
      const auto it = dist.find(entry->second.to);
      if (it == dist.end() || nd < it->second) {
        dist[entry->second.to] = nd;
        via[entry->second.to] = entry->first;
        queue.push({nd, entry->second.to});
      }
    }
  }
  if (from == to || !via.count(to)) return std::nullopt;
  std::string last = via.at(to), first = last;
  while (edges.at(first).from != from) first = via.at(edges.at(first).from);
  return std::pair{first, last};
}

std::optional<double> WaterwayNet::deepest_edge_m() const {
  std::optional<double> deepest;
  for (const auto& [id, e] : edges)
    if (e.least_depth_m && (!deepest || *e.least_depth_m > *deepest)) deepest = e.least_depth_m;
  return deepest;
}

WaterwayNet read_waterway_net(const std::string& net_file) {
  std::ifstream in(net_file);
  if (!in) throw std::runtime_error(net_file + ": cannot open the network");
  WaterwayNet net;
  const std::regex edge(R"re(<edge id="([^"]+)" from="([^"]+)" to="([^"]+)")re");
  const std::regex junction(
      R"re(<junction id="([^":][^"]*)" type="([^"]+)" x="([-0-9.eE+]+)" y="([-0-9.eE+]+)")re");
  const std::regex length(R"re(\slength="([-0-9.eE+]+)")re");
  const std::regex param(R"re(<param key="([^"]+)" value="([^"]*)")re");
  std::string line;
  std::smatch m;
  WaterwayEdge* current = nullptr;
  auto number = [&](const std::string& key, const std::string& text) {
    const std::optional<double> v = core::parse_strict_number(text);
    if (!v)
      throw std::runtime_error(net_file + ": edge param " + key + "='" + text +
                               "' is not a number");
    return *v;
  };
  while (std::getline(in, line)) {
    if (line.find("<edge ") != std::string::npos) {
      current = nullptr;
      if (line.find("function=\"internal\"") != std::string::npos) continue;
      if (std::regex_search(line, m, edge)) {
        current = &net.edges[m[1]];
        *current = {m[2], m[3], 0.0, {}, {}};
      }
    } else if (current && current->length_m == 0.0 && line.find("<lane ") != std::string::npos &&
               std::regex_search(line, m, length)) {
      current->length_m = std::stod(m[1]);
    } else if (line.find("</edge>") != std::string::npos) {
      current = nullptr;
    } else if (current && std::regex_search(line, m, param)) {
      if (m[1] == "vw.least_depth_m") current->least_depth_m = number(m[1], m[2]);
      if (m[1] == "vw.vertical_clearance_m") current->vertical_clearance_m = number(m[1], m[2]);
    } else if (line.find("<junction ") != std::string::npos &&
               std::regex_search(line, m, junction) && m[2] != "internal") {
      net.junction_xy[m[1]] = {std::stod(m[3]), std::stod(m[4])};
    }
  }
  return net;
}

}  // namespace vw::scenario
