// Links that leave a node together are joined up to where they part.
#include "enc2sumo/shared_starts.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vw::converters {
namespace {

NetLink link(const std::string& id, size_t from, size_t to, std::vector<XY> shape,
             double laid_depth_m) {
  NetLink l;
  l.id = id;
  l.from = from;
  l.to = to;
  l.shape = std::move(shape);
  l.lane_width_m = 20.0;
  l.laid_depth_m = laid_depth_m;
  return l;
}

// Node 0 at the origin; both links run east 10 m apart for 600 m, then one bends north, the
// other south. e1 is laid from its far end towards node 0.
Network fork(double apart_m) {
  Network net;
  net.structure = Structure::kTracksAndFairways;
  net.nodes = {{"n0", {0, 0}, "junction"},
               {"n1", {600, 1000}, "terminal"},
               {"n2", {600, -1000}, "terminal"}};
  net.links.push_back(link("e0", 0, 1, {{0, 0}, {600, 0}, {600, 1000}}, 9.0));
  net.links.push_back(link("e1", 2, 0, {{600, -1000}, {600, -apart_m}, {0, 0}}, 3.0));
  return net;
}

TEST(SharedStarts, LinksRunningTogetherShareALinkUpToWhereTheyPart) {
  Network net = fork(10.0);
  join_shared_starts(net, SharedStartOptions{});
  ASSERT_EQ(net.links.size(), 3u);
  ASSERT_EQ(net.nodes.size(), 4u);
  const NetLink& shared = net.links[2];
  EXPECT_EQ(shared.id, "e2");
  EXPECT_EQ(shared.from, 0u);
  EXPECT_EQ(shared.to, 3u);
  // Along the deeper link, and with its attributes.
  EXPECT_DOUBLE_EQ(shared.laid_depth_m, 9.0);
  const XY part = net.nodes[3].p;
  // Where they part: near the corner (the divergence allowance carries it a little past it).
  EXPECT_LT(std::hypot(part.x - 600.0, part.y), 150.0);
  EXPECT_GT(part.x, 500.0);
  // The two keep their ids and run on from the new node; e1 still ends at its far node.
  EXPECT_EQ(net.links[0].id, "e0");
  EXPECT_EQ(net.links[0].from, 3u);
  EXPECT_EQ(net.links[0].to, 1u);
  EXPECT_EQ(net.links[1].from, 2u);
  EXPECT_EQ(net.links[1].to, 3u);
  EXPECT_DOUBLE_EQ(net.links[1].shape.back().x, part.x);
  EXPECT_DOUBLE_EQ(net.links[1].shape.back().y, part.y);
}

TEST(SharedStarts, LinksThatPartAtTheNodeStayAsTheyAre) {
  Network net = fork(10.0);
  // e1 leaves south-east at 45 degrees instead.
  net.links[1].shape = {{600, -1000}, {0, 0}};
  join_shared_starts(net, SharedStartOptions{});
  EXPECT_EQ(net.links.size(), 2u);
  EXPECT_EQ(net.nodes.size(), 3u);
}

TEST(SharedStarts, LinksFartherApartThanALaneWidthStayAsTheyAre) {
  Network net = fork(80.0);
  net.links[1].shape = {{600, -1000}, {600, -80}, {0, -80}, {0, 0}};
  join_shared_starts(net, SharedStartOptions{});
  EXPECT_EQ(net.links.size(), 2u);
}

}  // namespace
}  // namespace vw::converters
