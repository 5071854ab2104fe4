#include "scenario/od_demand.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/config_error.h"
#include "core/config_json.h"
#include "core/geodesy.h"
#include "core/json_object_reader.h"
#include "core/route_clearance.h"
#include "core/sumo_home.h"
#include "scenario/waterway_net.h"
#include "vessel/vessel_library.h"

namespace vw::scenario {
namespace {

namespace fs = std::filesystem;
using core::ConfigError;
using core::ObjectReader;

// A number in its shortest form, for messages.
std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
std::string metres(double m) { return number_text(m) + " m"; }

}  // namespace

OdDemand read_od_demand(const std::string& file) {
  const nlohmann::json j = core::parse_config_json(core::read_config_file(file), file);
  ObjectReader root(j, file, "");
  OdDemand d;
  d.file = file;
  const std::string base = fs::absolute(file).parent_path().string();
  const std::string net = root.text("net", "");
  if (net.empty()) root.fail("/net", "is missing", "the .net.xml the places are in");
  d.net_file =
      fs::path(net).is_absolute() ? net : (fs::path(base) / net).lexically_normal().string();
  if (!fs::is_regular_file(d.net_file))
    root.fail("/net", "file '" + d.net_file + "' does not exist");
  const WaterwayNet waterways = read_waterway_net(d.net_file);

  // Places: a node's position, or a position given by latitude and longitude.
  ObjectReader places = root.child("places");
  std::optional<core::NetGeoreference> geo;
  std::map<std::string, std::pair<double, double>> place_xy;
  for (const auto& [name, spec] : places.value().items()) {
    places.optional(name);
    ObjectReader p(spec, file, "/places/" + name);
    if (spec.contains("node")) {
      const std::string node = p.text("node", "");
      if (!waterways.junction_xy.count(node)) {
        p.fail("/places/" + name + "/node", "node '" + node + "' is not in " + d.net_file);
      }
      place_xy[name] = waterways.junction_xy.at(node);
    } else if (spec.contains("lat_deg") || spec.contains("lon_deg")) {
      const double lat = p.number("lat_deg");
      const double lon = p.number("lon_deg");
      if (!geo) geo.emplace(core::read_net_location(d.net_file));
      const core::NetPoint xy = geo->to_net({lat, lon});
      place_xy[name] = {xy.x_m, xy.y_m};
    } else {
      p.fail("/places/" + name, "needs \"node\" or \"lat_deg\" and \"lon_deg\"");
    }
    p.reject_unknown_keys();
    d.places.push_back(name);
  }
  std::set<std::string> leaving, reaching;
  for (const auto& [id, e] : waterways.edges) leaving.insert(e.from), reaching.insert(e.to);

  vessel::VesselLibrary library;
  library.add_directory(vessel::default_vessel_library_directory());
  // A type mix: library type → share > 0, at `path` of the table.
  auto read_mix = [&](const nlohmann::json& mix, const std::string& path, const ObjectReader& at) {
    std::map<std::string, double> shares;
    for (const auto& [type, share] : mix.items()) {
      if (!library.contains(type)) at.fail(path + "/" + type, "is not a library vessel type");
      if (!share.is_number() || share.get<double>() <= 0.0)
        at.fail(path + "/" + type, "share must be > 0");
      shares[type] = share.get<double>();
    }
    return shares;
  };
  std::map<std::string, double> default_mix;
  if (const nlohmann::json* mix = root.optional("type_mix"))
    default_mix = read_mix(*mix, "/type_mix", root);
  // The junctions a type may use (deep and high enough, in the largest connected part of its
  // network), once per type.
  struct UsableJunctions {
    std::vector<std::pair<std::string, std::pair<double, double>>> at;
    PlaceJunction nearest(std::pair<double, double> xy) const {
      PlaceJunction best{"", std::numeric_limits<double>::infinity()};
      for (const auto& [id, where] : at) {
        const double dist = std::hypot(where.first - xy.first, where.second - xy.second);
        if (dist < best.distance_m) best = {id, dist};
      }
      return best;
    }
  };
  std::map<std::string, UsableJunctions> usable;
  auto needed_by = [&](const std::string& type) {
    const auto t = library.find(type);
    return ClearanceNeeded{core::depth_needed_m(t->draft_m), core::height_needed_m(t->air_draft_m)};
  };
  auto type_junctions = [&](const std::string& type, const std::string& at_path,
                            const ObjectReader& at) -> const UsableJunctions& {
    auto it = usable.find(type);
    if (it != usable.end()) return it->second;
    const auto t = library.find(type);
    const ClearanceNeeded needed = needed_by(type);
    UsableJunctions u;
    for (const auto& id : waterways.usable_junctions(needed))
      u.at.emplace_back(id, waterways.junction_xy.at(id));
    if (u.at.empty()) {
      const auto deepest = waterways.deepest_edge_m();
      at.fail(at_path,
              "no waterway of " + d.net_file + " is deep and high enough for " + type +
                  ": draught " + metres(t->draft_m) + " needs " + metres(needed.depth_m) +
                  " of water with under-keel clearance, air draught " + metres(t->air_draft_m) +
                  " needs " + metres(needed.height_m) +
                  (deepest ? "; the deepest edge has " + metres(*deepest) : std::string()),
              "convert the chart with enc2sumo --deep-draft-m " + number_text(t->draft_m) +
                  " (docs/enc2sumo.md), or leave the type out");
    }
    return usable.emplace(type, std::move(u)).first->second;
  };
  const nlohmann::json& rows = root.required("rows");
  if (!rows.is_array() || rows.empty())
    root.fail("/rows", "must be a non-empty array of demand rows");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string path = "/rows/" + std::to_string(i);
    ObjectReader r(rows[i], file, path);
    OdRow row;
    row.from = r.text("from", "");
    row.to = r.text("to", "");
    for (const auto& [key, place] : {std::pair{"from", row.from}, std::pair{"to", row.to}}) {
      if (!place_xy.count(place)) {
        std::string known;
        for (const auto& n : d.places) known += (known.empty() ? "" : ", ") + n;
        r.fail(path + "/" + key, "place '" + place + "' does not exist", "known places: " + known);
      }
    }
    if (row.from == row.to) r.fail(path + "/to", "origin and destination are the same place");
    row.begin_s = r.number("begin_s", 0.0);
    row.end_s = r.number("end_s", 3600.0);
    if (!(row.end_s > row.begin_s) || row.begin_s < 0.0)
      r.fail(path + "/end_s", "must be after begin_s (≥ 0)");
    row.vessels_per_hour = r.positive("vessels_per_hour");
    const nlohmann::json* mix = r.optional("type_mix");
    row.type_mix = mix ? read_mix(*mix, path + "/type_mix", r) : default_mix;
    if (row.type_mix.empty()) r.fail(path, "has no type_mix and the table gives none");
    r.reject_unknown_keys();
    const std::string mix_path = mix ? path + "/type_mix" : std::string("/type_mix");
    for (const auto& [type, share] : row.type_mix) {
      const auto& ends = type_junctions(type, mix_path + "/" + type, r);
      const PlaceJunction from = ends.nearest(place_xy.at(row.from));
      const PlaceJunction to = ends.nearest(place_xy.at(row.to));
      if (!leaving.count(from.junction)) r.fail(path + "/from", "no waterway leaves " + row.from);
      if (!reaching.count(to.junction)) r.fail(path + "/to", "no waterway reaches " + row.to);
      if (from.junction == to.junction) {
        r.fail(path,
               "for " + type + " both '" + row.from + "' and '" + row.to + "' are junction " +
                   from.junction + " (the nearest it may use)",
               "give places farther apart, or leave " + type + " out of this row's type_mix");
      }
      d.junctions[type][row.from] = from;
      d.junctions[type][row.to] = to;
      const auto way = waterways.end_edges(from.junction, to.junction, needed_by(type));
      if (!way) {
        r.fail(path, "no way for " + type + " from junction " + from.junction + " to " +
                         to.junction + " over edges deep and high enough for it");
      }
      d.end_edges[{i, type}] = *way;
    }
    d.rows.push_back(row);
  }
  root.reject_unknown_keys();
  return d;
}

