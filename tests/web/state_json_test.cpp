// The state's JSON, written directly as text (web/state_json.h): it reads back as the document
// of the documented keys with every number as the same double, strings escaped, and what is not
// a number as null.
#include "web/state_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "vessel/vessel_library.h"

namespace vw::web {
namespace {

LivePicture picture_with_awkward_values() {
  vessel::VesselLibrary library;
  library.add_directory(vessel::default_vessel_library_directory());
  LivePicture p;
  p.t_s = 12.0;
  p.utc_s = 1.7e9 + 0.1;
  p.paused = true;
  p.factor = 0.5;
  LiveVessel a;
  a.id = "quote\"back\\slash\ttab\x01";
  a.type = library.find("tug");
  a.lat_deg = 38.97812345678912;
  a.lon_deg = -76.123456789012345;
  a.heading_deg = 359.99999999999994;
  a.speed_mps = 1e-300;
  a.sog_mps = 5.0;
  a.cog_deg = 0.1 + 0.2;
  a.rot_degps = -0.0;
  a.rudder_deg = 1e21;
  a.rpm = 123456789.125;
  a.control = "external";
  p.vessels.push_back(a);
  LiveVessel b;  // no type: empty name, no size
  b.id = "b";
  b.lat_deg = std::numeric_limits<double>::quiet_NaN();
  b.lon_deg = std::numeric_limits<double>::infinity();
  b.control = "pilot";
  p.vessels.push_back(b);
  return p;
}

TEST(StateJson, ReadsBackAsTheDocumentedKeysWithTheSameNumbers) {
  const LivePicture p = picture_with_awkward_values();
  const nlohmann::json j = nlohmann::json::parse(state_json(p));
  EXPECT_EQ(j["t_s"].get<double>(), p.t_s);
  EXPECT_EQ(j["utc_s"].get<double>(), p.utc_s);
  EXPECT_EQ(j["paused"], true);
  EXPECT_EQ(j["factor"].get<double>(), 0.5);
  ASSERT_EQ(j["vessels"].size(), 2u);
  const nlohmann::json& a = j["vessels"][0];
  const LiveVessel& v = p.vessels[0];
  EXPECT_EQ(a.size(), 14u);
  EXPECT_EQ(a["id"], v.id);
  EXPECT_EQ(a["type"], "tug");
  EXPECT_EQ(a["control"], "external");
  // Bit for bit: the shortest text of a double reads back as that double.
  EXPECT_EQ(a["lat_deg"].get<double>(), v.lat_deg);
  EXPECT_EQ(a["lon_deg"].get<double>(), v.lon_deg);
  EXPECT_EQ(a["heading_deg"].get<double>(), v.heading_deg);
  EXPECT_EQ(a["speed_mps"].get<double>(), v.speed_mps);
  EXPECT_EQ(a["cog_deg"].get<double>(), v.cog_deg);
  EXPECT_EQ(a["rudder_deg"].get<double>(), v.rudder_deg);
  EXPECT_EQ(a["rpm"].get<double>(), v.rpm);
  EXPECT_TRUE(std::signbit(a["rot_degps"].get<double>()));
  EXPECT_EQ(a["length_m"].get<double>(), v.type->length_m);
  EXPECT_EQ(a["beam_m"].get<double>(), v.type->beam_m);
  // Whole numbers stay floats for typed readers, as before.
  EXPECT_TRUE(a["sog_mps"].is_number_float());
  EXPECT_TRUE(j["t_s"].is_number_float());
  const nlohmann::json& b = j["vessels"][1];
  EXPECT_EQ(b["type"], "");
  EXPECT_EQ(b["length_m"].get<double>(), 0.0);
  EXPECT_TRUE(b["lat_deg"].is_null());
  EXPECT_TRUE(b["lon_deg"].is_null());
}

TEST(StateJson, AnEmptyPictureHasNoVessels) {
  const nlohmann::json j = nlohmann::json::parse(state_json(LivePicture{}));
  EXPECT_TRUE(j["vessels"].is_array());
  EXPECT_TRUE(j["vessels"].empty());
  EXPECT_EQ(j["paused"], false);
}

}  // namespace
}  // namespace vw::web
