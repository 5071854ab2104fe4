// Cost of the vessel model and the pilot per vessel-step (Google Benchmark).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "pilot/route_pilot.h"
#include "vessel/nomoto_model.h"
#include "vessel/vessel_library.h"
#include "world/flow_spec.h"
#include "world/river_current_field.h"

namespace {

const vw::vessel::VesselType& type(const char* name) {
  static vw::vessel::VesselLibrary library = [] {
    vw::vessel::VesselLibrary l;
    l.add_directory(vw::vessel::default_vessel_library_directory());
    return l;
  }();
  static std::map<std::string, std::shared_ptr<const vw::vessel::VesselType>> cache;
  auto& t = cache[name];
  if (!t) t = library.find(name);
  return *t;
}

// One RK4 step (with actuators and the drift lookup) of one vessel.
void BM_Rk4StepPerVessel(benchmark::State& state) {
  const auto& t = type(state.range(0) == 0 ? "mariner" : "frigate");
  vw::vessel::VesselState s;
  s.speed_mps = 7.0;
  const vw::world::Environment env;
  const vw::vessel::VesselOrders orders{0.1, 80.0, 80.0};
  double time = 0.0;
  for (auto _ : state) {
    vw::vessel::advance_vessel(t, orders, env, time, 0.1, 0.1, s);
    time += 0.1;
    benchmark::DoNotOptimize(s);
  }
  state.SetLabel(t.name);
}
BENCHMARK(BM_Rk4StepPerVessel)->Arg(0)->Arg(1);

// The same step in a river current (a 100-point axis, closest-segment search) and a gusty wind.
void BM_Rk4StepPerVesselRiverAndGusts(benchmark::State& state) {
  const auto& t = type("inland_motor_cargo");
  vw::world::RiverCurrentSettings river;
  for (int i = 0; i < 100; ++i) {
    river.axis_m.emplace_back(300.0 * std::sin(i / 10.0), 100.0 * i);
    river.axis_km.push_back(0.1 * i);
  }
  river.speed_mps_by_km = vw::core::LinearTable({0.0, 5.0, 10.0}, {1.0, 1.5, 1.2});
  river.bank_distance_m = 150.0;
  vw::world::FlowSpec current;
  current.field = std::make_shared<vw::world::RiverCurrentField>(river);
  vw::world::FlowSpec wind;
  wind.east_mps = 5.0;
  wind.gusts = vw::world::GustSettings{1.5, 8.0, 10.0, 30.0, 0.5};
  const auto env = vw::world::build_environment(current, wind, 1);
  // Every step starts from the same point in the fairway (the vessel would otherwise leave
  // the meandering river and measure the out-of-water search).
  vw::vessel::VesselState start;
  start.speed_mps = 4.0;
  start.y_m = 5000.0;
  start.x_m = 300.0 * std::sin(5.0);
  vw::vessel::VesselState s;
  const vw::vessel::VesselOrders orders{0.05, 300.0, 300.0};
  double time = 0.0;
  for (auto _ : state) {
    s = start;
    vw::vessel::advance_vessel(t, orders, env, time, 0.1, 0.1, s);
    time += 0.1;
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_Rk4StepPerVesselRiverAndGusts);

// 10,000 vessels of mixed types, one RK4 sub-step each per iteration: the figure per vessel
// includes cache misses of a large fleet (items/s = vessel-steps/s).
void BM_Rk4StepFleetOf10000(benchmark::State& state) {
  const char* names[] = {"inland_motor_cargo", "push_convoy",    "passenger_rhine", "tug",
                         "recreational",       "coastal_feeder", "tanker",          "ferry"};
  std::vector<const vw::vessel::VesselType*> types;
  std::vector<vw::vessel::VesselState> states(10000);
  for (std::size_t i = 0; i < states.size(); ++i) {
    types.push_back(&type(names[i % 8]));
    states[i].speed_mps = types.back()->service_speed_mps;
    states[i].x_m = 10.0 * static_cast<double>(i);
  }
  const vw::world::Environment env;
  double time = 0.0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < states.size(); ++i) {
      vw::vessel::advance_vessel(*types[i], {0.05, 100.0, 100.0}, env, time, 0.1, 0.1, states[i]);
    }
    time += 0.1;
    benchmark::DoNotOptimize(states.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(states.size()));
}
BENCHMARK(BM_Rk4StepFleetOf10000)->Unit(benchmark::kMillisecond);

// Pilot decision on a 20 km route with shape points every 50 m.
void BM_PilotSteerPerVessel(benchmark::State& state) {
  const auto& t = type("inland_motor_cargo");
  vw::pilot::RoutePath path;
  std::vector<std::pair<double, double>> shape;
  for (int i = 0; i <= 400; ++i) shape.emplace_back(300.0 * std::sin(i / 40.0), 50.0 * i);
  path.append_lane("e", 0, 5.0, shape);
  vw::pilot::RoutePilot pilot(t);
  vw::vessel::VesselState s;
  s.speed_mps = 4.5;
  s.y_m = 5000.0;
  pilot.locate(path, s);
  for (auto _ : state) {
    benchmark::DoNotOptimize(pilot.steer(path, s));
  }
}
BENCHMARK(BM_PilotSteerPerVessel);

}  // namespace

BENCHMARK_MAIN();
