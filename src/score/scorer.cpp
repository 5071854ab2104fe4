#include "score/scorer.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <unordered_map>

#include "core/random_stream.h"
#include "score/gated_matching.h"
#include "score/local_plane.h"

namespace vw::score {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kSameTimeS = 1e-6;
constexpr double kFarOutsideM = 20000.0;  // a track this far outside the truth's extent is odd

// std::hypot guards against overflow we cannot have here, at several times the cost.
double length(double dx, double dy) { return std::sqrt(dx * dx + dy * dy); }
double power(double v, double p) { return p == 1.0 ? v : std::pow(v, p); }

struct PlaneSample {
  double t_s = 0.0;
  double x_m = 0.0, y_m = 0.0;
  bool has_velocity = false;
  double vx_mps = 0.0, vy_mps = 0.0;
  std::optional<std::uint32_t> mmsi;
};

struct TrackSeries {
  std::vector<PlaneSample> samples;
  std::size_t cursor = 0;
};

struct TrackState {
  int series = 0;
  double x_m = 0.0, y_m = 0.0;
  bool has_velocity = false;
  double vx_mps = 0.0, vy_mps = 0.0;
  std::optional<std::uint32_t> mmsi;
};

// The truth's position of one vessel at any time, for TTM targets relative to the own ship.
class VesselTrack {
 public:
  VesselTrack(const TruthTable& truth, const std::string& vessel_id) {
    int index = -1;
    for (std::size_t k = 0; k < truth.vessels.size(); ++k) {
      if (truth.vessels[k].id == vessel_id) index = static_cast<int>(k);
    }
    if (index < 0) return;
    for (const TruthStep& s : truth.steps) {
      for (const TruthPoint& p : s.points) {
        if (p.vessel == index) points_.push_back({s.t_s, p});
      }
    }
  }
  bool known() const { return !points_.empty(); }
  // false when t_s is outside the vessel's time in the truth.
  bool at(double t_s, double& x_m, double& y_m, double& heading_deg) const {
    if (points_.empty() || t_s < points_.front().first - kSameTimeS ||
        t_s > points_.back().first + kSameTimeS)
      return false;
    auto it = std::lower_bound(points_.begin(), points_.end(), t_s,
                               [](const auto& e, double t) { return e.first < t; });
    if (it == points_.end()) --it;
    if (it == points_.begin() || std::abs(it->first - t_s) < kSameTimeS) {
      x_m = it->second.x_m, y_m = it->second.y_m, heading_deg = it->second.heading_deg;
      return true;
    }
    const auto& a = *(it - 1);
    const auto& b = *it;
    const double f = (t_s - a.first) / (b.first - a.first);
    x_m = a.second.x_m + f * (b.second.x_m - a.second.x_m);
    y_m = a.second.y_m + f * (b.second.y_m - a.second.y_m);
    heading_deg = a.second.heading_deg;
    return true;
  }