void write_routes(const OdDemand& d, const std::string& trips_file, const std::string& routes_file,
                  unsigned seed) {
  vessel::VesselLibrary library;
  library.add_directory(vessel::default_vessel_library_directory());
  std::ofstream out(trips_file);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- generated by vwsim demand from "
      << fs::path(d.file).filename().string() << " -->\n<routes>\n";
  std::set<std::string> types;
  for (const auto& row : d.rows)
    for (const auto& [t, s] : row.type_mix) types.insert(t);
  for (const auto& name : types) {
    const auto t = library.find(name);
    out << "    <vType id=\"" << name << "\" vClass=\"ship\" length=\"" << t->length_m
        << "\" width=\"" << t->beam_m << "\" maxSpeed=\"" << t->service_speed_mps << "\" minGap=\""
        << 0.5 * t->length_m << "\" sigma=\"0\">\n        <param key=\"vw.type\" value=\"" << name
        << "\"/>\n";
    // What it needs of an edge, compared by duarouter --restriction-params with the edges' own
    // params of the same keys (an edge restricts when the vType's value is the greater).
    out << "        <param key=\"vw.least_depth_m\" value=\"" << core::depth_needed_m(t->draft_m)
        << "\"/>\n        <param key=\"vw.vertical_clearance_m\" value=\""
        << core::height_needed_m(t->air_draft_m) << "\"/>\n    </vType>\n";
  }
  // One flow per row and type; SUMO inserts them at a fixed period (deterministic).
  std::vector<std::pair<double, std::string>> flows;
  for (std::size_t i = 0; i < d.rows.size(); ++i) {
    const OdRow& row = d.rows[i];
    // Whole vessels per type by largest remainder, so the row's total is exactly its rate.
    const long total = std::lround(row.vessels_per_hour * (row.end_s - row.begin_s) / 3600.0);
    double shares = 0.0;
    for (const auto& [t, s] : row.type_mix) shares += s;
    std::vector<std::pair<std::string, long>> counts;
    std::vector<std::pair<double, std::size_t>> remainders;
    long assigned = 0;
    for (const auto& [type, share] : row.type_mix) {
      const double exact = static_cast<double>(total) * share / shares;
      counts.emplace_back(type, static_cast<long>(std::floor(exact)));
      remainders.emplace_back(exact - std::floor(exact), counts.size() - 1);
      assigned += counts.back().second;
    }
    std::stable_sort(remainders.begin(), remainders.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    for (std::size_t k = 0; assigned < total && k < remainders.size(); ++k, ++assigned) {
      ++counts[remainders[k].second].second;
    }
    // Types start staggered over one mean headway, so they do not all depart at once.
    const double headway_s = 3600.0 / row.vessels_per_hour;
    for (std::size_t k = 0; k < counts.size(); ++k) {
      const auto& [type, n] = counts[k];
      if (n == 0) continue;
      const double begin =
          row.begin_s + headway_s * static_cast<double>(k) / static_cast<double>(counts.size());
      std::ostringstream f;
      f.precision(10);
      f << "    <flow id=\"od" << i << "_" << row.from << "_" << row.to << "_" << type
        << "\" type=\"" << type << "\" from=\"" << d.end_edges.at({i, type}).first << "\" to=\""
        << d.end_edges.at({i, type}).second << "\" begin=\"" << begin << "\" end=\"" << row.end_s
        << "\" number=\"" << n << "\" departLane=\"best\" departSpeed=\"2\" departPos=\"base\">\n"
        << "        <param key=\"vw.od_row\" value=\"" << i << "\"/>\n    </flow>\n";
      flows.emplace_back(begin, f.str());
    }
  }
  // SUMO wants flows sorted by begin time.
  std::stable_sort(flows.begin(), flows.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [begin, text] : flows) out << text;
  out << "</routes>\n";
  out.close();

  const std::string log = routes_file + ".duarouter.log";
  vw::core::ensure_sumo_home();  // duarouter reads its schemas from SUMO_HOME
  const std::string command =
      "duarouter --net-file '" + d.net_file + "' --route-files '" + trips_file +
      "' --output-file '" + routes_file + "' --seed " + std::to_string(seed) +
      " --restriction-params vw.least_depth_m,vw.vertical_clearance_m --no-step-log "
      "--no-warnings --write-license false > '" +
      log + "' 2>&1";
  if (std::system(command.c_str()) != 0) {
    std::ifstream l(log);
    std::stringstream text;
    text << l.rdbuf();
    throw std::runtime_error(d.file + ": duarouter could not route the demand: " + text.str());
  }
  fs::remove(log);
  // duarouter's header names the machine's paths and the date: drop it, so the same table
  // gives the same file everywhere.
  {
    std::ifstream in(routes_file);
    std::stringstream text;
    text << in.rdbuf();
    std::string body = text.str();
    const auto open = body.find("<!-- generated on");
    const auto close = open == std::string::npos ? open : body.find("-->", open);
    if (close != std::string::npos) {
      body.replace(open, close + 3 - open, "<!-- routed by duarouter (vwsim demand) -->");
    }
    std::ofstream(routes_file) << body;
  }
  fs::remove(routes_file + ".alt.xml");
  std::string alt = routes_file;
  if (alt.size() > 8 && alt.substr(alt.size() - 8) == ".rou.xml") {
    fs::remove(alt.substr(0, alt.size() - 8) + ".rou.alt.xml");
  }
}

}  // namespace vw::scenario
