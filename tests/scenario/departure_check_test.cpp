// The departure check and the net reader behind it: which edges a vessel may sail, which
// junctions it may use, and which routes it is refused for.
#include "scenario/departure_check.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "../temp_path.h"
#include "core/route_clearance.h"
#include "scenario/waterway_net.h"

namespace vw::scenario {
namespace {

namespace fs = std::filesystem;

// Two deep edges pairs n0-n1-n2, a shallow pair n2-n3, a low bridge pair n1-n4, and a deep pair
// n5-n6 not joined to the others; one internal edge that must be ignored.
std::string write_net() {
  const fs::path file = vw::test::process_temp_path("departure_check_test.net.xml");
  std::ofstream out(file);
  out << "<net>\n";
  auto edge = [&](const std::string& id, const std::string& from, const std::string& to,
                  const std::string& params) {
    out << "    <edge id=\"" << id << "\" from=\"" << from << "\" to=\"" << to
        << "\" priority=\"1\">\n        <lane id=\"" << id << "_0\" index=\"0\"/>\n"
        << params << "    </edge>\n";
  };
  auto depth = [](const std::string& d) {
    return "        <param key=\"vw.least_depth_m\" value=\"" + d + "\"/>\n";
  };
  edge("e0", "n0", "n1", depth("10.90"));
  edge("-e0", "n1", "n0", depth("10.90"));
  edge("e1", "n1", "n2", depth("18.20"));
  edge("-e1", "n2", "n1", depth("18.20"));
  edge("e2", "n2", "n3", depth("3.60"));
  edge("-e2", "n3", "n2", depth("3.60"));
  edge("e3", "n1", "n4",
       depth("9.10") + "        <param key=\"vw.vertical_clearance_m\" value=\"17.60\"/>\n");
  edge("-e3", "n4", "n1",
       depth("9.10") + "        <param key=\"vw.vertical_clearance_m\" value=\"17.60\"/>\n");
  edge("e4", "n5", "n6", depth("12.00"));
  out << "    <edge id=\":n1_0\" function=\"internal\">\n"
         "        <param key=\"vw.least_depth_m\" value=\"0.5\"/>\n    </edge>\n";
  for (int j = 0; j < 7; ++j) {
    out << "    <junction id=\"n" << j << "\" type=\"unregulated\" x=\"" << 100 * j
        << ".00\" y=\"0.00\" incLanes=\"\"/>\n";
  }
  out << "    <junction id=\":n1_0\" type=\"internal\" x=\"100.00\" y=\"0.00\"/>\n</net>\n";
  return file.string();
}

vessel::VesselType type_of(const std::string& name, double draft_m, double air_draft_m) {
  vessel::VesselType t;
  t.name = name;
  t.draft_m = draft_m;
  t.air_draft_m = air_draft_m;
  return t;
}

TEST(WaterwayNet, ReadsDepthsAndClearancesOfPlainEdgesOnly) {
  const WaterwayNet net = read_waterway_net(write_net());
  EXPECT_EQ(net.edges.size(), 9u);
  EXPECT_EQ(net.junction_xy.size(), 7u);
  EXPECT_DOUBLE_EQ(*net.edges.at("e1").least_depth_m, 18.2);
  EXPECT_DOUBLE_EQ(*net.edges.at("-e3").vertical_clearance_m, 17.6);
  EXPECT_FALSE(net.edges.at("e0").vertical_clearance_m);
  EXPECT_EQ(net.edges.at("e2").from, "n2");
  EXPECT_DOUBLE_EQ(*net.deepest_edge_m(), 18.2);
}

TEST(WaterwayNet, UsableJunctionsAreTheLargestSailablePart) {
  const WaterwayNet net = read_waterway_net(write_net());
  // A feeder needs 9.35 m of water and 39 m of height: n0-n1-n2 (n4 is under the low bridge,
  // n3 too shallow, n5-n6 deep but a smaller part).
  const ClearanceNeeded feeder{core::depth_needed_m(8.5), core::height_needed_m(38.0)};
  EXPECT_DOUBLE_EQ(feeder.depth_m, 9.35);
  EXPECT_EQ(net.usable_junctions(feeder), (std::vector<std::string>{"n0", "n1", "n2"}));
  const ClearanceNeeded tug{core::depth_needed_m(3.0), core::height_needed_m(10.0)};
  EXPECT_EQ(net.usable_junctions(tug), (std::vector<std::string>{"n0", "n1", "n2", "n3", "n4"}));
  const ClearanceNeeded too_deep{core::depth_needed_m(20.0), 0.0};
  EXPECT_TRUE(net.usable_junctions(too_deep).empty());
}

TEST(DepartureCheck, RefusesRoutesThatWouldGroundOrStrike) {
  const DepartureCheck check(read_waterway_net(write_net()));
  const auto feeder = type_of("coastal_feeder", 8.5, 38.0);
  EXPECT_FALSE(check.refusal("f.0", feeder, {"e0", "e1", ":n1_0", "unknown"}));
  const auto shallow = check.refusal("f.1", feeder, {"e0", "e1", "e2"});
  ASSERT_TRUE(shallow);
  EXPECT_NE(shallow->find("vessel f.1 (coastal_feeder) refused at departure"), std::string::npos);
  EXPECT_NE(shallow->find("edge e2 of least charted depth 3.60 m"), std::string::npos) << *shallow;
  const auto low = check.refusal("f.2", feeder, {"e0", "e3"});
  ASSERT_TRUE(low);
  EXPECT_NE(low->find("under a clearance of 17.60 m"), std::string::npos) << *low;
  // The check refuses only what would ground: a 3.5 m draught on 3.6 m of water sails (routing,
  // not this check, keeps the under-keel clearance).
  EXPECT_FALSE(check.refusal("c.0", type_of("push_convoy", 3.5, 9.0), {"e0", "e1", "e2", "e3"}));
  // A net without recorded depths refuses nothing.
  EXPECT_FALSE(DepartureCheck().refusal("f.3", feeder, {"e2"}));
}

}  // namespace
}  // namespace vw::scenario
