// The magnetic fields of the GPS sentences on a chart with MAGVAR, read by independent code:
// pynmea2 decodes RMC's magnetic variation and VTG's magnetic course, and the expected variation
// comes from the S-57 cell itself (GDAL's OGR in Python: the nearest MAGVAR point with its
// annual change), not from enc2sumo's world file that vwsim reads.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/angles.h"
#include "core/geodesy.h"
#include "navigation_test_util.h"
#include "sensors/sensors_section.h"
#include "world/magnetic_variation.h"

using namespace vw::sensors;
using namespace vw::sensors::test;
using Json = nlohmann::json;

namespace {

// argv: sentences file, S-57 cell, latitude, longitude, decimal year.
const char* const kDecoder = R"(
import json, math, sys, pynmea2
from osgeo import ogr
nmea, cell, lat, lon, year = sys.argv[1], sys.argv[2], *map(float, sys.argv[3:6])
best = None
chart = ogr.Open(cell)  # kept: its layers die with it
layer = chart.GetLayerByName('MAGVAR')
for f in layer:
    g = f.GetGeometryRef()
    if g is None or g.GetGeometryName() != 'POINT':
        continue
    d = math.hypot((g.GetX() - lon) * math.cos(math.radians(lat)), g.GetY() - lat)
    if best is None or d < best[0]:
        best = (d, f.GetField('VALMAG') + (f.GetField('VALACM') or 0.0) / 60.0 * (year - float(f.GetField('RYRMGV'))))
print(json.dumps({'expected_variation': best[1]}))
for line in open(nmea):
    m = pynmea2.parse(line.strip(), check=True)
    out = {'type': m.sentence_type}
    if m.sentence_type == 'RMC':
        out['variation'] = float(m.mag_variation) * (-1 if m.mag_var_dir == 'W' else 1)
        out['true_course'] = float(m.true_course)
    if m.sentence_type == 'VTG':
        out['true_track'] = float(m.true_track)
        out['mag_track'] = float(m.mag_track)
    print(json.dumps(out))
)";

}  // namespace

TEST(MagneticFields, Pynmea2ReadsTheChartsVariationInRmcAndVtg) {
  const std::string source = VW_SOURCE_DIR;
  const vw::core::NetGeoreference geo(
      vw::core::read_net_location(source + "/sumo_net/charts/US4MD81M.net.xml"));
  const Json section = {
      {"magnetic_variation", {{"chart", source + "/sumo_net/charts/US4MD81M.world.json"}}}};
  const SensorsConfig config = read_sensors_section(section, "test.json", true);
  ASSERT_TRUE(config.magnetic_variation);

  auto gps = sensor_from(R"({"type": "gps", "grade": "dgps", "sentences": ["RMC", "VTG"]})");
  OneVesselWorld w;
  w.geo = &geo;
  w.magnetic_variation = config.magnetic_variation.get();
  // Off Kent Island, near the chart's northern compass rose; east at 5 m/s.
  const vw::core::GeoPoint start{38.95, -76.15};
  const auto p = geo.to_net(start);
  w.state.x_m = p.x_m;
  w.state.y_m = p.y_m;
  w.state.heading_rad = vw::core::deg_to_rad(90.0);
  w.state.speed_mps = w.state.ground_east_mps = 5.0;
  CapturingSink sink;
  for (int i = 0; i < 30; ++i) w.step(*gps, sink);
  std::string all;
  for (const auto& s : sink.sentences) all += s.text;

  const std::string prefix = ::testing::TempDir() + "/" + std::to_string(::getpid());
  const std::string nmea = prefix + "_vw_magnetic.nmea", script = prefix + "_vw_magnetic.py";
  std::ofstream(nmea, std::ios::binary) << all;
  std::ofstream(script) << kDecoder;
  const double year = vw::world::decimal_year_of_utc(w.utc0_s + w.t_s);
  char args[256];
  std::snprintf(args, sizeof args, " %.6f %.6f %.6f", start.lat_deg, start.lon_deg, year);
  int status = 0;
  const std::string out = run("/usr/bin/python3 " + script + " " + nmea + " " + source +
                                  "/tests/data/charts/US4MD81M.000" + args + " 2>&1",
                              &status);
  ASSERT_EQ(status, 0) << out;
  std::istringstream lines(out);
  std::string line;
  std::getline(lines, line);
  const double expected = Json::parse(line).at("expected_variation");
  EXPECT_LT(expected, -10.0);  // about 11° W on this chart
  int rmc = 0, vtg = 0;
  while (std::getline(lines, line)) {
    SCOPED_TRACE(line);
    const Json d = Json::parse(line);
    if (d["type"] == "RMC") {
      ++rmc;
      EXPECT_NEAR(d.at("variation").get<double>(), expected, 0.05 + 1e-9);  // one decimal
    } else if (d["type"] == "VTG") {
      ++vtg;
      // Magnetic = true − variation (west variation: magnetic reads more).
      const double diff =
          std::remainder(d.at("mag_track").get<double>() - d.at("true_track").get<double>(), 360.0);
      EXPECT_NEAR(diff, -expected, 0.1 + 1e-9);
    }
  }
  EXPECT_EQ(rmc, 30);
  EXPECT_EQ(vtg, 30);
}

TEST(MagneticFields, NoVariationLeavesTheFieldsEmpty) {
  const vw::core::NetGeoreference geo(
      vw::core::read_net_location(std::string(VW_SOURCE_DIR) + "/sumo_net/demo/demo.net.xml"));
  auto gps = sensor_from(R"({"type": "gps", "grade": "dgps", "sentences": ["RMC", "VTG"]})");
  OneVesselWorld w;
  w.geo = &geo;
  w.state.x_m = 2000.0;
  w.state.y_m = 2500.0;
  w.state.speed_mps = w.state.ground_north_mps = 4.0;
  CapturingSink sink;
  w.step(*gps, sink);
  const auto rmc = sink.texts("RMC"), vtg = sink.texts("VTG");
  ASSERT_EQ(rmc.size(), 1u);
  ASSERT_EQ(vtg.size(), 1u);
  EXPECT_NE(rmc[0].find(",,,"), std::string::npos) << rmc[0];    // variation and its E/W empty
  EXPECT_NE(vtg[0].find(",T,,,"), std::string::npos) << vtg[0];  // magnetic course and its M
}

TEST(MagneticFields, TheSectionsKeyIsCheckedWithItsPath) {
  auto error = [](const Json& value) {
    try {
      read_sensors_section({{"magnetic_variation", value}}, "s.json", true);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error(200.0).find("/sensors/magnetic_variation"), std::string::npos) << error(200.0);
  EXPECT_NE(error("west").find("/sensors/magnetic_variation"), std::string::npos);
  EXPECT_NE(error(Json{{"chart", "/nonexistent/x.world.json"}}).find("/sensors/magnetic_variation"),
            std::string::npos);
  const auto uniform = read_sensors_section({{"magnetic_variation", -3.5}}, "s.json", true);
  ASSERT_TRUE(uniform.magnetic_variation);
  EXPECT_NEAR(*uniform.magnetic_variation->variation_deg({0, 0}, 2026.0), -3.5, 1e-12);
  const auto none = read_sensors_section({{"magnetic_variation", false}}, "s.json", true);
  EXPECT_FALSE(none.magnetic_variation);
  EXPECT_TRUE(none.magnetic_variation_given);
}
