#include "scenario/scheduled_helm.h"

#include <cstdio>
#include <set>

namespace vw::scenario {
namespace {

std::string number_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6f", v);
  return buffer;
}

}  // namespace

ScheduledHelm::ScheduledHelm(const std::vector<ScenarioEvent>& events) {
  for (const auto& [event, helm] : events_of_kind<HelmEvent>(events))
    pending_.push_back({event, helm});
}

ScheduledHelm::StepResult ScheduledHelm::update(
    double t_s, const std::function<VesselAccess(const std::string&)>& find) {
  StepResult result;
  std::set<std::string> blocked;  // a vessel's later events wait behind its waiting one
  for (auto& p : pending_) {
    if (p.event->t_s > t_s + 1e-9) break;
    if (p.done || blocked.count(p.helm->vessel)) continue;
    const VesselAccess v = find(p.helm->vessel);
    if (!v.type) {
      blocked.insert(p.helm->vessel);
      continue;
    }
    p.done = true;
    ++applied_;
    auto it = helms_.find(p.helm->vessel);
    if (p.helm->hand_back) {
      if (it != helms_.end()) helms_.erase(it);
      result.handed_back.push_back(p.helm->vessel);
      continue;
    }
    if (it == helms_.end()) {
      it = helms_.emplace(p.helm->vessel, pilot::ExternalHelm(*v.type)).first;
      it->second.take_over(*v.state, t_s);
    }
    namespace keys = pilot::helm_keys;
    const std::pair<const char*, const std::optional<double>*> orders[] = {
        {keys::kRudderDeg, &p.helm->rudder_deg},
        {keys::kRpmStarboard, &p.helm->rpm},
        {keys::kRpmPort, &p.helm->rpm},
        {keys::kHeadingDeg, &p.helm->heading_deg},
        {keys::kSpeedMps, &p.helm->speed_mps}};
    for (const auto& [key, value] : orders) {
      if (!*value) continue;
      if (const auto error = it->second.apply(key, number_text(**value), t_s)) {
        result.messages.push_back(p.event->json_path + " (take_over of " + p.helm->vessel +
                                  "): " + *error);
      }
    }
  }
  return result;
}

const pilot::ExternalHelm* ScheduledHelm::helm(const std::string& vessel_id) const {
  const auto it = helms_.find(vessel_id);
  return it == helms_.end() ? nullptr : &it->second;
}

long ScheduledHelm::waiting(double t_s) const {
  long n = 0;
  for (const auto& p : pending_) n += !p.done && p.event->t_s <= t_s + 1e-9;
  return n;
}

long ScheduledHelm::not_reached(double t_s) const {
  long n = 0;
  for (const auto& p : pending_) n += p.event->t_s > t_s + 1e-9;
  return n;
}

std::vector<std::string> ScheduledHelm::never_applied(double t_s) const {
  std::vector<std::string> out;
  for (const auto& p : pending_) {
    if (p.done || p.event->t_s > t_s + 1e-9) continue;
    out.push_back("event " + p.event->json_path + " (" +
                  (p.helm->hand_back ? "hand_back" : "take_over") + " of " + p.helm->vessel +
                  " at t_s = " + number_text(p.event->t_s) +
                  ") never applied: the vessel was not under way after that time");
  }
  return out;
}

}  // namespace vw::scenario
