// Each navigation sensor against a vessel whose truth the test knows: error statistics of the
// GPS grades, latency, rates, failure modes, the gyro's steaming error, log components, depth
// below transducer, distance meters against hulls and segments, and configuration errors.
#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.h"
#include "core/config_error.h"
#include "navigation_test_util.h"
#include "sensors/angular_gps.h"
#include "sensors/depth_lookup.h"
#include "sensors/gps_receiver.h"
#include "sensors/gyro_compass.h"
#include "sensors/local_geo_frame.h"
#include "sensors/ray_world.h"
#include "sensors/sensors_section.h"

using namespace vw::sensors;
using namespace vw::sensors::test;
using vw::core::deg_to_rad;

namespace {

std::string config_error(const std::string& entry, bool georeferenced = true) {
  try {
    sensor_from(entry, georeferenced);
  } catch (const vw::core::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

double field(const std::string& sentence, int index) {
  std::vector<std::string> f;
  std::string cur;
  for (char c : sentence.substr(0, sentence.find('*'))) {
    if (c == ',') {
      f.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  f.push_back(cur);
  return f.at(static_cast<std::size_t>(index)).empty()
             ? NAN
             : std::stod(f.at(static_cast<std::size_t>(index)));
}

}  // namespace

class GpsGradeStatistics : public ::testing::TestWithParam<const char*> {};

TEST_P(GpsGradeStatistics, MeanSigmaAndCorrelationTimeMatchTheGradeTable) {
  GpsGrade grade;
  ASSERT_TRUE(parse_gps_grade(GetParam(), grade));
  const GpsGradeModel& g = gps_grade(grade);
  auto s = sensor_from(std::string(R"({"type": "gps", "sentences": ["GGA"], "grade": ")") +
                       GetParam() + "\"}");
  OneVesselWorld w;
  w.state.x_m = 1000.0;
  w.state.y_m = 2000.0;
  CapturingSink sink;
  const int n = static_cast<int>(500.0 * g.gm_tau_s);  // 500 correlation times
  std::vector<double> ex, ey;
  for (int i = 0; i < n; ++i) {
    w.step(*s, sink);
    sink.sentences.clear();
    ex.push_back(s->last_measured()[0] - w.state.x_m);
    ey.push_back(s->last_measured()[1] - w.state.y_m);
  }
  const double total = std::hypot(g.gm_sigma_m, g.noise_sigma_m);
  for (const auto* e : {&ex, &ey}) {
    const auto st = stats_of(*e);
    EXPECT_NEAR(st.mean, 0.0, 4.0 * g.gm_sigma_m / std::sqrt(250.0)) << GetParam();
    EXPECT_NEAR(st.sigma, total, 0.08 * total) << GetParam();
    // At lag τ only the Gauss–Markov part is left, at 1/e of its variance.
    const double expected = g.gm_sigma_m * g.gm_sigma_m / (total * total) * std::exp(-1.0);
    EXPECT_NEAR(st.autocorrelation(*e, static_cast<std::size_t>(g.gm_tau_s)), expected, 0.08)
        << GetParam();
  }
}

INSTANTIATE_TEST_SUITE_P(Grades, GpsGradeStatistics,
                         ::testing::Values("standard", "dgps", "pdgps", "cpdgps"));

TEST(GpsReceiver, LatencyReportsTheTruthOfEarlier) {
  auto s = sensor_from(R"({"type": "gps", "latency_s": 2.0, "errors": {
      "x_m": {"gm_sigma": 0, "noise_sigma": 0}, "y_m": {"gm_sigma": 0, "noise_sigma": 0},
      "ve_mps": {"noise_sigma": 0}, "vn_mps": {"noise_sigma": 0}}})");
  OneVesselWorld w;
  w.state.ground_east_mps = 5.0;
  CapturingSink sink;
  for (int i = 0; i < 10; ++i) w.step(*s, sink);
  EXPECT_NEAR(s->last_measured()[0], w.state.x_m - 10.0, 1e-9);
  EXPECT_NEAR(s->last_measured()[2], 5.0, 1e-12);
}

TEST(GpsReceiver, AntennaOffsetMovesThePosition) {
  auto s =
      sensor_from(R"({"type": "gps", "antenna_forward_m": 20, "antenna_starboard_m": 3, "errors": {
      "x_m": {"gm_sigma": 0, "noise_sigma": 0}, "y_m": {"gm_sigma": 0, "noise_sigma": 0}}})");
  OneVesselWorld w;
  w.state.heading_rad = deg_to_rad(90.0);  // bow east: forward = +x, starboard = −y
  CapturingSink sink;
  w.step(*s, sink);
  EXPECT_NEAR(s->last_measured()[0], 20.0, 1e-9);
  EXPECT_NEAR(s->last_measured()[1], -3.0, 1e-9);
}

