#include "radar/radar_scene.h"

#include <algorithm>
#include <cmath>

namespace vw::radar {

namespace {

// Embree 3 passes our context to the filter: extend it with the hit list.
struct CollectContext {
  RTCIntersectContext context;
  std::vector<RayHit>* out;  // one list per ray id
  int skip_vessel;
};

void collect_filter(const RTCFilterFunctionNArguments* args) {
  auto* ctx = reinterpret_cast<const CollectContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const float t = RTCRayN_tfar(args->ray, args->N, i);
    const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
    if (ctx->skip_vessel < 0 || static_cast<int>(prim / 8) != ctx->skip_vessel) {
      ctx->out[RTCRayN_id(args->ray, args->N, i)].push_back({t, prim});
    }
    args->valid[i] = 0;  // reject: traversal goes on and finds the next one
  }
}

void sort_and_dedupe(std::vector<RayHit>& out);

void trace(RTCScene scene, double x, double y, double dx, double dy, double max_range_m, int skip,
           std::vector<RayHit>& out) {
  out.clear();
  CollectContext c;
  rtcInitIntersectContext(&c.context);
  c.context.filter = collect_filter;
  c.out = &out;
  c.skip_vessel = skip;
  RTCRayHit rh{};
  rh.ray.org_x = static_cast<float>(x);
  rh.ray.org_y = static_cast<float>(y);
  rh.ray.org_z = 0.37f;  // off the quads' diagonals (which cross z = 0 mid-wall)
  rh.ray.dir_x = static_cast<float>(dx);
  rh.ray.dir_y = static_cast<float>(dy);
  rh.ray.dir_z = 0.0f;
  rh.ray.tnear = 0.5f;
  rh.ray.tfar = static_cast<float>(max_range_m);
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene, &c.context, &rh);
  sort_and_dedupe(out);
}

// n rays from one origin in packets of 16 (neighbouring bearings: coherent), ray k up to
// max_range_m[k · stride]; out[k] gets the sorted hits of ray k.
void trace_packets(RTCScene scene, double x_m, double y_m, const float* dx, const float* dy,
                   const float* max_range_m, std::size_t stride, std::size_t n, int skip,
                   std::vector<RayHit>* out) {
  CollectContext c;
  rtcInitIntersectContext(&c.context);
  c.context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  c.context.filter = collect_filter;
  c.out = out;
  c.skip_vessel = skip;
  for (std::size_t first = 0; first < n; first += 16) {
    alignas(64) RTCRayHit16 rh{};
    alignas(64) int valid[16];
    for (unsigned i = 0; i < 16; ++i) {
      const std::size_t k = first + i;
      valid[i] = k < n ? -1 : 0;
      if (k >= n) continue;
      out[k].clear();
      rh.ray.org_x[i] = static_cast<float>(x_m);
      rh.ray.org_y[i] = static_cast<float>(y_m);
      rh.ray.org_z[i] = 0.37f;  // off the quads' diagonals (which cross z = 0 mid-wall)
      rh.ray.dir_x[i] = dx[k];
      rh.ray.dir_y[i] = dy[k];
      rh.ray.dir_z[i] = 0.0f;
      rh.ray.tnear[i] = 0.5f;
      rh.ray.tfar[i] = max_range_m[k * stride];
      rh.ray.mask[i] = 0xFFFFFFFFu;
      rh.ray.id[i] = static_cast<unsigned>(k);
      rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect16(valid, scene, &c.context, &rh);
  }
  for (std::size_t k = 0; k < n; ++k) sort_and_dedupe(out[k]);
}

void sort_and_dedupe(std::vector<RayHit>& out) {
  std::sort(out.begin(), out.end(), [](const RayHit& a, const RayHit& b) {
    return a.range_m < b.range_m || (a.range_m == b.range_m && a.primitive < b.primitive);
  });
  // A quad is two triangles: a ray near their shared diagonal can report the wall twice, which
  // would break the land/water parity. One hit per wall and crossing.
  std::size_t k = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    bool dup = false;
    for (std::size_t j = k; j-- > 0 && out[i].range_m - out[j].range_m < 0.5f;) {
      if (out[j].primitive == out[i].primitive) {
        dup = true;
        break;
      }
    }
    if (!dup) out[k++] = out[i];
  }
  out.resize(k);
}

