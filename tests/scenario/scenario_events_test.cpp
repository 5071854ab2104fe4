// The scenario's scheduled events: parsing and validation, weather changes as flow fields,
// scheduled take-overs and hand-backs, and sensor failures reaching the sensors' schedules.
#include "scenario/scenario_events.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/config_error.h"
#include "scenario/scenario.h"
#include "scenario/scheduled_helm.h"
#include "scenario/scheduled_weather.h"
#include "sensors/navigation_observer.h"
#include "vessel/vessel_library.h"

using namespace vw;

namespace {

const std::string kBase = std::string(VW_SOURCE_DIR) + "/scenarios";

const char* const kSensors = R"("sensors": {"outputs": [],
   "vessels": {"own": [{"type": "gps"}, {"type": "gyro_compass"},
                       {"type": "laser_distance", "id": "laser_bow"}]},
   "vessel_types": {"tug": [{"type": "rate_gyro"}]},
   "shore_stations": [{"id": "quay", "x_m": 0, "y_m": 0,
                       "equipment": [{"type": "laser_distance", "id": "quay1"}]}]})";

std::string scenario_with(const std::string& events) {
  return std::string(R"({"sumo": {"config": "../sumo_net/demo/demo.sumocfg"}, )") + kSensors +
         R"(, "events": )" + events + "}";
}

scenario::Scenario parse(const std::string& events) {
  return scenario::parse_scenario(scenario_with(events), "s.json", kBase);
}

// The same, with the weather events' directions taken in the net's grid frame: the tests below
// check the schedule and the ramps; the turn from true north is checked end to end
// (vwsim_true_north_end_to_end).
scenario::Scenario parse_in_grid_frame(const std::string& events) {
  scenario::Scenario s = parse(events);
  for (auto& e : s.events) {
    if (auto* w = std::get_if<scenario::WeatherEvent>(&e.what)) {
      if (w->wind) w->wind->true_north = nullptr;
      if (w->current) w->current->true_north = nullptr;
    }
  }
  return s;
}

std::string error_for(const std::string& events) {
  try {
    parse(events);
  } catch (const core::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(ScenarioEvents, ReadsEveryKindInTimeOrder) {
  const auto s = parse(R"([
    {"t_s": 300, "hand_back": {"vessel": "v1"}},
    {"t_s": 100, "take_over": {"vessel": "v1", "rudder_deg": 20, "rpm": 150}},
    {"t_s": 50, "sensor_failure": {"vessel": "own", "sensor": "gps", "mode": "dropout", "duration_s": 60}},
    {"t_s": 60, "weather": {"wind": {"speed_mps": 15, "towards_deg": 90}, "ramp_s": 30}}])");
  ASSERT_EQ(s.events.size(), 4u);
  EXPECT_EQ(s.events[0].json_path, "/events/2");
  const auto& f = std::get<scenario::SensorFailureEvent>(s.events[0].what);
  EXPECT_EQ(f.platform_id, "own");
  EXPECT_EQ(f.failure.mode, sensors::FailureMode::kDropout);
  EXPECT_DOUBLE_EQ(f.failure.start_s, 50.0);
  EXPECT_DOUBLE_EQ(f.failure.end_s, 110.0);
  const auto& w = std::get<scenario::WeatherEvent>(s.events[1].what);
  ASSERT_TRUE(w.wind.has_value());
  EXPECT_NEAR(w.wind->east_mps, 15.0, 1e-9);
  EXPECT_FALSE(w.current.has_value());
  const auto& take = std::get<scenario::HelmEvent>(s.events[2].what);
  EXPECT_FALSE(take.hand_back);
  EXPECT_DOUBLE_EQ(*take.rudder_deg, 20.0);
  EXPECT_TRUE(std::get<scenario::HelmEvent>(s.events[3].what).hand_back);
}

TEST(ScenarioEvents, ErrorsNameTheJsonPathAndTheFix) {
  const std::pair<const char*, const char*> cases[] = {
      {R"([{"t_s": 5, "sensor_failure": {"vessel": "own", "sensor": "gpz", "mode": "dropout"}}])",
       "s.json: /events/0/sensor_failure/sensor: unknown sensor 'gpz' on vessel 'own' "
       "(known: gps, gyro_compass, laser_bow)"},
      {R"([{"t_s": 5, "sensor_failure": {"shore_station": "quai", "sensor": "quay1", "mode": "frozen"}}])",
       "/events/0/sensor_failure/shore_station: unknown shore station 'quai'"},
      // A vessel without equipment of its own: the sensors of the vessel types.
      {R"([{"t_s": 5, "sensor_failure": {"vessel": "x.0", "sensor": "gps", "mode": "dropout"}}])",
       "known: rate_gyro"},
      {R"([{"t_s": 5, "sensor_failure": {"vessel": "own", "sensor": "gyro_compass",
           "mode": "step_offset", "offset": 2, "channel": "heading"}}])",
       "/events/0/sensor_failure/channel: unknown channel 'heading' of sensor 'gyro_compass' "
       "(channels of this sensor: heading_deg, rot_deg_per_min)"},
      {R"([{"t_s": 5, "sensor_failure": {"vessel": "own", "sensor": "gps", "mode": "broken"}}])",
       "/events/0/sensor_failure/mode: unknown failure mode 'broken'"},
      {R"([{"t_s": 5, "weather": {"wind": {"speed_mps": 3}, "rain": 2}}])",
       "/events/0/weather/rain: unknown field"},
      {R"([{"t_s": 5, "take_over": {"vessel": "a"}, "hand_back": {"vessel": "a"}}])",
       "an event has exactly one kind"},
      {R"([{"t": 5}])", "/events/0/t_s: is missing"},
      {R"([{"t_s": 5}])", "/events/0: has no kind"},
      {R"([{"t_s": 5, "hand_back": {"vessel": "a"}}])",
       "/events/0/hand_back/vessel: vessel 'a' is not taken over"},
      {R"([{"t_s": 5, "take_over": {"vessel": "a", "rudder_deg": 10, "heading_deg": 90}}])",
       "/events/0/take_over/heading_deg: cannot be given with rudder_deg"},
      {R"([{"t_s": 5, "take_over": {"vessel": "a", "rudder": 10}}])",
       "/events/0/take_over/rudder: unknown field"},
      {R"({"t_s": 5})", "/events: must be an array"},
  };
  for (const auto& [events, expected] : cases) {
    const std::string e = error_for(events);
    EXPECT_NE(e.find(expected), std::string::npos) << "events: " << events << "\nerror: " << e;
  }
}