TEST(Sensor, RatesGiveTheirSamplesInTimeOrder) {
  auto gyro = sensor_from(R"({"type": "gyro_compass", "rate_hz": 10})");
  auto slow = sensor_from(R"({"type": "rate_gyro", "rate_hz": 0.5})");
  OneVesselWorld wa, wb;
  CapturingSink a, b;
  for (int i = 0; i < 40; ++i) {
    wa.step(*gyro, a);
    wb.step(*slow, b);
  }
  // t = 1..40 s: the gyro samples t = 1.0, 1.1, ... 40.0, the 0.5 Hz one t = 2, 4, ... 40.
  EXPECT_EQ(a.texts("HDT").size(), 391u);
  EXPECT_EQ(b.texts("ROT").size(), 20u);
  for (std::size_t i = 1; i < a.sentences.size(); ++i)
    EXPECT_LT(a.sentences[i - 1].utc_s, a.sentences[i].utc_s);
  EXPECT_NEAR(a.sentences[1].utc_s - a.sentences[0].utc_s, 0.1,
              1e-6);  // UTC ≈ 1.8e9 s: 0.2 µs steps
  EXPECT_NEAR(b.sentences[0].utc_s - wb.utc0_s, 2.0, 1e-6);
}

TEST(Sensor, TenHertzOnOneSecondStepsEmitsTenSamplesPerStep) {
  auto gyro = sensor_from(R"({"type": "gyro_compass", "rate_hz": 10})");
  OneVesselWorld w;
  CapturingSink sink;
  w.step(*gyro, sink);  // the first step starts the schedule at t = 1
  sink.sentences.clear();
  for (int i = 0; i < 5; ++i) w.step(*gyro, sink);
  EXPECT_EQ(sink.texts("HDT").size(), 50u);
}

TEST(Sensor, SubStepSamplesSeeTheTurnBetweenSteps) {
  auto gyro = sensor_from(R"({"type": "gyro_compass", "rate_hz": 10, "speed_correction": true,
      "errors": {"heading_deg": {"gm_sigma": 0, "noise_sigma": 0}}})");
  OneVesselWorld w;
  w.state.rot_radps = deg_to_rad(1.0);  // 1°/s to starboard, standing still
  CapturingSink sink;
  for (int i = 0; i < 3; ++i) w.step(*gyro, sink);
  const auto hdt = sink.texts("HDT");
  ASSERT_GE(hdt.size(), 12u);
  const double a = field(hdt[hdt.size() - 10], 1), b = field(hdt[hdt.size() - 1], 1);
  EXPECT_NEAR(b - a, 0.9, 0.11);  // nine tenths of a second apart
}

