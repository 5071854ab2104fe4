#pragma once
// The junctions and edges of a .net.xml with what enc2sumo records on an edge for routing
// (docs/enc2sumo.md): the least charted depth under its lanes and the least vertical clearance
// over them. `vwsim demand` snaps places and the run loop checks departures with it.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace vw::scenario {

struct WaterwayEdge {
  std::string from, to;                        // junction ids
  double length_m = 0.0;                       // of its first lane
  std::optional<double> least_depth_m;         // vw.least_depth_m; nullopt: not recorded
  std::optional<double> vertical_clearance_m;  // vw.vertical_clearance_m; nullopt: nothing over it
};

// What a vessel type needs of an edge (core::depth_needed_m, core::height_needed_m).
struct ClearanceNeeded {
  double depth_m = 0.0;
  double height_m = 0.0;
};

struct WaterwayNet {
  std::map<std::string, std::pair<double, double>> junction_xy;  // plain junctions → (x, y)
  std::map<std::string, WaterwayEdge> edges;                     // plain edges (no internal ones)

  // An edge with no recorded depth (or clearance) does not restrict.
  static bool may_sail(const WaterwayEdge& edge, const ClearanceNeeded& needed);
  // The junctions a vessel may depart from and arrive at: those of the edges it may sail that
  // form the largest connected part of its network (most edges), so
  // that every two of them are joined. Empty when it may sail no edge.
  std::vector<std::string> usable_junctions(const ClearanceNeeded& needed) const;
  // The first and last edge of the shortest way from junction `from` to junction `to` over the
  // edges a vessel may sail (nullopt when there is none). duarouter routes between them.
  std::optional<std::pair<std::string, std::string>> end_edges(const std::string& from,
                                                               const std::string& to,
                                                               const ClearanceNeeded& needed) const;
  // The deepest least depth of any edge (nullopt when no edge records one).
  std::optional<double> deepest_edge_m() const;
};

// Reads the net (one element per line, as netconvert writes it). Throws std::runtime_error
// naming the file when it cannot be read.
WaterwayNet read_waterway_net(const std::string& net_file);

}  // namespace vw::scenario
