#include <gtest/gtest.h>

#include "core/angles.h"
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

TEST(HelmParameterCheck, AnOrderMustBeTheWholeTextAsADecimalNumber) {
  const auto type = cargo();
  for (const char* bad : {"", " 20", "20 ", "0x10", "2.5x", "inf", "nan", "1e999"}) {
    EXPECT_TRUE(pilot::check_order(*type, "vw.rudder_deg", bad)) << "'" << bad << "'";
    // At the TraCI port, with the type and before the vessel is under way (only the number is
    // checked then): the same texts are refused, with the same text as any other non-number.
    const auto with_type = pilot::check_helm_parameter(type.get(), "vw.rudder_deg", bad);
    ASSERT_TRUE(with_type) << "'" << bad << "'";
    EXPECT_EQ(*with_type, *pilot::check_order(*type, "vw.rudder_deg", bad));
    EXPECT_NE(with_type->find("must be a number from -"), std::string::npos) << *with_type;
    const auto without_type = pilot::check_helm_parameter(nullptr, "vw.rudder_deg", bad);
    ASSERT_TRUE(without_type) << "'" << bad << "'";
    EXPECT_EQ(*without_type, std::string("vw.rudder_deg=") + bad + " rejected: must be a number");
  }
  for (const char* key :
       {"vw.rpm_s", "vw.rpm_p", "vw.heading_deg", "vw.speed_mps", "vw.timeout_s"}) {
    EXPECT_TRUE(pilot::check_helm_parameter(type.get(), key, "")) << key;
    EXPECT_TRUE(pilot::check_helm_parameter(nullptr, key, "")) << key;
  }
  // vw.control: "" is no mode, refused as "autopilot" is.
  EXPECT_EQ(pilot::check_helm_parameter(nullptr, "vw.control", "").value_or(""),
            "vw.control= rejected: must be external or pilot");
  EXPECT_EQ(pilot::check_helm_parameter(nullptr, "vw.control", "autopilot").value_or(""),
            "vw.control=autopilot rejected: must be external or pilot");
  EXPECT_FALSE(pilot::check_order(*type, "vw.rudder_deg", "+4"));
  EXPECT_FALSE(pilot::check_order(*type, "vw.rudder_deg", "-3"));
  EXPECT_FALSE(pilot::check_order(*type, "vw.timeout_s", "1e1"));
}

TEST(ExternalHelm, ARefusedOrderLeavesTheLastOneInForce) {
  const auto type = cargo();
  vessel::VesselState state;
  pilot::ExternalHelm helm(*type);
  helm.take_over(state, 0.0);
  ASSERT_FALSE(helm.apply("vw.rudder_deg", "10", 1.0));
  const pilot::RoutePilot route_pilot(*type);
  const double ordered_rad = helm.orders(route_pilot, state, 0.0).rudder_rad;
  EXPECT_DOUBLE_EQ(ordered_rad, core::deg_to_rad(10.0));
  for (const char* bad : {" 20", "0x10", ""}) {
    const auto error = helm.apply("vw.rudder_deg", bad, 2.0);
    ASSERT_TRUE(error) << "'" << bad << "'";
    EXPECT_NE(error->find(std::string("vw.rudder_deg=") + bad + " rejected"), std::string::npos);
    EXPECT_EQ(helm.orders(route_pilot, state, 0.0).rudder_rad, ordered_rad) << "'" << bad << "'";
  }
}

// The heading set point is from true north; the model's heading is grid. Where true north lies
// at grid bearing γ, a vessel on grid heading X + γ is on true heading X: no rudder.
TEST(ExternalHelm, TheHeadingSetPointIsTrue) {
  const auto type = cargo();
  const pilot::RoutePilot route_pilot(*type);
  vessel::VesselState state;
  state.speed_mps = 3.0;
  pilot::ExternalHelm helm(*type);
  helm.take_over(state, 0.0);
  ASSERT_FALSE(helm.apply("vw.heading_deg", "90", 0.0));
  const double gamma_rad = core::deg_to_rad(1.9);  // the demo river
  state.heading_rad = core::deg_to_rad(90.0) + gamma_rad;
  EXPECT_NEAR(helm.orders(route_pilot, state, gamma_rad).rudder_rad, 0.0, 1e-12);
  // On grid heading 090 the vessel heads 1.9° port of its true set point: starboard rudder.
  state.heading_rad = core::deg_to_rad(90.0);
  const double rudder_rad = helm.orders(route_pilot, state, gamma_rad).rudder_rad;
  EXPECT_GT(rudder_rad, 0.0);
  EXPECT_NEAR(rudder_rad, route_pilot.rudder_order_rad(gamma_rad, 0.0, 3.0), 1e-12);
  // Without a projection (γ = 0) grid and true coincide.
  EXPECT_NEAR(helm.orders(route_pilot, state, 0.0).rudder_rad, 0.0, 1e-12);
}