TEST(Failures, DropoutFrozenOffsetTotalFailureAndDegraded) {
  auto gyro = sensor_from(R"({"type": "gyro_compass", "rate_hz": 1, "sentences": ["THS"],
      "errors": {"heading_deg": {"gm_sigma": 0, "noise_sigma": 0.1}},
      "failures": [
        {"mode": "dropout", "start_s": 10, "end_s": 20},
        {"mode": "frozen", "start_s": 30, "end_s": 40},
        {"mode": "step_offset", "start_s": 50, "end_s": 60, "offset": 5.0, "channel": "heading_deg"},
        {"mode": "total_failure", "start_s": 70, "end_s": 80},
        {"mode": "degraded", "start_s": 100, "factor": 10}]})");
  OneVesselWorld w;
  w.state.rot_radps = deg_to_rad(0.1);
  CapturingSink sink;
  std::vector<double> heading(2000, NAN), truth(2000, NAN);
  std::vector<char> status(2000, ' ');
  for (int i = 0; i < 1100; ++i) {
    sink.sentences.clear();
    w.step(*gyro, sink);
    const int t = static_cast<int>(std::lround(w.t_s));
    truth[t] = std::fmod(vw::core::rad_to_deg(w.state.heading_rad), 360.0);
    if (!sink.sentences.empty()) {
      heading[t] = field(sink.sentences[0].text, 1);
      status[t] = sink.sentences[0].text[sink.sentences[0].text.find('*') - 1];
    }
  }
  for (int t = 10; t < 20; ++t) EXPECT_TRUE(std::isnan(heading[t]) && status[t] == ' ') << t;
  EXPECT_FALSE(std::isnan(heading[9]));
  EXPECT_FALSE(std::isnan(heading[20]));
  for (int t = 31; t < 40; ++t) EXPECT_EQ(heading[t], heading[30]) << t;  // stuck while turning
  EXPECT_NE(heading[41], heading[29]);
  double off = 0;
  for (int t = 50; t < 60; ++t) off += heading[t] - truth[t];
  EXPECT_NEAR(off / 10.0, 5.0, 0.2);
  for (int t = 70; t < 80; ++t) EXPECT_TRUE(status[t] == 'V' && std::isnan(heading[t])) << t;
  EXPECT_EQ(status[80], 'A');
  std::vector<double> before, after;
  for (int t = 81; t < 100; ++t) before.push_back(heading[t] - truth[t]);
  for (int t = 100; t < 1100; ++t) after.push_back(heading[t] - truth[t]);
  // 0.1° white noise (× sec 50° for the gyro's latitude factor) × 10 when degraded; the THS
  // resolution 0.1° adds ≈ 0.03°.
  EXPECT_NEAR(stats_of(after).sigma, 10.0 * 0.1 / std::cos(deg_to_rad(50.0)), 0.12);
}

TEST(GyroCompass, UncorrectedSteamingErrorMatchesTheFormula) {
  auto gyro = sensor_from(R"({"type": "gyro_compass", "rate_hz": 1, "speed_correction": false,
      "latitude_deg": 50, "errors": {"heading_deg": {"gm_sigma": 0, "noise_sigma": 0}}})");
  OneVesselWorld w;
  w.state.ground_north_mps = 5.0;  // due north at 5 m/s
  CapturingSink sink;
  for (int i = 0; i < 5; ++i) w.step(*gyro, sink);
  const double expected =
      vw::core::rad_to_deg(std::atan2(5.0, 7.2921150e-5 * 6378137.0 * std::cos(deg_to_rad(50.0))));
  EXPECT_NEAR(gyro_steaming_error_deg(0.0, 5.0, 50.0), expected, 1e-12);
  EXPECT_NEAR(expected, 0.958, 0.01);
  EXPECT_NEAR(gyro->last_measured()[0], expected, 1e-9);
}

