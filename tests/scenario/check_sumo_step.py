#!/usr/bin/python3
"""SUMO at a coarser step than the vessel model (time.sumo_step_s, docs/scenario.md), real SUMO:
1. the default scenario with SUMO every model step and every second model step: the same vessels
   depart, each within one SUMO step of its time with SUMO at every step; the truth keeps the
   model's 1 s step; SUMO stepped half as often;
2. the same coarse setting with a TraCI client attached: SUMO steps with the model (the fallback),
   and the client's getPosition / getAngle of every vessel at every step is within 1 m and 1° of
   the model's (truth.csv: midships and true heading, turned into SUMO's bow and grid angle).
usage: check_sumo_step.py VWSIM OUT_DIR SOURCE_DIR
"""
import csv
import json
import math
import os
import shutil
import socket
import subprocess
import sys

vwsim, out_dir, source_dir = sys.argv[1:4]
source_dir = os.path.abspath(source_dir)
shutil.rmtree(out_dir, ignore_errors=True)
os.makedirs(out_dir)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from check_list import check, failures  # noqa: E402
from grid_convergence import convergence_of_net  # noqa: E402
from traci_connect import connect_traci  # noqa: E402

DURATION_S = 1200  # covers the flows' departures at 900 s


def scenario_with_sumo_step(sumo_step_s):
    """scenarios/default.json with time.sumo_step_s, written beside the outputs."""
    default = os.path.join(source_dir, "scenarios", "default.json")
    s = json.load(open(default))
    s["sumo"]["config"] = os.path.join(source_dir, "sumo_net", "demo", "demo.sumocfg")
    s["time"]["sumo_step_s"] = sumo_step_s
    path = os.path.join(out_dir, f"default_sumo_step_{sumo_step_s}.json")
    json.dump(s, open(path, "w"), indent=2)
    return path


def run(sumo_step_s):
    out = os.path.join(out_dir, f"sumo_step_{sumo_step_s}")
    r = subprocess.run([vwsim, "run", scenario_with_sumo_step(sumo_step_s), "--out", out,
                        "--quiet", "--duration", str(DURATION_S)], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"vwsim with sumo_step_s {sumo_step_s} failed ({r.returncode}): {r.stderr}")
    return out, json.load(open(os.path.join(out, "summary.json")))


def truth_rows(out):
    with open(os.path.join(out, "truth.csv")) as f:
        return list(csv.DictReader(f))


def first_seen(rows):
    """Each vessel's first truth time: when the model took it in."""
    seen = {}
    for row in rows:
        seen.setdefault(row["id"], float(row["t_s"]))
    return seen


# 1. Departures at SUMO every step and every second step.
fine_out, fine = run(1)
coarse_out, coarse = run(2)
fine_rows, coarse_rows = truth_rows(fine_out), truth_rows(coarse_out)
fine_departures, coarse_departures = first_seen(fine_rows), first_seen(coarse_rows)
check(len(fine_departures) >= 10, f"only {len(fine_departures)} vessels: nothing to compare")
check(set(fine_departures) == set(coarse_departures),
      f"other vessels depart: only at SUMO every step {sorted(set(fine_departures) - set(coarse_departures))}, "
      f"only at every second step {sorted(set(coarse_departures) - set(fine_departures))}")
late = {v: coarse_departures[v] - fine_departures[v] for v in fine_departures if v in coarse_departures}
check(all(0.0 <= d <= 2.0 for d in late.values()),
      f"departures more than one SUMO step (2 s) off: {sorted((v, d) for v, d in late.items() if not 0 <= d <= 2)}")
check(any(d > 0.0 for d in late.values()) or not late, "no departure waited for SUMO's coarser step")
check(fine["vessels_departed"] == coarse["vessels_departed"] and fine["vessels_arrived"] == coarse["vessels_arrived"],
      f"departed {fine['vessels_departed']} / {coarse['vessels_departed']}, "
      f"arrived {fine['vessels_arrived']} / {coarse['vessels_arrived']}")
coarse_times = sorted({float(r["t_s"]) for r in coarse_rows})
check(all(abs(b - a - 1.0) < 1e-9 for a, b in zip(coarse_times, coarse_times[1:])),
      "truth.csv does not keep the model's 1 s step with SUMO every second step")
