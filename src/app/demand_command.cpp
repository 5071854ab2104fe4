#include "app/demand_command.h"

#include <cstdio>
#include <stdexcept>

#include "core/strict_number.h"
#include "scenario/od_demand.h"

namespace vw::app {

int demand_command(const std::vector<std::string>& args) {
  std::string table;
  std::string out;
  unsigned seed = 1;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if ((a == "--out" || a == "--seed") && i + 1 >= args.size()) {
      throw std::invalid_argument(a + " needs a value");
    }
    if (a == "--out") {
      out = args[++i];
    } else if (a == "--seed") {
      const double n = core::parse_cli_number(a, args[++i]);
      if (n < 0 || n > 4294967295.0 || n != static_cast<double>(static_cast<long long>(n))) {
        throw std::invalid_argument("--seed must be a whole number from 0 to 4294967295");
      }
      seed = static_cast<unsigned>(n);
    } else if (a.rfind("--", 0) == 0) {
      throw std::invalid_argument("unknown option " + a);
    } else if (table.empty()) {
      table = a;
    } else {
      throw std::invalid_argument("more than one demand table given");
    }
  }
  if (table.empty() || out.empty())
    throw std::invalid_argument("demand needs OD.json and --out FILE.rou.xml");
  const scenario::OdDemand demand = scenario::read_od_demand(table);
  const std::string trips = out + ".flows.xml";
  scenario::write_routes(demand, trips, out, seed);
  std::printf("vwsim: %zu demand rows over %zu places routed into %s (flows in %s)\n",
              demand.rows.size(), demand.places.size(), out.c_str(), trips.c_str());
  // Where a type departs far from a place: the nearest junction it may use (deep enough).
  for (const auto& [type, places] : demand.junctions) {
    for (const auto& [place, at] : places) {
      if (at.distance_m > 1000.0) {
        std::printf("vwsim: %s uses %s for '%s', %.1f km away (the nearest junction it may use)\n",
                    type.c_str(), at.junction.c_str(), place.c_str(), at.distance_m / 1000.0);
      }
    }
  }
  return 0;
}

}  // namespace vw::app
