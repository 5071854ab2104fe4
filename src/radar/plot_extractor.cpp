#include "radar/plot_extractor.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"

namespace vw::radar {

double plot_range_sigma_m(const RadarParameters& p) {
  return std::max(p.cell_size_m(), p.range_resolution_m()) / std::sqrt(12.0);
}

double plot_azimuth_sigma_rad(const RadarParameters& p) {
  return p.horizontal_beam_rad() / std::sqrt(12.0);
}

PlotExtractor::PlotExtractor(const ProcessingConfig& config, const RadarParameters& p,
                             double start_t_s)
    : config_(config),
      p_(p),
      start_t_s_(start_t_s),
      cfar_(config.cfar, p.counts_per_db(), p.video_bits) {}

void PlotExtractor::set_antenna(double x_m, double y_m, double true_north_grid_rad) {
  x_m_ = x_m;
  y_m_ = y_m;
  gamma_rad_ = true_north_grid_rad;
}

void PlotExtractor::absorb(Cluster& into, Cluster& from, std::uint64_t spoke) {
  // Bring both to last_spoke = spoke (a cluster last seen one spoke earlier has nothing yet on
  // this spoke), then join sums and intervals.
  for (Cluster* c : {&into, &from}) {
    if (c->last_spoke + 1 == spoke) {
      c->prev_lo = c->last_lo;
      c->prev_hi = c->last_hi;
      c->last_lo = 0;
      c->last_hi = -1;
      c->last_spoke = spoke;
    }
  }
  auto join = [](int& lo, int& hi, int lo2, int hi2) {
    if (hi2 < lo2) return;
    if (hi < lo) {
      lo = lo2;
      hi = hi2;
      return;
    }
    lo = std::min(lo, lo2);
    hi = std::max(hi, hi2);
  };
  join(into.last_lo, into.last_hi, from.last_lo, from.last_hi);
  join(into.prev_lo, into.prev_hi, from.prev_lo, from.prev_hi);
  into.weight += from.weight;
  into.weighted_cell += from.weighted_cell;
  into.weighted_spoke += from.weighted_spoke;
  into.cells += from.cells;
  into.cell_lo = std::min(into.cell_lo, from.cell_lo);
  into.cell_hi = std::max(into.cell_hi, from.cell_hi);
  into.first_spoke = std::min(into.first_spoke, from.first_spoke);
  into.peak.add(from.peak);
  from.open = false;
}

void PlotExtractor::add_spoke(std::uint64_t spoke, const std::uint8_t* counts,
                              std::vector<RadarPlot>& out, std::span<const CellRun> blanked) {
  detections_.clear();
  cfar_.detect(counts, p_.range_cells, detections_, blanked);
  detected_cells_ += detections_.size();
  runs_.clear();
  for (const CellDetection& d : detections_) {
    if (runs_.empty() || runs_.back().hi + 1 != d.cell) {
      runs_.push_back({d.cell, d.cell, 0, 0, {}});
    }
    Run& r = runs_.back();
    r.hi = d.cell;
    r.weight += d.power;
    r.weighted_cell += static_cast<double>(d.power) * d.cell;
    r.peak.add(d.ratio);
  }
  // One pass over the clusters: those the previous spoke did not extend are finished (closed in
  // their order), the others kept in theirs. Spokes in order (the usual case): every cluster
  // kept was extended by the previous spoke. Then a run touches the clusters whose cells on the
  // previous spoke overlap it, or what absorbed them earlier on this spoke; found by a sweep
  // over those intervals sorted by their start, as runs come in ascending cells (an interval
  // that ended before a run cannot touch a later one). A merged cluster's joined interval
  // touches a later run only where one of its parts does: the run that joined them covered the
  // gap between them.
  bool in_order = true;
  previous_.clear();
  std::size_t kept = 0;
  for (std::size_t k = 0; k < clusters_.size(); ++k) {
    Cluster& c = clusters_[k];
    if (!c.open) continue;
    if (c.last_spoke + 1 < spoke) {
      close(c, out);
      continue;
    }
    in_order = in_order && c.last_spoke + 1 == spoke;
    if (c.last_hi >= c.last_lo) previous_.push_back({c.last_lo, c.last_hi, kept});
    if (kept != k) clusters_[kept] = c;
    ++kept;
  }
  clusters_.resize(kept);
  if (!in_order) previous_.clear();
  const double spoke_centre = static_cast<double>(spoke) + 0.5;
  std::sort(previous_.begin(), previous_.end(),
            [](const Interval& a, const Interval& b) { return a.lo < b.lo; });
  absorbed_into_.resize(clusters_.size());
  for (std::size_t k = 0; k < clusters_.size(); ++k) absorbed_into_[k] = k;
  auto survivor = [&](std::size_t k) {
    while (absorbed_into_[k] != k) k = absorbed_into_[k];
    return k;
  };
  std::size_t next_interval = 0;
  active_.clear();
  for (const Run& r : runs_) {
    touching_.clear();
    if (in_order) {
      while (next_interval < previous_.size() && previous_[next_interval].lo <= r.hi)
        active_.push_back(next_interval++);
      std::erase_if(active_, [&](std::size_t a) { return previous_[a].hi < r.lo; });
      for (const std::size_t a : active_) touching_.push_back(survivor(previous_[a].cluster));
      if (touching_.size() > 1) {
        std::sort(touching_.begin(), touching_.end());
        touching_.erase(std::unique(touching_.begin(), touching_.end()), touching_.end());
      }
    } else {
      for (std::size_t k = 0; k < clusters_.size(); ++k) {
        const Cluster& c = clusters_[k];
        if (!c.open) continue;
        int lo = 0, hi = -1;  // the cluster's cells on the previous spoke
        if (c.last_spoke + 1 == spoke) {
          lo = c.last_lo;
          hi = c.last_hi;
        } else if (c.last_spoke == spoke) {
          lo = c.prev_lo;
          hi = c.prev_hi;
        }
        if (hi >= lo && r.lo <= hi && r.hi >= lo) touching_.push_back(k);
      }
    }
    if (touching_.empty()) {
      Cluster c;
      c.cell_lo = r.lo;
      c.cell_hi = r.hi;
      c.first_spoke = c.last_spoke = spoke;
      clusters_.push_back(c);
      touching_.push_back(clusters_.size() - 1);
    }
    Cluster& c = clusters_[touching_.front()];
    for (std::size_t k = 1; k < touching_.size(); ++k) {
      absorb(c, clusters_[touching_[k]], spoke);
      if (touching_[k] < absorbed_into_.size()) absorbed_into_[touching_[k]] = touching_.front();
    }
    if (c.last_spoke + 1 == spoke) {
      c.prev_lo = c.last_lo;
      c.prev_hi = c.last_hi;
      c.last_lo = r.lo;
      c.last_hi = r.hi;
      c.last_spoke = spoke;
    } else if (c.last_hi < c.last_lo) {
      c.last_lo = r.lo;
      c.last_hi = r.hi;
    } else {
      c.last_lo = std::min(c.last_lo, r.lo);
      c.last_hi = std::max(c.last_hi, r.hi);
    }
    c.weight += r.weight;
    c.weighted_cell += r.weighted_cell;
    c.weighted_spoke += r.weight * spoke_centre;
    c.cells += r.hi - r.lo + 1;
    c.cell_lo = std::min(c.cell_lo, r.lo);
    c.cell_hi = std::max(c.cell_hi, r.hi);
    c.peak.add(r.peak);
  }
  // A cluster going round a whole revolution (a ring of clutter) is closed before it wraps.
  for (Cluster& c : clusters_) {
    if (c.open && c.last_spoke - c.first_spoke + 1 >= static_cast<std::uint64_t>(p_.azimuths))
      close(c, out);
  }
}

void PlotExtractor::flush(std::vector<RadarPlot>& out) {
  for (Cluster& c : clusters_) {
    if (c.open) close(c, out);
  }
  clusters_.clear();
}

void PlotExtractor::close(Cluster& c, std::vector<RadarPlot>& out) {
  c.open = false;
  // Most clusters are a noise spike or two: dropped by their size before any plot is made.
  if (c.cells < config_.cluster.min_cells || c.cells > config_.cluster.max_cells) {
    ++dropped_clusters_;
    return;
  }
  const double cell_m = p_.cell_size_m();
  const double spoke_rad = 2.0 * core::kPi / p_.azimuths;
  RadarPlot plot;
  plot.cells = c.cells;
  plot.range_m = (c.weighted_cell / c.weight + 0.5) * cell_m;
  const double spoke = c.weighted_spoke / c.weight;  // centre of the spoke, absolute
  const double revolutions = spoke / p_.azimuths;
  plot.azimuth_true_rad = (revolutions - std::floor(revolutions)) * 2.0 * core::kPi;
  plot.t_s = start_t_s_ + revolutions * p_.rotation_period_s;
  plot.range_extent_m = (c.cell_hi - c.cell_lo + 1) * cell_m;
  plot.azimuth_extent_rad = static_cast<double>(c.last_spoke - c.first_spoke + 1) * spoke_rad;
  const double across_m = plot.range_m * plot.azimuth_extent_rad;
  if (plot.azimuth_extent_rad < config_.cluster.min_beam_fraction * p_.horizontal_beam_rad() ||
      plot.range_m < config_.cluster.min_range_m ||
      plot.range_extent_m > config_.cluster.max_extent_m ||
      across_m > config_.cluster.max_extent_m + plot.range_m * p_.horizontal_beam_rad()) {
    ++dropped_clusters_;
    return;
  }
  plot.peak_db = c.peak.db(0.0f);  // for the plots kept only; a peak is never below 0 dB
  const double grid_rad = plot.azimuth_true_rad + gamma_rad_;
  plot.x_m = x_m_ + plot.range_m * std::sin(grid_rad);
  plot.y_m = y_m_ + plot.range_m * std::cos(grid_rad);
  plot.sigma_range_m = plot_range_sigma_m(p_);
  plot.sigma_azimuth_rad = plot_azimuth_sigma_rad(p_);
  out.push_back(plot);
}

}  // namespace vw::radar