TEST(GyroCompass, CorrectedGyroShowsADecayingErrorAfterACourseReversal) {
  auto gyro = sensor_from(R"({"type": "gyro_compass", "rate_hz": 1, "settling_tau_s": 300,
      "latitude_deg": 50, "errors": {"heading_deg": {"gm_sigma": 0, "noise_sigma": 0}}})");
  OneVesselWorld w;
  w.state.ground_north_mps = 5.0;
  CapturingSink sink;
  for (int i = 0; i < 10; ++i) w.step(*gyro, sink);
  EXPECT_NEAR(gyro->last_measured()[0], 0.0, 1e-9);  // settled and corrected
  w.state.heading_rad = deg_to_rad(180.0);
  w.state.ground_north_mps = -5.0;
  const double d = gyro_steaming_error_deg(0.0, 5.0, 50.0);
  w.step(*gyro, sink);
  EXPECT_NEAR(gyro->last_measured()[0] - 180.0, 2.0 * d * std::exp(-1.0 / 300.0), 1e-6);
  for (int i = 0; i < 299; ++i) w.step(*gyro, sink);
  EXPECT_NEAR(gyro->last_measured()[0] - 180.0, 2.0 * d * std::exp(-1.0), 1e-6);
}

TEST(AngularGps, HeadingSigmaFollowsTheBaseline) {
  AngularGpsParameters p;
  p.baseline_m = 2.0;
  p.baseline_sigma_m = 0.01;
  EXPECT_NEAR(AngularGps::heading_sigma_deg(p), vw::core::rad_to_deg(std::atan(0.005)), 1e-12);
  auto s = sensor_from(
      R"({"type": "angular_gps", "rate_hz": 1, "baseline_m": 0.5, "baseline_sigma_m": 0.005,
      "heading_tau_s": 20})");
  OneVesselWorld w;
  w.state.heading_rad = deg_to_rad(45.0);
  CapturingSink sink;
  std::vector<double> e;
  for (int i = 0; i < 20000; ++i) {
    w.step(*s, sink);
    e.push_back(s->last_measured()[0] - 45.0);
  }
  const double gm = vw::core::rad_to_deg(std::atan(0.01));
  EXPECT_NEAR(stats_of(e).sigma, std::hypot(gm, 0.5 * gm), 0.06 * gm);
  EXPECT_EQ(sink.texts("HDT").size(), 20000u);
  EXPECT_EQ(sink.texts("HDT")[0].substr(0, 6), "$GPHDT");
}

TEST(SpeedLog, WaterAndGroundComponentsWithACrossCurrent) {
  auto log = sensor_from(R"({"type": "speed_log", "errors": {
      "water_longitudinal_kn": {"gm_sigma": 0, "noise_sigma": 0}, "water_transverse_kn": {"gm_sigma": 0, "noise_sigma": 0},
      "ground_longitudinal_kn": {"gm_sigma": 0, "noise_sigma": 0}, "ground_transverse_kn": {"gm_sigma": 0, "noise_sigma": 0}}})");
  OneVesselWorld w;
  w.environment.current =
      std::make_shared<vw::world::UniformFlowField>(vw::world::FlowVector{1.0, 0.0});
  w.state.ground_east_mps = 1.0;  // heading north at 3 m/s through water, set east by 1 m/s
  w.state.ground_north_mps = 3.0;
  CapturingSink sink;
  w.step(*log, sink);
  const auto& m = log->last_measured();
  EXPECT_NEAR(m[0], vw::core::mps_to_kn(3.0), 1e-9);
  EXPECT_NEAR(m[1], 0.0, 1e-9);
  EXPECT_NEAR(m[2], vw::core::mps_to_kn(3.0), 1e-9);
  EXPECT_NEAR(m[3], vw::core::mps_to_kn(1.0), 1e-9);  // drifting to starboard over ground
  const auto vbw = sink.texts("VBW");
  ASSERT_EQ(vbw.size(), 1u);
  EXPECT_EQ(vbw[0].substr(0, 6), "$VDVBW");
  EXPECT_NEAR(field(vbw[0], 5), 1.9, 0.051);
}

