// The VHF data link: radio horizon, collisions and capture at one receiver, and a running AIS
// system that loses messages when the channel is overloaded or stations are hidden from each
// other — and none when it is lightly loaded.
#include "ais/ais_vdl.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ais/ais_system.h"
#include "ais_test_util.h"

using namespace vw::ais;

TEST(AisVdl, RadioHorizon) {
  EXPECT_NEAR(radio_horizon_m(4.0, 9.0), 4120.0 * 5.0, 1e-9);
  EXPECT_NEAR(radio_horizon_m(0.0, 100.0), 41200.0, 1e-9);
  ReceiverSite rx{0, 0, 25.0, 15000.0, -1};
  EXPECT_NEAR(reception_range_m(4.0, rx), 15000.0, 1e-9);  // capped by the max range
  rx.max_range_m = 1e6;
  EXPECT_NEAR(reception_range_m(4.0, rx), 4120.0 * 7.0, 1e-9);
}

TEST(AisVdl, SlotTiming) {
  EXPECT_NEAR(kSlot_s * kSlotsPerFrame, 60.0, 1e-12);
  const double minute = 1781078400.0;  // a UTC minute boundary
  EXPECT_EQ(slot_number(slot_at(minute)), 0);
  EXPECT_EQ(slot_number(slot_at(minute + 30.0)), 1125);
  EXPECT_EQ(slot_number(slot_at(minute + 59.99)), 2249);
  EXPECT_EQ(slots_for_payload_bits(168), 1);
  EXPECT_EQ(slots_for_payload_bits(424), 2);
}

namespace {
AirTransmission tx(std::int64_t slot, int channel, int station, double x_m,
                   double power_dbm = 41.0) {
  AirTransmission t;
  t.slot = slot;
  t.channel = channel;
  t.station = station;
  t.x_m = x_m;
  t.antenna_height_m = 10.0;
  t.power_dbm = power_dbm;
  return t;
}
}  // namespace

TEST(AisVdl, OverlapDestroysBothWithoutCapture) {
  const ReceiverSite rx{0, 0, 30.0, 74000.0, -1};
  const std::vector<AirTransmission> burst{tx(100, 0, 1, 5000), tx(100, 0, 2, -5000),
                                           tx(100, 1, 3, 6000)};
  ReceptionCounters c;
  const auto got = receive(burst, 0, burst.size(), rx, std::nullopt, c);
  ASSERT_EQ(got.size(), 1u);  // only the one on the other channel
  EXPECT_EQ(got[0], 2u);
  EXPECT_EQ(c.lost_collision, 2u);
}

TEST(AisVdl, CaptureKeepsTheMuchStrongerSignal) {
  const ReceiverSite rx{0, 0, 30.0, 74000.0, -1};
  // 1 km and 20 km: 26 dB apart; 1 km and 2 km: 6 dB apart.
  std::vector<AirTransmission> burst{tx(100, 0, 1, 1000), tx(100, 0, 2, 20000)};
  ReceptionCounters c;
  auto got = receive(burst, 0, 2, rx, 10.0, c);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], 0u);
  EXPECT_EQ(c.captured, 1u);
  burst[1].x_m = 2000;
  ReceptionCounters c2;
  EXPECT_TRUE(receive(burst, 0, 2, rx, 10.0, c2).empty());
  EXPECT_EQ(c2.lost_collision, 2u);
  // A two-slot message is hit by a burst in its second slot.
  std::vector<AirTransmission> longer{tx(100, 0, 1, 3000), tx(101, 0, 2, 3000)};
  longer[0].length_slots = 2;
  ReceptionCounters c3;
  EXPECT_TRUE(receive(longer, 0, 2, rx, 10.0, c3).empty());
}

TEST(AisVdl, OutOfRangeNeitherReceivedNorInterfering) {
  const ReceiverSite rx{0, 0, 16.0, 74000.0, -1};  // horizon to a 9 m antenna: 4120·7 = 28.8 km
  std::vector<AirTransmission> burst{tx(100, 0, 1, 28000), tx(100, 0, 2, -29500)};
  burst[0].antenna_height_m = burst[1].antenna_height_m = 9.0;
  ReceptionCounters c;
  const auto got = receive(burst, 0, 2, rx, std::nullopt, c);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], 0u);
  EXPECT_EQ(c.out_of_range, 1u);
}

