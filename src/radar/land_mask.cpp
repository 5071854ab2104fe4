#include "radar/land_mask.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace vw::radar {

namespace {
constexpr double kTwoPi = 6.283185307179586;
}

LandMask::LandMask(const LandMaskSettings& settings, const RadarParameters& p)
    : s_(settings), p_(p) {}

void LandMask::place(const StaticScene& world, double x_m, double y_m, double true_north_grid_rad) {
  if (built_ && std::hypot(x_m - x_m_, y_m - y_m_) <= 0.5 * s_.margin_m) return;
  x_m_ = x_m;
  y_m_ = y_m;
  gamma_rad_ = true_north_grid_rad;
  build(world);
}

// Along each spoke's ray the land state flips at every land edge it crosses; where the land
// raster knows a cell (no coast passes through it) the state is taken from the raster, so a
// miscounted crossing (a ray through a vertex) cannot spread beyond the next such cell. The
// state before the first known cell is that cell's, un-flipped by the edges in front of it.
void LandMask::build(const StaticScene& world) {
  const auto azimuths = static_cast<std::size_t>(p_.azimuths);
  const auto cells = static_cast<std::size_t>(p_.range_cells);
  const double cell_m = p_.cell_size_m(), dphi = kTwoPi / static_cast<double>(azimuths);
  const double max_range_m = cell_m * static_cast<double>(cells);
  const auto& walls = world.world().walls;
  std::vector<std::uint8_t> land(azimuths * cells, 0);
  std::vector<std::uint8_t> surface(cells);
  for (std::size_t s = 0; s < azimuths; ++s) {
    const double az = (static_cast<double>(s) + 0.5) * dphi + gamma_rad_;
    const double dx = std::sin(az), dy = std::cos(az);
    world.hits(x_m_, y_m_, az, max_range_m, hits_);
    // Piers, quays and bridges: the cell each one crosses is masked (they do not toggle land).
    structures_.clear();
    if (s_.structures)
      for (const RayHit& h : hits_)
        if (h.primitive < walls.size() && walls[h.primitive].kind != WallKind::kLand)
          structures_.push_back(static_cast<std::size_t>(h.range_m / cell_m));
    std::erase_if(hits_, [&](const RayHit& h) {
      return h.primitive >= walls.size() || walls[h.primitive].kind != WallKind::kLand;
    });
    std::size_t first_known = cells;
    for (std::size_t c = 0; c < cells; ++c) {
      const double r = (static_cast<double>(c) + 0.5) * cell_m;
      surface[c] = static_cast<std::uint8_t>(world.surface_at(x_m_ + r * dx, y_m_ + r * dy));
      if (first_known == cells && surface[c] != static_cast<std::uint8_t>(Surface::kUnknown))
        first_known = c;
    }
    bool on_land = false;
    if (first_known < cells) {
      const double r0 = (static_cast<double>(first_known) + 0.5) * cell_m;
      std::size_t flips = 0;
      for (const RayHit& h : hits_) flips += h.range_m <= r0;
      on_land =
          (surface[first_known] == static_cast<std::uint8_t>(Surface::kLand)) != (flips % 2 == 1);
    }
    std::size_t k = 0;
    std::uint8_t* row = land.data() + s * cells;
    for (std::size_t c = 0; c < cells; ++c) {
      const double r = (static_cast<double>(c) + 0.5) * cell_m;
      for (; k < hits_.size() && hits_[k].range_m <= r; ++k) on_land = !on_land;
      if (surface[c] == static_cast<std::uint8_t>(Surface::kLand)) on_land = true;
      if (surface[c] == static_cast<std::uint8_t>(Surface::kWater)) on_land = false;
      row[c] = on_land;
    }
    for (std::size_t c : structures_)
      if (c < cells) row[c] = 1;
  }
  // Widen in range by margin_m (pulse length and the cells a coast straddles) …
  const auto range_margin = static_cast<std::ptrdiff_t>(std::ceil(s_.margin_m / cell_m));
  std::vector<std::uint8_t> widened(azimuths * cells, 0);
  for (std::size_t s = 0; s < azimuths; ++s) {
    const std::uint8_t* row = land.data() + s * cells;
    std::uint8_t* out = widened.data() + s * cells;
    std::ptrdiff_t last_land = -(1 << 30);
    for (std::ptrdiff_t c = 0; c < static_cast<std::ptrdiff_t>(cells); ++c) {  // behind
      if (row[c]) last_land = c;
      out[c] = c - last_land <= range_margin;
    }
    std::ptrdiff_t next_land = 1 << 30;
    for (std::ptrdiff_t c = static_cast<std::ptrdiff_t>(cells) - 1; c >= 0; --c) {  // in front
      if (row[c]) next_land = c;
      out[c] |= static_cast<std::uint8_t>(next_land - c <= range_margin);
    }
  }
  // … and in azimuth by azimuth_margin_beams × Θ each side (the beam smears every echo over
  // its width): a sliding count of widened rows over the window of spokes.
  const auto az_margin = static_cast<std::ptrdiff_t>(
      std::ceil(s_.azimuth_margin_beams * p_.horizontal_beam_rad() / dphi));
  const auto n = static_cast<std::ptrdiff_t>(azimuths);
  std::vector<std::int32_t> count(cells, 0);
  auto add_row = [&](std::ptrdiff_t s, int sign) {
    const std::uint8_t* row = widened.data() + static_cast<std::size_t>(((s % n) + n) % n) * cells;
    for (std::size_t c = 0; c < cells; ++c) count[c] += sign * row[c];
  };
  const std::ptrdiff_t window = std::min<std::ptrdiff_t>(az_margin, (n - 1) / 2);
  for (std::ptrdiff_t s = -window; s <= window; ++s) add_row(s, 1);
  first_run_.assign(azimuths + 1, 0);
  runs_.clear();
  masked_cells_ = 0;
  for (std::ptrdiff_t s = 0; s < n; ++s) {
    first_run_[static_cast<std::size_t>(s)] = static_cast<std::uint32_t>(runs_.size());
    for (std::size_t c = 0; c < cells;) {
      if (count[c] == 0) {
        ++c;
        continue;
      }
      const std::size_t lo = c;
      while (c < cells && count[c] > 0) ++c;
      runs_.push_back({static_cast<std::uint32_t>(lo), static_cast<std::uint32_t>(c)});
      masked_cells_ += c - lo;
    }
    add_row(s - window, -1);
    add_row(s + window + 1, 1);
  }
  first_run_[azimuths] = static_cast<std::uint32_t>(runs_.size());
  built_ = true;
  ++builds_;
}