struct Vertex {
  float x, y, z, pad;
};
struct Quad {
  std::uint32_t v0, v1, v2, v3;
};

}  // namespace

double incidence_cos(double dx, double dy, double wx, double wy) {
  const double len = std::hypot(wx, wy);
  if (len <= 0.0) return 0.0;
  // Normal of the wall (−wy, wx)/len; incidence relative to it.
  return std::fabs(dx * -wy + dy * wx) / len;
}

StaticScene::StaticScene(const RadarWorld& world) : world_(world) {
  RTCDevice device = shared_device();
  scene_.reset(rtcNewScene(device));
  rtcSetSceneFlags(scene_.get(), RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  rtcSetSceneBuildQuality(scene_.get(), RTC_BUILD_QUALITY_HIGH);
  if (!world_.walls.empty()) {
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_QUAD);
    const std::size_t n = world_.walls.size();
    auto* v = static_cast<Vertex*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, sizeof(Vertex), 4 * n));
    auto* q = static_cast<Quad*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4, sizeof(Quad), n));
    for (std::size_t i = 0; i < n; ++i) {
      const Wall& w = world_.walls[i];
      const auto x0 = static_cast<float>(w.x0_m), y0 = static_cast<float>(w.y0_m);
      const auto x1 = static_cast<float>(w.x1_m), y1 = static_cast<float>(w.y1_m);
      v[4 * i + 0] = {x0, y0, -1.0f, 0};
      v[4 * i + 1] = {x1, y1, -1.0f, 0};
      v[4 * i + 2] = {x1, y1, 1.0f, 0};
      v[4 * i + 3] = {x0, y0, 1.0f, 0};
      const auto b = static_cast<std::uint32_t>(4 * i);
      q[i] = {b, b + 1, b + 2, b + 3};
    }
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene_.get(), g);
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(scene_.get());
  build_surface_raster();
}

