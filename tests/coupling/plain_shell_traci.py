#!/usr/bin/python3
"""End-to-end: vwsim needs no SUMO_HOME. `env -u SUMO_HOME vwsim run SCENARIO --traci-port P`
starts SUMO behind the TraCI port with the SUMO it was built against, and a real Python TraCI
client steps it; a SUMO_HOME that points nowhere gives an error naming SUMO_HOME and the folder.
usage: plain_shell_traci.py VWSIM SCENARIO OUT_DIR
"""
import json
import os
import shutil
import socket
import subprocess
import sys

import traci

vwsim, scenario, out_dir = sys.argv[1:4]
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from check_list import check, failures  # noqa: E402
from traci_connect import connect_traci  # noqa: E402

shutil.rmtree(out_dir, ignore_errors=True)
with socket.socket() as s:
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]

duration = 60
sim = subprocess.Popen(["env", "-u", "SUMO_HOME", vwsim, "run", scenario, "--traci-port", str(port),
                        "--traci-clients", "1", "--duration", str(duration), "--out", out_dir, "--quiet"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


connect_traci(port, sim)
traci.setOrder(2)
start_s = traci.simulation.getTime()
for _ in range(10):
    traci.simulationStep()
vessels = traci.vehicle.getIDList()
check(traci.simulation.getTime() > start_s, "the simulation did not advance")
check(len(vessels) > 0, "no vessels after 10 steps")
if vessels:
    # vwsim's own port answers, not only SUMO: it refuses a rudder order out of range.
    try:
        traci.vehicle.setParameter(vessels[0], "vw.rudder_deg", "500")
        refusal = None
    except traci.TraCIException as e:
        refusal = str(e)
    check(refusal and "vw.rudder_deg=500" in refusal, f"vwsim did not refuse rudder 500: {refusal}")
traci.close()
try:
    out, err = sim.communicate(timeout=120)
except subprocess.TimeoutExpired:
    sim.kill()
    sys.exit("vwsim hung after the client closed")
check(sim.returncode == 0, f"vwsim exit {sim.returncode}: {err}")
check("SUMO_HOME" not in err, f"vwsim complained about SUMO_HOME: {err}")
summary = json.load(open(os.path.join(out_dir, "summary.json")))
check(summary["complete"] and summary["sim_time_s"] == duration, f"run stopped at {summary['sim_time_s']}")

# A user's SUMO_HOME wins, so a wrong one is reported, naming the variable and the folder.
missing = os.path.join(out_dir, "no_sumo_here")
bad = subprocess.run([vwsim, "run", scenario, "--duration", "1", "--out", os.path.join(out_dir, "bad"),
                      "--quiet"], env={**os.environ, "SUMO_HOME": missing},
                     capture_output=True, text=True, timeout=120)
check(bad.returncode != 0, "vwsim ran with a SUMO_HOME that does not exist")
check("SUMO_HOME" in bad.stderr and missing in bad.stderr, f"unclear error for a wrong SUMO_HOME: {bad.stderr}")

if failures:
    sys.exit(f"{len(failures)} checks failed")
print("all checks passed")
