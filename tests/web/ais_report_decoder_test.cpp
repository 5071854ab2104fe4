// The web station reads back the payloads the run's AIS encoders write: every field the AIS
// picture shows, as the encoder rounded it, and nothing for "not available" fields.
#include "web/ais_report_decoder.h"

#include <gtest/gtest.h>

#include "protocols/ais_messages.h"

namespace vw::web {
namespace {

namespace pa = protocols::ais;

TEST(AisReportDecoder, ReadsBackAClassAPositionReport) {
  pa::PositionReportA m;
  m.message_type = 1;
  m.mmsi = 211512340;
  m.nav_status = pa::NavStatus::kMoored;
  m.sog_kn = 12.34;
  m.position = core::GeoPoint{38.987654, -76.425871};
  m.cog_deg = 271.26;
  m.heading_deg = 270.4;
  const auto r = decode_ais_report(pa::encode_position_report_a(m));
  ASSERT_TRUE(r);
  EXPECT_EQ(r->mmsi, 211512340u);
  EXPECT_EQ(r->transponder_class, 'A');
  EXPECT_EQ(r->nav_status, 5);
  EXPECT_NEAR(*r->lat_deg, 38.987654, 1.0 / 600000.0);
  EXPECT_NEAR(*r->lon_deg, -76.425871, 1.0 / 600000.0);
  EXPECT_DOUBLE_EQ(*r->sog_kn, 12.3);
  EXPECT_DOUBLE_EQ(*r->cog_deg, 271.3);
  EXPECT_DOUBLE_EQ(*r->heading_deg, 270.0);
}

TEST(AisReportDecoder, NotAvailableStaysEmpty) {
  pa::PositionReportA m;
  m.message_type = 3;
  m.mmsi = 211512341;
  const auto r = decode_ais_report(pa::encode_position_report_a(m));
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->lat_deg);
  EXPECT_FALSE(r->sog_kn);
  EXPECT_FALSE(r->cog_deg);
  EXPECT_FALSE(r->heading_deg);
}

TEST(AisReportDecoder, ReadsClassBAndNames) {
  pa::ClassBPositionReport b;
  b.mmsi = 211512342;
  b.sog_kn = 5.0;
  b.position = core::GeoPoint{51.25, 6.7};
  const auto rb = decode_ais_report(pa::encode_class_b_position_report(b));
  ASSERT_TRUE(rb);
  EXPECT_EQ(rb->transponder_class, 'B');
  EXPECT_NEAR(*rb->lat_deg, 51.25, 1e-6);
  EXPECT_NEAR(*rb->lon_deg, 6.7, 1e-6);

  pa::StaticVoyageData s;
  s.mmsi = 211512340;
  s.name = "VIRTUAL WATERWAY";
  const auto rs = decode_ais_report(pa::encode_static_voyage_data(s));
  ASSERT_TRUE(rs);
  EXPECT_EQ(rs->name, "VIRTUAL WATERWAY");
  EXPECT_FALSE(rs->lat_deg);
}

TEST(AisReportDecoder, ReadsBaseStationsAndAidsToNavigation) {
  pa::BaseStationReport base;
  base.mmsi = 2111001;
  base.utc = pa::ais_utc_from_unix(1781078405.0);
  base.position = core::GeoPoint{38.98752, -76.42587};
  const auto rb = decode_ais_report(pa::encode_base_station_report(base));
  ASSERT_TRUE(rb);
  EXPECT_EQ(rb->message_type, 4);
  EXPECT_TRUE(is_fixed_station_report(rb->message_type));
  EXPECT_EQ(rb->mmsi, 2111001u);
  EXPECT_NEAR(*rb->lat_deg, 38.98752, 1.0 / 600000.0);
  EXPECT_NEAR(*rb->lon_deg, -76.42587, 1.0 / 600000.0);
  EXPECT_FALSE(rb->sog_kn);

  pa::AidToNavigationReport aid;
  aid.mmsi = 992111001;
  aid.aid_type = 24;
  aid.name = "CHESAPEAKE CHANNEL LIGHTED BUOY 7";  // 33 characters: 13 in the extension
  aid.position = core::GeoPoint{38.95, -76.40};
  aid.virtual_aid = true;
  const auto ra = decode_ais_report(pa::encode_aid_to_navigation_report(aid));
  ASSERT_TRUE(ra);
  EXPECT_EQ(ra->message_type, 21);
  EXPECT_EQ(ra->aid_type, 24);
  EXPECT_TRUE(ra->virtual_aid);
  EXPECT_EQ(ra->name, "CHESAPEAKE CHANNEL LIGHTED BUOY 7");
  EXPECT_NEAR(*ra->lat_deg, 38.95, 1.0 / 600000.0);
  EXPECT_NEAR(*ra->lon_deg, -76.40, 1.0 / 600000.0);

  aid.name = "RED 2";
  aid.virtual_aid = false;
  const auto short_name = decode_ais_report(pa::encode_aid_to_navigation_report(aid));
  ASSERT_TRUE(short_name);
  EXPECT_EQ(short_name->name, "RED 2");
  EXPECT_FALSE(short_name->virtual_aid);
}

TEST(AisReportDecoder, ShortOrOtherPayloadsGiveNothing) {
  EXPECT_FALSE(decode_ais_report(std::vector<std::uint8_t>(20, 0)));
  pa::PositionReportA m;
  m.mmsi = 211512340;
  auto bits = pa::encode_position_report_a(m);
  bits.resize(100);
  EXPECT_FALSE(decode_ais_report(bits));
}

}  // namespace
}  // namespace vw::web
