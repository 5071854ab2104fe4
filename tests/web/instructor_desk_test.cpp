#include "web/instructor_desk.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "web/run_replay.h"

namespace vw::web {
namespace {

// A checker that refuses wind faster than 50 m/s, as a parser would, and records what it saw.
InstructorChecks checks(std::vector<nlohmann::json>* seen = nullptr) {
  InstructorChecks c;
  c.scenario_event_count = 3;
  c.check_event = [seen](const nlohmann::json& e,
                         const std::string& path) -> std::optional<std::string> {
    if (seen) seen->push_back(e);
    if (e.contains("weather") && e["weather"]["wind"].value("speed_mps", 0.0) > 50)
      return "s.json: " + path + "/weather/wind/speed_mps: too fast";
    return std::nullopt;
  };
  c.vessel_types = {"inland_motor_cargo", "tug"};
  c.edges = {"a", "b", "c"};
  return c;
}

TEST(InstructorDesk, EventsAreNumberedAfterTheScenarioAndCheckedAtTheRunsTime) {
  std::vector<nlohmann::json> seen;
  InstructorDesk desk(checks(&seen));
  const auto a = desk.post_event(R"({"weather": {"wind": {"speed_mps": 10}}})", 42.0);
  EXPECT_EQ(a.status, 202);
  EXPECT_EQ(a.body["json_path"], "/events/3");
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0]["t_s"], 42.0);  // checked as an event now
  const auto b = desk.post_event(R"({"t_s": 100, "radar_failure": {"radar": "r"}})", 42.0);
  EXPECT_EQ(b.body["json_path"], "/events/4");
  const auto taken = desk.take_events();
  ASSERT_EQ(taken.size(), 2u);
  EXPECT_FALSE(taken[0].event.contains("t_s"));  // the run loop gives it the step's time
  EXPECT_EQ(taken[1].event["t_s"], 100);
  EXPECT_TRUE(desk.take_events().empty());
}

TEST(InstructorDesk, RefusedEventsChangeNothing) {
  InstructorDesk desk(checks());
  const auto refused = desk.post_event(R"({"weather": {"wind": {"speed_mps": 99}}})", 1.0);
  EXPECT_EQ(refused.status, 400);
  EXPECT_EQ(refused.body["error"], "s.json: /events/3/weather/wind/speed_mps: too fast");
  EXPECT_EQ(desk.post_event("not json", 1.0).status, 400);
  EXPECT_EQ(desk.post_event(R"({"take_over": {"vessel": "v"}})", 1.0).status, 400);
  const auto past = desk.post_event(R"({"t_s": 5, "weather": {"wind": {}}})", 5.0);
  EXPECT_EQ(past.status, 400);
  EXPECT_NE(past.body["error"].get<std::string>().find("not after the run's time"),
            std::string::npos);
  EXPECT_TRUE(desk.take_events().empty());
  // The next accepted one still takes the first free number.
  EXPECT_EQ(desk.post_event(R"({"weather": {"wind": {}}})", 1.0).body["json_path"], "/events/3");
}

TEST(InstructorDesk, NewVesselsNeedALibraryTypeAndEdgesOfTheNet) {
  InstructorDesk desk(checks());
  const std::set<std::string> under_way{"web.0"};
  auto error_of = [&](const std::string& body) {
    const auto a = desk.post_vessel(body, under_way);
    EXPECT_EQ(a.status, 400) << body;
    return a.body.value("error", std::string());
  };
  EXPECT_NE(
      error_of(R"({"type": "liner", "from": "a", "to": "b"})")
          .find("unknown vessel type 'liner' (the vessel library's types: inland_motor_cargo, "
                "tug)"),
      std::string::npos);
  EXPECT_NE(error_of(R"({"type": "tug", "route": ["a", "x"]})").find("unknown edge 'x'"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"type": "tug", "route": ["a"], "from": "a", "to": "b"})").find("either"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"type": "tug", "from": "a"})").find("both"), std::string::npos);
  EXPECT_NE(error_of(R"({"type": "tug", "route": ["a"], "speed": 3})").find("unknown key 'speed'"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"type": "tug", "route": ["a"], "id": "web.0"})").find("is taken"),
            std::string::npos);
  const auto ok = desk.post_vessel(R"({"type": "tug", "from": "a", "to": "c"})", under_way);
  EXPECT_EQ(ok.status, 202);
  EXPECT_EQ(ok.body["id"], "web.0_");  // web.0 is under way
  const auto named =
      desk.post_vessel(R"({"type": "tug", "route": ["a", "b"], "id": "t1"})", under_way);
  EXPECT_EQ(named.body["id"], "t1");
  EXPECT_EQ(desk.post_vessel(R"({"type": "tug", "route": ["a"], "id": "t1"})", under_way).status,
            400);
  const auto taken = desk.take_vessels();
  ASSERT_EQ(taken.size(), 2u);
  EXPECT_EQ(taken[0].from, "a");
  EXPECT_EQ(taken[0].to, "c");
  EXPECT_EQ(taken[1].route, (std::vector<std::string>{"a", "b"}));
}

