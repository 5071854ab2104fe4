#include "protocols/ais_messages.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"
#include "protocols/nmea0183.h"

namespace vw::protocols::ais {
namespace {

void check_range(long long v, long long lo, long long hi, const char* what) {
  if (v < lo || v > hi) {
    throw AisError(std::string("AIS: ") + what + " = " + std::to_string(v) + " outside [" +
                   std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
}

void check_finite(double v, const char* what) {
  if (!std::isfinite(v)) throw AisError(std::string("AIS: ") + what + " is not finite");
}

void put_header(BitWriter& w, int type, int repeat, std::uint32_t mmsi) {
  check_range(repeat, 0, 3, "repeat indicator");
  check_range(mmsi, 0, 999999999, "MMSI");
  w.put_unsigned(static_cast<std::uint64_t>(type), 6);
  w.put_unsigned(static_cast<std::uint64_t>(repeat), 2);
  w.put_unsigned(mmsi, 30);
}

void put_position(BitWriter& w, const std::optional<core::GeoPoint>& p) {
  std::optional<double> lon, lat;
  if (p) {
    lon = p->lon_deg;
    lat = p->lat_deg;
  }
  w.put_signed(longitude_field(lon), 28);
  w.put_signed(latitude_field(lat), 27);
}

std::uint32_t dimension(double v_m, std::uint32_t max, const char* what) {
  check_finite(v_m, what);
  if (v_m < 0) throw AisError(std::string("AIS: negative dimension ") + what);
  return std::min<std::uint32_t>(static_cast<std::uint32_t>(std::lround(v_m)), max);
}

void put_dimensions(BitWriter& w, const ShipDimensions& d) {
  w.put_unsigned(dimension(d.to_bow_m, 511, "to_bow_m"), 9);
  w.put_unsigned(dimension(d.to_stern_m, 511, "to_stern_m"), 9);
  w.put_unsigned(dimension(d.to_port_m, 63, "to_port_m"), 6);
  w.put_unsigned(dimension(d.to_starboard_m, 63, "to_starboard_m"), 6);
}

void put_utc_second(BitWriter& w, int s) {
  check_range(s, 0, 63, "UTC second");
  w.put_unsigned(static_cast<std::uint64_t>(s), 6);
}

std::int32_t angle_minutes_field(const std::optional<double>& deg, double limit, double na,
                                 const char* what) {
  if (!deg) return static_cast<std::int32_t>(std::lround(na * 600000.0));
  check_finite(*deg, what);
  if (std::fabs(*deg) > limit) throw AisError(std::string("AIS: ") + what + " out of range");
  return static_cast<std::int32_t>(std::lround(*deg * 600000.0));
}

}  // namespace

std::int32_t longitude_field(const std::optional<double>& lon_deg) {
  return angle_minutes_field(lon_deg, 180.0, 181.0, "longitude");
}

std::int32_t latitude_field(const std::optional<double>& lat_deg) {
  return angle_minutes_field(lat_deg, 90.0, 91.0, "latitude");
}

std::uint32_t sog_field(const std::optional<double>& sog_kn) {
  if (!sog_kn) return 1023;
  check_finite(*sog_kn, "SOG");
  if (*sog_kn < 0) throw AisError("AIS: negative SOG");
  const long v = std::lround(*sog_kn * 10.0);
  return static_cast<std::uint32_t>(std::min(v, 1022L));
}

std::uint32_t cog_field(const std::optional<double>& cog_deg) {
  if (!cog_deg) return 3600;
  check_finite(*cog_deg, "COG");
  const long v = std::lround(core::wrap_360(*cog_deg) * 10.0);
  return static_cast<std::uint32_t>(v % 3600);
}

std::uint32_t heading_field(const std::optional<double>& heading_deg) {
  if (!heading_deg) return 511;
  check_finite(*heading_deg, "heading");
  const long v = std::lround(core::wrap_360(*heading_deg));
  return static_cast<std::uint32_t>(v % 360);
}

std::int32_t rot_field(const std::optional<double>& rot_deg_per_min, bool from_turn_indicator) {
  if (!rot_deg_per_min) return -128;
  const double r = *rot_deg_per_min;
  check_finite(r, "rate of turn");
  if (!from_turn_indicator) {
    // More than 5° per 30 s is more than 10°/min.
    if (r > 10.0) return 127;
    if (r < -10.0) return -127;
    return 0;
  }
  const long v = std::min(std::lround(4.733 * std::sqrt(std::fabs(r))), 126L);
  return static_cast<std::int32_t>(r < 0 ? -v : v);
}

std::uint32_t draught_field(const std::optional<double>& draught_m) {
  if (!draught_m) return 0;
  check_finite(*draught_m, "draught");
  if (*draught_m < 0) throw AisError("AIS: negative draught");
  return static_cast<std::uint32_t>(std::min(std::lround(*draught_m * 10.0), 255L));
}

std::uint32_t sotdma_bits(const SotdmaState& s) {
  check_range(s.slot_timeout, 0, 7, "SOTDMA slot time-out");
  std::uint32_t sub = 0;
  switch (s.slot_timeout) {
    case 3:
    case 5:
    case 7:
      check_range(s.received_stations, 0, 16383, "received stations");
      sub = static_cast<std::uint32_t>(s.received_stations);
      break;
    case 2:
    case 4:
    case 6:
      check_range(s.slot_number, 0, 2249, "slot number");
      sub = static_cast<std::uint32_t>(s.slot_number);
      break;
    case 1:
      check_range(s.utc_hour, 0, 24, "UTC hour");
      check_range(s.utc_minute, 0, 60, "UTC minute");
      sub = static_cast<std::uint32_t>(s.utc_hour) << 9 | static_cast<std::uint32_t>(s.utc_minute)
                                                              << 2;
      break;
    default:
      check_range(s.slot_offset, 0, 16383, "slot offset");
      sub = static_cast<std::uint32_t>(s.slot_offset);
  }
  return static_cast<std::uint32_t>(s.sync_state) << 17 |
         static_cast<std::uint32_t>(s.slot_timeout) << 14 | sub;
}

std::uint32_t itdma_bits(const ItdmaState& s) {
  check_range(s.slot_increment, 0, 8191, "ITDMA slot increment");
  check_range(s.number_of_slots, 0, 7, "ITDMA number of slots");
  return static_cast<std::uint32_t>(s.sync_state) << 17 |
         static_cast<std::uint32_t>(s.slot_increment) << 4 |
         static_cast<std::uint32_t>(s.number_of_slots) << 1 | (s.keep_flag ? 1U : 0U);
}

int utc_second_of(double utc_s) {
  check_finite(utc_s, "time");
  const double s = std::fmod(std::floor(utc_s), 60.0);
  return static_cast<int>(s < 0 ? s + 60.0 : s);
}

AisUtc ais_utc_from_unix(double utc_s) {
  check_finite(utc_s, "time");
  const nmea::UtcFields f = nmea::utc_fields(std::floor(utc_s), 0);
  return AisUtc{f.year, f.month, f.day, f.hour, f.minute, static_cast<int>(f.second)};
}

AisEta ais_eta_from_unix(double utc_s) {
  const AisUtc u = ais_utc_from_unix(utc_s);
  return AisEta{u.month, u.day, u.hour, u.minute};
}

Bits encode_position_report_a(const PositionReportA& m) {
  check_range(m.message_type, 1, 3, "position report message type");
  check_range(m.special_manoeuvre, 0, 2, "special manoeuvre indicator");
  BitWriter w;
  put_header(w, m.message_type, m.repeat, m.mmsi);
  w.put_unsigned(static_cast<std::uint64_t>(m.nav_status), 4);
  w.put_signed(rot_field(m.rot_deg_per_min, m.rot_from_turn_indicator), 8);
  w.put_unsigned(sog_field(m.sog_kn), 10);
  w.put_bool(m.position_accuracy_high);
  put_position(w, m.position);
  w.put_unsigned(cog_field(m.cog_deg), 12);
  w.put_unsigned(heading_field(m.heading_deg), 9);
  put_utc_second(w, m.utc_second);
  w.put_unsigned(static_cast<std::uint64_t>(m.special_manoeuvre), 2);
  w.put_spare(3);
  w.put_bool(m.raim);
  w.put_unsigned(m.message_type == 3 ? itdma_bits(m.itdma) : sotdma_bits(m.sotdma), 19);
  return w.bits();
}

Bits encode_base_station_report(const BaseStationReport& m) {
  const AisUtc& u = m.utc;
  check_range(u.year, 0, 9999, "year");
  check_range(u.month, 0, 12, "month");
  check_range(u.day, 0, 31, "day");
  check_range(u.hour, 0, 24, "hour");
  check_range(u.minute, 0, 60, "minute");
  check_range(u.second, 0, 60, "second");
  BitWriter w;
  put_header(w, 4, m.repeat, m.mmsi);
  w.put_unsigned(static_cast<std::uint64_t>(u.year), 14);
  w.put_unsigned(static_cast<std::uint64_t>(u.month), 4);
  w.put_unsigned(static_cast<std::uint64_t>(u.day), 5);
  w.put_unsigned(static_cast<std::uint64_t>(u.hour), 5);
  w.put_unsigned(static_cast<std::uint64_t>(u.minute), 6);
  w.put_unsigned(static_cast<std::uint64_t>(u.second), 6);
  w.put_bool(m.position_accuracy_high);
  put_position(w, m.position);
  w.put_unsigned(static_cast<std::uint64_t>(m.epfd), 4);
  w.put_spare(10);
  w.put_bool(m.raim);
  w.put_unsigned(sotdma_bits(m.sotdma), 19);
  return w.bits();
}

Bits encode_static_voyage_data(const StaticVoyageData& m) {
  check_range(m.ais_version, 0, 3, "AIS version");
  check_range(m.imo, 0, (1LL << 30) - 1, "IMO number");
  check_range(m.ship_type, 0, 255, "ship type");
  check_range(m.eta.month, 0, 12, "ETA month");
  check_range(m.eta.day, 0, 31, "ETA day");
  check_range(m.eta.hour, 0, 24, "ETA hour");
  check_range(m.eta.minute, 0, 60, "ETA minute");
  BitWriter w;
  put_header(w, 5, m.repeat, m.mmsi);
  w.put_unsigned(static_cast<std::uint64_t>(m.ais_version), 2);
  w.put_unsigned(m.imo, 30);
  w.put_text(m.callsign, 7);
  w.put_text(m.name, 20);
  w.put_unsigned(static_cast<std::uint64_t>(m.ship_type), 8);
  put_dimensions(w, m.dimensions);
  w.put_unsigned(static_cast<std::uint64_t>(m.epfd), 4);
  w.put_unsigned(static_cast<std::uint64_t>(m.eta.month), 4);
  w.put_unsigned(static_cast<std::uint64_t>(m.eta.day), 5);
  w.put_unsigned(static_cast<std::uint64_t>(m.eta.hour), 5);
  w.put_unsigned(static_cast<std::uint64_t>(m.eta.minute), 6);
  w.put_unsigned(draught_field(m.draught_m), 8);
  w.put_text(m.destination, 20);
  w.put_bool(!m.dte_ready);
  w.put_spare(1);
  return w.bits();
}

Bits encode_class_b_position_report(const ClassBPositionReport& m) {
  check_range(m.regional_reserved, 0, 255, "regional reserved");
  check_range(m.regional_reserved_2, 0, 3, "regional reserved 2");
  BitWriter w;
  put_header(w, 18, m.repeat, m.mmsi);
  w.put_unsigned(static_cast<std::uint64_t>(m.regional_reserved), 8);
  w.put_unsigned(sog_field(m.sog_kn), 10);
  w.put_bool(m.position_accuracy_high);
  put_position(w, m.position);
  w.put_unsigned(cog_field(m.cog_deg), 12);
  w.put_unsigned(heading_field(m.heading_deg), 9);
  put_utc_second(w, m.utc_second);
  w.put_unsigned(static_cast<std::uint64_t>(m.regional_reserved_2), 2);
  w.put_bool(m.cs_unit);
  w.put_bool(m.has_display);
  w.put_bool(m.has_dsc);
  w.put_bool(m.whole_band);
  w.put_bool(m.accepts_message_22);
  w.put_bool(m.assigned_mode);
  w.put_bool(m.raim);
  w.put_bool(m.itdma_selected);
  w.put_unsigned(m.itdma_selected ? itdma_bits(m.itdma) : sotdma_bits(m.sotdma), 19);
  return w.bits();
}

Bits encode_extended_class_b_position_report(const ExtendedClassBPositionReport& m) {
  check_range(m.regional_reserved, 0, 255, "regional reserved");
  check_range(m.regional_reserved_4, 0, 15, "regional reserved 4");
  check_range(m.ship_type, 0, 255, "ship type");
  BitWriter w;
  put_header(w, 19, m.repeat, m.mmsi);
  w.put_unsigned(static_cast<std::uint64_t>(m.regional_reserved), 8);
  w.put_unsigned(sog_field(m.sog_kn), 10);
  w.put_bool(m.position_accuracy_high);
  put_position(w, m.position);
  w.put_unsigned(cog_field(m.cog_deg), 12);
  w.put_unsigned(heading_field(m.heading_deg), 9);
  put_utc_second(w, m.utc_second);
  w.put_unsigned(static_cast<std::uint64_t>(m.regional_reserved_4), 4);
  w.put_text(m.name, 20);
  w.put_unsigned(static_cast<std::uint64_t>(m.ship_type), 8);
  put_dimensions(w, m.dimensions);
  w.put_unsigned(static_cast<std::uint64_t>(m.epfd), 4);
  w.put_bool(m.raim);
  w.put_bool(!m.dte_ready);
  w.put_bool(m.assigned_mode);
  w.put_spare(4);
  return w.bits();
}

Bits encode_static_data_report_a(const StaticDataReportA& m) {
  BitWriter w;
  put_header(w, 24, m.repeat, m.mmsi);
  w.put_unsigned(0, 2);
  w.put_text(m.name, 20);
  return w.bits();
}

Bits encode_static_data_report_b(const StaticDataReportB& m) {
  check_range(m.ship_type, 0, 255, "ship type");
  check_range(m.unit_model, 0, 15, "unit model");
  check_range(m.serial_number, 0, (1 << 20) - 1, "serial number");
  BitWriter w;
  put_header(w, 24, m.repeat, m.mmsi);
  w.put_unsigned(1, 2);
  w.put_unsigned(static_cast<std::uint64_t>(m.ship_type), 8);
  w.put_text(m.vendor_id, 3);
  w.put_unsigned(static_cast<std::uint64_t>(m.unit_model), 4);
  w.put_unsigned(m.serial_number, 20);
  w.put_text(m.callsign, 7);
  if (m.mothership_mmsi) {
    check_range(*m.mothership_mmsi, 0, 999999999, "mother ship MMSI");
    w.put_unsigned(*m.mothership_mmsi, 30);
  } else {
    put_dimensions(w, m.dimensions);
  }
  w.put_unsigned(static_cast<std::uint64_t>(m.epfd), 4);
  w.put_spare(2);
  return w.bits();
}

Bits encode_aid_to_navigation_report(const AidToNavigationReport& m) {
  check_range(m.aid_type, 0, 31, "aid type");
  check_range(m.regional_reserved, 0, 255, "regional reserved");
  if (m.name.size() > 34) throw AisError("AIS: aid-to-navigation name longer than 34 characters");
  const std::string_view name(m.name);
  const std::string_view head = name.substr(0, std::min<std::size_t>(20, name.size()));
  const std::string_view ext = name.size() > 20 ? name.substr(20) : std::string_view();
  BitWriter w;
  put_header(w, 21, m.repeat, m.mmsi);
  w.put_unsigned(static_cast<std::uint64_t>(m.aid_type), 5);
  w.put_text(head, 20);
  w.put_bool(m.position_accuracy_high);
  put_position(w, m.position);
  put_dimensions(w, m.dimensions);
  w.put_unsigned(static_cast<std::uint64_t>(m.epfd), 4);
  put_utc_second(w, m.utc_second);
  w.put_bool(m.off_position);
  w.put_unsigned(static_cast<std::uint64_t>(m.regional_reserved), 8);
  w.put_bool(m.raim);
  w.put_bool(m.virtual_aid);
  w.put_bool(m.assigned_mode);
  w.put_spare(1);
  if (!ext.empty()) {
    w.put_text(ext, static_cast<int>(ext.size()));
    w.put_spare(static_cast<int>((8 - w.size() % 8) % 8));  // to a byte boundary
  }
  return w.bits();
}

}  // namespace vw::protocols::ais
