#include "pilot/helm_parameter_gate.h"

#include "pilot/external_helm.h"

namespace vw::pilot {

void HelmParameterGate::vessel_entered(const std::string& id,
                                       std::shared_ptr<const vessel::VesselType> type) {
  std::lock_guard lock(mutex_);
  types_[id] = std::move(type);
}

void HelmParameterGate::vessel_left(const std::string& id) {
  std::lock_guard lock(mutex_);
  types_.erase(id);
}

std::optional<std::string> HelmParameterGate::check(const std::string& id, const std::string& key,
                                                    const std::string& value) {
  std::shared_ptr<const vessel::VesselType> type;
  {
    std::lock_guard lock(mutex_);
    const auto it = types_.find(id);
    if (it != types_.end()) type = it->second;
  }
  auto error = check_helm_parameter(type.get(), key, value);
  if (error) {
    std::lock_guard lock(mutex_);
    ++refused_;
  }
  return error;
}

long HelmParameterGate::refused() const {
  std::lock_guard lock(mutex_);
  return refused_;
}

}  // namespace vw::pilot
