// The bucketed ray world (dense grids, circle rejection, per-cast dedupe) finds exactly the
// nearest hit a brute-force test of every hull side and every world segment finds, also when
// the fleet is spread so wide that the grid falls back to coarser cells.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/random_stream.h"
#include "sensors/ray_world.h"

namespace {

using vw::sensors::RayWorld;
using vw::sensors::Segment;
using vw::sensors::SegmentGrid;

struct Fleet {
  std::vector<std::string> ids;
  std::vector<vw::vessel::VesselState> states;
  vw::vessel::VesselType type;
};

// Every side of every other hull and every segment: the smallest t.
std::optional<double> brute_force(const Fleet& f, const std::vector<Segment>& segments,
                                  vw::core::NetPoint o, double bearing, double max_m,
                                  const std::string& exclude) {
  const double dx = std::sin(bearing), dy = std::cos(bearing);
  std::optional<double> best;
  auto consider = [&](const Segment& s) {
    const auto t = vw::sensors::ray_segment(o, dx, dy, s, best ? *best : max_m);
    if (t) best = t;
  };
  for (std::size_t i = 0; i < f.ids.size(); ++i) {
    if (f.ids[i] == exclude) continue;
    const auto& s = f.states[i];
    const double hl = 0.5 * f.type.length_m, hb = 0.5 * f.type.beam_m;
    const double sn = std::sin(s.heading_rad), cs = std::cos(s.heading_rad);
    auto corner = [&](double fw, double st) {
      return vw::core::NetPoint{s.x_m + fw * sn + st * cs, s.y_m + fw * cs - st * sn};
    };
    const auto bs = corner(hl, hb), bp = corner(hl, -hb), ss = corner(-hl, hb),
               sp = corner(-hl, -hb);
    for (const Segment& side : {Segment{bp, bs}, Segment{bs, ss}, Segment{ss, sp}, Segment{sp, bp}})
      consider(side);
  }
  for (const Segment& s : segments) consider(s);
  return best;
}

// Casts `rays` random rays from random vessels' bows and compares; returns the number of hits.
int compare_casts(const Fleet& f, const std::vector<Segment>& segments, double max_m, int rays,
                  vw::core::RandomStream& rng) {
  const SegmentGrid grid(segments);
  RayWorld world(&grid);
  vw::vessel::TrafficView view;
  for (std::size_t i = 0; i < f.ids.size(); ++i)
    view.vessels.push_back({f.ids[i], f.type, f.states[i]});
  world.update(view);
  int hits = 0;
  for (int k = 0; k < rays; ++k) {
    const std::size_t i = static_cast<std::size_t>(rng.next_u64() % f.ids.size());
    const auto& s = f.states[i];
    const vw::core::NetPoint o{s.x_m + 50.0 * std::sin(s.heading_rad),
                               s.y_m + 50.0 * std::cos(s.heading_rad)};
    const double bearing = rng.uniform(0.0, 6.283185307179586);
    const auto got = world.cast(o, bearing, max_m, f.ids[i]);
    const auto want = brute_force(f, segments, o, bearing, max_m, f.ids[i]);
    EXPECT_EQ(got.has_value(), want.has_value()) << "ray " << k;
    if (got && want) {
      EXPECT_EQ(*got, *want) << "ray " << k;  // the same t, bit for bit
      ++hits;
    }
  }
  return hits;
}

Fleet random_fleet(int n, double half_width_m, vw::core::RandomStream& rng) {
  Fleet f;
  f.type.length_m = 110.0;
  f.type.beam_m = 11.4;
  for (int i = 0; i < n; ++i) {
    f.ids.push_back("v" + std::to_string(i));
    vw::vessel::VesselState s;
    s.x_m = rng.uniform(-half_width_m, half_width_m);
    s.y_m = rng.uniform(-half_width_m, half_width_m);
    s.heading_rad = rng.uniform(0.0, 6.283185307179586);
    f.states.push_back(s);
  }
  return f;
}

}  // namespace

TEST(RayWorldGrid, DenseFleetGivesTheBruteForceNearestHit) {
  vw::core::RandomStream rng(3, "ray_world_grid");
  const Fleet f = random_fleet(400, 800.0, rng);
  std::vector<Segment> quays;
  for (int k = 0; k < 40; ++k) {
    const double x = rng.uniform(-900, 900), y = rng.uniform(-900, 900);
    quays.push_back({{x, y}, {x + rng.uniform(-300, 300), y + rng.uniform(-300, 300)}});
  }
  const int hits = compare_casts(f, quays, 150.0, 4000, rng);
  EXPECT_GT(hits, 1000);  // the comparison is about hits, not only misses
}

TEST(RayWorldGrid, FleetSpreadOverAWholeSeaUsesCoarseCellsAndStillAgrees) {
  vw::core::RandomStream rng(4, "ray_world_grid_wide");
  Fleet f = random_fleet(300, 500.0, rng);
  // Two vessels 400 km apart: 4·10^10 m² at 100 m cells would be 1.6·10^7 cells.
  f.ids.push_back("far_west");
  f.states.push_back({});
  f.states.back().x_m = -200000.0;
  f.ids.push_back("far_east");
  f.states.push_back({});
  f.states.back().x_m = 200000.0;
  f.states.back().y_m = 200000.0;
  const int hits = compare_casts(f, {Segment{{-600, 0}, {600, 10}}}, 1000.0, 2000, rng);
  EXPECT_GT(hits, 500);
}
