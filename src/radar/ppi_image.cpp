#include "radar/ppi_image.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/angles.h"
#include "io/output_file.h"

namespace vw::radar {

void write_ppi_png(const std::string& path, const RadarParameters& p, double antenna_x_m,
                   double antenna_y_m, const std::vector<std::uint8_t>& video,
                   const RadarWorld& world, const std::vector<PpiMarker>& markers, int size_px,
                   double true_north_grid_rad) {
  const int w = size_px, h = size_px;
  const double half = size_px / 2.0, m_per_px = p.max_range_m / half;
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(w) * h * 3, 0);
  auto px_x = [&](double x) { return (x - antenna_x_m) / m_per_px + half; };
  auto px_y = [&](double y) { return half - (y - antenna_y_m) / m_per_px; };

  // Land: even-odd scanline fill of the chart's land rings.
  std::vector<std::vector<double>> crossings(static_cast<std::size_t>(h));
  for (const auto& ring : world.land_rings) {
    for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
      const double x0 = px_x(ring[i][0]), y0 = px_y(ring[i][1]);
      const double x1 = px_x(ring[i + 1][0]), y1 = px_y(ring[i + 1][1]);
      if (y0 == y1) continue;
      const int r0 = std::max(0, static_cast<int>(std::ceil(std::min(y0, y1) - 0.5)));
      const int r1 = std::min(h - 1, static_cast<int>(std::floor(std::max(y0, y1) - 0.5)));
      for (int r = r0; r <= r1; ++r) {
        const double yc = r + 0.5;
        if ((yc < std::min(y0, y1)) || (yc >= std::max(y0, y1))) continue;
        crossings[static_cast<std::size_t>(r)].push_back(x0 + (yc - y0) * (x1 - x0) / (y1 - y0));
      }
    }
  }
  for (int r = 0; r < h; ++r) {
    auto& xs = crossings[static_cast<std::size_t>(r)];
    std::sort(xs.begin(), xs.end());
    for (int c = 0; c < w; ++c) {
      std::uint8_t* px = &rgb[(static_cast<std::size_t>(r) * w + c) * 3];
      const double xc = c + 0.5;
      const auto inside = std::upper_bound(xs.begin(), xs.end(), xc) - xs.begin();
      if (inside % 2 == 1) {
        px[0] = 70;
        px[1] = 62;
        px[2] = 40;
      } else {
        px[0] = 8;
        px[1] = 20;
        px[2] = 45;
      }
    }
  }
  // Video: amber, brightness by count.
  const int max_count = (1 << p.video_bits) - 1;
  const double cell = p.cell_size_m();
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const double ex = (c + 0.5 - half) * m_per_px, ny = (half - r - 0.5) * m_per_px;
      const double range = std::hypot(ex, ny);
      if (range >= p.max_range_m) continue;
      const double az = core::wrap_two_pi(std::atan2(ex, ny) - true_north_grid_rad);
      const auto s = std::min(p.azimuths - 1, static_cast<int>(az / (2 * core::kPi) * p.azimuths));
      const auto k = std::min(p.range_cells - 1, static_cast<int>(range / cell));
      const double a =
          video[static_cast<std::size_t>(s) * p.range_cells + k] / static_cast<double>(max_count);
      std::uint8_t* px = &rgb[(static_cast<std::size_t>(r) * w + c) * 3];
      const double v = std::min(1.0, a * 1.6);
      px[0] = static_cast<std::uint8_t>(px[0] * (1 - v) + 255 * v);
      px[1] = static_cast<std::uint8_t>(px[1] * (1 - v) + 200 * v);
      px[2] = static_cast<std::uint8_t>(px[2] * (1 - v) + 40 * v);
    }
  }
  // Range rings every 1/4 of the range, true vessel positions as cyan rings.
  auto dot = [&](double fx, double fy, std::uint8_t rr, std::uint8_t gg, std::uint8_t bb) {
    const int x = static_cast<int>(fx), y = static_cast<int>(fy);
    if (x < 0 || y < 0 || x >= w || y >= h) return;
    std::uint8_t* px = &rgb[(static_cast<std::size_t>(y) * w + x) * 3];
    px[0] = rr;
    px[1] = gg;
    px[2] = bb;
  };
  for (int q = 1; q <= 4; ++q) {
    const double rad = half * q / 4.0;
    for (int a = 0; a < 2000; ++a) {
      const double t = 2 * core::kPi * a / 2000;
      dot(half + rad * std::sin(t), half - rad * std::cos(t), 90, 90, 90);
    }
  }
  for (const PpiMarker& mk : markers) {
    const double cx = px_x(mk.x_m), cy = px_y(mk.y_m);
    for (int a = 0; a < 24; ++a) {
      const double t = 2 * core::kPi * a / 24;
      dot(cx + 6 * std::sin(t), cy - 6 * std::cos(t), 0, 230, 230);
    }
  }

  // An output file (io/output_file.h): PATH.partial until the run completes.
  io::OutputFile out(path);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw io::OutputError(out.partial_path() + ": libpng failed to write the PPI picture");
  }
  png_init_io(png, out.stream());
  png_set_IHDR(png, info, static_cast<png_uint_32>(w), static_cast<png_uint_32>(h), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < h; ++y) png_write_row(png, rgb.data() + static_cast<std::size_t>(y) * w * 3);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  out.close();
}

}  // namespace vw::radar
