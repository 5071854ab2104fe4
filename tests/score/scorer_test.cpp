// Known answers (issue: the scorer is proven on inputs with known answers), on small fakes in
// the network frame: vessels on straight lines, tracks made from them.
#include "score/scorer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "score/score_report.h"

namespace vw::score {
namespace {

constexpr int kVessels = 6;
constexpr int kSteps = 50;

// Vessel v at step k: 1 km apart in y, moving east at (2 + v) m/s, sampled every second.
TruthTable fake_truth() {
  TruthTable t;
  t.file = "fake truth.csv";
  t.geographic = false;
  for (int v = 0; v < kVessels; ++v)
    t.vessels.push_back({"v" + std::to_string(v), v % 2 ? "cargo" : "tug"});
  for (int k = 0; k < kSteps; ++k) {
    TruthStep s{static_cast<double>(k), {}};
    for (int v = 0; v < kVessels; ++v)
      s.points.push_back({v, (2.0 + v) * k, 1000.0 * v, 2.0 + v, 0.0, 90.0});
    t.steps.push_back(s);
  }
  t.min_x_m = 0, t.max_x_m = 7.0 * kSteps, t.min_y_m = 0, t.max_y_m = 1000.0 * kVessels;
  return t;
}

TrackSample sample_of(const TruthTable& t, int k, int v, const std::string& id) {
  const TruthPoint& p = t.steps[static_cast<std::size_t>(k)].points[static_cast<std::size_t>(v)];
  TrackSample s;
  s.t_s = t.steps[static_cast<std::size_t>(k)].t_s;
  s.track_id = id;
  s.geographic = false;
  s.x_m = p.x_m, s.y_m = p.y_m;
  s.has_velocity = true;
  s.sog_mps = std::hypot(p.vx_mps, p.vy_mps);
  s.cog_deg = 90.0;
  return s;
}

TrackFile truth_as_tracks(const TruthTable& t) {
  TrackFile f;
  f.file = "tracks.csv";
  for (int k = 0; k < kSteps; ++k)
    for (int v = 0; v < kVessels; ++v)
      f.samples.push_back(sample_of(t, k, v, "T" + std::to_string(v)));
  return f;
}

double value(const nlohmann::json& j, const char* key) { return j.at(key).get<double>(); }

TEST(Scorer, TruthAsTracksScoresPerfect) {
  const TruthTable truth = fake_truth();
  const ScoreResult r = score_tracks(truth, {truth_as_tracks(truth)}, ScoreOptions{});
  const nlohmann::json s = siap_json(r.all);
  EXPECT_DOUBLE_EQ(value(s, "completeness"), 1.0);
  EXPECT_DOUBLE_EQ(value(s, "ambiguity"), 1.0);
  EXPECT_DOUBLE_EQ(value(s, "spuriousness"), 0.0);
  EXPECT_DOUBLE_EQ(value(s, "positional_accuracy_m"), 0.0);
  EXPECT_NEAR(value(s, "velocity_accuracy_mps"), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(value(s, "track_number_changes"), 0.0);
  EXPECT_DOUBLE_EQ(value(s, "longest_track_segment"), 1.0);
  EXPECT_DOUBLE_EQ(s["latency_s"]["max"].get<double>(), 0.0);
  ASSERT_EQ(r.steps.size(), static_cast<std::size_t>(kSteps));
  for (const StepScore& st : r.steps) {
    EXPECT_DOUBLE_EQ(st.gospa_m, 0.0)
        << "t " << st.t_s << " missed " << st.gospa_missed << " false " << st.gospa_false
        << " switches " << st.gospa_switches;
    EXPECT_DOUBLE_EQ(st.ospa_m, 0.0);
  }
  ASSERT_EQ(r.by_type.size(), 2u);
  EXPECT_DOUBLE_EQ(r.by_type.at("tug").truth_steps, 3.0 * kSteps);
}

TEST(Scorer, ConstantOffsetGivesThatPositionalAccuracy) {
  const TruthTable truth = fake_truth();
  for (double d : {5.0, 37.5, 120.0}) {
    TrackFile f = truth_as_tracks(truth);
    for (TrackSample& s : f.samples) s.x_m += d * 0.6, s.y_m -= d * 0.8;
    const ScoreResult r = score_tracks(truth, {f}, ScoreOptions{});
    const nlohmann::json s = siap_json(r.all);
    EXPECT_NEAR(value(s, "positional_accuracy_m"), d, 1e-9);
    EXPECT_DOUBLE_EQ(value(s, "completeness"), 1.0);
    // GOSPA with p = 1: every truth matched at distance d.
    EXPECT_NEAR(r.steps[10].gospa_m, kVessels * d, 1e-9);
    EXPECT_NEAR(r.steps[10].ospa_m, d, 1e-9);
  }
}

TEST(Scorer, OffsetBeyondTheGateMakesMissedAndFalseTracks) {
  const TruthTable truth = fake_truth();
  TrackFile f = truth_as_tracks(truth);
  for (TrackSample& s : f.samples) s.y_m += 300.0;  // gate and c are 250 m
  const ScoreResult r = score_tracks(truth, {f}, ScoreOptions{});
  const nlohmann::json s = siap_json(r.all);
  EXPECT_DOUBLE_EQ(value(s, "completeness"), 0.0);
  EXPECT_DOUBLE_EQ(value(s, "spuriousness"), 1.0);
  // c^p / 2 for each missed truth and each false track: 6 · 125 · 2.
  EXPECT_NEAR(r.steps[3].gospa_m, kVessels * 250.0, 1e-9);
  EXPECT_NEAR(r.steps[3].ospa_m, 250.0, 1e-9);
}

TEST(Scorer, EveryTrackDuplicatedGivesAmbiguityTwo) {
  const TruthTable truth = fake_truth();
  TrackFile f = truth_as_tracks(truth);
  const std::size_t n = f.samples.size();
  for (std::size_t i = 0; i < n; ++i) {
    TrackSample copy = f.samples[i];
    copy.track_id += "_dup";
    copy.x_m += 3.0;
    f.samples.push_back(copy);
  }
  const ScoreResult r = score_tracks(truth, {f}, ScoreOptions{});
  const nlohmann::json s = siap_json(r.all);
  EXPECT_DOUBLE_EQ(value(s, "ambiguity"), 2.0);
  EXPECT_DOUBLE_EQ(value(s, "spuriousness"), 0.0);
  EXPECT_DOUBLE_EQ(value(s, "completeness"), 1.0);
  EXPECT_NEAR(value(s, "positional_accuracy_m"), 1.5, 1e-9);
  // GOSPA still counts the duplicates as false: one per truth.
  EXPECT_DOUBLE_EQ(r.steps[5].gospa_false, kVessels);
}

TEST(Scorer, HalfTheTruthsDroppedGivesCompletenessOneHalf) {
  const TruthTable truth = fake_truth();
  TrackFile f = truth_as_tracks(truth);
  std::erase_if(f.samples, [](const TrackSample& s) {
    return s.track_id == "T1" || s.track_id == "T3" || s.track_id == "T4";
  });
  const ScoreResult r = score_tracks(truth, {f}, ScoreOptions{});
  const nlohmann::json s = siap_json(r.all);
  EXPECT_DOUBLE_EQ(value(s, "completeness"), 0.5);
  EXPECT_DOUBLE_EQ(value(s, "spuriousness"), 0.0);
  EXPECT_EQ(s["latency_s"]["never_tracked"].get<long>(), 3);
  EXPECT_DOUBLE_EQ(r.steps[0].gospa_missed, 3.0);
}

TEST(Scorer, SwappedTrackNumbersCountAsTrackChanges) {
  TruthTable truth = fake_truth();
  // Vessels 0 and 1 only 100 m apart so that the swap is between neighbours.
  for (TruthStep& st : truth.steps) st.points[1].y_m = 100.0;
  TrackFile f = truth_as_tracks(truth);
  for (TrackSample& s : f.samples) {
    if (s.t_s < 25.0) continue;
    if (s.track_id == "T0")
      s.track_id = "T1";
    else if (s.track_id == "T1")
      s.track_id = "T0";
  }
  const ScoreResult r = score_tracks(truth, {f}, ScoreOptions{});
  const nlohmann::json s = siap_json(r.all);
  EXPECT_DOUBLE_EQ(value(s, "track_number_changes"), 2.0);  // one for each of the two vessels
  EXPECT_NEAR(value(s, "track_number_change_rate_per_s"), 2.0 / (kVessels * kSteps), 1e-12);
  // Longest segment: 25 of 50 s for the two swapped vessels, 50 for the rest.
  EXPECT_NEAR(value(s, "longest_track_segment"), (2 * 25.0 + 4 * 50.0) / (kVessels * 50.0), 1e-12);
  EXPECT_DOUBLE_EQ(r.steps[25].gospa_switches, 2.0);
  EXPECT_DOUBLE_EQ(r.steps[24].gospa_switches, 0.0);
  EXPECT_DOUBLE_EQ(value(s, "completeness"), 1.0);
}

TEST(Scorer, RandomFalseTracksRaiseSpuriousnessByTheirShare) {
  const TruthTable truth = fake_truth();
  TrackFile f = truth_as_tracks(truth);
  std::mt19937 rng(3);
  // False tracks far from every vessel (x beyond 10 km), a random number per step.
  std::uniform_int_distribution<int> count(0, 4);
  std::uniform_real_distribution<double> pos(0.0, 5000.0);
  double n_false = 0;
  for (int k = 0; k < kSteps; ++k) {
    const int n = count(rng);
    for (int i = 0; i < n; ++i) {
      TrackSample s;
      s.t_s = k;
      s.geographic = false;
      s.track_id = "F" + std::to_string(k) + "_" + std::to_string(i);
      s.x_m = 10000.0 + pos(rng), s.y_m = pos(rng);
      f.samples.push_back(s);
      ++n_false;
    }
  }
  const ScoreResult r = score_tracks(truth, {f}, ScoreOptions{});
  const nlohmann::json s = siap_json(r.all);
  const double n_true = kVessels * kSteps;
  EXPECT_NEAR(value(s, "spuriousness"), n_false / (n_false + n_true), 1e-12);
  EXPECT_DOUBLE_EQ(value(s, "completeness"), 1.0);
  EXPECT_DOUBLE_EQ(value(s, "ambiguity"), 1.0);
}

TEST(Scorer, TruthsOutsideCoverageDoNotCountAndTheirTracksAreNotFalse) {
  const TruthTable truth = fake_truth();
  ScoreOptions o;
  // A circle of 2.5 km around the origin covers vessels 0, 1, 2 (y = 0, 1000, 2000 m).
  o.coverage.circles.push_back({"site", "", 0.0, 0.0, 2500.0});
  o.coverage.description = "radar";
  TrackFile f = truth_as_tracks(truth);
  std::erase_if(f.samples, [](const TrackSample& s) { return s.track_id == "T0"; });
  const ScoreResult r = score_tracks(truth, {f}, o);
  const nlohmann::json s = siap_json(r.all);
  EXPECT_NEAR(value(s, "completeness"), 2.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(value(s, "spuriousness"), 0.0);
  EXPECT_EQ(s["truths"].get<long>(), 3);
}

TEST(Scorer, LatencyIsTheTimeToTheFirstAssignedTrack) {
  const TruthTable truth = fake_truth();
  TrackFile f = truth_as_tracks(truth);
  std::erase_if(f.samples, [](const TrackSample& s) { return s.track_id == "T2" && s.t_s < 12.0; });
  const ScoreResult r = score_tracks(truth, {f}, ScoreOptions{});
  const nlohmann::json s = siap_json(r.all);
  EXPECT_DOUBLE_EQ(s["latency_s"]["max"].get<double>(), 12.0);
  EXPECT_NEAR(s["latency_s"]["mean"].get<double>(), 12.0 / kVessels, 1e-12);
}

TEST(Scorer, SparseReportsAreInterpolatedWithinTheGap) {
  const TruthTable truth = fake_truth();
  TrackFile every_fifth;
  for (int k = 0; k < kSteps; k += 5)
    for (int v = 0; v < kVessels; ++v)
      every_fifth.samples.push_back(sample_of(truth, k, v, "T" + std::to_string(v)));
  ScoreOptions o;
  const ScoreResult r = score_tracks(truth, {every_fifth}, o);
  // Straight lines at constant speed: interpolation is exact; the last 4 s after the final
  // report are untracked (hold 0).
  const nlohmann::json s = siap_json(r.all);
  EXPECT_NEAR(value(s, "positional_accuracy_m"), 0.0, 1e-9);
  EXPECT_NEAR(value(s, "completeness"), 46.0 / 50.0, 1e-12);
  o.hold_s = 5.0;
  EXPECT_NEAR(siap_json(score_tracks(truth, {every_fifth}, o).all)["completeness"].get<double>(),
              1.0, 1e-12);
  o.max_gap_s = 4.0;  // reports 5 s apart are no longer bridged; hold still covers 5 s
  EXPECT_NEAR(siap_json(score_tracks(truth, {every_fifth}, o).all)["completeness"].get<double>(),
              1.0, 1e-12);
  o.hold_s = 2.0;  // k, k+1, k+2 of every 5
  EXPECT_NEAR(siap_json(score_tracks(truth, {every_fifth}, o).all)["completeness"].get<double>(),
              30.0 / 50.0, 1e-12);
}

TEST(Scorer, MmsiOfTracksIsCheckedAgainstTheTruth) {
  const TruthTable truth = fake_truth();
  TrackFile f = truth_as_tracks(truth);
  for (TrackSample& s : f.samples) {
    if (s.track_id == "T0") s.mmsi = default_mmsi("v0");
    if (s.track_id == "T1") s.mmsi = default_mmsi("v0");  // wrong
  }
  const ScoreResult r = score_tracks(truth, {f}, ScoreOptions{});
  const nlohmann::json s = siap_json(r.all);
  EXPECT_DOUBLE_EQ(s["id"]["correct"].get<double>(), kSteps);
  EXPECT_DOUBLE_EQ(s["id"]["incorrect"].get<double>(), kSteps);
  EXPECT_DOUBLE_EQ(s["id"]["correctness"].get<double>(), 0.5);
}

TEST(Scorer, TracksOutsideTheRunsTimeAreWarnedAboutByFile) {
  const TruthTable truth = fake_truth();
  TrackFile f = truth_as_tracks(truth);
  for (TrackSample& s : f.samples) s.t_s += 3600.0;
  const ScoreResult r = score_tracks(truth, {f}, ScoreOptions{});
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("tracks.csv"), std::string::npos);
  EXPECT_NE(r.warnings[0].find("outside the run's time"), std::string::npos);
  EXPECT_DOUBLE_EQ(siap_json(r.all)["completeness"].get<double>(), 0.0);
}

}  // namespace
}  // namespace vw::score
