#pragma once
// The vessel types the TraCI port checks orders against, kept by the run as vessels come and go
// and read by the port's relay threads (hence the lock).
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "vessel/vessel_type.h"

namespace vw::pilot {

class HelmParameterGate {
 public:
  void vessel_entered(const std::string& id, std::shared_ptr<const vessel::VesselType> type);
  void vessel_left(const std::string& id);
  // check_helm_parameter() with the vessel's type when it is under way.
  // Counts the refusals.
  std::optional<std::string> check(const std::string& id, const std::string& key,
                                   const std::string& value);
  long refused() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const vessel::VesselType>> types_;
  long refused_ = 0;
};

}  // namespace vw::pilot
