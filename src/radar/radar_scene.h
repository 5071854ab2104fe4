#pragma once
// Embree scenes of the radar: the static world (walls, one BVH built once, high quality) and the
// vessels (hull + superstructure boxes, a low-quality dynamic BVH refitted as the antenna turns).
// Rays are horizontal and walls vertical; heights, earth curvature and shadowing are applied
// along each ray by the caller (radar_video.cpp), so one ray finds everything on its bearing.
#include <cstdint>
#include <memory>
#include <vector>

#include "radar/embree_handles.h"
#include "radar/radar_world.h"

namespace vw::radar {

struct RayHit {
  float range_m;
  std::uint32_t primitive;  // wall index (static) or quad index (vessels: 8 per vessel)
};

// Land or water at a point, read from a raster of the land polygons; kUnknown in raster cells
// a land edge passes through and off the chart.
enum class Surface : std::uint8_t { kWater, kLand, kUnknown };

// Collects every hit of a ray up to `max_range_m`, sorted by range.
class StaticScene {
 public:
  explicit StaticScene(const RadarWorld& world);
  const RadarWorld& world() const { return world_; }
  void hits(double x_m, double y_m, double azimuth_rad, double max_range_m,
            std::vector<RayHit>& out) const;
  // n rays from one origin in packets of 16, ray k up to max_range_m[k]; out[k] gets its sorted
  // hits.
  void hits_from(double x_m, double y_m, const float* dx, const float* dy, const float* max_range_m,
                 std::size_t n, std::vector<RayHit>* out) const;
  // Whether a point is on land, from the even-odd rule over the land edges (as the rays count
  // them) evaluated once per raster cell: lets a ray that ends in open water or inland check
  // its land/water parity without being traced across the whole chart.
  Surface surface_at(double x_m, double y_m) const;
  // Hits along an arbitrary direction from an arbitrary point (multipath).
  void hits_along(double x_m, double y_m, double dx, double dy, double max_range_m,
                  std::vector<RayHit>& out) const;

 private:
  void build_surface_raster();
  RadarWorld world_;
  SceneHandle scene_;
  double raster_x0_m_ = 0, raster_y0_m_ = 0, raster_cell_m_ = 1;
  std::int64_t raster_w_ = 0, raster_h_ = 0;
  std::vector<Surface> raster_;
};

// A vessel as boxes: the hull (length × beam, up to the freeboard) and the superstructure.
struct VesselBox {
  double x_m = 0, y_m = 0, heading_rad = 0;
  double length_m = 0, beam_m = 0;
  double hull_height_m = 0;            // freeboard
  double superstructure_height_m = 0;  // air draft
  double superstructure_length_m = 0;  // towards the stern
  double rcs_m2 = 0;                   // total radar cross-section (broadside-average)
};

class VesselScene {
 public:
  VesselScene();
  // Replaces all vessels (refits the BVH; grows the buffers when there are more vessels).
  void update(const std::vector<VesselBox>& vessels);
  const std::vector<VesselBox>& vessels() const { return vessels_; }
  // Hits up to max_range, sorted, ignoring vessel `skip` (a ship's own hull), or -1.
  void hits_along(double x_m, double y_m, double dx, double dy, double max_range_m, int skip,
                  std::vector<RayHit>& out) const;
  // n rays from one origin in packets of 16, ray k up to max_range_m[k]; out[k] gets the sorted
  // hits of ray k.
  void hits_from(double x_m, double y_m, const float* dx, const float* dy, std::size_t n,
                 const float* max_range_m, int skip, std::vector<RayHit>* out) const;

 private:
  void allocate(std::size_t capacity);
  SceneHandle scene_;
  RTCGeometry geometry_ = nullptr;  // owned by the scene
  std::size_t capacity_ = 0;
  std::vector<VesselBox> vessels_;
};

// Cosine of the incidence angle of a ray (dx, dy unit) on a wall segment, in [0, 1].
double incidence_cos(double dx, double dy, double wx, double wy);

}  // namespace vw::radar
