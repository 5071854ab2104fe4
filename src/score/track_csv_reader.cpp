// The documented CSV of tracks (docs/score.md): t_s, id, lat_deg/lon_deg or x_m/y_m, optional
// sog_mps + cog_deg and mmsi; any other column is ignored, so a truth.csv reads as tracks.
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "score/csv_line.h"
#include "score/track_file_reader.h"

namespace vw::score {

TrackFile read_track_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the tracks file");
  TrackFile out;
  out.file = path;
  out.format = "csv";
  std::string line;
  std::vector<std::string_view> f;
  std::getline(in, line);
  const std::string header_line = line;
  split_csv_line(header_line, f);
  const std::vector<std::string_view> header = f;
  const int t_col = column_index(header, "t_s"), id_col = column_index(header, "id");
  int a_col = column_index(header, "lat_deg"), b_col = column_index(header, "lon_deg");
  const bool geographic = a_col >= 0 && b_col >= 0;
  if (!geographic) a_col = column_index(header, "x_m"), b_col = column_index(header, "y_m");
  if (t_col < 0 || id_col < 0 || a_col < 0 || b_col < 0)
    throw std::runtime_error(
        path +
        ": line 1: a tracks CSV needs the columns t_s, id and lat_deg, lon_deg "
        "(or x_m, y_m); this header has '" +
        header_line + "'");
  const int sog_col = column_index(header, "sog_mps"), cog_col = column_index(header, "cog_deg");
  const int mmsi_col = column_index(header, "mmsi");
  {  // rows of an hour of a thousand vessels: grow once, not by doubling
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(path, ec);
    if (!ec) out.samples.reserve(static_cast<std::size_t>(bytes / 48));
  }
  long line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    const bool last_without_newline = in.eof();
    if (line.empty() || line == "\r") continue;
    split_csv_line(line, f);
    auto fail = [&](const std::string& problem) {
      // A last line cut short (no newline) is where a file being written stopped: score up to it.
      if (last_without_newline) {
        out.partial = PartialRead{path, "line " + std::to_string(line_no) + " (" + problem + ")"};
        return true;
      }
      throw std::runtime_error(path + ": line " + std::to_string(line_no) + ": " + problem);
    };
    if (f.size() != header.size()) {
      if (fail(std::to_string(f.size()) + " fields, the header has " +
               std::to_string(header.size())))
        break;
    }
    TrackSample s;
    s.geographic = geographic;
    double a = 0, b = 0;
    auto number = [&](int col, double& v) {
      if (read_number(f[static_cast<std::size_t>(col)], v)) return true;
      return !fail("column " + std::string(header[static_cast<std::size_t>(col)]) + ": '" +
                   std::string(f[static_cast<std::size_t>(col)]) + "' is not a number");
    };
    if (!number(t_col, s.t_s) || !number(a_col, a) || !number(b_col, b)) break;
    if (geographic) {
      s.lat_deg = a, s.lon_deg = b;
      if (a < -90 || a > 90 || b < -180 || b > 360) {
        if (fail("lat_deg/lon_deg " + std::to_string(a) + ", " + std::to_string(b) +
                 " is not a position"))
          break;
      }
    } else {
      s.x_m = a, s.y_m = b;
    }
    s.track_id = std::string(f[static_cast<std::size_t>(id_col)]);
    if (sog_col >= 0 && cog_col >= 0 && !f[static_cast<std::size_t>(sog_col)].empty() &&
        !f[static_cast<std::size_t>(cog_col)].empty()) {
      if (!number(sog_col, s.sog_mps) || !number(cog_col, s.cog_deg)) break;
      s.has_velocity = true;
    }
    if (mmsi_col >= 0 && !f[static_cast<std::size_t>(mmsi_col)].empty()) {
      double m = 0;
      if (!number(mmsi_col, m)) break;
      if (m < 0 || m > 999999999 || m != static_cast<double>(static_cast<long long>(m))) {
        if (fail("mmsi '" + std::string(f[static_cast<std::size_t>(mmsi_col)]) +
                 "' is not a 9-digit number"))
          break;
      }
      s.mmsi = static_cast<std::uint32_t>(m);
    }
    out.samples.push_back(std::move(s));
  }
  return out;
}

}  // namespace vw::score