fine_end_s = max(float(r["t_s"]) for r in fine_rows)
check(coarse_times[-1] == fine_end_s, f"the runs end at {fine_end_s} and {coarse_times[-1]} s")
check(fine["timing"]["sumo_steps"] == fine["steps"], f"SUMO stepped {fine['timing']['sumo_steps']} "
      f"times in {fine['steps']} steps at sumo_step_s 1")
check(abs(coarse["timing"]["sumo_steps"] - coarse["steps"] / 2) <= 1,
      f"SUMO stepped {coarse['timing']['sumo_steps']} times in {coarse['steps']} steps at sumo_step_s 2")
print(f"departures: {len(fine_departures)} vessels at both SUMO steps, "
      f"{sum(1 for d in late.values() if d > 0)} of them later at 2 s (at most {max(late.values())} s); "
      f"SUMO steps {fine['timing']['sumo_steps']} / {coarse['timing']['sumo_steps']}; near misses "
      f"{fine['near_misses']} / {coarse['near_misses']}, collisions {fine['collisions']} / {coarse['collisions']}")

# 2. A TraCI client with time.sumo_step_s 2: SUMO steps with the model, positions as the model's.
import traci  # noqa: E402

with socket.socket() as s:
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
traci_out = os.path.join(out_dir, "traci")
STEPS = 150
sim = subprocess.Popen([vwsim, "run", scenario_with_sumo_step(2), "--traci-port", str(port),
                        "--traci-clients", "1", "--duration", str(STEPS + 5), "--out", traci_out,
                        "--quiet"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
connect_traci(port, sim)
traci.setOrder(2)
delta_t = traci.simulation.getDeltaT()
seen = {}  # (t, id) -> (x, y, angle) as SUMO reports them: the bow, grid north
for _ in range(STEPS):
    traci.simulationStep()
    t = traci.simulation.getTime()
    for vid in traci.vehicle.getIDList():
        x, y = traci.vehicle.getPosition(vid)
        seen[(t, vid)] = (x, y, traci.vehicle.getAngle(vid))
traci.close()
_, err = sim.communicate(timeout=120)
check(sim.returncode == 0, f"vwsim with a TraCI client exit {sim.returncode}: {err}")
check(delta_t == 1.0, f"SUMO steps {delta_t} s with a TraCI client attached, not the model's 1 s")
summary = json.load(open(os.path.join(traci_out, "summary.json")))
check(any("sumo_step_s" in w for w in summary["warning_messages"]),
      f"no warning that time.sumo_step_s is set aside with a TraCI client: {summary['warning_messages']}")

convergence_deg = convergence_of_net(os.path.join(source_dir, "sumo_net/demo/demo.net.xml"))


lengths_m = {}
for name in os.listdir(os.path.join(source_dir, "scenarios", "vessel_types")):
    t = json.load(open(os.path.join(source_dir, "scenarios", "vessel_types", name)))
    lengths_m[t["name"]] = t["length_m"]
worst_m, worst_deg, compared = 0.0, 0.0, 0
for row in truth_rows(traci_out):
    key = (float(row["t_s"]), row["id"])
    if key not in seen:
        continue
    x, y = float(row["x_m"]), float(row["y_m"])
    grid_deg = float(row["heading_deg"]) + convergence_deg(x, y)
    half_m = 0.5 * lengths_m[row["type"]]
    bow_x = x + half_m * math.sin(math.radians(grid_deg))
    bow_y = y + half_m * math.cos(math.radians(grid_deg))
    sx, sy, sa = seen[key]
    worst_m = max(worst_m, math.hypot(sx - bow_x, sy - bow_y))
    worst_deg = max(worst_deg, abs((sa - grid_deg + 180.0) % 360.0 - 180.0))
    compared += 1
check(compared >= 10 * STEPS, f"only {compared} vessel positions compared")
check(worst_m <= 1.0, f"a client's getPosition is {worst_m:.3f} m from the model's bow")
check(worst_deg <= 1.0, f"a client's getAngle is {worst_deg:.3f}° from the model's heading")
print(f"TraCI client: SUMO step {delta_t} s, {compared} positions, worst {worst_m:.4f} m, {worst_deg:.4f}°")

if failures:
    sys.exit(f"{len(failures)} checks failed")
print("all checks passed")
