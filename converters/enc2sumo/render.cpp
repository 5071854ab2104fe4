// PNG picture of a conversion: depth shades, land, shore, locks, bridges, network, aids.
#include <gdal_alg.h>
#include <gdal_priv.h>
#include <png.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>

#include "enc2sumo/output.h"

namespace vw::converters {

namespace {

using RGB = std::array<unsigned char, 3>;

struct Canvas {
  int w = 0, h = 0;
  double x0 = 0, y1 = 0, res = 1;
  std::unique_ptr<GDALDataset, void (*)(GDALDataset*)> ds{nullptr,
                                                          [](GDALDataset* d) { GDALClose(d); }};

  void burn(const std::vector<const OGRGeometry*>& geoms, RGB c, bool all_touched = false) {
    if (geoms.empty()) return;
    std::vector<OGRGeometryH> hs;
    std::vector<double> values;
    for (const auto* g : geoms) {
      hs.push_back(OGRGeometry::ToHandle(const_cast<OGRGeometry*>(g)));
      values.insert(values.end(), {double(c[0]), double(c[1]), double(c[2])});
    }
    int bands[3] = {1, 2, 3};
    char* opts[] = {const_cast<char*>(all_touched ? "ALL_TOUCHED=TRUE" : "ALL_TOUCHED=FALSE"),
                    nullptr};
    GDALRasterizeGeometries(GDALDataset::ToHandle(ds.get()), 3, bands, static_cast<int>(hs.size()),
                            hs.data(), nullptr, nullptr, values.data(), opts, nullptr, nullptr);
  }
  void burn_lines(const std::vector<const OGRGeometry*>& geoms, RGB c, double width_px) {
    std::vector<std::unique_ptr<OGRGeometry, void (*)(OGRGeometry*)>> owned;
    std::vector<const OGRGeometry*> buffered;
    for (const auto* g : geoms) {
      owned.emplace_back(g->Buffer(0.5 * width_px * res, 2),
                         [](OGRGeometry* x) { OGRGeometryFactory::destroyGeometry(x); });
      if (owned.back()) buffered.push_back(owned.back().get());
    }
    burn(buffered, c, true);
  }
};

RGB depth_colour(double drval1) {
  if (drval1 < 0) return {172, 206, 160};
  if (drval1 < 2) return {140, 190, 235};
  if (drval1 < 5) return {170, 210, 242};
  if (drval1 < 10) return {200, 228, 250};
  return {236, 246, 255};
}

RGB aid_colour(const Feature& f) {
  std::string cls = f.object_class;
  if (cls == "LIGHTS") return {200, 0, 200};
  auto cat = f.number("CATLAM");
  if (cat && *cat == 1) return {220, 0, 0};
  if (cat && *cat == 2) return {0, 150, 0};
  std::string colour = f.text("COLOUR");
  switch (colour.empty() ? '0' : colour[0]) {
    case '3':
      return {220, 0, 0};
    case '4':
      return {0, 150, 0};
    case '6':
      return {230, 200, 0};
    case '2':
      return {0, 0, 0};
    default:
      return {90, 90, 90};
  }
}

}  // namespace

void render_png(const ChartSet& charts, const OGRGeometry& water, const Network& net,
                const std::string& png_file, int max_px) {
  OGREnvelope env;
  for (const char* cls : {"DEPARE", "LNDARE", "DRGARE"})
    for (const Feature* f : charts.of_class(cls)) {
      OGREnvelope e;
      f->geometry->getEnvelope(&e);
      env.Merge(e);
    }
  OGREnvelope we;
  water.getEnvelope(&we);
  env.Merge(we);
  Canvas cv;
  cv.res = std::max(env.MaxX - env.MinX, env.MaxY - env.MinY) / max_px;
  cv.w = std::max(1, static_cast<int>(std::ceil((env.MaxX - env.MinX) / cv.res)));
  cv.h = std::max(1, static_cast<int>(std::ceil((env.MaxY - env.MinY) / cv.res)));
  cv.x0 = env.MinX;
  cv.y1 = env.MaxY;
  GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
  cv.ds.reset(mem->Create("", cv.w, cv.h, 3, GDT_Byte, nullptr));
  double gt[6] = {cv.x0, cv.res, 0, cv.y1, 0, -cv.res};
  cv.ds->SetGeoTransform(gt);
  for (int b = 1; b <= 3; ++b) cv.ds->GetRasterBand(b)->Fill(215);

  // Depth shades, shallow on top of deep so overlaps show the least depth.
  std::vector<const Feature*> depth = charts.of_class("DEPARE");
  auto drg = charts.of_class("DRGARE");
  depth.insert(depth.end(), drg.begin(), drg.end());
  std::sort(depth.begin(), depth.end(), [](const Feature* a, const Feature* b) {
    return a->number("DRVAL1").value_or(0) > b->number("DRVAL1").value_or(0);
  });
  for (const Feature* f : depth) {
    auto t = wkbFlatten(f->geometry->getGeometryType());
    if (t == wkbPolygon || t == wkbMultiPolygon)
      cv.burn({f->geometry.get()}, depth_colour(f->number("DRVAL1").value_or(0)));
  }
  std::vector<const OGRGeometry*> land, shore, locks, bridges, links, coast;
  for (const Feature* f : charts.of_class("LNDARE")) land.push_back(f->geometry.get());
  cv.burn(land, {230, 212, 160});
  std::vector<const OGRGeometry*> tss_zones, tss_lanes;
  for (const Feature* f : charts.of_class("TSSEPZ")) tss_zones.push_back(f->geometry.get());
  cv.burn(tss_zones, {230, 190, 235});
  for (const char* cls : {"TSSLPT", "FAIRWY"})
    for (const Feature* f : charts.of_class(cls)) tss_lanes.push_back(f->geometry.get());
  cv.burn_lines(tss_lanes, {190, 60, 200}, 1.0);
  for (const Feature* f : charts.of_class("LOKBSN")) locks.push_back(f->geometry.get());
  cv.burn(locks, {255, 170, 60});
  for (const char* cls : {"COALNE", "SLCONS"})
    for (const Feature* f : charts.of_class(cls)) coast.push_back(f->geometry.get());
  cv.burn_lines(coast, {110, 85, 50}, 1.0);
  std::vector<std::unique_ptr<OGRLineString>> owned;
  for (const auto& l : net.links) {
    auto line = std::make_unique<OGRLineString>();
    for (const auto& p : l.shape) line->addPoint(p.x, p.y);
    links.push_back(line.get());
    owned.push_back(std::move(line));
  }
  cv.burn_lines(links, {220, 20, 20}, 2.5);
  for (const Feature* f : charts.of_class("BRIDGE")) bridges.push_back(f->geometry.get());
  cv.burn_lines(bridges, {0, 0, 0}, 3.0);

  std::vector<unsigned char> rgb(static_cast<size_t>(cv.w) * cv.h * 3);
  for (int b = 0; b < 3; ++b) {
    std::vector<unsigned char> band(static_cast<size_t>(cv.w) * cv.h);
    if (cv.ds->GetRasterBand(b + 1)->RasterIO(GF_Read, 0, 0, cv.w, cv.h, band.data(), cv.w, cv.h,
                                              GDT_Byte, 0, 0) != CE_None)
      throw std::runtime_error(png_file + ": rasterising failed");
    for (size_t i = 0; i < band.size(); ++i) rgb[i * 3 + b] = band[i];
  }
  // Aids to navigation: filled dots; nodes of the network: dark dots.
  auto dot = [&](double x, double y, int r, RGB c) {
    int cx = static_cast<int>((x - cv.x0) / cv.res), cy = static_cast<int>((cv.y1 - y) / cv.res);
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        int px = cx + dx, py = cy + dy;
        if (dx * dx + dy * dy > r * r || px < 0 || py < 0 || px >= cv.w || py >= cv.h) continue;
        std::copy(c.begin(), c.end(), rgb.begin() + (static_cast<size_t>(py) * cv.w + px) * 3);
      }
  };
  for (const char* cls : {"BOYLAT", "BOYCAR", "BOYSAW", "BOYSPP", "BOYISD", "BOYSAF", "BCNLAT",
                          "BCNCAR", "BCNSPP", "BCNISD", "BCNSAW", "LIGHTS", "DISMAR"}) {
    for (const Feature* f : charts.of_class(cls)) {
      if (wkbFlatten(f->geometry->getGeometryType()) != wkbPoint) continue;
      const auto* p = f->geometry->toPoint();
      dot(p->getX(), p->getY(), cls[0] == 'L' ? 2 : 3,
          std::string(cls) == "DISMAR" ? RGB{60, 60, 60} : aid_colour(*f));
    }
  }
  for (const auto& n : net.nodes) dot(n.p.x, n.p.y, 3, {120, 0, 0});

  FILE* fp = std::fopen(png_file.c_str(), "wb");
  if (!fp) throw std::runtime_error(png_file + ": cannot write");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(fp);
    throw std::runtime_error(png_file + ": libpng failed");
  }
  png_init_io(png, fp);
  png_set_IHDR(png, info, cv.w, cv.h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < cv.h; ++y) png_write_row(png, rgb.data() + static_cast<size_t>(y) * cv.w * 3);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(fp);
}

}  // namespace vw::converters
