#pragma once
// Small helpers for the radar tests: a quiet radar (no noise or clutter unless asked), a full
// revolution rendered into memory, and where the strongest echo is.
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "radar/radar_video.h"

namespace vw::radar::test {

inline RadarParameters quiet_parameters() {
  RadarParameters p;
  p.stc_depth_db = 0.0;
  p.dynamic_range_db = 100.0;
  return p;
}

inline RadarEffects no_effects() {
  RadarEffects e;
  e.receiver_noise = false;
  e.sea_clutter = false;
  e.side_lobes = false;
  e.multipath = false;
  return e;
}

struct Picture {
  int azimuths = 0, cells = 0;
  std::vector<std::uint8_t> counts;
  int at(int spoke, int cell) const {
    return counts[static_cast<std::size_t>(((spoke % azimuths) + azimuths) % azimuths) * cells +
                  cell];
  }
};

inline Picture revolution(RadarVideo& video, std::uint64_t rev = 0) {
  Picture pic;
  pic.azimuths = video.parameters().azimuths;
  pic.cells = video.parameters().range_cells;
  pic.counts.resize(static_cast<std::size_t>(pic.azimuths) * pic.cells);
  video.render(0, static_cast<std::uint32_t>(pic.azimuths), rev, pic.counts.data());
  return pic;
}

struct Peak {
  int spoke = -1, cell = -1, count = 0;
};

// Strongest cell in a window of spokes [s0, s1] and cells [c0, c1] (spokes wrap).
inline Peak peak(const Picture& pic, int s0, int s1, int c0, int c1) {
  Peak best;
  for (int s = s0; s <= s1; ++s) {
    for (int c = std::max(0, c0); c <= std::min(pic.cells - 1, c1); ++c) {
      if (pic.at(s, c) > best.count)
        best = {((s % pic.azimuths) + pic.azimuths) % pic.azimuths, c, pic.at(s, c)};
    }
  }
  return best;
}

inline int spoke_of_bearing(double bearing_deg, int azimuths) {
  return static_cast<int>(std::floor(bearing_deg / 360.0 * azimuths));
}

inline VesselBox boat(double x, double y, double length, double beam, double height, double rcs) {
  VesselBox b;
  b.x_m = x;
  b.y_m = y;
  b.length_m = length;
  b.beam_m = beam;
  b.hull_height_m = height;
  b.superstructure_height_m = height;
  b.superstructure_length_m = length / 2;
  b.rcs_m2 = rcs;
  return b;
}

// Payloads and timestamps of a classic pcap with Ethernet + IPv4 (20) + UDP (8) frames.
struct Frame {
  double time_s;
  std::vector<std::uint8_t> payload;
};
inline std::vector<Frame> read_pcap(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::uint8_t> b((std::istreambuf_iterator<char>(in)), {});
  auto u32 = [&](std::size_t o) {
    return b[o] | b[o + 1] << 8 | b[o + 2] << 16 | static_cast<std::uint32_t>(b[o + 3]) << 24;
  };
  std::vector<Frame> frames;
  for (std::size_t o = 24; o + 16 <= b.size();) {
    const std::uint32_t len = u32(o + 8);
    const double t = u32(o) + u32(o + 4) * 1e-6;
    frames.push_back({t, std::vector<std::uint8_t>(b.begin() + static_cast<long>(o + 16 + 42),
                                                   b.begin() + static_cast<long>(o + 16 + len))});
    o += 16 + len;
  }
  return frames;
}

}  // namespace vw::radar::test
