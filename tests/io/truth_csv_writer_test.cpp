// truth.csv (io/truth_csv_writer.h): its rows are formatted without printf, yet must read exactly
// as printf's fixed formats, which earlier runs (and the golden cases) were written with.
#include "io/truth_csv_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "../temp_path.h"

namespace fs = std::filesystem;
using vw::io::TruthCsvWriter;
using vw::io::TruthRow;

namespace {

std::string text_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The row as printf writes it (the formats truth.csv was defined with).
std::string printf_row(const TruthRow& r, bool georeferenced) {
  char buffer[4096];
  std::string line;
  std::snprintf(buffer, sizeof buffer, "%.3f,%s,%s,%.3f,%.3f,", r.t_s, std::string(r.id).c_str(),
                std::string(r.type).c_str(), r.x_m, r.y_m);
  line += buffer;
  if (georeferenced) {
    std::snprintf(buffer, sizeof buffer, "%.8f,%.8f,", r.lat_deg.value_or(0.0),
                  r.lon_deg.value_or(0.0));
    line += buffer;
  }
  std::snprintf(buffer, sizeof buffer, "%.4f,%.4f,%.4f,%.4f,%.5f,%.3f,%.2f,%.3f,%s\n",
                r.heading_deg, r.speed_mps, r.sog_mps, r.cog_deg, r.rot_degps, r.rudder_deg, r.rpm,
                r.cross_track_m, std::string(r.edge).c_str());
  line += buffer;
  return line;
}

// The rows' texts (a row holds views of them).
const std::vector<std::string>& names() {
  static const std::vector<std::string> all = [] {
    std::vector<std::string> n;
    for (int k = 0; k < 2000; ++k) n.push_back("vessel_" + std::to_string(k));
    for (int k = 0; k < 7; ++k) n.push_back("edge_" + std::to_string(k));
    return n;
  }();
  return all;
}

std::vector<TruthRow> rows_to_check() {
  // Ties and near-ties of the rounding, signs, zeros of both signs, large and non-finite values,
  // and random values over the ranges a run writes.
  const double specials[] = {0.0,
                             -0.0,
                             0.0005,
                             -0.0005,
                             0.0015,
                             2.5e-5,
                             1.0005,
                             -123456.78949999,
                             359.99995,
                             1e15 + 0.5,
                             -1e300,
                             std::numeric_limits<double>::denorm_min(),
                             std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::quiet_NaN()};
  std::vector<TruthRow> rows;
  for (double v : specials) {
    TruthRow r;
    r.t_s = r.x_m = r.y_m = r.heading_deg = r.speed_mps = r.sog_mps = r.cog_deg = r.rot_degps =
        r.rudder_deg = r.rpm = r.cross_track_m = v;
    r.lat_deg = v;
    r.lon_deg = v;
    r.id = "ship.0";
    r.type = "motor_cargo";
    r.edge = "E1";
    rows.push_back(r);
  }
  std::mt19937_64 random(17);
  std::uniform_real_distribution<double> coordinate(-60000.0, 60000.0);
  std::uniform_real_distribution<double> small(-5.0, 5.0);
  for (int k = 0; k < 2000; ++k) {
    TruthRow r;
    r.t_s = 0.1 * k;
    r.id = names()[static_cast<std::size_t>(k)];
    r.type = k % 2 ? "tanker" : "";
    r.x_m = coordinate(random);
    r.y_m = coordinate(random);
    if (k % 3) {
      r.lat_deg = coordinate(random) / 1000.0;
      r.lon_deg = coordinate(random) / 500.0;
    }
    r.heading_deg = std::abs(coordinate(random)) * 0.006;
    r.speed_mps = small(random) + 5.0;
    r.sog_mps = small(random) + 5.0;
    r.cog_deg = std::abs(coordinate(random)) * 0.006;
    r.rot_degps = small(random) * 1e-2;
    r.rudder_deg = small(random) * 7.0;
    r.rpm = std::abs(coordinate(random)) * 0.01;
    r.cross_track_m = small(random);
    r.edge = k % 5 ? std::string_view(names()[static_cast<std::size_t>(2000 + k % 7)]) : "";
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

TEST(TruthCsvWriter, RowsReadExactlyAsPrintfFixedFormats) {
  const fs::path dir = vw::test::process_temp_path("truth_csv_writer");
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (bool georeferenced : {false, true}) {
    const fs::path path = dir / (georeferenced ? "geo.csv" : "net.csv");
    const auto rows = rows_to_check();
    std::string expected;
    {
      TruthCsvWriter writer(path.string(), georeferenced);
      for (const auto& r : rows) {
        writer.write(r);
        expected += printf_row(r, georeferenced);
      }
      EXPECT_EQ(writer.rows(), static_cast<long>(rows.size()));
      writer.finish();
    }
    std::string text = text_of(path);
    const std::size_t header_end = text.find('\n');
    ASSERT_NE(header_end, std::string::npos);
    EXPECT_EQ(text.substr(0, 4), "t_s,");
    EXPECT_EQ(text.find("lat_deg") != std::string::npos, georeferenced);
    text.erase(0, header_end + 1);
    // Row by row, so a failure shows the first row that differs.
    std::istringstream got(text), want(expected);
    std::string got_line, want_line;
    while (std::getline(want, want_line)) {
      ASSERT_TRUE(std::getline(got, got_line)) << "missing row: " << want_line;
      ASSERT_EQ(got_line, want_line);
    }
    EXPECT_FALSE(std::getline(got, got_line)) << "extra row: " << got_line;
  }
  fs::remove_all(dir);
}