TEST(ScenarioEvents, SensorFailuresGoToTheirPlatforms) {
  const auto s = parse(R"([
    {"t_s": 10, "sensor_failure": {"vessel": "own", "sensor": "gyro_compass", "mode": "step_offset",
                                   "offset": 5, "channel": "heading_deg", "duration_s": 20}},
    {"t_s": 20, "sensor_failure": {"vessel_type": "tug", "sensor": "rate_gyro", "mode": "degraded", "factor": 3}},
    {"t_s": 30, "sensor_failure": {"shore_station": "quay", "sensor": "quay1", "mode": "total_failure"}}])");
  const sensors::ExtraFailures f = scenario::scheduled_sensor_failures(s.events);
  const auto& gyro = f.vessels.at("own").at("gyro_compass").at(0);
  EXPECT_EQ(gyro.channel, 0);
  EXPECT_DOUBLE_EQ(gyro.offset, 5.0);
  EXPECT_DOUBLE_EQ(gyro.end_s, 30.0);
  EXPECT_DOUBLE_EQ(f.vessel_types.at("tug").at("rate_gyro").at(0).factor, 3.0);
  EXPECT_TRUE(std::isinf(f.vessel_types.at("tug").at("rate_gyro").at(0).end_s));
  EXPECT_EQ(f.shore_stations.at("quay").at("quay1").at(0).mode,
            sensors::FailureMode::kTotalFailure);
}