const std::uint8_t* LandMask::apply(std::uint32_t spoke, const std::uint8_t* cells) {
  const std::uint32_t a = first_run_[spoke], b = first_run_[spoke + 1];
  if (a == b) return cells;
  buffer_.assign(cells, cells + p_.range_cells);
  for (std::uint32_t k = a; k < b; ++k)
    std::memset(buffer_.data() + runs_[k].lo, 0, runs_[k].hi - runs_[k].lo);
  return buffer_.data();
}

bool LandMask::masked(double range_m, double azimuth_true_rad) const {
  if (!built_) return false;
  const double cell = std::floor(range_m / p_.cell_size_m());
  if (cell < 0 || cell >= p_.range_cells) return false;
  const auto azimuths = static_cast<std::int64_t>(p_.azimuths);
  auto s = static_cast<std::int64_t>(
      std::floor(azimuth_true_rad / (kTwoPi / static_cast<double>(azimuths))));
  s = ((s % azimuths) + azimuths) % azimuths;
  const auto c = static_cast<std::uint32_t>(cell);
  for (std::uint32_t k = first_run_[static_cast<std::size_t>(s)];
       k < first_run_[static_cast<std::size_t>(s) + 1]; ++k)
    if (c >= runs_[k].lo && c < runs_[k].hi) return true;
  return false;
}

}  // namespace vw::radar
