#pragma once
// The TraCI parameter protocol of docs/traci.md for one vessel and one step: control changes,
// orders (consumed: cleared once read, so a repeated order counts as a new one), the lease
// timeout, and the published state. Rejected orders are reported to the client in vw.error.
#include "core/geodesy.h"
#include "coupling/traffic_backend.h"
#include "scenario/run_summary.h"
#include "scenario/vessel.h"

namespace vw::scenario {

// `georeference` (null for a net without projection) gives the published true heading.
void exchange_traci_orders(coupling::TrafficBackend& backend, Vessel& vessel,
                           const core::NetGeoreference* georeference, double t_s,
                           TraciCounters& counters);

}  // namespace vw::scenario
