// The give-way manoeuvre in open water: the predicted track of a course alteration to
// starboard, the choice of offset and speed against the vessels around, the ramped offset.
#include "traffic/course_alteration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "seen_hull_at.h"

using namespace vw;

namespace {

using fleet_test::seen_hull_at;

// Northwards from (0, 0) on its route's centre line.
traffic::OwnTrack northwards(double speed_mps) {
  return {0.0, 0.0, 0.0, 0.0, speed_mps, speed_mps, 0.0};
}

}  // namespace

TEST(ManoeuvreApproach, OnTheTrackItIsTheStraightClosestApproach) {
  const auto other = seen_hull_at(1000, 1200, 270, 5);
  const auto straight = traffic::closest_approach(seen_hull_at(0, 0, 0, 5), other);
  const auto kept = traffic::manoeuvre_approach(northwards(5), 0.0, 5.0, other, 480.0);
  EXPECT_NEAR(kept.distance_m, straight.distance_m, 1e-6);
  EXPECT_NEAR(kept.time_s, straight.time_s, 1e-6);
  // Only within the look-ahead: the approach at 240 s lies beyond 100 s.
  EXPECT_GT(traffic::manoeuvre_approach(northwards(5), 0.0, 5.0, other, 100.0).distance_m,
            straight.distance_m + 100.0);
}

TEST(ManoeuvreApproach, AnOffsetToStarboardPassesAsternOfAVesselFromStarboard) {
  // b from the east, westwards: both at (0, 1000) after 200 s.
  const auto b = seen_hull_at(1000, 1000, 270, 5);
  EXPECT_LT(traffic::manoeuvre_approach(northwards(5), 0.0, 5.0, b, 480.0).distance_m, 1.0);
  const auto altered = traffic::manoeuvre_approach(northwards(5), 400.0, 5.0, b, 480.0);
  // Shifting the track 400 m east at equal speeds opens the pass to about 400/sqrt(2) m (the
  // delay and the slower progress while moving across change it a little); more offset, more.
  EXPECT_GT(altered.distance_m, 200.0);
  EXPECT_LT(traffic::manoeuvre_approach(northwards(5), 200.0, 5.0, b, 480.0).distance_m,
            altered.distance_m);
}

TEST(ChooseManoeuvre, AltersCourseAtFullSpeedWhenThereIsSeaRoom) {
  const auto b = seen_hull_at(1500, 1500, 270, 5);
  const double safe_m = 250.0, planned_m = traffic::AlterationSettings{}.planning_margin * safe_m;
  const auto m = traffic::choose_manoeuvre(northwards(5), 0.0, 1000.0,
                                           {{b, safe_m, true, false, std::nullopt}}, 480.0);
  ASSERT_TRUE(m.clears);
  EXPECT_EQ(m.speed_mps, 5.0);
  EXPECT_GT(m.track_offset_m, 0.0);
  EXPECT_GE(traffic::manoeuvre_approach(northwards(5), m.track_offset_m, 5.0, b, 480.0).distance_m,
            planned_m);
  // The smallest offset of the list that clears: 50 m less does not.
  EXPECT_LT(
      traffic::manoeuvre_approach(northwards(5), m.track_offset_m - 50.0, 5.0, b, 480.0).distance_m,
      planned_m);
}

TEST(ChooseManoeuvre, SlowsDownWhereTheLaneLeavesNoRoom) {
  const auto b = seen_hull_at(1500, 1500, 270, 5);
  const auto m = traffic::choose_manoeuvre(northwards(5), 0.0, 20.0,
                                           {{b, 250.0, true, false, std::nullopt}}, 480.0);
  ASSERT_TRUE(m.clears);
  EXPECT_LT(m.speed_mps, 5.0);
}

TEST(ChooseManoeuvre, DoesNotRunIntoAnotherVesselToClearTheFirst) {
  const auto b = seen_hull_at(1500, 1500, 270, 5);
  const auto alone = traffic::choose_manoeuvre(northwards(5), 0.0, 1000.0,
                                               {{b, 250.0, true, false, std::nullopt}}, 480.0);
  ASSERT_TRUE(alone.clears);
  // c lies stopped on the track that clears b (and well clear of the own track).
  const auto c = seen_hull_at(alone.track_offset_m, 1500, 270, 0.0);
  ASSERT_GT(traffic::manoeuvre_approach(northwards(5), 0.0, 5.0, c, 480.0).distance_m, 250.0);
  const auto m = traffic::choose_manoeuvre(
      northwards(5), 0.0, 1000.0,
      {{b, 250.0, true, false, std::nullopt}, {c, 250.0, false, false, std::nullopt}}, 480.0);
  ASSERT_TRUE(m.clears);
  EXPECT_NE(m.track_offset_m, alone.track_offset_m);
  EXPECT_GE(traffic::manoeuvre_approach(northwards(5), m.track_offset_m, m.speed_mps, c, 480.0)
                .distance_m,
            250.0);
}