TEST(ScheduledWeather, ChangesAtItsTimeAndRampsLinearly) {
  const auto s = parse_in_grid_frame(R"([
    {"t_s": 100, "weather": {"wind": {"speed_mps": 10, "towards_deg": 90}, "ramp_s": 50}},
    {"t_s": 200, "weather": {"wind": {"speed_mps": 4, "towards_deg": 0},
                             "current": {"speed_mps": 1, "towards_deg": 180}}}])");
  world::Environment initial;
  initial.wind = std::make_shared<world::UniformFlowField>(world::FlowVector{0.0, 2.0});
  const world::Environment e = scenario::environment_with_weather(initial, s.events, 1);
  auto wind = [&](double t) { return e.wind->at(0.0, 0.0, t); };
  EXPECT_DOUBLE_EQ(wind(99.9).east_mps, 0.0);
  EXPECT_DOUBLE_EQ(wind(99.9).north_mps, 2.0);
  EXPECT_NEAR(wind(125.0).east_mps, 5.0, 1e-9);  // half way through the ramp
  EXPECT_NEAR(wind(125.0).north_mps, 1.0, 1e-9);
  EXPECT_NEAR(wind(150.0).east_mps, 10.0, 1e-9);
  EXPECT_NEAR(wind(199.0).east_mps, 10.0, 1e-9);
  EXPECT_NEAR(wind(200.0).east_mps, 0.0, 1e-9);  // no ramp: at once
  EXPECT_NEAR(wind(200.0).north_mps, 4.0, 1e-9);
  EXPECT_NEAR(e.current->at(0.0, 0.0, 199.0).north_mps, 0.0, 1e-12);
  EXPECT_NEAR(e.current->at(0.0, 0.0, 200.0).north_mps, -1.0, 1e-9);
}

TEST(ScheduledWeather, SeaStateAndRainForTheRadarsInForceFromTheirTime) {
  const auto s = parse_in_grid_frame(R"([
    {"t_s": 100, "weather": {"sea_state": 4, "rain_cells": [{"x_m": 10, "y_m": 20, "radius_m": 500, "rate_mm_h": 8}]}},
    {"t_s": 200, "weather": {"wind": {"speed_mps": 12, "towards_deg": 90}, "rain_cells": []}}])");
  const world::Environment e =
      scenario::environment_with_weather(world::Environment{}, s.events, 1);
  ASSERT_TRUE(e.sea_and_rain);
  EXPECT_EQ(e.sea_and_rain->changes_at(99.0), 0u);
  EXPECT_FALSE(e.sea_and_rain->at(99.0).sea_state);
  const auto mid = e.sea_and_rain->at(150.0);
  EXPECT_EQ(*mid.sea_state, 4.0);
  ASSERT_EQ(mid.rain_cells->size(), 1u);
  EXPECT_EQ((*mid.rain_cells)[0].rate_mm_h, 8.0);
  const auto late = e.sea_and_rain->at(250.0);
  EXPECT_EQ(*late.sea_state, 4.0);        // kept: the second event does not set it
  EXPECT_TRUE(late.rain_cells->empty());  // the rain stopped
  ASSERT_TRUE(late.wind);
  EXPECT_NEAR(late.wind->at(0, 0, 250.0).east_mps, 12.0, 1e-9);
  EXPECT_NE(
      error_for(R"([{"t_s": 5, "weather": {"sea_state": 9}}])").find("/events/0/weather/sea_state"),
      std::string::npos);
  EXPECT_NE(
      error_for(
          R"([{"t_s": 5, "weather": {"rain_cells": [{"x_m": 0, "y_m": 0, "radius_m": 0, "rate_mm_h": 3}]}}])")
          .find("/events/0/weather/rain_cells/0/radius_m"),
      std::string::npos);
}

TEST(ScheduledWeather, VisibilityChangesFromTheScenariosAtTheEventsTimes) {
  const auto s = parse_in_grid_frame(R"([
    {"t_s": 100, "weather": {"visibility_m": 500}},
    {"t_s": 300, "weather": {"visibility_m": 20000}}])");
  world::Environment initial;
  initial.visibility = std::make_shared<world::VisibilitySchedule>(3000.0);
  const world::Environment e = scenario::environment_with_weather(initial, s.events, 1);
  ASSERT_TRUE(e.visibility);
  EXPECT_EQ(e.visibility->at(99.0), 3000.0);
  EXPECT_EQ(e.visibility->at(100.0), 500.0);
  EXPECT_EQ(e.visibility->at(299.0), 500.0);
  EXPECT_EQ(e.visibility->at(300.0), 20000.0);
  EXPECT_FALSE(e.sea_and_rain);  // visibility alone is no change for the radars
  // Without a scenario visibility it is unlimited before the first event.
  const world::Environment from_clear =
      scenario::environment_with_weather(world::Environment{}, s.events, 1);
  EXPECT_EQ(from_clear.visibility->at(50.0), world::kUnlimitedVisibility_m);
  const std::string bad = error_for(R"([{"t_s": 5, "weather": {"visibility_m": -3}}])");
  EXPECT_NE(bad.find("/events/0/weather/visibility_m"), std::string::npos) << bad;
}

