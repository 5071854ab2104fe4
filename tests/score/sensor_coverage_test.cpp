// Coverage from the sensors of the run, with known answers: a vessel behind an island is outside
// the radar's viewshed and does not count, one in open water within range does, one beyond
// max_range_m does not; a ship radar covers around its carrier, not its own hull; an AIS
// station covers a vessel for ais_window_s after each message it received (read from a log in
// the format the run writes); and the scorer counts only covered truths.
#include "score/sensor_coverage.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../temp_path.h"
#include "score/scorer.h"

namespace vw::score {
namespace {

// Three vessels at rest, net frame = plane frame: v0 north of the radar in open water (5 km),
// v1 east behind an island (5 km, island at 2–3 km), v2 west beyond the range (12 km).
TruthTable truth_of_three() {
  TruthTable t;
  t.file = "fake truth.csv";
  t.vessels = {{"v0", "tug"}, {"v1", "tug"}, {"v2", "tug"}};
  for (int k = 0; k < 10; ++k) {
    TruthStep s{static_cast<double>(k), {}};
    const double xy[3][2] = {{0, 5000}, {5000, 0}, {-12000, 0}};
    for (int v = 0; v < 3; ++v) {
      TruthPoint p;
      p.vessel = v;
      p.x_m = p.net_x_m = xy[v][0];
      p.y_m = p.net_y_m = xy[v][1];
      s.points.push_back(p);
    }
    t.steps.push_back(s);
  }
  t.min_x_m = -12000, t.max_x_m = 5000, t.min_y_m = 0, t.max_y_m = 5000;
  return t;
}

SensorCoverageSetup radar_with_island() {
  radar::RadarWorld w;
  w.land_height_m = 30;
  w.add_land_polygon({{2000, -500}, {3000, -500}, {3000, 500}, {2000, 500}, {2000, -500}});
  SensorCoverageSetup s;
  s.world = std::make_shared<const radar::StaticScene>(w);
  radar::RadarParameters p;  // 10 km, antenna 15 m
  s.radars.push_back({"shore", "", 0, 0, p});
  s.height_of_type_m["tug"] = 8;
  return s;
}

}  // namespace

TEST(SensorCoverage, RadarViewshedLeavesOutShadowedAndFarTruths) {
  const TruthTable truth = truth_of_three();
  SensorCoverage c(radar_with_island(), truth);
  EXPECT_TRUE(c.covers(0, 0));   // open water, 5 km
  EXPECT_FALSE(c.covers(0, 1));  // behind the island
  EXPECT_FALSE(c.covers(0, 2));  // beyond max_range_m
  EXPECT_TRUE(c.warnings().empty());
  // Without the island the second vessel is seen.
  SensorCoverageSetup open = radar_with_island();
  open.world = nullptr;
  SensorCoverage o(open, truth);
  EXPECT_TRUE(o.covers(0, 1));
}

TEST(SensorCoverage, AShipRadarCoversAroundItsCarrierButNotItsOwnHull) {
  const TruthTable truth = truth_of_three();
  SensorCoverageSetup s;
  radar::RadarParameters p;
  p.max_range_m = 6000;
  s.radars.push_back({"arpa", "v0", 0, 0, p});  // on v0 at (0, 5000)
  s.height_of_type_m["tug"] = 8;
  SensorCoverage c(s, truth);
  EXPECT_FALSE(c.covers(0, 0));  // its own hull
  EXPECT_FALSE(c.covers(0, 1));  // 7.1 km from v0
  SensorCoverageSetup t = s;
  t.radars[0].vessel_id = "nobody";
  SensorCoverage missing(t, truth);
  EXPECT_FALSE(missing.warnings().empty());
}

TEST(SensorCoverage, AisCoversAVesselForTheWindowAfterEachReceivedMessage) {
  const TruthTable truth = truth_of_three();
  // A log as the run writes it: v1's messages received at t = 2 s and 3 s (start 1,000,000 s),
  // a base station's (an MMSI not in the truth) at 4 s.
  const auto log = vw::test::process_temp_path("sensor_coverage_ais.log");
  auto mmsi_payload = [](std::uint32_t mmsi) {  // message 1: type, repeat, MMSI, 4 bits of 0
    std::uint64_t bits = (std::uint64_t{1} << 36) | (std::uint64_t{mmsi} << 4);
    std::string out;
    for (int k = 6; k >= 0; --k) {
      int v = static_cast<int>((bits >> (6 * k)) & 63);
      out += static_cast<char>(v < 40 ? v + 48 : v + 56);
    }
    return out + "0000000000000000000";
  };
  {
    std::ofstream f(log);
    f << "\\s:south,c:1000002*00\\!AIVDM,1,1,,A," << mmsi_payload(default_mmsi("v1")) << ",0*00\n";
    f << "\\s:south,c:1000003*00\\!AIVDM,2,1,3,A," << mmsi_payload(default_mmsi("v1")) << ",0*00\n";
    f << "\\s:south,c:1000003*00\\!AIVDM,2,2,3,A,0000,2*00\n";  // part 2: no MMSI
    f << "\\s:south,c:1000004*00\\!AIVDM,1,1,,B," << mmsi_payload(2111001) << ",0*00\n";
    f << "not a sentence\n";
  }
  SensorCoverageSetup s;
  s.ais.push_back(read_ais_receptions(log.string(), "south", 1000000.0, truth, {}));
  EXPECT_EQ(s.ais[0].messages, 3);
  EXPECT_EQ(s.ais[0].unknown_senders, 1);
  s.ais_window_s = 4;
  SensorCoverage c(s, truth);
  EXPECT_FALSE(c.covers(1, 1));  // before the first message
  EXPECT_TRUE(c.covers(2, 1));
  EXPECT_TRUE(c.covers(7, 1));   // 4 s after the last (3 s)
  EXPECT_FALSE(c.covers(8, 1));  // 5 s after
  EXPECT_FALSE(c.covers(5, 0));  // never heard
  EXPECT_THROW(read_ais_receptions("/nonexistent/ais.log", "south", 0, truth, {}),
               std::runtime_error);
}

TEST(SensorCoverage, TheScorerCountsOnlyCoveredTruths) {
  const TruthTable truth = truth_of_three();
  auto coverage = std::make_shared<SensorCoverage>(radar_with_island(), truth);
  ScoreOptions o;
  o.coverage.description = "radar:shore";
  o.coverage.sensors = [coverage](std::size_t k, std::size_t i) { return coverage->covers(k, i); };
  // Tracks on v0 only: complete, since v1 (shadowed) and v2 (far) do not count.
  TrackFile f;
  f.file = "tracks.csv";
  for (int k = 0; k < 10; ++k) {
    TrackSample s;
    s.t_s = k;
    s.track_id = "T0";
    s.geographic = false;
    s.x_m = 0, s.y_m = 5000;
    f.samples.push_back(s);
  }
  const ScoreResult r = score_tracks(truth, {f}, o);
  EXPECT_DOUBLE_EQ(r.all.truth_steps, 10.0);
  EXPECT_DOUBLE_EQ(r.all.tracked_truth_steps, 10.0);
  ScoreOptions everywhere;
  const ScoreResult all = score_tracks(truth, {f}, everywhere);
  EXPECT_DOUBLE_EQ(all.all.truth_steps, 30.0);
}

TEST(SensorCoverage, SensorListsAreParsedAndBadItemsNamed) {
  const auto c = parse_sensor_choices("radar:western_shore,ais:south");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].kind, SensorChoice::Kind::kRadar);
  EXPECT_EQ(c[1].id, "south");
  EXPECT_THROW(parse_sensor_choices("radar:"), std::invalid_argument);
  EXPECT_THROW(parse_sensor_choices("sonar:x"), std::invalid_argument);
}

}  // namespace vw::score