TEST(ChooseManoeuvre, ComesBackTowardsItsTrackWhenNoOffsetFartherOutClears) {
  // Own 500 m to starboard of its track (an earlier alteration), at most 600 m allowed; c lies
  // stopped 1000 m ahead on that offset track: no offset from 500 m outwards clears it.
  traffic::OwnTrack own = northwards(5);
  own.lateral_m = 500.0;
  const auto c = seen_hull_at(0, 1000, 270, 0.0);
  const std::vector<traffic::OtherVessel> others{{c, 250.0, true, false, std::nullopt}};
  const auto held = traffic::choose_manoeuvre(own, 500.0, 600.0, others, 480.0);
  EXPECT_GE(held.track_offset_m, 500.0);
  EXPECT_FALSE(held.clears && held.speed_mps == 5.0);  // only by slowing down, if at all
  // Allowed back towards the track: it clears at full speed nearer the track.
  const auto back = traffic::choose_manoeuvre(own, 500.0, 600.0, others, 480.0, {}, 0.0);
  ASSERT_TRUE(back.clears);
  EXPECT_EQ(back.speed_mps, 5.0);
  EXPECT_LT(back.track_offset_m, 500.0);
  EXPECT_GE(traffic::manoeuvre_approach(own, back.track_offset_m, 5.0, c, 480.0).distance_m,
            traffic::AlterationSettings{}.planning_margin * 250.0);
}

TEST(ChooseManoeuvre, AVesselOnItsWayBackKeepsGoingBackWhileThatClears) {
  // Own 500 m to starboard of its track (centre line x = 0), on its way back to 400 m; c lies
  // stopped 1000 m ahead at x = 450, to be kept 60 m off (50 m x the planning margin): the
  // offsets 400-500 m do not clear it, 350 m (going on back) and 550 m (out again) do.
  traffic::OwnTrack own = northwards(5);
  own.x_m = 500.0;
  own.lateral_m = 500.0;
  const auto c = seen_hull_at(450, 1000, 270, 0.0);
  const std::vector<traffic::OtherVessel> others{{c, 50.0, true, false, std::nullopt}};
  const auto m = traffic::choose_manoeuvre(own, 400.0, 1000.0, others, 480.0, {}, 0.0);
  ASSERT_TRUE(m.clears);
  EXPECT_EQ(m.speed_mps, 5.0);
  EXPECT_EQ(m.track_offset_m, 350.0);  // not a swing back out to 550 m
}

TEST(ManoeuvreApproach, ASpeedReductionTakesEffectAfterTheSpeedLag) {
  // b from the east: slowing to 2.5 m/s at once keeps 1000 m north of the crossing point ...
  const auto b = seen_hull_at(1000, 1000, 270, 5);
  traffic::OwnTrack own = northwards(5);
  const double at_once_m = traffic::manoeuvre_approach(own, 0.0, 2.5, b, 480.0).distance_m;
  // ... with a lag of 60 s the hull covers 150 m more at first: it passes closer.
  own.speed_lag_s = 60.0;
  const double lagged_m = traffic::manoeuvre_approach(own, 0.0, 2.5, b, 480.0).distance_m;
  EXPECT_LT(lagged_m, at_once_m - 50.0);
}

TEST(ManoeuvreApproach, AHullAlreadyMovingAcrossKeepsMovingAcross) {
  // Heading 30 degrees to starboard of its northward track, on its way to a 500 m offset: after
  // 20 s at 5 m/s it is 50 m east and 86.6 m north. Predicted on the route's course for the turn
  // delay it would pass that point 50 m off.
  traffic::OwnTrack own = northwards(5);
  own.heading_off_track_rad = M_PI / 6.0;
  const auto buoy = seen_hull_at(50.0, 86.6, 0, 0);
  EXPECT_LT(traffic::manoeuvre_approach(own, 500.0, 5.0, buoy, 480.0).distance_m, 5.0);
  // Turning away from its offset (heading to port, offset to starboard) it keeps that heading
  // for the turn delay first: 50 m west of the track after 20 s.
  own.heading_off_track_rad = -M_PI / 6.0;
  EXPECT_LT(traffic::manoeuvre_approach(own, 500.0, 5.0, seen_hull_at(-50.0, 86.6, 0, 0), 480.0)
                .distance_m,
            5.0);
}

