// The C++ example of docs/traci.md: an external autopilot written against SUMO's libtraci takes
// a vessel of a running vwsim, steers it onto 090° (true) at 3 m/s, and hands it back. SUMO's
// getAngle is grid north; vwsim publishes the true heading in vw.true_heading_deg.
// usage: traci_client_example PORT   (exit 0 when the vessel settled on the ordered heading)
#define LIBTRACI 1
#include <libsumo/libtraci.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using libtraci::Simulation;
using libtraci::Vehicle;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s PORT\n", argv[0]);
    return 2;
  }
  Simulation::init(std::atoi(argv[1]), 50);  // retry while vwsim starts SUMO
  Simulation::setOrder(2);                   // vwsim is client 1
  Simulation::step();
  const std::string id = Vehicle::getIDList().front();

  Vehicle::setParameter(id, "vw.control", "external");
  Vehicle::setParameter(id, "vw.heading_deg", "90");
  Vehicle::setParameter(id, "vw.speed_mps", "3");
  for (int step = 0; step < 400; ++step) {
    Simulation::step();
    if (step % 20 == 0) Vehicle::setParameter(id, "vw.heading_deg", "90");  // keep the lease
  }
  const double true_heading_deg = std::stod(Vehicle::getParameter(id, "vw.true_heading_deg"));
  const double heading_error_deg = std::remainder(true_heading_deg - 90.0, 360.0);
  const double stw = std::stod(Vehicle::getParameter(id, "vw.stw_mps"));
  std::printf("%s: heading error %.3f deg, speed through water %.3f m/s\n", id.c_str(),
              heading_error_deg, stw);
  Vehicle::setParameter(id, "vw.control", "pilot");
  Simulation::step();
  Simulation::close();
  return std::abs(heading_error_deg) < 0.5 && std::abs(stw - 3.0) < 0.05 ? 0 : 1;
}