TEST(DepthSounder, DepthBelowTransducerAndKeelOffset) {
  auto s = sensor_from(R"({"type": "depth_sounder", "transducer_depth_m": 1.0,
      "errors": {"depth_m": {"noise_sigma": 0}}})");
  ConstantDepth depth(7.5);
  OneVesselWorld w;  // draft 3 m
  w.depth = &depth;
  CapturingSink sink;
  w.step(*s, sink);
  const auto dpt = sink.texts("DPT"), dbt = sink.texts("DBT");
  ASSERT_EQ(dpt.size(), 1u);
  EXPECT_NEAR(field(dpt[0], 1), 6.5, 1e-9);   // 7.5 − 1.0 below the transducer
  EXPECT_NEAR(field(dpt[0], 2), -2.0, 1e-9);  // transducer 2 m above the keel
  EXPECT_NEAR(field(dbt[0], 3), 6.5, 1e-9);
}

TEST(DepthSounder, ProfileAroundTheAxisAndNoBottom) {
  AxisProfileDepth depth({{0, 0}, {0, 1000}}, vw::core::LinearTable({0, 40, 70}, {6, 6, 1}));
  EXPECT_NEAR(*depth.depth_m({55, 500}), 3.5, 1e-12);
  auto s = sensor_from(R"({"type": "depth_sounder", "errors": {"depth_m": {"noise_sigma": 0}}})");
  OneVesselWorld w;
  w.depth = &depth;
  w.state.x_m = 55;
  w.state.y_m = 500;
  CapturingSink sink;
  w.step(*s, sink);
  EXPECT_NEAR(field(sink.texts("DBT")[0], 3), 0.5, 1e-9);
  w.state.x_m = 70;  // 1 m of water under a 3 m draft: aground, no echo
  sink.sentences.clear();
  w.step(*s, sink);
  EXPECT_TRUE(std::isnan(field(sink.texts("DBT")[0], 3)));
}

TEST(DistanceMeter, RangesToAnotherHullAndToASegment) {
  SegmentGrid quay(std::vector<Segment>{Segment{{-100, 30}, {100, 30}}});
  RayWorld rays(&quay);
  auto laser =
      sensor_from(R"({"type": "laser_distance", "id": "bow", "bearing_deg": 0, "forward_m": 50,
      "errors": {"range_m": {"noise_sigma": 0}}})");
  auto us = sensor_from(
      R"({"type": "ultrasonic_distance", "id": "stb", "bearing_deg": 90, "starboard_m": 5,
      "beam_width_deg": 0, "errors": {"range_m": {"noise_sigma": 0}}})");
  OneVesselWorld w;      // at the origin, bow north, hull 100 × 10
  w.state.y_m = -100.0;  // bow at y = −50: 80 m to the quay
  vw::vessel::VesselState other;
  other.x_m = 17.0;  // 17 − 5 (its half beam) − 5 (mount) = 7 m from the starboard meter
  other.y_m = -100.0;
  w.others.push_back({"other", other});
  w.rays = &rays;
  CapturingSink sink;
  rays.update(w.view());
  w.step(*laser, sink);
  w.t_s -= 1.0;
  w.step(*us, sink);
  EXPECT_NEAR(laser->last_measured()[0], 80.0, 1e-9);
  EXPECT_NEAR(us->last_measured()[0], 7.0, 1e-9);
  ASSERT_EQ(sink.sentences.size(), 2u);
  EXPECT_EQ(sink.sentences[0].text.substr(0, 26), "$PVWWDST,bow,L,0.0,80.00,A");
  EXPECT_NE(sink.sentences[1].text.find("$PVWWDST,stb,U,90.0,7.00,A*"), std::string::npos);
}

