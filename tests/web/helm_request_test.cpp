#include "web/helm_request.h"

#include <gtest/gtest.h>

#include "pilot/external_helm.h"
#include "vessel/vessel_library.h"

namespace vw::web {
namespace {

vessel::VesselType library_type(const std::string& name) {
  vessel::VesselLibrary library;
  library.add_directory(vessel::default_vessel_library_directory());
  return *library.find(name);
}

TEST(HelmRequest, TakesTheTraciKeysWithoutPrefixControlFirst) {
  const auto type = library_type("inland_motor_cargo");
  const auto r = parse_helm_request(R"({"rudder_deg": 20, "control": "external"})", type);
  ASSERT_FALSE(r.error) << *r.error;
  ASSERT_EQ(r.parameters.size(), 2u);
  EXPECT_EQ(r.parameters[0], std::make_pair(std::string("vw.control"), std::string("external")));
  EXPECT_EQ(r.parameters[1], std::make_pair(std::string("vw.rudder_deg"), std::string("20")));
}

TEST(HelmRequest, OutOfRangeGivesTheTraciPortsText) {
  const auto type = library_type("inland_motor_cargo");
  const auto r = parse_helm_request(R"({"control": "external", "rudder_deg": 99})", type);
  ASSERT_TRUE(r.error);
  EXPECT_EQ(*r.error, *pilot::check_helm_parameter(&type, "vw.rudder_deg", "99"));
  EXPECT_TRUE(r.parameters.empty());  // nothing of a refused request is applied
}

TEST(HelmRequest, RefusesWhatIsNotAnOrder) {
  const auto type = library_type("tug");
  for (const char* body : {"", "[]", "{}", "not json", R"({"rudder": 5})", R"({"rot_degps": 1})",
                           R"({"rudder_deg": [1]})", R"({"control": "steer"})"}) {
    EXPECT_TRUE(parse_helm_request(body, type).error) << body;
  }
  const auto r = parse_helm_request(R"({"heading_deg": "90.5", "speed_mps": 2})", type);
  EXPECT_FALSE(r.error) << *r.error;
}

}  // namespace
}  // namespace vw::web
