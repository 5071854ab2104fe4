// SUMO as a separate process, reached over TraCI through libtraci: for external clients that
// take the helm, and for watching the run in sumo-gui.
#define LIBTRACI 1
#include <libsumo/libtraci.h>

#define SUMO_API libtraci
#include "core/sumo_home.h"
#include "coupling/sumo_backend_impl.h"
#include "coupling/traci_proxy.h"

namespace vw::coupling {

std::unique_ptr<TrafficBackend> start_traci_server(const std::vector<std::string>& sumo_args,
                                                   const TraciServerSettings& settings) {
  if (settings.external_clients < 0) throw BackendError("the number of TraCI clients must be >= 0");
  vw::core::ensure_sumo_home();  // the sumo (or sumo-gui) child inherits it
  // External clients connect to our port; SUMO serves a free port behind it (traci_proxy.h).
  std::shared_ptr<TraciProxy> port;
  int sumo_port = settings.port;
  if (settings.external_clients > 0) {
    sumo_port = free_local_port();
    port = std::make_shared<TraciProxy>(settings.port, sumo_port, settings.check_parameter);
  }
  auto backend = std::make_unique<SumoBackend>([&] {
    std::vector<std::string> command{settings.gui ? "sumo-gui" : "sumo"};
    command.insert(command.end(), sumo_args.begin(), sumo_args.end());
    command.push_back("--num-clients");
    command.push_back(std::to_string(settings.external_clients + 1));
    if (settings.gui) {
      // Start the GUI running, not paused, so the user sees the traffic move at once; close it
      // with the run (a window left open would keep the run's process tree alive).
      command.insert(command.end(),
                     {"--start", "true", "--quit-on-end", "true", "--window-size", "1200,900"});
    }
    libtraci::Simulation::start(command, sumo_port);
    libtraci::Simulation::setOrder(1);  // we step first; external clients follow
  });
  backend->keep_alive(port);
  return backend;
}

}  // namespace vw::coupling
