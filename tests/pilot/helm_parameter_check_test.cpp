#include <gtest/gtest.h>

#include "pilot/external_helm.h"
#include "pilot/helm_parameter_gate.h"
#include "vessel/vessel_library.h"

using namespace vw;

namespace {
std::shared_ptr<const vessel::VesselType> cargo() {
  vessel::VesselLibrary library;
  library.add_directory(vessel::default_vessel_library_directory());
  return library.find("inland_motor_cargo");
}
}  // namespace

TEST(HelmParameterCheck, OrdersAreCheckedAgainstTheType) {
  const auto type = cargo();
  EXPECT_FALSE(pilot::check_helm_parameter(type.get(), "vw.rudder_deg", "20"));
  const auto error = pilot::check_helm_parameter(type.get(), "vw.rudder_deg", "500");
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("vw.rudder_deg=500"), std::string::npos);
  EXPECT_TRUE(pilot::check_helm_parameter(type.get(), "vw.rpm_s", "-1e9"));
  EXPECT_TRUE(pilot::check_helm_parameter(type.get(), "vw.heading_deg", "360"));
}

TEST(HelmParameterCheck, KeysAndModes) {
  EXPECT_FALSE(pilot::check_helm_parameter(nullptr, "vw.control", "external"));
  EXPECT_FALSE(pilot::check_helm_parameter(nullptr, "vw.control", "pilot"));
  EXPECT_TRUE(pilot::check_helm_parameter(nullptr, "vw.control", "autopilot"));
  // Not under way yet: only that an order is a number.
  EXPECT_FALSE(pilot::check_helm_parameter(nullptr, "vw.rudder_deg", "500"));
  EXPECT_TRUE(pilot::check_helm_parameter(nullptr, "vw.rudder_deg", "hard a-port"));
  const auto misspelt = pilot::check_helm_parameter(nullptr, "vw.ruder_deg", "10");
  ASSERT_TRUE(misspelt);
  EXPECT_NE(misspelt->find("unknown key vw.ruder_deg"), std::string::npos);
  EXPECT_NE(misspelt->find("vw.rudder_deg"), std::string::npos);  // names the right keys
  EXPECT_TRUE(pilot::check_helm_parameter(nullptr, "vw.error", "x"));
  EXPECT_FALSE(pilot::check_helm_parameter(nullptr, "vw.error", ""));  // clearing is allowed
}

TEST(HelmParameterGate, UsesTheTypeWhileTheVesselIsUnderWayAndCountsRefusals) {
  pilot::HelmParameterGate gate;
  EXPECT_FALSE(gate.check("v1", "vw.rudder_deg", "500"));  // unknown vessel: a number is enough
  gate.vessel_entered("v1", cargo());
  EXPECT_TRUE(gate.check("v1", "vw.rudder_deg", "500"));
  gate.vessel_left("v1");
  EXPECT_FALSE(gate.check("v1", "vw.rudder_deg", "500"));
  EXPECT_EQ(gate.refused(), 1);
}
