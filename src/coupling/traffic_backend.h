#pragma once
// What the simulation needs from SUMO, without SUMO's headers: the only implementation that
// talks to SUMO lives in libsumo_backend.cpp, so tests can drive the runner with a fake.
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace vw::coupling {

using Shape = std::vector<std::pair<double, double>>;  // (x, y) in metres, network frame

// One piece of a vessel's route: a lane to follow (route edges and the junction lanes between).
struct RouteLane {
  std::string edge_id;  // the route edge this lane belongs to ("" for a junction lane)
  std::string lane_id;
  int lane_index = 0;
  double speed_limit_mps = 0.0;
  Shape shape;
  double width_m = 0.0;  // 0: unknown
};

struct Placement {
  double x_m = 0.0;
  double y_m = 0.0;
  double angle_deg = 0.0;  // SUMO angle: clockwise from north
  double speed_mps = 0.0;
};

// What SUMO needs to know of a library vessel type to insert vessels of it.
struct VesselTypeSpec {
  std::string name;
  double length_m = 0.0;
  double beam_m = 0.0;
  double max_speed_mps = 0.0;
};

// A SUMO error raised by one call: names the vessel and what went wrong. The run goes on.
class BackendError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Too few TraCI clients connected within the wait: a fault of the clients, not of the scenario.
class NoClientError : public BackendError {
 public:
  using BackendError::BackendError;
};

// What vwsim's TraCI port saw of its external clients (docs/traci.md, "Faults").
struct TraciPortCounters {
  long clients_served = 0;       // took one of the places and were relayed to SUMO
  long clients_lost = 0;         // went away without close(): killed, reset, network gone
  long connections_refused = 0;  // not TraCI, silent, cut off mid-message, or no place left
  long clients_timed_out = 0;    // the run waited for them longer than the client timeout
  long commands_refused = 0;     // malformed commands answered with a TraCI error, not sent on
};

class TrafficBackend {
 public:
  virtual ~TrafficBackend() = default;
  // Advances SUMO by one step and returns the new simulation time.
  virtual double step() = 0;
  virtual double time_s() const = 0;
  virtual double step_length_s() const = 0;
  virtual std::vector<std::string> departed_ids() = 0;
  virtual std::vector<std::string> arrived_ids() = 0;
  // Vehicles SUMO still expects (running + waiting to depart).
  virtual int expected_count() = 0;
  // The vessel's route as lanes, starting on its departure lane. Throws BackendError.
  virtual std::vector<RouteLane> route_lanes(const std::string& vessel_id) = 0;
  virtual Placement placement(const std::string& vessel_id) = 0;
  virtual std::string type_id(const std::string& vessel_id) = 0;
  // A parameter of the vessel's vType ("" when not set).
  virtual std::string type_parameter(const std::string& type_id, const std::string& key) = 0;
  // The vTypes SUMO has loaded so far (those of later route chunks come with their vessels).
  virtual std::vector<std::string> type_ids() { return {}; }
  // A vType's length and width as SUMO spaces and inserts its vessels; nullopt when unknown.
  virtual std::optional<std::pair<double, double>> type_length_width_m(const std::string& type_id) {
    (void)type_id;
    return std::nullopt;
  }
  // Gives a vType (and so its vessels already in the net) this length and width.
  virtual void set_type_length_width_m(const std::string& type_id, double length_m,
                                       double width_m) {
    (void)type_id, (void)length_m, (void)width_m;
  }
  // Places the vessel exactly at (x, y) on its route (moveToXY with keepRoute=3).
  virtual void move(const std::string& vessel_id, const std::string& edge_id, int lane_index,
                    double x_m, double y_m, double angle_deg) = 0;
  // The cheap hand-over of a vessel on a lane of its route whose lane the model knows: puts it on
  // that lane at the point abreast of (x, y), less what SUMO's next step at `speed_mps` carries
  // it, and has SUMO carry it at that speed (libsumo moveTo, setPreviousSpeed, setSpeed: no
  // search of the route, which is most of moveToXY's cost). Across the lane SUMO keeps the
  // vessel where it had it on that lane (on the centre line when it had it on another), so after
  // SUMO's step the bow is abreast of (x, y) there, unless a leader or a junction makes SUMO
  // brake. Returns false and does nothing when (x, y) is further than `max_offset_m` from that
  // lateral position, or that point, or the hull before or after the move, is off the lane; the
  // caller then uses move(). A backend without it always returns false.
  virtual bool move_along_lane(const std::string& vessel_id, const std::string& edge_id,
                               int lane_index, double x_m, double y_m, double speed_mps,
                               double max_offset_m) {
    (void)vessel_id, (void)edge_id, (void)lane_index, (void)x_m, (void)y_m, (void)speed_mps,
        (void)max_offset_m;
    return false;
  }
  // The same hand-over for a vessel that SUMO must see exactly where move() would put it (one
  // near its departure point, which SUMO's insertions of the vessels departing behind it look
  // at), on the lane SUMO has it on: after SUMO's step its bow is abreast of (x, y) and its speed
  // is the one moveToXY leaves, the bow's distance along the lane over the step (at most the
  // lane's speed for the vessel). SUMO's speed checks are off for that step, as they are for a
  // vessel moveToXY places; any other hand-over of the vessel turns them back on. Returns false
  // and does nothing when move() is needed: (x, y) further than `max_offset_m` from SUMO's
  // lateral position, on another lane or off this one, behind SUMO's position, the hull off the
  // lane, or a slowdown harder than SUMO's emergency braking (moveToXY's speed is then another).
  virtual bool move_along_lane_as_move(const std::string& vessel_id, const std::string& edge_id,
                                       int lane_index, double x_m, double y_m,
                                       double max_offset_m) {
    (void)vessel_id, (void)edge_id, (void)lane_index, (void)x_m, (void)y_m, (void)max_offset_m;
    return false;
  }
  // SUMO's own steps carry the vessel at this speed (setSpeed) until told otherwise: after a
  // hand-over it then sails on at the model's pace instead of gathering speed by SUMO's
  // kinematics, and stays within the hand-over tolerance for longer. A backend that cannot hold
  // a speed ignores it: the vessel is then handed over as often as SUMO's kinematics need.
  virtual void hold_speed(const std::string& vessel_id, double speed_mps) {
    (void)vessel_id, (void)speed_mps;
  }
  virtual void remove(const std::string& vessel_id) = 0;
  // Generic vehicle parameters: the channel external TraCI clients use to talk to us.
  virtual std::string vessel_parameter(const std::string& vessel_id, const std::string& key) = 0;
  virtual void set_vessel_parameter(const std::string& vessel_id, const std::string& key,
                                    const std::string& value) = 0;
  // Makes a vType of this name known to SUMO (for vehicle.add by clients) unless it exists.
  virtual void ensure_vessel_type(const VesselTypeSpec& spec) = 0;
  // A new vessel of a known vType on a route of edges, departing at SUMO's next step (the web
  // station's "add a vessel"); `edges` empty: SUMO's fastest route from `from` to `to`.
  // Throws BackendError with SUMO's reason (unknown edge, edges not connected, id in use).
  virtual void add_vessel(const std::string& vessel_id, const std::string& type_id,
                          const std::vector<std::string>& edges, const std::string& from,
                          const std::string& to) {
    (void)type_id, (void)edges, (void)from, (void)to;
    throw BackendError("vessel " + vessel_id + ": this traffic backend cannot add vessels");
  }
  // Length of a normal edge (its first lane), negative when the net has no such edge; backends
  // that cannot tell answer +infinity (waterway structures are then not checked against the net).
  virtual double edge_length_m(const std::string& edge_id) {
    (void)edge_id;
    return std::numeric_limits<double>::infinity();
  }
  // The TraCI port's counters (all zero without external clients).
  virtual TraciPortCounters traci_port_counters() const { return {}; }
  virtual void close() = 0;
};

// Starts SUMO in-process (libsumo) with the given command line (without the program name).
// Throws BackendError with SUMO's message when the configuration cannot be loaded.
std::unique_ptr<TrafficBackend> start_libsumo(const std::vector<std::string>& sumo_args);

// Starts `sumo` (or `sumo-gui`) as a separate process serving TraCI on `port` to
// `external_clients` clients besides us, and connects to it with libtraci as client number 1.
// External clients (Python traci, libtraci, ...) connect to the same port; one that closes its
// connection, or dies without closing it, does not end the run. Throws BackendError, also when
// the clients do not all connect within settings.wait_for_clients_s (SUMO is then stopped).
// (vehicle id, key, value) of a client's vehicle.setParameter on a "vw." key → the error the
// client gets as a TraCI error, or nullopt to let it through to SUMO.
using ParameterCheck = std::function<std::optional<std::string>(
    const std::string&, const std::string&, const std::string&)>;

struct TraciServerSettings {
  int port = 8813;
  int external_clients = 1;
  bool gui = false;
  ParameterCheck check_parameter;  // empty: every parameter goes through
  // How long to wait for the external clients before giving up with an error.
  double wait_for_clients_s = 60.0;
  // A client the run waits for this long (it sends nothing, or takes none of its answers) is
  // dropped like one that went away (docs/traci.md, "Faults").
  double client_timeout_s = 60.0;
};

std::unique_ptr<TrafficBackend> start_traci_server(const std::vector<std::string>& sumo_args,
                                                   const TraciServerSettings& settings);

}  // namespace vw::coupling
