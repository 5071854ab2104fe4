// NMEA 0183 ARPA targets (docs/score.md): TLL (target latitude/longitude) gives positions; TTM
// (tracked target message) gives true speed and course, and a position from its range and true
// bearing relative to the own ship when the same target has no TLL. Lines may carry our log's
// "YYYY-MM-DDThh:mm:ss.sssZ " stamp (the time used); else the sentence's own hhmmss.ss on the
// day of the scenario's start.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

#include "score/csv_line.h"
#include "score/track_file_reader.h"

namespace vw::score {
namespace {

constexpr double kKnotMps = 1852.0 / 3600.0;

bool checksum_ok(std::string_view s) {
  const std::size_t star = s.rfind('*');
  if (star == std::string_view::npos || star + 3 > s.size()) return false;
  unsigned sum = 0;
  for (std::size_t i = 1; i < star; ++i) sum ^= static_cast<unsigned char>(s[i]);
  unsigned given = 0;
  for (std::size_t i = star + 1; i < star + 3; ++i) {
    const char c = s[i];
    given <<= 4;
    if (c >= '0' && c <= '9')
      given |= static_cast<unsigned>(c - '0');
    else if (c >= 'A' && c <= 'F')
      given |= static_cast<unsigned>(c - 'A' + 10);
    else if (c >= 'a' && c <= 'f')
      given |= static_cast<unsigned>(c - 'a' + 10);
    else
      return false;
  }
  return sum == given;
}

// "2026-06-10T08:00:01.250Z" → UTC seconds, or NaN.
double iso_utc(std::string_view s) {
  int y = 0, mo = 0, d = 0, h = 0, mi = 0;
  double sec = 0;
  if (s.size() < 20 || s.back() != 'Z') return std::nan("");
  if (std::sscanf(std::string(s).c_str(), "%4d-%2d-%2dT%2d:%2d:%lfZ", &y, &mo, &d, &h, &mi, &sec) !=
      6)
    return std::nan("");
  // Days from the civil date (proleptic Gregorian).
  const int yy = mo <= 2 ? y - 1 : y;
  const int era = (yy >= 0 ? yy : yy - 399) / 400;
  const int yoe = yy - era * 400;
  const int doy = (153 * (mo + (mo > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const int doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  const double days = era * 146097.0 + doe - 719468.0;
  return days * 86400.0 + h * 3600.0 + mi * 60.0 + sec;
}

// "hhmmss.ss" → seconds of the day, or NaN.
double time_of_day(std::string_view s) {
  if (s.size() < 6) return std::nan("");
  double rest = 0;
  for (std::size_t i = 0; i < 6; ++i)
    if (s[i] < '0' || s[i] > '9') return std::nan("");
  if (s.size() > 6 && !read_number(std::string("0") + std::string(s.substr(6)), rest))
    return std::nan("");
  return ((s[0] - '0') * 10 + (s[1] - '0')) * 3600.0 + ((s[2] - '0') * 10 + (s[3] - '0')) * 60.0 +
         (s[4] - '0') * 10 + (s[5] - '0') + rest;
}

// ddmm.mmmm + hemisphere → degrees, or NaN.
double angle(std::string_view value, std::string_view hemisphere, int degree_digits) {
  double v = 0;
  if (!read_number(value, v) || value.size() < static_cast<std::size_t>(degree_digits))
    return std::nan("");
  const double deg = std::floor(v / 100.0);
  const double out = deg + (v - deg * 100.0) / 60.0;
  if (hemisphere == "S" || hemisphere == "W") return -out;
  if (hemisphere == "N" || hemisphere == "E") return out;
  return std::nan("");
}

double speed_mps(double value, std::string_view units) {
  if (units == "K") return value / 3.6;
  if (units == "S") return value * 0.44704;
  return value * kKnotMps;  // N
}

double distance_m(double value, std::string_view units) {
  if (units == "K") return value * 1000.0;
  if (units == "S") return value * 1609.344;
  return value * 1852.0;  // N
}

}  // namespace

TrackFile read_nmea_tracks(const std::string& path, const TrackReadContext& context) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the tracks file");
  TrackFile out;
  out.file = path;
  out.format = "nmea";
  const double start_day_s = std::floor(context.start_utc_s / 86400.0) * 86400.0;
  std::string line;
  std::vector<std::string_view> f;
  long line_no = 0, bad_checksum = 0, relative = 0, lost = 0, no_time = 0, other = 0;
  struct Ttm {
    double t_s;
    TrackSample sample;
  };
  std::map<std::string, std::vector<Ttm>> ttm_of_target;
  std::set<std::string> targets_with_tll;
  std::vector<TrackSample> tll;
  while (std::getline(in, line)) {
    ++line_no;
    const bool last_without_newline = in.eof();
    std::string_view s(line);
    while (!s.empty() && (s.back() == '\r' || s.back() == '\n')) s.remove_suffix(1);
    if (s.empty()) continue;
    double stamp_utc = std::nan("");
    if (s.front() != '$' && s.front() != '!') {
      const std::size_t space = s.find(' ');
      if (space != std::string_view::npos) {
        stamp_utc = iso_utc(s.substr(0, space));
        s.remove_prefix(space + 1);
      }
      if (std::isnan(stamp_utc) || s.empty() || (s.front() != '$' && s.front() != '!')) {
        throw std::runtime_error(path + ": line " + std::to_string(line_no) +
                                 ": neither an NMEA sentence nor 'YYYY-MM-DDThh:mm:ss.sssZ "
                                 "SENTENCE' (is this a tracks file?)");
      }
    }
    if (!checksum_ok(s)) {
      if (last_without_newline) {
        out.partial = PartialRead{path, "line " + std::to_string(line_no) + " (cut short)"};
        break;
      }
      ++bad_checksum;
      continue;
    }
    split_csv_line(s.substr(0, s.rfind('*')), f);
    if (f[0].size() != 6) {
      ++other;
      continue;
    }
    const std::string_view kind = f[0].substr(3);
    const std::string talker(f[0].substr(1, 2));
    auto time_of = [&](std::string_view hhmmss) -> double {
      if (!std::isnan(stamp_utc)) return stamp_utc - context.start_utc_s;
      const double tod = time_of_day(hhmmss);
      if (std::isnan(tod)) return std::nan("");
      // The day of the start, or the next when the clock has passed midnight since.
      double utc = start_day_s + tod;
      if (utc < context.start_utc_s - 43200.0) utc += 86400.0;
      return utc - context.start_utc_s;
    };
    if (kind == "TLL" && f.size() >= 10) {
      // $--TLL,nn,llll.ll,a,yyyyy.yy,a,name,hhmmss.ss,status,ref
      if (f[8] == "L") {
        ++lost;
        continue;
      }
      TrackSample t;
      t.track_id = talker + std::string(f[1]);
      t.lat_deg = angle(f[2], f[3], 2);
      t.lon_deg = angle(f[4], f[5], 3);
      t.t_s = time_of(f[7]);
      if (std::isnan(t.t_s)) {
        ++no_time;
        continue;
      }
      if (std::isnan(t.lat_deg) || std::isnan(t.lon_deg))
        throw std::runtime_error(path + ": line " + std::to_string(line_no) + ": TLL position '" +
                                 std::string(f[2]) + "," + std::string(f[3]) + "," +
                                 std::string(f[4]) + "," + std::string(f[5]) +
                                 "' is not ddmm.mm,N/S,dddmm.mm,E/W");
      targets_with_tll.insert(t.track_id);
      tll.push_back(t);
    } else if (kind == "TTM" && f.size() >= 13) {
      // $--TTM,nn,dist,brg,T/R,speed,course,T/R,cpa,tcpa,units,name,status,ref[,hhmmss.ss,acq]
      if (f[12] == "L") {
        ++lost;
        continue;
      }
      TrackSample t;
      t.track_id = talker + std::string(f[1]);
      t.t_s = time_of(f.size() > 14 ? f[14] : std::string_view());
      if (std::isnan(t.t_s)) {
        ++no_time;
        continue;
      }
      double dist = 0, brg = 0, spd = 0, crs = 0;
      const bool true_bearing = f[4] == "T", true_course = f[7] == "T";
      if (read_number(f[5], spd) && read_number(f[6], crs) && true_course) {
        t.has_velocity = true;
        t.sog_mps = speed_mps(spd, f[10]);
        t.cog_deg = crs;
      }
      if (read_number(f[2], dist) && read_number(f[3], brg) && true_bearing) {
        t.range_m = distance_m(dist, f[10]);
        t.bearing_deg = brg;
      } else if (!true_bearing) {
        ++relative;
      }
      ttm_of_target[t.track_id].push_back({t.t_s, t});
    } else {
      ++other;
    }
  }
  // TLL positions, with the speed and course of the target's TTM of the same second.
  for (TrackSample& t : tll) {
    const auto it = ttm_of_target.find(t.track_id);
    if (it != ttm_of_target.end()) {
      for (const Ttm& m : it->second) {
        if (std::abs(m.t_s - t.t_s) <= 1.0 && m.sample.has_velocity) {
          t.has_velocity = true, t.sog_mps = m.sample.sog_mps, t.cog_deg = m.sample.cog_deg;
          break;
        }
      }
    }
    out.samples.push_back(t);
  }
  for (auto& [target, list] : ttm_of_target) {
    if (targets_with_tll.count(target)) continue;
    for (Ttm& m : list) {
      if (m.sample.range_m) out.samples.push_back(m.sample);
    }
  }
  auto warn = [&](long n, const std::string& what) {
    if (n) out.warnings.push_back(path + ": " + std::to_string(n) + " " + what);
  };
  warn(bad_checksum, "sentences with a bad or missing checksum skipped");
  warn(relative, "TTM targets with a relative bearing (R) skipped: only true bearings are placed");
  warn(no_time, "sentences without a time (no log stamp, no hhmmss field) skipped");
  warn(other, "sentences other than TTM/TLL ignored");
  if (out.samples.empty() && !out.partial && line_no > 0 && tll.empty() && ttm_of_target.empty())
    throw std::runtime_error(path + ": no TTM or TLL sentence in " + std::to_string(line_no) +
                             " lines");
  (void)lost;
  return out;
}

}  // namespace vw::score