TEST(ScheduledWeather, NoWeatherEventsLeaveTheFieldsAlone) {
  world::Environment initial;
  const world::Environment e = scenario::environment_with_weather(initial, {}, 1);
  EXPECT_EQ(e.wind.get(), initial.wind.get());
  EXPECT_EQ(e.current.get(), initial.current.get());
}

TEST(ScheduledHelm, TakesOverWhenTheVesselIsUnderWayAndHandsBack) {
  const auto s = parse(R"([
    {"t_s": 10, "take_over": {"vessel": "v1", "rudder_deg": 20, "rpm": 100}},
    {"t_s": 15, "take_over": {"vessel": "v1", "rudder_deg": 60}},
    {"t_s": 30, "hand_back": {"vessel": "v1"}}])");
  vessel::VesselLibrary library;
  library.add_directory(vessel::default_vessel_library_directory());
  const auto type = library.find("inland_motor_cargo");
  vessel::VesselState state;
  state.rpm_starboard = state.rpm_port = 50.0;
  bool under_way = false;
  auto find = [&](const std::string& id) {
    return id == "v1" && under_way ? scenario::ScheduledHelm::VesselAccess{type.get(), &state}
                                   : scenario::ScheduledHelm::VesselAccess{};
  };
  scenario::ScheduledHelm helm(s.events);
  helm.update(5.0, find);
  EXPECT_EQ(helm.helm("v1"), nullptr);
  EXPECT_EQ(helm.not_reached(5.0), 3);
  helm.update(12.0, find);  // due, but the vessel has not departed: it waits
  EXPECT_EQ(helm.helm("v1"), nullptr);
  EXPECT_EQ(helm.waiting(12.0), 1);
  EXPECT_EQ(helm.never_applied(12.0).size(), 1u);
  under_way = true;
  auto r = helm.update(20.0, find);  // both take-overs apply; 60° exceeds the type's rudder limit
  ASSERT_NE(helm.helm("v1"), nullptr);
  EXPECT_EQ(helm.applied(), 2);
  ASSERT_EQ(r.messages.size(), 1u);
  EXPECT_NE(r.messages[0].find("/events/1"), std::string::npos);
  const pilot::RoutePilot pilot(*type);
  const vessel::VesselOrders o = helm.helm("v1")->orders(pilot, state, 0.0);
  EXPECT_NEAR(o.rudder_rad, 20.0 * M_PI / 180.0, 1e-9);  // the rejected order left 20° in force
  EXPECT_DOUBLE_EQ(o.rpm_starboard, 100.0);
  EXPECT_DOUBLE_EQ(o.rpm_port, 100.0);
  r = helm.update(30.0, find);
  EXPECT_EQ(helm.helm("v1"), nullptr);
  ASSERT_EQ(r.handed_back.size(), 1u);
  EXPECT_EQ(helm.applied(), 3);
  EXPECT_EQ(helm.waiting(30.0), 0);
}

// The failures reach the sensors of every vessel of a type and of a shore station: sentence
// counts of the real navigation sensors over 20 one-second steps, with and without events.
TEST(ScenarioEvents, FailuresOfVesselTypesAndShoreStationsSilenceTheirSensors) {
  const nlohmann::json section = nlohmann::json::parse(R"({"outputs": [],
     "vessel_types": {"tug": [{"type": "rate_gyro"}, {"type": "rudder_indicator"}]},
     "shore_stations": [{"id": "quay", "x_m": 0, "y_m": 0,
                         "equipment": [{"type": "laser_distance", "id": "quay1"}]}]})");
  const std::string text =
      std::string(R"({"sumo": {"config": "../sumo_net/demo/demo.sumocfg"}, "sensors": )") +
      section.dump() + R"(, "events": [
    {"t_s": 5, "sensor_failure": {"vessel_type": "tug", "sensor": "rate_gyro", "mode": "dropout", "duration_s": 10}},
    {"t_s": 0, "sensor_failure": {"shore_station": "quay", "sensor": "quay1", "mode": "dropout"}}]})";
  const auto s = scenario::parse_scenario(text, "s.json", kBase);
  vessel::VesselLibrary library;
  library.add_directory(vessel::default_vessel_library_directory());
  const auto tug = library.find("tug");
  auto sentences = [&](const sensors::ExtraFailures& failures) {
    auto observer = sensors::build_navigation_sensors(section, "s.json", 1, nullptr, ".", failures);
    const std::string ids[] = {"tug.0", "tug.1"};
    vessel::VesselState state;
    state.x_m = 500.0;
    world::Environment environment;
    for (int k = 1; k <= 20; ++k) {
      vessel::TrafficView view;
      view.t_s = k;
      view.environment = &environment;
      for (const auto& id : ids) view.vessels.push_back({id, *tug, state});
      observer->on_step(view);
    }
    observer->finish();
    return observer->metrics()["sentences_by_sensor_type"];
  };
  const nlohmann::json without = sentences({});
  const nlohmann::json with = sentences(scenario::scheduled_sensor_failures(s.events));
  // Rate gyro at 5 Hz on two tugs, silent for 10 s: 100 sentences fewer; the rudder indicator
  // keeps talking; the quay's laser is silent from the start.
  EXPECT_EQ(without["rate_gyro"].get<int>() - with["rate_gyro"].get<int>(), 2 * 5 * 10);
  EXPECT_EQ(without["rudder_indicator"], with["rudder_indicator"]);
  EXPECT_GT(without["laser_distance"].get<int>(), 0);
  EXPECT_EQ(with.value("laser_distance", 0), 0);
}

