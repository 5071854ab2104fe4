#!/usr/bin/python3
"""End-to-end: an external TraCI client (SUMO's own Python traci) takes the helm of a vessel in a
running `vwsim run --traci-port P` and checks that the vessel answers as the Nomoto model says.
usage: traci_helm.py VWSIM OUT_DIR SOURCE_DIR
"""
import json
import math
import os
import shutil
import socket
import subprocess
import sys

import traci

vwsim, out_dir, source_dir = sys.argv[1:4]
shutil.rmtree(out_dir, ignore_errors=True)
with socket.socket() as s:
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]

duration = 900
sim = subprocess.Popen([vwsim, "run", "--traci-port", str(port), "--traci-clients", "1",
                        "--duration", str(duration), "--out", out_dir, "--quiet"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from check_list import check, failures  # noqa: E402
from grid_convergence import convergence_of_net  # noqa: E402
from traci_connect import connect_traci  # noqa: E402

convergence_deg = convergence_of_net(os.path.join(source_dir, "sumo_net/demo/demo.net.xml"))


def signed_deg(a):
    return (a + 180.0) % 360.0 - 180.0


def param(vid, key):
    return traci.vehicle.getParameter(vid, key)


def steps(n):
    for _ in range(n):
        traci.simulationStep()


connect_traci(port, sim)
traci.setOrder(2)
steps(2)
ids = sorted(traci.vehicle.getIDList())
vid = next(i for i in ids if "inland_motor_cargo" in i)
inland = json.load(open(os.path.join(source_dir, "scenarios/vessel_types/inland_motor_cargo.json")))

# 1. Take over: hard over 20 deg to starboard, speed held by the autopilot.
speed = float(traci.vehicle.getSpeed(vid))
traci.vehicle.setParameter(vid, "vw.control", "external")
traci.vehicle.setParameter(vid, "vw.timeout_s", "600")
traci.vehicle.setParameter(vid, "vw.rudder_deg", "20")
traci.vehicle.setParameter(vid, "vw.speed_mps", "3.5")
steps(450)  # > 5 yaw time constants at 3.5 m/s (T = 2L/U = 63 s)


def heading_rate(n):
    """Mean rate of turn (deg/s) from SUMO's own vehicle angle over n steps."""
    total = 0.0
    last = traci.vehicle.getAngle(vid)
    for _ in range(n):
        traci.simulationStep()
        now = traci.vehicle.getAngle(vid)
        total += (now - last + 180.0) % 360.0 - 180.0
        last = now
    return total / n


rate = heading_rate(60)
stw = float(param(vid, "vw.stw_mps"))
published = float(param(vid, "vw.rot_degps"))
# K(v) from the type file, linear interpolation (the model's characteristic curve).
table = inland["yaw"]["gain_by_speed"]
k = None
for (v0, v1), (k0, k1) in zip(zip(table["speed_mps"], table["speed_mps"][1:]),
                              zip(table["gain_per_s"], table["gain_per_s"][1:])):
    if v0 <= stw <= v1:
        k = k0 + (k1 - k0) * (stw - v0) / (v1 - v0)
expected = math.degrees(k * math.radians(20.0))
print(f"{vid}: stw {stw:.3f} m/s, turn {rate:.4f} deg/s from SUMO angles, published {published:.4f}, "
      f"Nomoto K*delta {expected:.4f} deg/s")
check(abs(stw - 3.5) < 0.02, f"autopilot speed {stw} instead of 3.5 m/s")
check(abs(rate - expected) < 0.01 * expected, f"turn rate {rate} deg/s, model says {expected}")
check(abs(published - rate) < 0.01 * expected, f"published vw.rot_degps {published} vs measured {rate}")
check(abs(float(param(vid, "vw.rudder_actual_deg")) - 20.0) < 1e-6, "rudder not at 20 deg")

# 2. Bad orders are refused at the TraCI port with a TraCI error naming the key, the value and
#    the allowed range; the last valid order stays in force and the connection goes on.
def refusal(key, value):
    try:
        traci.vehicle.setParameter(vid, key, value)
    except traci.TraCIException as e:
        return str(e)
    return None


error = refusal("vw.rudder_deg", "500")
check(error and "vw.rudder_deg=500" in error and "-45" in error, f"no clear TraCI error for rudder 500: {error}")
error = refusal("vw.rpm_s", "banana")
check(error and "vw.rpm_s=banana" in error, f"no TraCI error for a non-number: {error}")
error = refusal("vw.control", "autopilot")
check(error and "vw.control=autopilot" in error, f"no TraCI error for an unknown control mode: {error}")
error = refusal("vw.ruder_deg", "10")
check(error and "unknown key vw.ruder_deg" in error and "vw.rudder_deg" in error,
      f"no TraCI error for a misspelt key: {error}")
error = refusal("vw.rot_degps", "3")
check(error and "written by vwsim" in error, f"no TraCI error for setting a published key: {error}")
# Malformed numbers and an empty control mode: refused with the same text as any non-number.
for bad in ("", " 20", "0x10"):
    error = refusal("vw.rudder_deg", bad)
    check(error and f"vw.rudder_deg={bad} rejected: must be a number from -" in error,
          f"no TraCI error for vw.rudder_deg {bad!r}: {error}")
error = refusal("vw.control", "")
check(error and "vw.control= rejected: must be external or pilot" in error,
      f"no TraCI error for an empty vw.control: {error}")
check(refusal("my.own_key", "anything") is None, "a key outside vw.* was refused")
steps(2)
check(abs(float(param(vid, "vw.rudder_actual_deg")) - 20.0) < 1e-6, "refused order changed the rudder")
check(param(vid, "vw.control") == "external", "refused control mode changed the mode")
check(param(vid, "vw.ruder_deg") == "", "a refused parameter reached SUMO")

# 3. Heading autopilot: steady on 90 deg true. SUMO's angle is grid: it reads 90 + γ, with γ the
#    grid bearing of true north at the vessel (GDAL/OSR here); vwsim publishes the true heading.
traci.vehicle.setParameter(vid, "vw.heading_deg", "90")
steps(300)
angle = traci.vehicle.getAngle(vid)
true_heading = float(param(vid, "vw.true_heading_deg"))
gamma = convergence_deg(*traci.vehicle.getPosition(vid))
check(abs(signed_deg(true_heading - 90.0)) < 0.2, f"heading autopilot holds {true_heading} true, not 90")
check(abs(signed_deg(angle - true_heading - gamma)) < 0.01,
      f"SUMO angle {angle} − published true heading {true_heading} is not the convergence {gamma:.4f}")
print(f"heading set point 90 true: published {true_heading:.3f}, SUMO grid angle {angle:.3f} (γ {gamma:.3f})")

# 4. Hand back to the pilot.
traci.vehicle.setParameter(vid, "vw.control", "pilot")
steps(2)

# 5. A lease that runs out returns the vessel to its pilot.
other = next(i for i in sorted(traci.vehicle.getIDList()) if i != vid)
traci.vehicle.setParameter(other, "vw.control", "external")
traci.vehicle.setParameter(other, "vw.timeout_s", "5")
steps(8)
check(param(other, "vw.control") == "pilot", "lease did not run out")
check("no order for" in param(other, "vw.error"), f"no timeout message: {param(other, 'vw.error')}")

# 6. A vessel of a library type added by the client.
traci.vehicle.add("client_mariner", "U_D", typeID="mariner", depart="now")
steps(5)
check("client_mariner" in traci.vehicle.getIDList(), "added vessel not in the simulation")

# 7. The client goes away mid-run; the simulation goes on to its end.
end_of_client = traci.simulation.getTime()
traci.close()
try:
    out, err = sim.communicate(timeout=120)
except subprocess.TimeoutExpired:
    sim.kill()
    sys.exit("vwsim hung after the client closed")
check(sim.returncode == 0, f"vwsim exit {sim.returncode}: {err}")
summary = json.load(open(os.path.join(out_dir, "summary.json")))
check(summary["complete"] and summary["sim_time_s"] == duration,
      f"run stopped at {summary['sim_time_s']} (client left at {end_of_client})")
t = summary["traci"]
check(t["take_overs"] == 2 and t["hand_backs"] == 1 and t["timeouts"] == 1, f"counters {t}")
check(t["orders_rejected"] == 9, f"rejected {t['orders_rejected']}")
check(t["clients_lost"] == 0 and t["connections_refused"] == 0, f"port counters {t}")
with open(os.path.join(out_dir, "truth.csv")) as f:
    check(any(line.split(",")[1:3] == ["client_mariner", "mariner"] for line in f),
          "the added mariner is not in truth.csv")

if failures:
    sys.exit(f"{len(failures)} checks failed")
print("all checks passed")