TEST(PredictedPass, TheOtherIsPredictedOnItsManoeuvreInHand) {
  // b comes from the east onto the own track: on its velocity both reach (0, 1000) together ...
  const auto b = seen_hull_at(1000, 1000, 270, 5);
  traffic::OtherVessel other{b, 250.0, true, false, std::nullopt};
  EXPECT_LT(traffic::predicted_pass(northwards(5), 0.0, 5.0, other, 480.0).cpa.distance_m, 1.0);
  // ... but it has stopped (speed 0 ordered, no lag): it waits 1000 m east of the crossing.
  const traffic::OwnTrack b_track{1000.0, 1000.0, 1.5 * M_PI, 0.0, 5.0, 5.0, 0.0};
  other.plan = traffic::PlannedTrack{b_track, 0.0, 0.0};
  EXPECT_NEAR(traffic::predicted_pass(northwards(5), 0.0, 5.0, other, 480.0).cpa.distance_m, 1000.0,
              1.0);
}

TEST(ChooseManoeuvre, PassingAheadOfTheStandOnVesselNeedsTheLargerMargin) {
  // b from starboard: on the own track and speed the own vessel passes ahead of it, 354 m off,
  // more than the planning margin (1.2 x 250 m) asks but less than the crossing-ahead one.
  const auto b = seen_hull_at(1500, 1000, 270, 5);
  const traffic::AlterationSettings s;
  const double safe_m = 250.0;
  const traffic::OtherVessel plain{b, safe_m, true, false, std::nullopt};
  const auto straight = traffic::predicted_pass(northwards(5), 0.0, 5.0, plain, 480.0);
  ASSERT_GT(straight.own_ahead_m, 0.0);
  ASSERT_GT(straight.cpa.distance_m, s.planning_margin * safe_m);
  ASSERT_LT(straight.cpa.distance_m, s.crossing_ahead_margin * safe_m);
  const auto m = traffic::choose_manoeuvre(northwards(5), 0.0, 1000.0, {plain}, 480.0);
  EXPECT_EQ(m.track_offset_m, 0.0);
  EXPECT_EQ(m.speed_mps, 5.0);
  // Given way to in a crossing: the manoeuvre passes astern, or ahead with the larger margin.
  const traffic::OtherVessel stand_on{b, safe_m, true, true, std::nullopt};
  const auto chosen = traffic::choose_manoeuvre(northwards(5), 0.0, 1000.0, {stand_on}, 480.0);
  ASSERT_TRUE(chosen.clears);
  const auto pass = traffic::predicted_pass(northwards(5), chosen.track_offset_m, chosen.speed_mps,
                                            stand_on, 480.0);
  EXPECT_GE(pass.cpa.distance_m,
            (pass.own_ahead_m > 0.0 ? s.crossing_ahead_margin : s.planning_margin) * safe_m);
}

TEST(WayBack, OntoTheTrackOnlyWhereTheWayBackKeepsClear) {
  // Own 600 m to starboard of its track (centre line x = 0), its encounters over; c lies stopped
  // at x = 300, 600 m ahead, to be kept 240 m off: the way back to the track runs through it.
  traffic::OwnTrack own = northwards(5);
  own.x_m = 600.0;
  own.lateral_m = 600.0;
  const auto c = seen_hull_at(300, 600, 0, 0.0);
  const std::vector<traffic::OtherVessel> others{{c, 240.0, false, false, std::nullopt}};
  // The offset nearest the track that passes c far enough: 550 m (250 m off; 500 m: 200 m).
  EXPECT_EQ(traffic::way_back_offset_m(own, others, 480.0), 550.0);
  // Nobody around, or c beyond the look-ahead: straight back onto the track.
  EXPECT_EQ(traffic::way_back_offset_m(own, {}, 480.0), 0.0);
  const std::vector<traffic::OtherVessel> far{
      {seen_hull_at(300, 5000, 0, 0.0), 250.0, false, false, std::nullopt}};
  EXPECT_EQ(traffic::way_back_offset_m(own, far, 480.0), 0.0);
}

TEST(RampedOffset, MovesAtTheAlterationAngleWithoutOvershooting) {
  const double step_m = 10.0 * std::sin(30.0 * M_PI / 180.0);
  EXPECT_NEAR(traffic::ramped_offset_m(0.0, 300.0, 10.0, 1.0), step_m, 1e-9);
  EXPECT_NEAR(traffic::ramped_offset_m(300.0, 0.0, 10.0, 1.0), 300.0 - step_m, 1e-9);
  EXPECT_EQ(traffic::ramped_offset_m(298.0, 300.0, 10.0, 1.0), 300.0);
  EXPECT_EQ(traffic::ramped_offset_m(0.0, 300.0, 0.0, 1.0), 0.0);  // stopped: stays
}

TEST(MaxOffset, OpenWaterBeyondTheLaneElseWithinIt) {
  EXPECT_EQ(traffic::max_offset_m(300.0, 23.0, 5.0), traffic::AlterationSettings{}.max_offset_m);
  EXPECT_NEAR(traffic::max_offset_m(120.0, 20.0, 5.0), 60.0 - 5.0 - 10.0, 1e-9);
  EXPECT_EQ(traffic::max_offset_m(20.0, 20.0, 5.0), 0.0);
}
