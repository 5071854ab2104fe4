// The hand-over rule: SUMO carries a vessel only while its next position stays within the
// tolerance of the model's bow.
#include "coupling/hand_over_rule.h"

#include <gtest/gtest.h>

namespace vw::coupling {
namespace {

// SUMO has the bow at the origin heading east (SUMO angle 90) at 5 m/s; steps of 1 s.
HandOverCase carried_east(double model_bow_x_m, double model_bow_y_m) {
  HandOverCase c;
  c.sumo = Placement{0.0, 0.0, 90.0, 5.0};
  c.bow_x_m = model_bow_x_m;
  c.bow_y_m = model_bow_y_m;
  c.step_s = 1.0;
  c.exact_required = false;
  return c;
}

HandOverSettings within_m(double tolerance_m) {
  HandOverSettings s;
  s.tolerance_m = tolerance_m;
  return s;
}

TEST(HandOverRule, SumoCarriesAVesselWhoseNextPositionItMatches) {
  EXPECT_FALSE(needs_hand_over(carried_east(5.0, 0.0), within_m(1.0)));
  EXPECT_FALSE(needs_hand_over(carried_east(5.6, 0.6), within_m(1.0)));
}

TEST(HandOverRule, AVesselStrayingBeyondTheToleranceIsHandedOver) {
  EXPECT_TRUE(needs_hand_over(carried_east(6.2, 0.0), within_m(1.0)));   // 1.2 m ahead
  EXPECT_TRUE(needs_hand_over(carried_east(5.0, -1.1), within_m(1.0)));  // to starboard
  EXPECT_TRUE(needs_hand_over(carried_east(0.0, 0.0), within_m(1.0)));   // stopped
  EXPECT_FALSE(needs_hand_over(carried_east(6.2, 0.0), within_m(2.0)));
}

TEST(HandOverRule, ExactCasesAreAlwaysHandedOver) {
  HandOverCase c = carried_east(5.0, 0.0);
  c.exact_required = true;
  EXPECT_TRUE(needs_hand_over(c, within_m(1.0)));
}

TEST(HandOverRule, SumoAnglesAreClockwiseFromNorth) {
  HandOverCase c = carried_east(0.0, 5.0);
  c.sumo.angle_deg = 0.0;  // north
  EXPECT_FALSE(needs_hand_over(c, within_m(1.0)));
  c.sumo.angle_deg = 180.0;  // south: 10 m off
  EXPECT_TRUE(needs_hand_over(c, within_m(1.0)));
}

}  // namespace
}  // namespace vw::coupling
