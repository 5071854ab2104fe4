#include "radar/radar_processor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "core/angles.h"
#include "core/config_error.h"
#include "core/random_stream.h"
#include "io/nmea_log_writer.h"
#include "io/output_file.h"
#include "io/pcap_writer.h"
#include "io/udp_sender.h"
#include "protocols/asterix_cat010.h"
#include "protocols/nmea_arpa.h"
#include "radar/arpa_target_numbers.h"
#include "radar/fixed_target_mask.h"
#include "radar/land_mask.h"
#include "radar/plot_extractor.h"
#include "radar/radar_tracker.h"

namespace vw::radar {

namespace cat = protocols::cat010;
namespace nmea = protocols::nmea;

namespace {

constexpr double kMetresPerNauticalMile = 1852.0;

// The tracks as CSV (t_s,id,x_m,y_m,lat_deg,lon_deg,sog_mps,cog_deg): an io::OutputFile, so it
// stays NAME.partial until the run completes, as every output does.
class TracksCsv {
 public:
  explicit TracksCsv(std::string path) : file_(std::move(path)) {
    file_.write("t_s,id,x_m,y_m,lat_deg,lon_deg,sog_mps,cog_deg\n");
  }
  void write(double t_s, int id, double x_m, double y_m, const std::optional<core::GeoPoint>& g,
             double sog_mps, double cog_deg) {
    file_.print("%.3f,%d,%.3f,%.3f,", t_s, id, x_m, y_m);
    if (g) {
      file_.print("%.8f,%.8f,", g->lat_deg, g->lon_deg);
    } else {
      file_.write(",,");
    }
    file_.print("%.4f,%.4f\n", sog_mps, cog_deg);
    ++rows_;
  }
  void finish() { file_.close(); }
  std::uint64_t rows() const { return rows_; }

 private:
  io::OutputFile file_;
  std::uint64_t rows_ = 0;
};

std::string with_suffix(const std::string& name, const std::string& suffix) {
  if (suffix.empty()) return name;
  const std::filesystem::path p(name);
  return (p.parent_path() / (p.stem().string() + suffix + p.extension().string())).string();
}

}  // namespace

struct RadarProcessor::Impl {
  ProcessingConfig config;
  RadarParameters p;
  RadarProcessorSetup setup;
  std::optional<PlotExtractor> extractor;
  std::optional<PlotModel> model;
  std::optional<LandMask> land_mask;
  std::optional<FixedTargetMask> fixed_targets;
  RadarTracker tracker;
  std::vector<RadarPlot> plots;       // of the current step
  std::vector<RadarPlot> last_plots;  // of the step end_step finished
  double x_m = 0, y_m = 0, gamma_rad = 0, own_east_mps = 0, own_north_mps = 0;
  int own_vessel = -1;
  std::optional<io::UdpSender> udp;
  std::optional<io::PcapWriter> pcap;
  io::Ipv4Endpoint source, destination;
  std::optional<TracksCsv> csv;
  std::optional<io::NmeaLogWriter> nmea_log;
  std::optional<io::UdpSender> nmea_udp;
  ArpaTargetNumbers ttm_numbers;
  std::uint64_t last_revolution = ~std::uint64_t{0};
  std::vector<double> cycle_starts_t_s;  // revolutions begun during the step
  std::uint64_t masked_plots = 0;        // model mode: plots inside the land mask, dropped
  std::uint64_t fixed_target_plots = 0;  // plots at charted point objects, dropped
  std::uint64_t plot_count = 0, false_plots = 0, reports = 0, datagrams = 0, sentences = 0;
  int clamped = 0;
  std::vector<PositionMeasurement> measurements;
  std::vector<double> ranges, azimuths;
  std::vector<std::vector<std::uint8_t>> records;

  std::shared_ptr<const StaticScene> world;

  Impl(const ProcessingConfig& c, const RadarParameters& params,
       std::shared_ptr<const StaticScene> w, const RadarProcessorSetup& s)
      : config(c),
        p(params),
        setup(s),
        tracker(c.tracker, params.rotation_period_s),
        world(std::move(w)) {
    if (c.land_mask.enabled && world) land_mask.emplace(c.land_mask, params);
    if (c.fixed_targets.enabled && world) fixed_targets.emplace(c.fixed_targets, params);
    start(s.start_t_s);
  }