 private:
  std::vector<std::pair<double, TruthPoint>> points_;
};

// Tracks of every file as time-sorted series in the truth's plane; warnings for samples
// outside the run's time or area name the file.
std::vector<TrackSeries> build_series(const TruthTable& truth, const std::vector<TrackFile>& files,
                                      const ScoreOptions& options, ScoreResult& result) {
  std::vector<TrackSeries> series;
  std::optional<LocalPlane> plane;
  if (truth.geographic) plane.emplace(truth.reference);
  std::optional<VesselTrack> own_ship;
  const double t0 = truth.steps.front().t_s, t1 = truth.steps.back().t_s;
  for (const TrackFile& file : files) {
    std::unordered_map<std::string, std::size_t> index;
    long early = 0, late = 0, far = 0, no_own_ship = 0;
    std::string first_far;
    for (const TrackSample& s : file.samples) {
      PlaneSample p;
      p.t_s = s.t_s;
      if (s.range_m && s.bearing_deg) {
        if (!own_ship) own_ship.emplace(truth, options.own_ship_id);
        double ox = 0, oy = 0, heading = 0;
        if (!own_ship->known() || !own_ship->at(s.t_s, ox, oy, heading)) {
          ++no_own_ship;
          continue;
        }
        p.x_m = ox + *s.range_m * std::sin(*s.bearing_deg * kDegToRad);
        p.y_m = oy + *s.range_m * std::cos(*s.bearing_deg * kDegToRad);
      } else if (s.geographic != truth.geographic) {
        throw std::runtime_error(file.file + ": positions are " +
                                 (s.geographic ? "geographic" : "network x_m/y_m") +
                                 " but the run's truth.csv has " +
                                 (truth.geographic ? "lat_deg/lon_deg" : "only x_m/y_m") +
                                 " (give the tracks in the truth's frame)");
      } else if (plane) {
        plane->to_plane(s.lat_deg, s.lon_deg, p.x_m, p.y_m);
      } else {
        p.x_m = s.x_m, p.y_m = s.y_m;
      }
      if (s.has_velocity) {
        p.has_velocity = true;
        p.vx_mps = s.sog_mps * std::sin(s.cog_deg * kDegToRad);
        p.vy_mps = s.sog_mps * std::cos(s.cog_deg * kDegToRad);
      }
      p.mmsi = s.mmsi;
      if (s.t_s < t0 - options.max_gap_s) ++early;
      if (s.t_s > t1 + options.max_gap_s) ++late;
      if (p.x_m < truth.min_x_m - kFarOutsideM || p.x_m > truth.max_x_m + kFarOutsideM ||
          p.y_m < truth.min_y_m - kFarOutsideM || p.y_m > truth.max_y_m + kFarOutsideM) {
        if (far++ == 0)
          first_far = "track " + s.track_id + " at t = " + std::to_string(s.t_s) + " s";
      }
      auto [it, added] = index.try_emplace(s.track_id, series.size());
      if (added) {
        series.emplace_back();
        series.back().samples.reserve(64);
      }
      series[it->second].samples.push_back(p);
      ++result.samples_used;
    }
    if (early || late)
      result.warnings.push_back(file.file + ": " + std::to_string(early + late) +
                                " reports outside the run's time (" + std::to_string(early) +
                                " before t = " + std::to_string(t0) + " s, " +
                                std::to_string(late) + " after t = " + std::to_string(t1) +
                                " s): wrong file, or a time offset (--start-utc)?");
    if (far)
      result.warnings.push_back(file.file + ": " + std::to_string(far) +
                                " reports more than 20 km outside the area of the run's truth, "
                                "the first: " +
                                first_far);
    if (no_own_ship)
      result.warnings.push_back(
          file.file + ": " + std::to_string(no_own_ship) + " TTM targets skipped: " +
          (options.own_ship_id.empty()
               ? "no --own-ship VESSEL given for their range and bearing"
               : "the own ship '" + options.own_ship_id + "' is not in the truth at their time"));
    result.warnings.insert(result.warnings.end(), file.warnings.begin(), file.warnings.end());
  }
  for (TrackSeries& s : series) {
    std::stable_sort(s.samples.begin(), s.samples.end(),
                     [](const PlaneSample& a, const PlaneSample& b) { return a.t_s < b.t_s; });
  }
  result.tracks_read = static_cast<long>(series.size());
  return series;
}

// The track's state at t_s (steps come in increasing time), or false when it has none then.
bool state_at(TrackSeries& s, double t_s, const ScoreOptions& o, TrackState& out) {
  auto& v = s.samples;
  while (s.cursor + 1 < v.size() && v[s.cursor + 1].t_s <= t_s + kSameTimeS) ++s.cursor;
  const PlaneSample& a = v[s.cursor];
  if (a.t_s > t_s + kSameTimeS) return false;
  out.mmsi = a.mmsi;
  if (std::abs(a.t_s - t_s) <= kSameTimeS) {
    out.x_m = a.x_m, out.y_m = a.y_m, out.has_velocity = a.has_velocity;
    out.vx_mps = a.vx_mps, out.vy_mps = a.vy_mps;
    return true;
  }
  if (s.cursor + 1 < v.size() && v[s.cursor + 1].t_s - a.t_s <= o.max_gap_s) {
    const PlaneSample& b = v[s.cursor + 1];
    const double f = (t_s - a.t_s) / (b.t_s - a.t_s);
    out.x_m = a.x_m + f * (b.x_m - a.x_m);
    out.y_m = a.y_m + f * (b.y_m - a.y_m);
    out.has_velocity = a.has_velocity && b.has_velocity;
    out.vx_mps = a.vx_mps + f * (b.vx_mps - a.vx_mps);
    out.vy_mps = a.vy_mps + f * (b.vy_mps - a.vy_mps);
    return true;
  }
  if (t_s - a.t_s <= o.hold_s) {
    const double dt = a.has_velocity ? t_s - a.t_s : 0.0;
    out.x_m = a.x_m + a.vx_mps * dt, out.y_m = a.y_m + a.vy_mps * dt;
    out.has_velocity = a.has_velocity;
    out.vx_mps = a.vx_mps, out.vy_mps = a.vy_mps;
    return true;
  }
  return false;
}

struct PlaneArea {
  std::string name;
  std::vector<std::array<double, 2>> ring;
};

std::vector<PlaneArea> to_plane(const std::vector<NamedArea>& areas, const TruthTable& truth) {
  std::vector<PlaneArea> out;
  std::optional<LocalPlane> plane;
  if (truth.geographic) plane.emplace(truth.reference);
  for (const NamedArea& a : areas) {
    PlaneArea p{a.name, {}};
    for (const auto& pos : a.ring) {
      double x = pos[0], y = pos[1];
      if (plane) plane->to_plane(pos[1], pos[0], x, y);
      p.ring.push_back({x, y});
    }
    out.push_back(std::move(p));
  }
  return out;
}

// One truth's record over the steps it spent in coverage.
struct TruthHistory {
  std::vector<int> covered_steps;
  std::vector<std::pair<int, int>> associations;  // (step, track series)
};

void add_truth_figures(const TruthHistory& h, const std::vector<StepScore>& steps, double step_s,
                       SiapSums& sums) {
  if (h.covered_steps.empty()) return;
  ++sums.truths;
  sums.truth_time_s += static_cast<double>(h.covered_steps.size()) * step_s;
  if (h.associations.empty()) {
    ++sums.never_tracked;
    return;
  }
  // Tracked steps, in order, and for each the tracks associated with the truth.
  std::vector<int> tracked;
  for (const auto& [step, track] : h.associations) {
    if (tracked.empty() || tracked.back() != step) tracked.push_back(step);
  }
  sums.tracked_time_s += static_cast<double>(tracked.size()) * step_s;
  sums.latencies_s.push_back(steps[static_cast<std::size_t>(tracked.front())].t_s -
                             steps[static_cast<std::size_t>(h.covered_steps.front())].t_s);
  // Per track, the positions (in `tracked`) where it is associated.
  std::map<int, std::vector<int>> positions;
  std::size_t pos = 0;
  for (const auto& [step, track] : h.associations) {
    while (tracked[pos] != step) ++pos;
    positions[track].push_back(static_cast<int>(pos));
  }
  // Longest segment: the most consecutive grid steps one track stayed associated.
  int longest = 0;
  for (const auto& [track, list] : positions) {
    int run = 1;
    for (std::size_t k = 1; k < list.size(); ++k) {
      const int a = tracked[static_cast<std::size_t>(list[k - 1])];
      const int b = tracked[static_cast<std::size_t>(list[k])];
      run = b == a + 1 ? run + 1 : 1;
      longest = std::max(longest, run);
    }
    longest = std::max(longest, run);
  }
  sums.longest_segment_sum_s += longest * step_s;
  // NU, the fewest tracks covering the tracked time: from the first tracked step, the track
  // that stays associated longest (over tracked steps), then from where it stops, again.
  std::vector<std::vector<int>> tracks_at(tracked.size());
  for (const auto& [track, list] : positions) {
    for (int p : list) tracks_at[static_cast<std::size_t>(p)].push_back(track);
  }
  int picks = 0;
  std::size_t at = 0;
  while (at < tracked.size()) {
    std::size_t best_end = at + 1;
    for (int track : tracks_at[at]) {
      const auto& list = positions[track];
      auto it = std::lower_bound(list.begin(), list.end(), static_cast<int>(at));
      std::size_t end = at;
      while (it != list.end() && static_cast<std::size_t>(*it) == end) ++it, ++end;
      best_end = std::max(best_end, end);
    }
    ++picks;
    at = best_end;
  }
  sums.track_number_changes += picks - 1;
}

}  // namespace