TEST(ScheduledEvents, ARadarFailureNamesARadarOfTheSectionAndBecomesItsOutage) {
  const nlohmann::json radar = nlohmann::json::parse(
      R"({"sites": [{"id": "quay_radar"}], "vessels": [{"id": "ship_radar", "vessel_id": "v"}]})");
  const nlohmann::json events = nlohmann::json::parse(
      R"([{"t_s": 50, "radar_failure": {"radar": "ship_radar"}},
          {"t_s": 10, "radar_failure": {"radar": "quay_radar", "duration_s": 20}}])");
  const auto parsed = scenario::parse_events(events, "s.json", kBase, nullptr, radar);
  const radar::RadarOutages outages = scenario::scheduled_radar_outages(parsed);
  ASSERT_EQ(outages.at("quay_radar").size(), 1u);
  EXPECT_DOUBLE_EQ(outages.at("quay_radar")[0].start_s, 10.0);
  EXPECT_DOUBLE_EQ(outages.at("quay_radar")[0].end_s, 30.0);
  EXPECT_TRUE(std::isinf(outages.at("ship_radar")[0].end_s));  // to the end of the run
  auto error_of = [&](const char* text, const nlohmann::json& section) {
    try {
      scenario::parse_events(nlohmann::json::parse(text), "s.json", kBase, nullptr, section);
    } catch (const core::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of(R"([{"t_s": 1, "radar_failure": {"radar": "nope"}}])", radar),
            "s.json: /events/0/radar_failure/radar: unknown radar 'nope' in /radar (known: "
            "quay_radar, ship_radar)");
  EXPECT_NE(error_of(R"([{"t_s": 1, "radar_failure": {"radar": "quay_radar"}}])", nullptr)
                .find("no \"radar\" section"),
            std::string::npos);
  EXPECT_NE(
      error_of(R"([{"t_s": 1, "radar_failure": {"radar": "quay_radar", "duration_s": 0}}])", radar)
          .find("/events/0/radar_failure/duration_s"),
      std::string::npos);
}

TEST(ScheduledEvents, OneEventParsedAloneIsTheSameAsInTheArray) {
  const nlohmann::json event = nlohmann::json::parse(
      R"({"t_s": 7, "weather": {"wind": {"speed_mps": 9, "towards_deg": 90}, "ramp_s": 4}})");
  const scenario::EventContext context{"s.json", kBase, nullptr, nullptr};
  const scenario::ScenarioEvent alone = scenario::parse_event(event, "/events/5", context);
  EXPECT_EQ(alone.json_path, "/events/5");
  EXPECT_DOUBLE_EQ(alone.t_s, 7.0);
  EXPECT_EQ(alone.source, event);  // what summary.json records
  EXPECT_DOUBLE_EQ(std::get<scenario::WeatherEvent>(alone.what).ramp_s, 4.0);
  try {
    scenario::parse_event(nlohmann::json::parse(R"({"t_s": 7, "weather": {"ramp_s": -1}})"),
                          "/events/5", context);
    FAIL() << "a negative ramp was accepted";
  } catch (const core::ConfigError& e) {
    EXPECT_EQ(e.json_path(), "/events/5/weather/ramp_s");
  }
}
