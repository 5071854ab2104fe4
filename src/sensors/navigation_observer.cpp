#include "sensors/navigation_observer.h"

#include <cmath>
#include <cstdio>

#include "core/angles.h"
#include "core/config_error.h"
#include "sensors/sensor_factory.h"
#include "world/magnetic_variation.h"
#include "world/world_file.h"

namespace vw::sensors {

NavigationSensors::NavigationSensors(SensorsConfig config, std::uint64_t seed, bool georeferenced,
                                     const std::string& out_dir, ExtraFailures extra_failures)
    : config_(std::move(config)),
      extra_failures_(std::move(extra_failures)),
      seed_(seed),
      georeferenced_(georeferenced) {
  outputs_ = std::make_unique<NmeaOutputs>(config_.outputs, config_.file, out_dir);
  auto ranges = [](const nlohmann::json& list) {
    for (const auto& e : list) {
      const std::string t = e.value("type", "");
      if (t == "ultrasonic_distance" || t == "laser_distance") return true;
    }
    return false;
  };
  for (const auto& [k, v] : config_.by_type) need_rays_ = need_rays_ || ranges(v.first);
  for (const auto& [k, v] : config_.by_vessel) need_rays_ = need_rays_ || ranges(v.first);
  for (const auto& s : config_.shore_stations) need_rays_ = need_rays_ || ranges(s.equipment);
  if (need_rays_) rays_ = std::make_unique<RayWorld>(config_.segments.get());
  for (const auto& s : config_.shore_stations) {
    Station st{s, {}, {}};
    st.state.x_m = s.x_m;
    st.state.y_m = s.y_m;
    st.state.heading_rad =
        core::wrap_two_pi(core::deg_to_rad(s.heading_deg));  // true; grid at the first step
    stations_.push_back(std::move(st));
  }
  for (auto& st : stations_) {
    st.equipment =
        build(st.config.equipment, st.config.json_path + "/equipment", st.config.id, true);
    add_failures(st.equipment, extra_failures_.shore_stations, st.config.id);
  }
}

NavigationSensors::Equipment NavigationSensors::build(const nlohmann::json& list,
                                                      const std::string& path,
                                                      const std::string& platform, bool shore) {
  Equipment e;
  for (std::size_t i = 0; i < list.size(); ++i) {
    SensorBuild b{seed_, platform + "/" + list[i].value("id", list[i].value("type", std::string())),
                  georeferenced_, shore};
    auto s = make_sensor(list[i], config_.file, path + "/" + std::to_string(i), b);
    // IEC 61162-450 system function id: talker + a 4-digit instance number per talker.
    const std::string talker = s->common().talker == "P" ? "VW" : s->common().talker;
    const int n = ++source_counter_[talker];
    char sfi[8];
    std::snprintf(sfi, sizeof sfi, "%s%04d", talker.c_str(), n % 10000);
    s->set_source(sfi);
    e.sensors.push_back(std::move(s));
  }
  ++platforms_equipped_;
  return e;
}

void NavigationSensors::add_failures(
    Equipment& e, const std::map<std::string, ExtraFailures::BySensor>& by_platform,
    const std::string& platform) {
  const auto p = by_platform.find(platform);
  if (p == by_platform.end()) return;
  for (auto& s : e.sensors) {
    const auto f = p->second.find(s->common().name);
    if (f == p->second.end()) continue;
    for (const auto& failure : f->second) s->add_failure(failure);
  }
}

void NavigationSensors::add_extra_failures(const ExtraFailures& more) {
  auto merge = [](std::map<std::string, ExtraFailures::BySensor>& into,
                  const std::map<std::string, ExtraFailures::BySensor>& from) {
    for (const auto& [platform, by_sensor] : from) {
      for (const auto& [sensor, failures] : by_sensor) {
        auto& list = into[platform][sensor];
        list.insert(list.end(), failures.begin(), failures.end());
      }
    }
  };
  merge(extra_failures_.vessels, more.vessels);
  merge(extra_failures_.vessel_types, more.vessel_types);
  merge(extra_failures_.shore_stations, more.shore_stations);
  for (auto& [id, equipment] : vessels_) {
    add_failures(equipment, more.vessels, id);
    if (!equipment.type_name.empty())
      add_failures(equipment, more.vessel_types, equipment.type_name);
  }
  for (auto& st : stations_) add_failures(st.equipment, more.shore_stations, st.config.id);
}

void NavigationSensors::retire(const Equipment& e) {
  for (const auto& s : e.sensors) sentences_by_type_[std::string(s->type())] += s->sentences();
}

void NavigationSensors::on_step(const vessel::TrafficView& view) {
  ++step_;
  if (rays_) rays_->update(view);
  SensorWorld world{&view, config_.depth.get(), rays_.get(), config_.magnetic_variation.get()};
  for (std::size_t i = 0; i < view.vessels.size(); ++i) {
    const auto& v = view.vessels[i];
    Equipment* e = i < by_view_index_.size() && *by_view_index_[i].first == v.id
                       ? by_view_index_[i].second
                       : nullptr;
    if (!e) {
      auto it = vessels_.find(v.id);
      if (it == vessels_.end()) {
        const auto by_id = config_.by_vessel.find(v.id);
        const auto* spec = by_id != config_.by_vessel.end() ? &by_id->second : nullptr;
        if (!spec) {
          const auto by_type = config_.by_type.find(v.type.name);
          if (by_type != config_.by_type.end()) spec = &by_type->second;
        }
        it = vessels_
                 .emplace(v.id, spec ? build(spec->first, spec->second, v.id, false) : Equipment{})
                 .first;
        it->second.type_name = v.type.name;
        add_failures(it->second, extra_failures_.vessels, v.id);
        add_failures(it->second, extra_failures_.vessel_types, v.type.name);
      }
      e = &it->second;
      if (i >= by_view_index_.size()) by_view_index_.resize(i + 1);
      by_view_index_[i] = {&it->first, e};
    }
    e->seen_step = step_;
    const Platform p{v.id, &v.type, &v.state};
    for (auto& s : e->sensors) s->on_step(p, world, *outputs_);
  }
  for (auto& st : stations_) {
    if (!st.heading_in_grid) {  // the station's reference direction is given from true north
      const double gamma =
          core::true_north_grid_rad(view.georeference, {st.state.x_m, st.state.y_m});
      st.state.heading_rad = core::true_to_grid_rad(core::deg_to_rad(st.config.heading_deg), gamma);
      st.heading_in_grid = true;
    }
    const Platform p{st.config.id, nullptr, &st.state};
    for (auto& s : st.equipment.sensors) s->on_step(p, world, *outputs_);
  }
  // Vessels that left: their sensors go (ids are not reused by SUMO).
  if (vessels_.size() > view.vessels.size()) {
    for (auto it = vessels_.begin(); it != vessels_.end();) {
      if (it->second.seen_step != step_) {
        retire(it->second);
        it = vessels_.erase(it);
        by_view_index_.clear();  // may point at it
      } else {
        ++it;
      }
    }
  }
  outputs_->flush();
}

void NavigationSensors::finish() {
  for (const auto& [id, e] : vessels_) retire(e);
  for (const auto& st : stations_) retire(st.equipment);
  vessels_.clear();
  by_view_index_.clear();
  for (auto& st : stations_) st.equipment.sensors.clear();
  outputs_->finish();
}

nlohmann::json NavigationSensors::metrics() const {
  nlohmann::json m;
  m["sentences"] = outputs_->sentences();
  m["platforms_equipped"] = platforms_equipped_;
  nlohmann::json by_type = nlohmann::json::object();
  auto counts = sentences_by_type_;
  for (const auto& [id, e] : vessels_) {
    for (const auto& s : e.sensors) counts[std::string(s->type())] += s->sentences();
  }
  for (const auto& st : stations_) {
    for (const auto& s : st.equipment.sensors) counts[std::string(s->type())] += s->sentences();
  }
  for (const auto& [k, v] : counts) by_type[k] = v;
  m["sentences_by_sensor_type"] = by_type;
  m["sinks"] = outputs_->metrics();
  std::uint64_t dropped = 0;
  for (const auto& s : m["sinks"]) dropped += s.value("dropped", std::uint64_t{0});
  m["dropped"] = dropped;
  return m;
}

std::unique_ptr<vessel::StepObserver> build_navigation_sensors(
    const nlohmann::json& section, const std::string& scenario_file, std::uint64_t seed,
    const core::NetGeoreference* georeference, const std::string& out_dir,
    ExtraFailures extra_failures, const std::string& chart_world_file) {
  if (section.is_null()) return nullptr;
  SensorsConfig c = read_sensors_section(section, scenario_file, georeference != nullptr);
  if (!c.magnetic_variation_given && !chart_world_file.empty()) {
    // The scenario's chart gives the variation when the section does not.
    try {
      auto v = world::MagneticVariation::from_world(world::read_world_file(chart_world_file),
                                                    chart_world_file);
      if (v.has_values())
        c.magnetic_variation = std::make_shared<world::MagneticVariation>(std::move(v));
    } catch (const std::runtime_error& e) {
      throw core::ConfigError(scenario_file, "/world", e.what(),
                              "repair the chart's MAGVAR features, or give "
                              "/sensors/magnetic_variation (degrees east, or false)");
    }
  }
  return std::make_unique<NavigationSensors>(std::move(c), seed, georeference != nullptr, out_dir,
                                             std::move(extra_failures));
}

}  // namespace vw::sensors