  void start(double t_s) {
    setup.start_t_s = t_s;
    if (config.mode == ProcessingMode::kVideo) extractor.emplace(config, p, t_s);
    if (config.mode == ProcessingMode::kModel) {
      const double sea_state = model ? model->sea_state() : setup.sea_state;
      model.emplace(config, p, world, sea_state,
                    setup.seed ^ core::hash_name("radar.model." + setup.radar_id), t_s);
      model->set_rain(setup.rain);
    }
  }

  void note_revolutions(std::uint64_t first_spoke, std::uint64_t count) {
    const auto azimuths_per_rev = static_cast<std::uint64_t>(p.azimuths);
    for (std::uint64_t s = first_spoke; s < first_spoke + count;) {
      const std::uint64_t rev = s / azimuths_per_rev;
      if (rev != last_revolution) {
        last_revolution = rev;
        cycle_starts_t_s.push_back(setup.start_t_s +
                                   static_cast<double>(rev) * p.rotation_period_s);
      }
      s = (rev + 1) * azimuths_per_rev;
    }
  }

  void send(const std::vector<std::uint8_t>& d, double utc_s) {
    if (udp) udp->send(d);
    if (pcap) {
      const double whole = std::floor(utc_s);
      pcap->write_udp({static_cast<std::uint32_t>(whole),
                       static_cast<std::uint32_t>(std::lround((utc_s - whole) * 1e6))},
                      source, destination, d);
    }
    ++datagrams;
  }

  void send_nmea(double utc_s, const std::string& sentence) {
    if (nmea_log) nmea_log->write(utc_s, sentence);
    if (nmea_udp)
      nmea_udp->send({reinterpret_cast<const std::uint8_t*>(sentence.data()), sentence.size()});
    ++sentences;
  }

  std::optional<core::GeoPoint> geo(double x, double y) const {
    if (!setup.georeference) return std::nullopt;
    return setup.georeference->to_geo({x, y});
  }

  cat::TargetReport report_base(double t_s, double utc_step_s, double step_t_s) const {
    cat::TargetReport r;
    r.source = {setup.sac, setup.sic};
    r.time_of_day_s = std::fmod(utc_step_s + (t_s - step_t_s), 86400.0);
    return r;
  }