namespace {

struct LoadResult {
  std::uint64_t received = 0, lost = 0, out_of_range = 0;
};

// n vessels on a line through the station's area, all at the same speed; returns the
// station's counters after `duration_s`.
LoadResult run_load(const std::vector<std::pair<double, double>>& positions, double speed_kn,
                    double rot_degps, double station_height_m, double duration_s,
                    double max_range_km = 74.0) {
  const std::string dir = test::temp_dir("load");
  AisConfig config;
  ShoreStationConfig st;
  st.name = "vts";
  st.has_ais = true;
  st.antenna_height_m = station_height_m;
  st.max_range_km = max_range_km;
  st.position = test::demo_georeference().to_geo({2500.0, 8000.0});
  st.output.udp = false;
  st.output.log_file = "";
  config.stations.push_back(st);
  AisSystem system(config, {"test.json", dir, 11, &test::demo_georeference()});
  test::FakeTraffic traffic;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    traffic.add("v" + std::to_string(i), positions[i].first, positions[i].second, 0.0,
                vw::core::kn_to_mps(speed_kn), rot_degps);
  }
  for (double t = 0; t < duration_s; t += 1.0) system.on_step(traffic.view(t));
  system.finish();
  const auto m = system.metrics()["receivers"]["vts"];
  std::printf("  %zu vessels: %s\n", positions.size(), m.dump().c_str());
  return {m["received"].get<std::uint64_t>(), m["lost_collision"].get<std::uint64_t>(),
          m["out_of_range"].get<std::uint64_t>()};
}

std::vector<std::pair<double, double>> cluster(int n, double cx, double cy, double spacing_m) {
  std::vector<std::pair<double, double>> p;
  const int side = static_cast<int>(std::ceil(std::sqrt(n)));
  for (int i = 0; i < n; ++i)
    p.emplace_back(cx + (i % side) * spacing_m, cy + (i / side) * spacing_m);
  return p;
}

}  // namespace

TEST(AisVdl, LightLoadLosesNothing) {
  const auto r = run_load(cluster(30, 2000, 7000, 150), 8.0, 0.0, 30.0, 300.0);
  EXPECT_GT(r.received, 30u * 25u);
  EXPECT_EQ(r.lost, 0u);
}

TEST(AisVdl, OverloadedChannelLosesMessages) {
  // 400 turning vessels within 3 km report every 3⅓ s: 120 reports/s for 75 slots/s.
  const auto r = run_load(cluster(400, 1000, 6500, 150), 8.0, 0.5, 30.0, 90.0);
  EXPECT_GT(r.lost, r.received / 10) << "received " << r.received;
  EXPECT_GT(r.received, 1000u);
}

TEST(AisVdl, HiddenStationsCollideAtTheShoreStation) {
  // Two groups 50 km apart cannot hear each other (ship horizon 4120·2·√8 m = 23 km) but a
  // 100-m mast between them hears both: their independent slot choices collide there.
  auto a = cluster(60, 2500 - 25000, 8000, 200);
  const auto b = cluster(60, 2500 + 25000, 8000, 200);
  a.insert(a.end(), b.begin(), b.end());
  const auto hidden = run_load(a, 8.0, 0.0, 100.0, 300.0);
  EXPECT_GT(hidden.lost, 20u);
  EXPECT_LT(hidden.lost, hidden.received);
}

TEST(AisVdl, RangeLimitedByHorizonAndMaximum) {
  // Station mast 10 m, ship antennas 8 m: horizon 4120·(√10 + √8) = 24.7 km.
  const auto near_far =
      run_load({{2500, 8000 + 20000}, {2500, 8000 - 30000}}, 8.0, 0.0, 10.0, 120.0);
  EXPECT_GT(near_far.received, 8u);
  EXPECT_LE(near_far.received, 14u);     // one vessel's reports only
  EXPECT_GE(near_far.out_of_range, 8u);  // the other's
  // A 5-km receiver limit cuts the 20-km vessel too.
  const auto capped =
      run_load({{2500, 8000 + 20000}, {2500, 8000 + 3000}}, 8.0, 0.0, 10.0, 120.0, 5.0);
  EXPECT_LE(capped.received, 14u);
  EXPECT_GE(capped.out_of_range, 8u);
}
