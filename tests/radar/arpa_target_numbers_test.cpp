// TTM target numbers: 1…99, unique among live tracks, kept by a track for its life, a freed
// number reused only after the numbers freed before it, none beyond 99 live tracks.
#include "radar/arpa_target_numbers.h"

#include <gtest/gtest.h>

#include <set>

using vw::radar::ArpaTargetNumbers;

TEST(ArpaTargetNumbers, LiveTracksGetDistinctNumbersWithinOneTo99) {
  ArpaTargetNumbers n;
  std::set<int> seen;
  for (int track = 100; track < 199; ++track) {  // 99 tracks, numbers 100…198 (mod 100 collide)
    const auto k = n.number_of(track);
    ASSERT_TRUE(k.has_value());
    EXPECT_GE(*k, 1);
    EXPECT_LE(*k, 99);
    EXPECT_TRUE(seen.insert(*k).second) << "number " << *k << " given twice";
  }
  EXPECT_FALSE(n.number_of(500).has_value());  // a 100th live track: none free
  EXPECT_EQ(n.refused(), 1u);
  EXPECT_EQ(n.number_of(150), n.number_of(150));  // a track keeps its number
}

TEST(ArpaTargetNumbers, FreedNumbersAreReusedOldestFreedFirst) {
  ArpaTargetNumbers n;
  for (int track = 1; track <= 99; ++track) n.number_of(track);
  const int a = *n.held_by(10), b = *n.held_by(20);
  n.release(10);
  n.release(20);
  EXPECT_FALSE(n.held_by(10).has_value());
  EXPECT_EQ(n.number_of(1000), a);
  EXPECT_EQ(n.number_of(1001), b);
  n.release(77);
  n.release(77);  // twice: harmless
  EXPECT_TRUE(n.number_of(1002).has_value());
  EXPECT_FALSE(n.number_of(1003).has_value());
}

TEST(ArpaTargetNumbers, ALostReportDoesNotTakeANumber) {
  ArpaTargetNumbers n;
  EXPECT_FALSE(n.held_by(5).has_value());
  EXPECT_EQ(*n.number_of(6), 1);
}