TEST(RayWorld, OwnHullIsIgnoredAndNothingBeyondRange) {
  RayWorld rays(nullptr);
  OneVesselWorld w;
  w.others.push_back({"far", {}});
  w.others.back().second.x_m = 500.0;
  rays.update(w.view());
  EXPECT_FALSE(rays.cast({0, 0}, deg_to_rad(90.0), 100.0, "own").has_value());  // inside own hull
  EXPECT_NEAR(*rays.cast({0, 0}, deg_to_rad(90.0), 1000.0, "own"), 495.0, 1e-9);
  EXPECT_FALSE(rays.cast({0, 0}, deg_to_rad(90.0), 400.0, "own").has_value());
}

TEST(SensorConfig, BadEntriesNameTheirJsonPath) {
  const std::string at = "/sensors/vessels/own/0";
  EXPECT_NE(config_error(R"({"type": "sonar"})").find(at + "/type: unknown sensor type 'sonar'"),
            std::string::npos);
  EXPECT_NE(
      config_error(R"({"type": "gps", "grade": "rtk"})").find(at + "/grade: unknown GPS grade"),
      std::string::npos);
  EXPECT_NE(config_error(R"({"type": "gps", "rate_hz": 0})").find(at + "/rate_hz"),
            std::string::npos);
  EXPECT_NE(config_error(R"({"type": "gps", "errors": {"x_m": {"noise_sigma": -1}}})")
                .find(at + "/errors/x_m/noise_sigma"),
            std::string::npos);
  EXPECT_NE(config_error(R"({"type": "gps", "errors": {"z_m": {}}})")
                .find(at + "/errors/z_m: unknown channel"),
            std::string::npos);
  EXPECT_NE(config_error(R"({"type": "gyro_compass", "colour": "red"})")
                .find(at + "/colour: unknown field"),
            std::string::npos);
  EXPECT_NE(config_error(R"({"type": "gps", "sentences": ["HDT"]})").find(at + "/sentences/0"),
            std::string::npos);
  EXPECT_NE(config_error(R"({"type": "rate_gyro", "talker": "ti"})").find(at + "/talker"),
            std::string::npos);
  EXPECT_NE(config_error(R"({"type": "laser_distance"})").find(at + "/id: is missing"),
            std::string::npos);
  EXPECT_NE(config_error(R"({"type": "gps"})", false).find("geo-referenced"), std::string::npos);
  EXPECT_NE(config_error(R"({"type": "gps", "latency_s": -1})").find(at + "/latency_s"),
            std::string::npos);
}

