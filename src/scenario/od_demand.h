#pragma once
// Origin–destination demand (docs/demand.md): places of a waterway network (nodes, or positions),
// a vessel type mix and vessels per hour per time band, turned into SUMO flows and routed by
// SUMO's own duarouter into a route file vwsim runs. For every type a place is the nearest
// junction that type may use (deep enough, high enough: core/route_clearance.h), and duarouter
// routes it only over edges it may sail.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace vw::scenario {

struct OdRow {
  std::string from;  // place names
  std::string to;
  double begin_s = 0.0;
  double end_s = 3600.0;
  double vessels_per_hour = 0.0;
  std::map<std::string, double> type_mix;  // library type → share (normalised)
};

// Where a type departs from or arrives at for a place, and how far that is from the place.
struct PlaceJunction {
  std::string junction;
  double distance_m = 0.0;
};

struct OdDemand {
  std::string file;
  std::string net_file;
  std::vector<std::string> places;
  // type → place → junction, for the types and places the rows use
  std::map<std::string, std::map<std::string, PlaceJunction>> junctions;
  // (row, type) → the first and last edge of its shortest sailable way between its junctions
  std::map<std::pair<std::size_t, std::string>, std::pair<std::string, std::string>> end_edges;
  std::vector<OdRow> rows;
};

// Reads and checks an OD table against its network and the vessel library. Throws
// core::ConfigError naming the file, the row (JSON path) and the place or type at fault.
OdDemand read_od_demand(const std::string& file);

// Writes the SUMO flows (from/to edges of the places, vTypes of the library types used) to
// `trips_file`, then runs duarouter into `routes_file`. Throws std::runtime_error with
// duarouter's message when a row cannot be routed.
void write_routes(const OdDemand& demand, const std::string& trips_file,
                  const std::string& routes_file, unsigned seed);

}  // namespace vw::scenario
