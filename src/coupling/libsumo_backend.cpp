// SUMO in-process through libsumo: the fast default.
#include <libsumo/libsumo.h>

#define SUMO_API libsumo
#include "core/sumo_home.h"
#include "coupling/sumo_backend_impl.h"

namespace vw::coupling {

std::unique_ptr<TrafficBackend> start_libsumo(const std::vector<std::string>& sumo_args) {
  vw::core::ensure_sumo_home();  // libsumo reads its schemas from SUMO_HOME
  return std::make_unique<SumoBackend>([&] {
    libsumo::Simulation::load(sumo_args);  // options only: libsumo takes no program name
    if (!libsumo::Simulation::isLoaded()) throw BackendError("SUMO did not load the scenario");
  });
}

}  // namespace vw::coupling
