// SUMO as a separate process, reached over TraCI through libtraci: for external clients that
// take the helm, and for watching the run in sumo-gui.
#define LIBTRACI 1
#include <libsumo/libtraci.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#define SUMO_API libtraci
#include "core/sumo_home.h"
#include "coupling/seconds_text.h"
#include "coupling/sumo_backend_impl.h"
#include "coupling/sumo_process.h"
#include "coupling/traci_proxy.h"

namespace vw::coupling {
namespace {

// What outlives the connection to SUMO: the port in front of it, released first (its relays
// hang up on SUMO), then SUMO itself, stopped and reaped.
struct TraciCompanions {
  std::unique_ptr<SumoProcess> sumo;
  std::unique_ptr<TraciProxy> port;
  ~TraciCompanions() {
    port.reset();
    sumo.reset();
  }
};

}  // namespace

std::unique_ptr<TrafficBackend> start_traci_server(const std::vector<std::string>& sumo_args,
                                                   const TraciServerSettings& settings) {
  if (settings.external_clients < 0) throw BackendError("the number of TraCI clients must be >= 0");
  if (!(settings.wait_for_clients_s > 0.0) || !std::isfinite(settings.wait_for_clients_s))
    throw BackendError("the wait for TraCI clients must be a positive number of seconds");
  if (!(settings.client_timeout_s > 0.0) || !std::isfinite(settings.client_timeout_s))
    throw BackendError("the TraCI client timeout must be a positive number of seconds");
  vw::core::ensure_sumo_home();  // the sumo (or sumo-gui) child inherits it
  auto companions = std::make_shared<TraciCompanions>();
  // External clients connect to our port; SUMO serves a free port behind it (traci_proxy.h).
  int sumo_port = settings.port;
  if (settings.external_clients > 0) {
    sumo_port = free_local_port();
    companions->port =
        std::make_unique<TraciProxy>(settings.port, sumo_port, settings.external_clients,
                                     settings.check_parameter, settings.client_timeout_s);
  }
  std::vector<std::string> command{settings.gui ? "sumo-gui" : "sumo"};
  command.insert(command.end(), sumo_args.begin(), sumo_args.end());
  command.insert(command.end(), {"--remote-port", std::to_string(sumo_port), "--num-clients",
                                 std::to_string(settings.external_clients + 1)});
  if (settings.gui) {
    // Start the GUI running, not paused, so the user sees the traffic move at once; close it
    // with the run (a window left open would keep the run's process tree alive).
    command.insert(command.end(),
                   {"--start", "true", "--quit-on-end", "true", "--window-size", "1200,900"});
  }
  companions->sumo = std::make_unique<SumoProcess>(command);
  if (companions->port) {
    // SUMO waits for every client before the first step, and so do we, but not forever.
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(settings.wait_for_clients_s));
    const int connected =
        companions->port->wait_for_clients(deadline, [&] { return companions->sumo->running(); });
    if (!companions->sumo->running()) {
      throw BackendError("SUMO could not load the scenario (" +
                         companions->sumo->ending().value_or("ended") +
                         "; its messages are above)");
    }
    if (connected < settings.external_clients) {
      companions->sumo->stop(0.0);
      throw NoClientError(
          std::to_string(connected) + " of " + std::to_string(settings.external_clients) +
          " TraCI client(s) connected to 127.0.0.1:" + std::to_string(settings.port) + " within " +
          seconds_text(settings.wait_for_clients_s) +
          " s; start the clients sooner, wait longer (--traci-wait S or traci.wait_for_client_s)"
          " or lower --traci-clients");
    }
  }
  auto backend = std::make_unique<SumoBackend>([&] {
    libtraci::Simulation::init(sumo_port);
    libtraci::Simulation::setOrder(1);  // we step first; external clients follow
  });
  TraciProxy* port = companions->port.get();
  backend->keep_alive(companions, [port] { return port ? port->counters() : TraciPortCounters{}; });
  return backend;
}

}  // namespace vw::coupling
