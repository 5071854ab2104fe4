#pragma once
// ASTERIX CAT010 edition 1.1 (EUROCONTROL, "Transmission of Monosensor Surface Movement
// Data", 2007) target reports of a surface radar: plots and tracks. Pure: values in, bytes out.
// Layout, units and what we send: docs/radar-processing.md §5.
//
// A data block is CAT (10) | LEN (2 octets, whole block) | records; a record is FSPEC | items
// in UAP order. UAP (FRN: item): 1 010, 2 000, 3 020, 4 140, 5 041, 6 040, 7 042, FX,
// 8 200, 9 202, 10 161, 11 170, 12 060, 13 220, 14 245, FX, 15 250, 16 300, 17 090, 18 091,
// 19 270, 20 550, 21 310, FX, 22 500, 23 280, 24 131, 25 210, 26 spare, 27 SP, 28 RE, FX.
#include <cstdint>
#include <optional>
#include <vector>

#include "protocols/asterix_cat240.h"

namespace vw::protocols::cat010 {

inline constexpr std::uint8_t kCategory = 10;

using DataSource = cat240::DataSource;

// I010/000.
enum class MessageType : std::uint8_t {
  kTargetReport = 1,
  kStartOfUpdateCycle = 2,
  kPeriodicStatus = 3,
  kEventStatus = 4,
};

// I010/020 TYP.
enum class DetectionType : std::uint8_t {
  kSsrMultilateration = 0,
  kModeSMultilateration = 1,
  kAdsB = 2,
  kPrimaryRadar = 3,
  kMagneticLoop = 4,
  kHfMultilateration = 5,
  kOther = 7,
};

// I010/170 CST.
enum class Coasting : std::uint8_t {
  kNone = 0,
  kSensorRefreshPeriod = 1,
  kMaskedArea = 2,
  kUnpredictableAbsence = 3,
};

struct TrackStatus {
  bool confirmed = true;     // CNF (sent inverted: 0 = confirmed)
  bool last_report = false;  // TRE
  Coasting coasting = Coasting::kNone;
  bool smoothed = true;  // STH (0: measured position)
};

struct TargetSize {
  double length_m = 0;         // 1 m, 0…127
  double orientation_deg = 0;  // of the length, from true north, 360/128
  double width_m = 0;          // 1 m, 0…127
};

struct PositionSigma {
  double x_m = 0, y_m = 0;  // 0.25 m, 0…63.75
  double xy_m2 = 0;         // covariance, 0.25 m², signed
};

struct TargetReport {
  DataSource source;
  MessageType type = MessageType::kTargetReport;
  DetectionType detection = DetectionType::kPrimaryRadar;   // I010/020
  std::optional<double> time_of_day_s;                      // I010/140, 1/128 s
  std::optional<double> lat_deg, lon_deg;                   // I010/041, 180/2^31 °
  std::optional<double> range_m, azimuth_deg;               // I010/040: 1 m, 360/2^16 °
  std::optional<double> x_m, y_m;                           // I010/042: 1 m, east/north
  std::optional<double> ground_speed_mps, track_angle_deg;  // I010/200: 2^-14 NM/s, 360/2^16 °
  std::optional<double> vx_mps, vy_mps;                     // I010/202: 1/16 m/s
  std::optional<std::uint16_t> track_number;                // I010/161, 0…4095
  std::optional<TrackStatus> status;                        // I010/170
  std::optional<TargetSize> size;                           // I010/270
  std::optional<PositionSigma> sigma;                       // I010/500
  std::optional<double> amplitude;                          // I010/131, 0…255
};

// One record (FSPEC + items), to be put in a data block. Values beyond a field's range are
// clamped to it (counted in `clamped` when given).
std::vector<std::uint8_t> encode_record(const TargetReport& report, int* clamped = nullptr);

// Data blocks of at most `max_datagram_bytes` octets, each as many whole records as fit.
std::vector<std::vector<std::uint8_t>> pack_records(
    const std::vector<std::vector<std::uint8_t>>& records, std::size_t max_datagram_bytes = 1400);

}  // namespace vw::protocols::cat010
