#pragma once
// Small fakes for the navigation sensor tests: one vessel on a straight course in a TrafficView,
// a sink that keeps the sentences, sensors built from JSON entries as the scenario gives them, and
// a shell runner for the independent decoders.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sensors/sensor.h"
#include "sensors/sensor_factory.h"
#include "vessel/traffic_view.h"

namespace vw::sensors::test {

// A sentence as the sink kept it (Sentence itself only views the sensor's buffer).
struct CapturedSentence {
  std::string platform_id;
  std::string source;
  double utc_s = 0.0;
  std::string text;
};

struct CapturingSink : SentenceSink {
  std::vector<CapturedSentence> sentences;
  void emit(const Sentence& s) override {
    sentences.push_back(
        {std::string(s.platform_id), std::string(s.source), s.utc_s, std::string(s.text)});
  }
  std::vector<std::string> texts(const std::string& formatter) const {
    std::vector<std::string> out;
    for (const auto& s : sentences) {
      if (s.text.size() > 6 && s.text.find(formatter) == 3) out.push_back(s.text);
    }
    return out;
  }
};

inline vessel::VesselType test_type() {
  vessel::VesselType t;
  t.name = "test_ship";
  t.length_m = 100.0;
  t.beam_m = 10.0;
  t.draft_m = 3.0;
  return t;
}

inline std::unique_ptr<Sensor> sensor_from(const std::string& json, bool georeferenced = true,
                                           std::uint64_t seed = 42,
                                           const std::string& stream = "own/s") {
  SensorBuild b{seed, stream, georeferenced, false};
  return make_sensor(nlohmann::json::parse(json), "test.json", "/sensors/vessels/own/0", b);
}

// Steps one vessel through time; `move` may change its state before each step.
struct OneVesselWorld {
  vessel::VesselType type = test_type();
  vessel::VesselState state;
  std::string id = "own";
  double t_s = 0.0;
  double step_s = 1.0;
  double utc0_s = 1781078400.0;
  const core::NetGeoreference* geo = nullptr;
  const DepthLookup* depth = nullptr;
  const RayWorld* rays = nullptr;
  const world::MagneticVariation* magnetic_variation = nullptr;
  world::Environment environment;
  std::vector<std::pair<std::string, vessel::VesselState>> others;  // other vessels (same type)

  vessel::TrafficView view() {
    vessel::TrafficView v;
    v.t_s = t_s;
    v.step_s = step_s;
    v.utc_s = utc0_s + t_s;
    v.georeference = geo;
    v.environment = &environment;
    v.vessels.push_back({id, type, state});
    for (const auto& [oid, os] : others) v.vessels.push_back({oid, type, os});
    return v;
  }
  // Advances by one step with constant velocity and runs the sensor.
  void step(Sensor& s, SentenceSink& sink) {
    t_s += step_s;
    state.x_m += state.ground_east_mps * step_s;
    state.y_m += state.ground_north_mps * step_s;
    state.heading_rad += state.rot_radps * step_s;
    const vessel::TrafficView v = view();
    SensorWorld w{&v, depth, rays, magnetic_variation};
    s.on_step(Platform{id, &type, &state}, w, sink);
  }
};

// Mean, standard deviation and the lag-k autocorrelation of a series.
struct SeriesStats {
  double mean = 0.0;
  double sigma = 0.0;
  double autocorrelation(const std::vector<double>& x, std::size_t lag) const {
    double num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      den += (x[i] - mean) * (x[i] - mean);
      if (i + lag < x.size()) num += (x[i] - mean) * (x[i + lag] - mean);
    }
    return num / den;
  }
};

inline SeriesStats stats_of(const std::vector<double>& x) {
  SeriesStats s;
  for (double v : x) s.mean += v;
  s.mean /= static_cast<double>(x.size());
  for (double v : x) s.sigma += (v - s.mean) * (v - s.mean);
  s.sigma = std::sqrt(s.sigma / static_cast<double>(x.size() - 1));
  return s;
}

// Runs a shell command (an independent decoder) and returns its standard output.
inline std::string run(const std::string& command, int* status) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  *status = ::pclose(pipe);
  return out;
}

}  // namespace vw::sensors::test