TEST(SensorsSection, SectionErrorsNameTheirJsonPath) {
  auto message = [](const char* text) {
    try {
      read_sensors_section(nlohmann::json::parse(text), "scn.json", true);
    } catch (const vw::core::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(R"({"vesels": {}})").find("scn.json: /sensors/vesels: unknown field"),
            std::string::npos);
  EXPECT_NE(message(R"({"outputs": [{"type": "serial"}]})").find("/sensors/outputs/0/type"),
            std::string::npos);
  EXPECT_NE(
      message(R"({"outputs": [{"type": "udp", "port": 70000}]})").find("/sensors/outputs/0/port"),
      std::string::npos);
  EXPECT_NE(message(R"({"vessel_types": {"tug": [{"type": "gps", "grade": "x"}]}})")
                .find("/sensors/vessel_types/tug/0/grade"),
            std::string::npos);
  EXPECT_NE(message(R"({"vessels": {"a": [{"type": "gps"}, {"type": "gps"}]}})")
                .find("/sensors/vessels/a/1/id"),
            std::string::npos);
  EXPECT_NE(
      message(
          R"({"shore_stations": [{"id": "s", "x_m": 0, "y_m": 0, "equipment": [{"type": "gps"}]}]})")
          .find("/sensors/shore_stations/0/equipment/0/type"),
      std::string::npos);
  EXPECT_NE(message(R"({"depth": {"constant_m": -3}})").find("/sensors/depth/constant_m"),
            std::string::npos);
  EXPECT_EQ(
      message(
          R"({"vessels": {"a": [{"type": "gps"}, {"type": "gps", "id": "gps2"}]}, "outputs": []})"),
      "no error");
}

TEST(Determinism, SameSeedAndNameSameSentencesOtherNameOthers) {
  auto run = [](std::uint64_t seed, const std::string& name) {
    auto s =
        sensor_from(R"({"type": "gyro_compass", "sentences": ["HDT", "ROT"]})", false, seed, name);
    OneVesselWorld w;
    w.state.rot_radps = 0.01;
    CapturingSink sink;
    std::string all;
    for (int i = 0; i < 50; ++i) w.step(*s, sink);
    for (const auto& x : sink.sentences) all += x.text;
    return all;
  };
  EXPECT_EQ(run(5, "own/gyro"), run(5, "own/gyro"));
  EXPECT_NE(run(5, "own/gyro"), run(6, "own/gyro"));
  EXPECT_NE(run(5, "own/gyro"), run(5, "other/gyro"));
}

TEST(LocalGeoFrame, AgreesWithProjWithinTwoMillimetres) {
  const vw::core::NetGeoreference geo(
      vw::core::read_net_location(std::string(VW_SOURCE_DIR) + "/sumo_net/demo/demo.net.xml"));
  LocalGeoFrame frame;
  double worst_m = 0.0;
  for (int i = 0; i < 4000; ++i) {  // a vessel sailing 4 km north-east in 1.4 m steps
    const vw::core::NetPoint p{1000.0 + i, 2000.0 + i};
    const auto a = frame.to_geo(geo, p), b = geo.to_geo(p);
    const double dn = (a.lat_deg - b.lat_deg) * 111200.0;
    const double de =
        (a.lon_deg - b.lon_deg) * 111200.0 * std::cos(vw::core::deg_to_rad(b.lat_deg));
    worst_m = std::max(worst_m, std::hypot(dn, de));
  }
  EXPECT_LT(worst_m, 0.002);
  EXPECT_GT(worst_m, 0.0);  // it is an approximation, not PROJ itself
}

TEST(SensorConfig, ValuesOutsideTheirPhysicalRangeNameTheirJsonPath) {
  const std::string at = "/sensors/vessels/own/0";
  const std::string offset =
      config_error(R"({"type": "depth_sounder", "transducer_forward_m": -1e300})");
  EXPECT_NE(offset.find(at + "/transducer_forward_m: must be within -500…500"), std::string::npos)
      << offset;
  const std::string slow = config_error(R"({"type": "gps", "rate_hz": 1e-12})");
  EXPECT_NE(slow.find(at + "/rate_hz: must be within 0.001…100"), std::string::npos) << slow;
  EXPECT_NE(
      config_error(R"({"type": "gps", "antenna_forward_m": 1e9})").find(at + "/antenna_forward_m"),
      std::string::npos);
  const std::string id = config_error(R"({"type": "gps", "id": ")" + std::string(500, 'g') + "\"}");
  EXPECT_NE(id.find(at + "/id: is 500 characters long"), std::string::npos) << id;
  EXPECT_EQ(
      config_error(R"({"type": "depth_sounder", "transducer_forward_m": 40, "rate_hz": 0.01})"),
      "no error");
}

TEST(SensorsSection, LogOutputsStayInsideTheOutputFolder) {
  auto message = [](const std::string& file) {
    try {
      read_sensors_section(
          nlohmann::json::parse(R"({"outputs": [{"type": "log", "file": ")" + file + "\"}]}"),
          "scn.json", true);
    } catch (const vw::core::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // An absolute path of a file is allowed (given on purpose); a folder or a device is not.
  for (const std::string bad :
       {"", "/", "/dev/null", "logs/", "../nmea.log", "logs/../../nmea.log"}) {
    EXPECT_NE(message(bad).find("scn.json: /sensors/outputs/0/file:"), std::string::npos)
        << bad << ": " << message(bad);
  }
  EXPECT_EQ(message("logs/nmea.log"), "no error");
}