std::uint32_t default_mmsi(const std::string& vessel_id) {
  return 211000000u + static_cast<std::uint32_t>(core::hash_name(vessel_id) % 1000000u);
}

ScoreResult score_tracks(const TruthTable& truth, const std::vector<TrackFile>& files,
                         const ScoreOptions& options) {
  ScoreResult result;
  std::vector<TrackSeries> series = build_series(truth, files, options, result);

  // The time grid: the truth's steps, thinned to one per step_s when asked.
  std::vector<std::size_t> grid;
  for (std::size_t k = 0; k < truth.steps.size(); ++k) {
    if (grid.empty() || options.step_s <= 0 ||
        truth.steps[k].t_s >= truth.steps[grid.back()].t_s + options.step_s - kSameTimeS)
      grid.push_back(k);
  }
  if (options.step_s > 0) {
    result.step_s = options.step_s;
  } else if (grid.size() > 1) {
    std::vector<double> gaps;
    for (std::size_t k = 1; k < grid.size(); ++k)
      gaps.push_back(truth.steps[grid[k]].t_s - truth.steps[grid[k - 1]].t_s);
    std::nth_element(gaps.begin(), gaps.begin() + static_cast<long>(gaps.size() / 2), gaps.end());
    result.step_s = gaps[gaps.size() / 2];
  } else {
    result.step_s = 1.0;
  }

  // Coverage in the plane.
  std::optional<LocalPlane> plane;
  if (truth.geographic) plane.emplace(truth.reference);
  struct Circle {
    int vessel = -1;  // ≥ 0: centred on that vessel
    bool fixed = true;
    double x_m = 0, y_m = 0, r_m = 0;
    std::string name;
    bool seen = false;  // covered a truth at some step
  };
  std::vector<Circle> circles;
  std::size_t circles_seen = 0;
  for (const CoverageCircle& c : options.coverage.circles) {
    Circle k;
    k.r_m = c.radius_m;
    k.name = c.name;
    if (!c.vessel_id.empty()) {
      k.fixed = false;
      for (std::size_t v = 0; v < truth.vessels.size(); ++v) {
        if (truth.vessels[v].id == c.vessel_id) k.vessel = static_cast<int>(v);
      }
      if (k.vessel < 0) {
        result.warnings.push_back("coverage: " + c.name + ": the vessel '" + c.vessel_id +
                                  "' is not in the truth; its radar covers nothing");
        continue;
      }
    } else if (plane) {
      plane->to_plane(c.lat_deg, c.lon_deg, k.x_m, k.y_m);
    } else {
      k.x_m = c.lon_deg, k.y_m = c.lat_deg;
    }
    circles.push_back(k);
  }
  const std::vector<PlaneArea> limits = to_plane(options.coverage.limit_areas, truth);
  const std::vector<PlaneArea> areas = to_plane(options.coverage.report_areas, truth);
  for (const PlaneArea& a : areas) {
    result.by_area[a.name].has_truth_figures = false;
  }
  std::vector<std::uint32_t> truth_mmsi(truth.vessels.size());
  for (std::size_t v = 0; v < truth.vessels.size(); ++v) {
    const auto it = options.mmsi_of_vessel.find(truth.vessels[v].id);
    truth_mmsi[v] =
        it != options.mmsi_of_vessel.end() ? it->second : default_mmsi(truth.vessels[v].id);
  }

  std::vector<TruthHistory> history(truth.vessels.size());
  std::vector<int> previous_match(truth.vessels.size(), -1);
  std::vector<int> previous_present(truth.vessels.size(), -2);  // grid index last in X
  const double cp = std::pow(options.gospa_c_m, options.gospa_p);
  const double gamma_p = std::pow(options.switch_penalty_m, options.gospa_p);

  std::vector<TrackState> states;
  // Series by their first report, so that each step visits only the tracks alive then.
  std::vector<std::size_t> by_start(series.size());
  std::iota(by_start.begin(), by_start.end(), 0);
  std::stable_sort(by_start.begin(), by_start.end(), [&](std::size_t a, std::size_t b) {
    return series[a].samples.front().t_s < series[b].samples.front().t_s;
  });
  std::size_t next_to_start = 0;
  std::vector<std::size_t> active;
  const double linger_s = std::max(options.max_gap_s, options.hold_s);
  std::vector<PlanePoint> truth_xy, track_xy, x_set, y_set;
  std::vector<char> covered;
  std::vector<int> truth_of_track, vessel_pos, x_truth, y_track;
  std::vector<double> best_d;
  std::vector<const std::string*> area_names;
  for (std::size_t g = 0; g < grid.size(); ++g) {
    const TruthStep& step = truth.steps[grid[g]];
    const int gi = static_cast<int>(g);
    StepScore score;
    score.t_s = step.t_s;
    // Tracks present now: the series that have begun and not long ended, in series order.
    while (next_to_start < by_start.size() &&
           series[by_start[next_to_start]].samples.front().t_s <= step.t_s + kSameTimeS)
      active.push_back(by_start[next_to_start++]);
    std::sort(active.begin(), active.end());
    std::erase_if(active, [&](std::size_t s) {
      return series[s].samples.back().t_s + linger_s < step.t_s - kSameTimeS;
    });
    states.clear();
    for (std::size_t s : active) {
      TrackState st;
      st.series = static_cast<int>(s);
      if (state_at(series[s], step.t_s, options, st)) states.push_back(st);
    }
    // Truths and whether they count.
    const std::size_t n_truth = step.points.size();
    truth_xy.resize(n_truth);
    covered.assign(n_truth, 1);
    bool moving_circles = false;
    for (const Circle& c : circles) moving_circles |= !c.fixed;
    if (moving_circles) {
      vessel_pos.assign(truth.vessels.size(), -1);
      for (std::size_t i = 0; i < n_truth; ++i)
        vessel_pos[static_cast<std::size_t>(step.points[i].vessel)] = static_cast<int>(i);
    }
    for (std::size_t i = 0; i < n_truth; ++i) {
      const TruthPoint& p = step.points[i];
      truth_xy[i] = {p.x_m, p.y_m};
      bool in = circles.empty() && !options.coverage.sensors;
      if (options.coverage.sensors) in = options.coverage.sensors(grid[g], i);
      for (Circle& c : circles) {
        if (in && c.seen) continue;  // unseen circles are all asked, for the warning below
        double cx = c.x_m, cy = c.y_m;
        if (!c.fixed) {
          const int at = vessel_pos[static_cast<std::size_t>(c.vessel)];
          if (at < 0) continue;
          cx = step.points[static_cast<std::size_t>(at)].x_m;
          cy = step.points[static_cast<std::size_t>(at)].y_m;
        }
        if (length(p.x_m - cx, p.y_m - cy) <= c.r_m) {
          in = true;
          if (!c.seen) c.seen = true, ++circles_seen;
          if (circles_seen == circles.size()) break;
        }
      }
      if (in && !limits.empty()) {
        in = false;
        for (const PlaneArea& a : limits) in = in || inside_ring(a.ring, p.x_m, p.y_m);
      }
      covered[i] = in ? 1 : 0;
    }
    track_xy.resize(states.size());
    for (std::size_t j = 0; j < states.size(); ++j) track_xy[j] = {states[j].x_m, states[j].y_m};

    // SIAP association: gated optimal assignment, then left-over tracks to the nearest truth.
    const std::vector<GatedPair> pairs = pairs_within(truth_xy, track_xy, options.gate_m);
    const std::vector<int> matched = optimal_matching(
        pairs, static_cast<int>(n_truth), static_cast<int>(states.size()), options.gate_m, 1.0);
    truth_of_track.assign(states.size(), -1);
    for (std::size_t i = 0; i < n_truth; ++i) {
      if (matched[i] >= 0)
        truth_of_track[static_cast<std::size_t>(matched[i])] = static_cast<int>(i);
    }
    best_d.assign(states.size(), 1e300);
    std::vector<char> primary(states.size(), 0);
    for (std::size_t j = 0; j < states.size(); ++j) primary[j] = truth_of_track[j] >= 0;
    for (const GatedPair& e : pairs) {
      const auto j = static_cast<std::size_t>(e.track);
      if (!primary[j] && e.distance_m < best_d[j]) {
        best_d[j] = e.distance_m;
        truth_of_track[j] = e.truth;
      }
    }

    // Counts per table.
    std::vector<int> tracks_of_truth(n_truth, 0);
    x_set.clear(), y_set.clear(), x_truth.clear(), y_track.clear();
    for (std::size_t i = 0; i < n_truth; ++i) {
      if (covered[i]) {
        x_set.push_back(truth_xy[i]);
        x_truth.push_back(static_cast<int>(i));
      }
    }
    auto areas_of = [&](double x, double y) {
      area_names.clear();
      for (const PlaneArea& a : areas) {
        if (inside_ring(a.ring, x, y)) area_names.push_back(&a.name);
      }
    };
    for (std::size_t j = 0; j < states.size(); ++j) {
      const int i = truth_of_track[j];
      if (i >= 0 && !covered[static_cast<std::size_t>(i)]) continue;  // a truth that does not count
      y_set.push_back(track_xy[j]);
      y_track.push_back(static_cast<int>(j));
      ++score.tracks;
      if (i < 0) {
        ++result.all.track_steps, ++result.all.false_track_steps;
        areas_of(track_xy[j].x_m, track_xy[j].y_m);
        for (const std::string* a : area_names) {
          ++result.by_area[*a].track_steps, ++result.by_area[*a].false_track_steps;
        }
        continue;
      }
      const TruthPoint& p = step.points[static_cast<std::size_t>(i)];
      ++tracks_of_truth[static_cast<std::size_t>(i)];
      ++score.tracks_assigned;
      const double d = length(track_xy[j].x_m - p.x_m, track_xy[j].y_m - p.y_m);
      score.position_error_sum_m += d;
      const TrackState& st = states[j];
      const double dv = st.has_velocity ? length(st.vx_mps - p.vx_mps, st.vy_mps - p.vy_mps) : 0.0;
      const int id =
          !st.mmsi ? 0 : (*st.mmsi == truth_mmsi[static_cast<std::size_t>(p.vessel)] ? 1 : -1);
      history[static_cast<std::size_t>(p.vessel)].associations.push_back({gi, st.series});
      auto add = [&](SiapSums& s) {
        ++s.assigned_track_steps, ++s.track_steps;
        s.position_error_sum_m += d;
        if (st.has_velocity) s.velocity_error_sum_mps += dv, ++s.velocity_pairs;
        if (id > 0)
          ++s.id_correct;
        else if (id < 0)
          ++s.id_incorrect;
        else
          ++s.id_unknown;
      };
      add(result.all);
      SiapSums& by_type = result.by_type[truth.vessels[static_cast<std::size_t>(p.vessel)].type];
      by_type.has_false_tracks = false;
      add(by_type);
      areas_of(p.x_m, p.y_m);
      for (const std::string* a : area_names) add(result.by_area[*a]);
    }
    for (std::size_t i = 0; i < n_truth; ++i) {
      if (!covered[i]) continue;
      const TruthPoint& p = step.points[i];
      const bool tracked = tracks_of_truth[i] > 0;
      ++score.truths;
      if (tracked) ++score.truths_tracked;
      history[static_cast<std::size_t>(p.vessel)].covered_steps.push_back(gi);
      auto add = [&](SiapSums& s) {
        ++s.truth_steps;
        if (tracked) ++s.tracked_truth_steps;
      };
      add(result.all);
      SiapSums& by_type = result.by_type[truth.vessels[static_cast<std::size_t>(p.vessel)].type];
      by_type.has_false_tracks = false;
      add(by_type);
      areas_of(p.x_m, p.y_m);
      for (const std::string* a : area_names) add(result.by_area[*a]);
    }
    // Associations of one step are kept in track order; per truth they must be by step, then track.

    // GOSPA and OSPA on the truths that count and the tracks not taken by truths that do not.
    const std::vector<GatedPair> gpairs = pairs_within(x_set, y_set, options.gospa_c_m);
    const std::vector<int> gmatch =
        optimal_matching(gpairs, static_cast<int>(x_set.size()), static_cast<int>(y_set.size()),
                         options.gospa_c_m, options.gospa_p);
    int matches = 0;
    double localisation = 0.0, switches = 0.0;
    for (std::size_t a = 0; a < x_set.size(); ++a) {
      const int vessel = step.points[static_cast<std::size_t>(x_truth[a])].vessel;
      const auto v = static_cast<std::size_t>(vessel);
      int now = -1;
      if (gmatch[a] >= 0) {
        ++matches;
        const PlanePoint& t = y_set[static_cast<std::size_t>(gmatch[a])];
        localisation += power(length(t.x_m - x_set[a].x_m, t.y_m - x_set[a].y_m), options.gospa_p);
        now = states[static_cast<std::size_t>(y_track[static_cast<std::size_t>(gmatch[a])])].series;
      }
      // Switches only between consecutive steps a truth counts in (docs/score.md).
      if (previous_present[v] == gi - 1 && previous_match[v] != now)
        switches += (previous_match[v] >= 0 && now >= 0) ? 1.0 : 0.5;
      previous_match[v] = now;
      previous_present[v] = gi;
    }
    const double missed = static_cast<double>(x_set.size()) - matches;
    const double false_tracks = static_cast<double>(y_set.size()) - matches;
    score.gospa_localisation = localisation;
    score.gospa_missed = missed;
    score.gospa_false = false_tracks;
    score.gospa_switches = switches;
    score.gospa_m = std::pow(localisation + cp / 2.0 * (missed + false_tracks) + gamma_p * switches,
                             1.0 / options.gospa_p);
    const double n = static_cast<double>(std::max(x_set.size(), y_set.size()));
    score.ospa_m =
        n > 0 ? std::pow((localisation + cp * (n - matches)) / n, 1.0 / options.gospa_p) : 0.0;
    result.steps.push_back(score);
  }
  for (TruthHistory& h : history) std::sort(h.associations.begin(), h.associations.end());
  for (std::size_t v = 0; v < truth.vessels.size(); ++v) {
    add_truth_figures(history[v], result.steps, result.step_s, result.all);
    add_truth_figures(history[v], result.steps, result.step_s,
                      result.by_type[truth.vessels[v].type]);
  }
  for (auto& [type, sums] : result.by_type) sums.has_false_tracks = false;
  for (const Circle& c : circles)
    if (!c.seen)
      result.warnings.push_back("coverage: " + c.name + ": no truth within " +
                                std::to_string(static_cast<long>(c.r_m)) +
                                " m at any step: that sensor adds nothing to the score");
  return result;
}

}  // namespace vw::score