void StaticScene::build_surface_raster() {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Wall& w : world_.walls) {
    if (w.kind != WallKind::kLand) continue;
    x0 = std::min({x0, w.x0_m, w.x1_m});
    y0 = std::min({y0, w.y0_m, w.y1_m});
    x1 = std::max({x1, w.x0_m, w.x1_m});
    y1 = std::max({y1, w.y0_m, w.y1_m});
  }
  if (x0 > x1) return;  // no land: every point is unknown, rays are traced to the end
  // 50 m cells, coarser for a very large chart (at most 2^24 cells).
  raster_cell_m_ = std::max(50.0, std::sqrt((x1 - x0) * (y1 - y0) / 16777216.0));
  raster_x0_m_ = x0 - raster_cell_m_;
  raster_y0_m_ = y0 - raster_cell_m_;
  raster_w_ = static_cast<std::int64_t>((x1 - raster_x0_m_) / raster_cell_m_) + 2;
  raster_h_ = static_cast<std::int64_t>((y1 - raster_y0_m_) / raster_cell_m_) + 2;
  raster_.assign(static_cast<std::size_t>(raster_w_ * raster_h_), Surface::kWater);
  // Even-odd rule along each row of cell centres: the x where land edges cross it (an edge
  // holds its lower end, not its upper: a vertex on the row counts once).
  std::vector<std::vector<double>> crossings(static_cast<std::size_t>(raster_h_));
  for (const Wall& w : world_.walls) {
    if (w.kind != WallKind::kLand || w.y0_m == w.y1_m) continue;
    const double lo = std::min(w.y0_m, w.y1_m), hi = std::max(w.y0_m, w.y1_m);
    const auto r0 = std::max<std::int64_t>(
        0, static_cast<std::int64_t>(std::ceil((lo - raster_y0_m_) / raster_cell_m_ - 0.5)));
    for (std::int64_t r = r0; r < raster_h_; ++r) {
      const double y = raster_y0_m_ + (static_cast<double>(r) + 0.5) * raster_cell_m_;
      if (y >= hi) break;
      if (y < lo) continue;
      crossings[static_cast<std::size_t>(r)].push_back(w.x0_m + (y - w.y0_m) * (w.x1_m - w.x0_m) /
                                                                    (w.y1_m - w.y0_m));
    }
  }
  for (std::int64_t r = 0; r < raster_h_; ++r) {
    auto& xs = crossings[static_cast<std::size_t>(r)];
    std::sort(xs.begin(), xs.end());
    std::size_t k = 0;
    for (std::int64_t c = 0; c < raster_w_; ++c) {
      const double x = raster_x0_m_ + (static_cast<double>(c) + 0.5) * raster_cell_m_;
      while (k < xs.size() && xs[k] < x) ++k;
      if (k % 2 == 1) raster_[static_cast<std::size_t>(r * raster_w_ + c)] = Surface::kLand;
    }
  }
  // Cells a land edge passes through (and their neighbours, for edges that clip a corner) are
  // unknown: there the ray has to decide.
  for (const Wall& w : world_.walls) {
    if (w.kind != WallKind::kLand) continue;
    const double len = std::hypot(w.x1_m - w.x0_m, w.y1_m - w.y0_m);
    const auto samples = static_cast<std::int64_t>(std::ceil(len / (0.5 * raster_cell_m_))) + 1;
    for (std::int64_t i = 0; i <= samples; ++i) {
      const double f = static_cast<double>(i) / static_cast<double>(samples);
      const auto c = static_cast<std::int64_t>((w.x0_m + f * (w.x1_m - w.x0_m) - raster_x0_m_) /
                                               raster_cell_m_);
      const auto r = static_cast<std::int64_t>((w.y0_m + f * (w.y1_m - w.y0_m) - raster_y0_m_) /
                                               raster_cell_m_);
      for (std::int64_t dr = -1; dr <= 1; ++dr) {
        for (std::int64_t dc = -1; dc <= 1; ++dc) {
          const std::int64_t rr = r + dr, cc = c + dc;
          if (rr >= 0 && rr < raster_h_ && cc >= 0 && cc < raster_w_)
            raster_[static_cast<std::size_t>(rr * raster_w_ + cc)] = Surface::kUnknown;
        }
      }
    }
  }
}

Surface StaticScene::surface_at(double x_m, double y_m) const {
  if (raster_.empty()) return Surface::kUnknown;
  const double fc = (x_m - raster_x0_m_) / raster_cell_m_,
               fr = (y_m - raster_y0_m_) / raster_cell_m_;
  if (fc < 0 || fr < 0 || fc >= static_cast<double>(raster_w_) ||
      fr >= static_cast<double>(raster_h_))
    return Surface::kUnknown;
  return raster_[static_cast<std::size_t>(static_cast<std::int64_t>(fr) * raster_w_ +
                                          static_cast<std::int64_t>(fc))];
}

void StaticScene::hits_from(double x_m, double y_m, const float* dx, const float* dy,
                            const float* max_range_m, std::size_t n,
                            std::vector<RayHit>* out) const {
  trace_packets(scene_.get(), x_m, y_m, dx, dy, max_range_m, 1, n, -1, out);
}

void StaticScene::hits(double x_m, double y_m, double azimuth_rad, double max_range_m,
                       std::vector<RayHit>& out) const {
  trace(scene_.get(), x_m, y_m, std::sin(azimuth_rad), std::cos(azimuth_rad), max_range_m, -1, out);
}

void StaticScene::hits_along(double x_m, double y_m, double dx, double dy, double max_range_m,
                             std::vector<RayHit>& out) const {
  trace(scene_.get(), x_m, y_m, dx, dy, max_range_m, -1, out);
}

VesselScene::VesselScene() {
  scene_.reset(rtcNewScene(shared_device()));
  rtcSetSceneFlags(
      scene_.get(),
      static_cast<RTCSceneFlags>(RTC_SCENE_FLAG_DYNAMIC | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION));
  rtcSetSceneBuildQuality(scene_.get(), RTC_BUILD_QUALITY_LOW);
  allocate(64);
}