  // Offsets east/north of the antenna in the true frame.
  core::EastNorth true_offset(double x, double y) const {
    return core::grid_to_true({x - x_m, y - y_m}, gamma_rad);
  }
};

RadarProcessor::RadarProcessor(const ProcessingConfig& config, const RadarParameters& p,
                               std::shared_ptr<const StaticScene> world,
                               const RadarProcessorSetup& setup)
    : impl_(std::make_unique<Impl>(config, p, std::move(world), setup)) {
  Impl& m = *impl_;
  const ProcessingOutputConfig& o = config.output;
  const std::string at = setup.json_path + "/processing";
  m.source = {0x7F000001,
              o.source_port != 0 ? o.source_port : static_cast<std::uint16_t>(41000 + setup.index)};
  if (o.udp) {
    io::UdpSenderOptions u;
    u.host = o.udp_host;
    u.port = o.udp_port;
    try {
      m.udp.emplace(u);
    } catch (const io::UdpSenderError& e) {
      throw core::ConfigError(setup.scenario_file, at + "/udp", e.what(),
                              "a reachable host and port");
    }
    m.destination = {m.udp->destination_address(), o.udp_port};
  } else {
    m.destination = {0x7F000001, o.udp_port};
  }
  if (o.nmea_udp) {
    io::UdpSenderOptions u;
    u.host = o.nmea_udp_host;
    u.port = o.nmea_udp_port;
    u.bind_address = o.nmea_udp_bind_address;
    try {
      m.nmea_udp.emplace(u);
    } catch (const io::UdpSenderError& e) {
      throw core::ConfigError(setup.scenario_file, at + "/nmea_udp", e.what(),
                              "a reachable host and port");
    }
  }
  auto path = [&](const std::string& name) {
    return (std::filesystem::path(setup.out_dir) / with_suffix(name, setup.file_suffix)).string();
  };
  try {
    if (!o.pcap_file.empty()) m.pcap.emplace(path(o.pcap_file));
    if (!o.tracks_csv.empty()) m.csv.emplace(path(o.tracks_csv));
    if (!o.nmea_log.empty()) m.nmea_log.emplace(path(o.nmea_log), true);
  } catch (const std::exception& e) {
    throw core::ConfigError(setup.scenario_file, at, e.what());
  }
}

RadarProcessor::~RadarProcessor() = default;

ProcessingMode RadarProcessor::mode() const { return impl_->config.mode; }

void RadarProcessor::start(double t_s) {
  impl_->start(t_s);
  set_antenna(impl_->x_m, impl_->y_m, impl_->gamma_rad, impl_->own_vessel, impl_->own_east_mps,
              impl_->own_north_mps);
}

void RadarProcessor::set_antenna(double x_m, double y_m, double true_north_grid_rad, int own_vessel,
                                 double own_east_mps, double own_north_mps) {
  Impl& m = *impl_;
  m.x_m = x_m;
  m.y_m = y_m;
  m.gamma_rad = true_north_grid_rad;
  m.own_east_mps = own_east_mps;
  m.own_vessel = own_vessel;
  m.own_north_mps = own_north_mps;
  if (m.extractor) m.extractor->set_antenna(x_m, y_m, true_north_grid_rad);
  if (m.model) m.model->set_antenna(x_m, y_m, true_north_grid_rad, own_vessel);
  if (m.land_mask) m.land_mask->place(*m.world, x_m, y_m, true_north_grid_rad);
  if (m.fixed_targets) m.fixed_targets->place(m.world->world(), x_m, y_m, true_north_grid_rad);
}

void RadarProcessor::set_weather(double sea_state, const std::vector<RainCell>& rain) {
  impl_->setup.rain = rain;
  if (impl_->model) {
    impl_->model->set_sea_state(sea_state);
    impl_->model->set_rain(rain);
  }
}

void RadarProcessor::add_spokes(std::uint64_t first_spoke, std::uint32_t count,
                                const std::uint8_t* cells) {
  Impl& m = *impl_;
  if (!m.extractor) return;
  m.note_revolutions(first_spoke, count);
  const auto n = static_cast<std::size_t>(m.p.range_cells);
  const auto azimuths = static_cast<std::uint64_t>(m.p.azimuths);
  constexpr std::uint32_t kAhead = 2;  // spokes read ahead (the video is read once, from memory)
  for (std::uint32_t i = 0; i < count; ++i) {
    if (i + kAhead < count) {
      const std::uint8_t* next = cells + (i + kAhead) * n;
      for (std::size_t at = 0; at < n; at += 64) __builtin_prefetch(next + at);
    }
    // The land mask blanks its cells on the detector's own copy of the spoke.
    const std::span<const CellRun> blanked =
        m.land_mask ? m.land_mask->blanked(static_cast<std::uint32_t>((first_spoke + i) % azimuths))
                    : std::span<const CellRun>{};
    m.extractor->add_spoke(first_spoke + i, cells + i * n, m.plots, blanked);
  }
}

void RadarProcessor::sweep(std::uint64_t first_spoke, std::uint64_t count,
                           const std::vector<ModelTarget>& targets, double t_s) {
  Impl& m = *impl_;
  if (!m.model) return;
  m.note_revolutions(first_spoke, count);
  const std::size_t before = m.plots.size();
  m.model->sweep(first_spoke, count, targets, t_s, m.plots);
  if (m.land_mask) {
    const auto masked = std::remove_if(
        m.plots.begin() + static_cast<std::ptrdiff_t>(before), m.plots.end(),
        [&](const RadarPlot& q) { return m.land_mask->masked(q.range_m, q.azimuth_true_rad); });
    m.masked_plots += static_cast<std::uint64_t>(m.plots.end() - masked);
    m.plots.erase(masked, m.plots.end());
  }
}

void RadarProcessor::end_step(double t_s, double utc_s) {
  Impl& m = *impl_;
  m.records.clear();
  for (double start : m.cycle_starts_t_s) {
    cat::TargetReport r = m.report_base(start, utc_s, t_s);
    r.type = cat::MessageType::kStartOfUpdateCycle;
    m.records.push_back(cat::encode_record(r, &m.clamped));
  }
  m.cycle_starts_t_s.clear();

  if (m.fixed_targets) {
    const auto fixed = std::remove_if(m.plots.begin(), m.plots.end(), [&](const RadarPlot& q) {
      return m.fixed_targets->masked(q.range_m, q.azimuth_true_rad);
    });
    m.fixed_target_plots += static_cast<std::uint64_t>(m.plots.end() - fixed);
    m.plots.erase(fixed, m.plots.end());
  }
  // Plots: tracked in time order, reported as measured.
  std::stable_sort(m.plots.begin(), m.plots.end(),
                   [](const RadarPlot& a, const RadarPlot& b) { return a.t_s < b.t_s; });
  m.measurements.clear();
  m.ranges.clear();
  m.azimuths.clear();
  for (const RadarPlot& plot : m.plots) {
    ++m.plot_count;
    m.false_plots += plot.false_alarm;
    m.measurements.push_back(polar_measurement(plot.t_s, plot.x_m, plot.y_m, plot.range_m,
                                               plot.azimuth_true_rad + m.gamma_rad,
                                               plot.sigma_range_m, plot.sigma_azimuth_rad));
    m.ranges.push_back(plot.range_m);
    m.azimuths.push_back(plot.azimuth_true_rad);
    if (!m.config.output.send_plots) continue;
    cat::TargetReport r = m.report_base(plot.t_s, utc_s, t_s);
    if (const auto g = m.geo(plot.x_m, plot.y_m)) {
      r.lat_deg = g->lat_deg;
      r.lon_deg = g->lon_deg;
    }
    r.range_m = plot.range_m;
    r.azimuth_deg = core::rad_to_deg(plot.azimuth_true_rad);
    const core::EastNorth e = m.true_offset(plot.x_m, plot.y_m);
    r.x_m = e.east;
    r.y_m = e.north;
    r.size = cat::TargetSize{plot.range_extent_m, core::rad_to_deg(plot.azimuth_true_rad),
                             plot.range_m * plot.azimuth_extent_rad};
    r.amplitude = std::clamp(plot.peak_db, 0.0, 255.0);
    m.records.push_back(cat::encode_record(r, &m.clamped));
  }
  m.tracker.process(m.measurements, m.ranges, m.azimuths);
  m.last_plots.swap(m.plots);
  m.plots.clear();

  auto report_track = [&](const RadarTrack& t, bool last) {
    const Vector4& x = t.filter.state();
    const Matrix4& pc = t.filter.covariance();
    const core::EastNorth v = core::grid_to_true({x[2], x[3]}, m.gamma_rad);
    const double sog = std::hypot(v.east, v.north);
    const double cog_deg = core::rad_to_deg(core::heading_of_rad(v.east, v.north));
    const auto g = m.geo(x[0], x[1]);
    cat::TargetReport r = m.report_base(t.filter.t_s(), utc_s, t_s);
    if (g) {
      r.lat_deg = g->lat_deg;
      r.lon_deg = g->lon_deg;
    }
    r.range_m = t.plot_range_m;
    r.azimuth_deg = core::rad_to_deg(t.plot_azimuth_true_rad);
    const core::EastNorth e = m.true_offset(x[0], x[1]);
    r.x_m = e.east;
    r.y_m = e.north;
    r.ground_speed_mps = sog;
    r.track_angle_deg = cog_deg;
    r.vx_mps = v.east;
    r.vy_mps = v.north;
    r.track_number = t.number;
    cat::TrackStatus status;
    status.confirmed = t.confirmed;
    status.last_report = last;
    status.coasting = t.updated ? cat::Coasting::kNone : cat::Coasting::kUnpredictableAbsence;
    r.status = status;
    r.sigma = cat::PositionSigma{std::sqrt(pc[0][0]), std::sqrt(pc[1][1]), pc[0][1]};
    m.records.push_back(cat::encode_record(r, &m.clamped));
    ++m.reports;
    if (m.csv && !last) m.csv->write(t.filter.t_s(), t.number, x[0], x[1], g, sog, cog_deg);
    std::optional<int> ttm_number;
    if (m.nmea_log || m.nmea_udp)
      ttm_number = last ? m.ttm_numbers.held_by(t.number) : m.ttm_numbers.number_of(t.number);
    if (last) m.ttm_numbers.release(t.number);
    if (ttm_number) {
      const double utc = utc_s + (t.filter.t_s() - t_s);
      const double range_nm = std::hypot(e.east, e.north) / kMetresPerNauticalMile;
      // CPA/TCPA from the relative motion (target minus own ship, true frame).
      const core::EastNorth own =
          core::grid_to_true({m.own_east_mps, m.own_north_mps}, m.gamma_rad);
      const double rvx = v.east - own.east, rvy = v.north - own.north;
      const double rv2 = rvx * rvx + rvy * rvy;
      double tcpa_s = rv2 > 1e-9 ? -(e.east * rvx + e.north * rvy) / rv2 : 0.0;
      const double cx = e.east + rvx * tcpa_s, cy = e.north + rvy * tcpa_s;
      nmea::TtmData ttm;
      ttm.target_number = *ttm_number;
      ttm.distance_nm = range_nm;
      ttm.bearing_true_deg = core::rad_to_deg(core::heading_of_rad(e.east, e.north));
      ttm.speed_kn = core::mps_to_kn(sog);
      ttm.course_true_deg = cog_deg;
      ttm.cpa_nm = std::hypot(cx, cy) / kMetresPerNauticalMile;
      ttm.tcpa_min = tcpa_s / 60.0;
      ttm.status = last ? nmea::TargetStatus::kLost : nmea::TargetStatus::kTracking;
      ttm.utc_s = utc;
      m.send_nmea(utc_s, nmea::encode_ttm(ttm));
      nmea::TllData tll;
      tll.target_number = ttm.target_number;
      tll.position = g.value_or(core::GeoPoint{});
      tll.utc_s = utc;
      tll.status = ttm.status;
      if (g) m.send_nmea(utc_s, nmea::encode_tll(tll));
    }
  };
  for (const RadarTrack& t : m.tracker.tracks()) {
    if (t.confirmed && t.updated) report_track(t, false);
  }
  for (const RadarTrack& t : m.tracker.prune(t_s)) report_track(t, true);

  for (const auto& d : cat::pack_records(m.records)) m.send(d, utc_s);
}

const std::vector<RadarPlot>& RadarProcessor::step_plots() const { return impl_->last_plots; }
const std::vector<RadarTrack>& RadarProcessor::tracks() const { return impl_->tracker.tracks(); }

void RadarProcessor::finish() {
  Impl& m = *impl_;
  if (m.pcap) m.pcap->close();
  if (m.csv) m.csv->finish();
  if (m.nmea_log) m.nmea_log->finish();
}

nlohmann::json RadarProcessor::metrics() const {
  const Impl& m = *impl_;
  nlohmann::json j{{"mode", m.config.mode == ProcessingMode::kVideo ? "video" : "model"},
                   {"plots", m.plot_count},
                   {"tracks_started", m.tracker.tracks_started()},
                   {"tracks_confirmed", m.tracker.tracks_confirmed()},
                   {"track_reports", m.reports},
                   {"cat010_datagrams", m.datagrams},
                   {"clamped_fields", m.clamped}};
  if (m.model) {
    j["false_plots"] = m.false_plots;
    j["hidden_targets"] = m.model->hidden();
    j["rain_plots"] = m.model->rain_plots();
  }
  if (m.extractor) {
    j["detected_cells"] = m.extractor->detected_cells();
    j["dropped_clusters"] = m.extractor->dropped_clusters();
  }
  if (m.land_mask) {
    j["land_mask_cells"] = m.land_mask->masked_cells_per_revolution();
    j["land_mask_builds"] = m.land_mask->builds();
    if (m.model) j["land_masked_plots"] = m.masked_plots;
  }
  if (m.fixed_targets) {
    j["fixed_targets"] = m.fixed_targets->objects();
    j["fixed_target_plots"] = m.fixed_target_plots;
  }
  if (m.nmea_log || m.nmea_udp) {
    j["nmea_sentences"] = m.sentences;
    j["ttm_unnumbered_reports"] = m.ttm_numbers.refused();
  }
  if (m.nmea_udp) {
    const auto c = m.nmea_udp->counters();
    j["nmea_udp_sent"] = c.sent_datagrams;
    j["nmea_udp_dropped"] = c.dropped();
  }
  if (m.udp) {
    const auto c = m.udp->counters();
    j["udp_sent"] = c.sent_datagrams;
    j["udp_dropped"] = c.dropped();
  }
  return j;
}

}  // namespace vw::radar