TEST(InstructorDesk, TheQueuesAreBounded) {
  InstructorDesk desk(checks(), 2);
  EXPECT_EQ(desk.post_event(R"({"weather": {"wind": {}}})", 0).status, 202);
  EXPECT_EQ(desk.post_event(R"({"weather": {"wind": {}}})", 0).status, 202);
  EXPECT_EQ(desk.post_event(R"({"weather": {"wind": {}}})", 0).status, 503);
  EXPECT_EQ(desk.post_vessel(R"({"type": "tug", "route": ["a"]})", {}).status, 202);
  EXPECT_EQ(desk.post_vessel(R"({"type": "tug", "route": ["a"]})", {}).status, 202);
  EXPECT_EQ(desk.post_vessel(R"({"type": "tug", "route": ["a"]})", {}).status, 503);
}

TEST(RunReplay, ShowsTheLatestLoggedTimeAtOrBeforeT) {
  const std::string file = ::testing::TempDir() + "replay_truth.csv";
  {
    std::ofstream out(file);
    out << "t_s,id,type,x_m,y_m,lat_deg,lon_deg,heading_deg,speed_mps,sog_mps,cog_deg,rot_degps,"
           "rudder_deg,rpm,cross_track_m,edge\n"
           "1.000,a,tug,0,0,52.10000000,4.10000000,10,1,1,10,0,0,100,0,e\n"
           "1.000,b,liner,0,0,52.20000000,4.20000000,20,2,2,20,0,0,100,0,e\n"
           "3.000,a,tug,0,0,52.30000000,4.30000000,30,3,3,30,0,0,100,0,e\n";
  }
  auto tug = std::make_shared<vessel::VesselType>();
  tug->name = "tug";
  tug->length_m = 30;
  const RunReplay replay(
      file, [&](const std::string& n) { return n == "tug" ? tug : nullptr; }, 1000.0);
  EXPECT_EQ(replay.times_s(), (std::vector<double>{1.0, 3.0}));
  EXPECT_EQ(replay.rows(), 3u);
  const LivePicture early = replay.at(0.0);  // before the first: the first
  EXPECT_EQ(early.t_s, 1.0);
  ASSERT_EQ(early.vessels.size(), 2u);
  EXPECT_EQ(early.vessels[1].lat_deg, 52.2);
  EXPECT_EQ(early.vessels[1].type->name, "liner");  // not in the library: a name without size
  EXPECT_EQ(early.vessels[0].type->length_m, 30);
  const LivePicture between = replay.at(2.9);
  EXPECT_EQ(between.t_s, 1.0);
  const LivePicture late = replay.at(3.0);
  EXPECT_EQ(late.t_s, 3.0);
  EXPECT_EQ(late.utc_s, 1003.0);
  ASSERT_EQ(late.vessels.size(), 1u);
  EXPECT_EQ(late.vessels[0].heading_deg, 30.0);
  std::remove(file.c_str());
}

TEST(RunReplay, RefusesATruthWithoutGeographicPositions) {
  const std::string file = ::testing::TempDir() + "replay_plain.csv";
  {
    std::ofstream out(file);
    out << "t_s,id,type,x_m,y_m,heading_deg,speed_mps,sog_mps,cog_deg,rot_degps,rudder_deg,rpm,"
           "cross_track_m,edge\n";
  }
  try {
    RunReplay(file, nullptr, 0.0);
    FAIL() << "accepted a truth without lat_deg";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no column lat_deg"), std::string::npos) << e.what();
  }
  std::remove(file.c_str());
}

}  // namespace
}  // namespace vw::web