void VesselScene::allocate(std::size_t capacity) {
  if (geometry_ != nullptr) rtcDetachGeometry(scene_.get(), 0);
  capacity_ = capacity;
  RTCGeometry g = rtcNewGeometry(shared_device(), RTC_GEOMETRY_TYPE_QUAD);
  rtcSetGeometryBuildQuality(g, RTC_BUILD_QUALITY_REFIT);
  rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, sizeof(Vertex),
                          capacity * 16);
  auto* q = static_cast<Quad*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4, sizeof(Quad), capacity * 8));
  // Vessel k, part p (0 hull, 1 superstructure), side s: quad 8k + 4p + s; 16 vertices per vessel,
  // 8 per part.
  for (std::size_t k = 0; k < capacity; ++k) {
    for (std::uint32_t p = 0; p < 2; ++p) {
      const auto base = static_cast<std::uint32_t>(16 * k + 8 * p);  // 4 low, 4 high
      for (std::uint32_t s = 0; s < 4; ++s) {
        const std::uint32_t a = base + s, b = base + (s + 1) % 4;
        q[8 * k + 4 * p + s] = {a, b, b + 4, a + 4};
      }
    }
  }
  geometry_ = g;
  rtcAttachGeometryByID(scene_.get(), g, 0);
  rtcReleaseGeometry(g);
}

void VesselScene::update(const std::vector<VesselBox>& vessels) {
  vessels_ = vessels;
  if (vessels.size() > capacity_) allocate(std::max(vessels.size(), 2 * capacity_));
  auto* v = static_cast<Vertex*>(rtcGetGeometryBufferData(geometry_, RTC_BUFFER_TYPE_VERTEX, 0));
  for (std::size_t k = 0; k < capacity_; ++k) {
    Vertex* vk = v + 16 * k;
    if (k >= vessels.size()) {  // unused slots: degenerate, far away
      for (int i = 0; i < 16; ++i) vk[i] = {1e9f, 1e9f, 0.0f, 0};
      continue;
    }
    const VesselBox& b = vessels[k];
    const double s = std::sin(b.heading_rad), c = std::cos(b.heading_rad);
    // Boxes in ship coordinates (along, across): hull centred, superstructure at the stern.
    const double hl = b.length_m / 2, hb = b.beam_m / 2;
    const double sl = std::min(b.superstructure_length_m, b.length_m);
    const double boxes[2][4] = {{-hl, hl, -hb, hb}, {-hl, -hl + sl, -0.8 * hb, 0.8 * hb}};
    for (int p = 0; p < 2; ++p) {
      const double a0 = boxes[p][0], a1 = boxes[p][1], c0 = boxes[p][2], c1 = boxes[p][3];
      const double corners[4][2] = {{a0, c0}, {a1, c0}, {a1, c1}, {a0, c1}};
      for (int i = 0; i < 4; ++i) {
        const double along = corners[i][0], across = corners[i][1];
        const auto x = static_cast<float>(b.x_m + along * s + across * c);
        const auto y = static_cast<float>(b.y_m + along * c - across * s);
        vk[8 * p + i] = {x, y, -1.0f, 0};
        vk[8 * p + i + 4] = {x, y, 1.0f, 0};
      }
    }
  }
  rtcUpdateGeometryBuffer(geometry_, RTC_BUFFER_TYPE_VERTEX, 0);
  rtcCommitGeometry(geometry_);
  rtcCommitScene(scene_.get());
}

void VesselScene::hits_along(double x_m, double y_m, double dx, double dy, double max_range_m,
                             int skip, std::vector<RayHit>& out) const {
  trace(scene_.get(), x_m, y_m, dx, dy, max_range_m, skip, out);
}

void VesselScene::hits_from(double x_m, double y_m, const float* dx, const float* dy, std::size_t n,
                            const float* max_range_m, int skip, std::vector<RayHit>* out) const {
  trace_packets(scene_.get(), x_m, y_m, dx, dy, max_range_m, 1, n, skip, out);
}

}  // namespace vw::radar
