#!/usr/bin/python3
"""End-to-end: scenarios/structures_demo.json on the demo net with real SUMO. A lift bridge on
canal_1_in (closed 0-1200 s, then open 300 s of every 1800 s) and a lock on river_2_down
(capacity 2). Checked from truth.csv, independently of the simulator's own counters: vessels
queue before the closed bridge and their bows pass it only while it is open (those that fit
under it excepted); the lock lets at most two vessels out per lockage; summary.json agrees.
usage: check_structures_run.py VWSIM WORK_DIR SOURCE_DIR
"""
import collections
import csv
import json
import math
import os
import shutil
import subprocess
import sys

import sumolib

vwsim, work, source = sys.argv[1:4]
source = os.path.abspath(source)
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from check_list import check, failures  # noqa: E402


scenario_file = os.path.join(source, "scenarios/structures_demo.json")
scenario = json.load(open(scenario_file))
bridge, lock = scenario["structures"]
run = subprocess.run([vwsim, "run", scenario_file, "--quiet", "--out", work], capture_output=True, text=True)
check(run.returncode == 0, f"vwsim run failed: {run.stderr}")
summary = json.load(open(os.path.join(work, "summary.json")))
check(summary["complete"] and summary["warnings"] == 0, f"run incomplete or warnings: {summary.get('warning_messages')}")

types = {}
for name in os.listdir(os.path.join(source, "scenarios/vessel_types")):
    t = json.load(open(os.path.join(source, "scenarios/vessel_types", name)))
    types[t["name"]] = t
net = sumolib.net.readNet(os.path.join(source, "sumo_net/demo/demo.net.xml"))


def along_lane(shape, x, y):
    """Distance along a lane shape of the foot point of (x, y)."""
    best, acc, at = 1e18, 0.0, 0.0
    for (x1, y1), (x2, y2) in zip(shape, shape[1:]):
        sx, sy = x2 - x1, y2 - y1
        length = math.hypot(sx, sy)
        f = max(0.0, min(1.0, ((x - x1) * sx + (y - y1) * sy) / (length * length)))
        d = math.hypot(x - x1 - f * sx, y - y1 - f * sy)
        if d < best:
            best, at = d, acc + f * length
        acc += length
    return at


def bows_on(edge):
    """{vessel: [(t, bow along the edge, speed over ground)]} from truth.csv."""
    shape = net.getLane(edge + "_0").getShape()
    out = collections.defaultdict(list)
    with open(os.path.join(work, "truth.csv")) as f:
        for r in csv.DictReader(f):
            if r["edge"] != edge:
                continue
            a = along_lane(shape, float(r["x_m"]), float(r["y_m"]))
            out[r["id"]].append((float(r["t_s"]), a + 0.5 * types[r["type"]]["length_m"], float(r["sog_mps"]), r["type"]))
    return out


def crossings(rows, position):
    """Time of each vessel's last bow crossing of `position` going ahead (a vessel that started
    in the lock's doorway backs into the chamber first), vessels starting past it: none."""
    out = {}
    for vid, series in rows.items():
        if series[0][1] >= position:
            continue
        for (t0, b0, _, _), (t1, b1, _, vtype) in zip(series, series[1:]):
            if b0 < position <= b1:
                out[vid] = (t1, vtype)
    return out


# Bridge: nothing taller than the closed clearance passes while it is closed.
schedule = bridge["schedule"]
def bridge_open(t):
    return (t - schedule["offset_s"]) % schedule["period_s"] < schedule["open_s"]

canal = bows_on(bridge["edge"])
passed = crossings(canal, bridge["position_m"])
held_types = [v for v, (_, vtype) in passed.items() if types[vtype]["air_draft_m"] >= bridge["clearance_m"]]
check(len(held_types) >= 3, f"only {len(held_types)} tall vessels passed the bridge: {passed}")
for v in held_types:
    t, _ = passed[v]
    check(bridge_open(t), f"{v} passed the bridge at t={t:.0f} s while it was closed")
# While closed at first, a queue of stopped vessels forms before it.
queue = {v for v, series in canal.items()
         for (t, bow, sog, _) in series
         if t < schedule["offset_s"] and bridge["position_m"] - 800 < bow < bridge["position_m"] and sog < 0.2}
check(len(queue) >= 2, f"no queue before the closed bridge: {sorted(queue)}")
s_bridge = next(s for s in summary["structures"] if s["name"] == bridge["name"])
check(s_bridge["vessels_passed"] >= len(held_types), f"bridge counter {s_bridge}")
check(s_bridge["wait_s"]["max"] > 300.0, f"bridge waits too short: {s_bridge}")

# Lock: at most `capacity` vessels leave per lockage; lockages are a chamber cycle apart.
river = bows_on(lock["edge"])
out_of_lock = sorted(t for t, _ in crossings(river, lock["position_m"]).values())
check(len(out_of_lock) >= 3, f"only {len(out_of_lock)} vessels came out of the lock")
lockage_s = 2 * lock["doors_s"] + lock["cycle_s"]  # one way; the same again to return empty
for i in range(len(out_of_lock) - lock["capacity"]):
    window = out_of_lock[i + lock["capacity"]] - out_of_lock[i]
    check(window > lockage_s, f"{lock['capacity'] + 1} vessels out of the lock within {window:.0f} s: {out_of_lock}")
check(any(b - a <= lockage_s for a, b in zip(out_of_lock, out_of_lock[1:])),
      f"no lockage took two vessels: {out_of_lock}")
lower_door = lock["position_m"] - lock["chamber_length_m"]
waiting = {v for v, series in river.items() for (t, bow, sog, _) in series
           if lower_door - 1500 < bow < lower_door and sog < 0.2}
check(len(waiting) >= 2, f"nobody waited before the lock: {sorted(waiting)}")
s_lock = next(s for s in summary["structures"] if s["name"] == lock["name"])
check(s_lock["lock_cycles"] >= 2, f"lock counter {s_lock}")
check(1 <= s_lock["max_vessels_per_cycle"] <= lock["capacity"], f"lock counter {s_lock}")

# A structure on an edge the net does not have: an error with its JSON path, nothing written.
bad = dict(scenario, sumo={"config": os.path.join(source, "sumo_net/demo/demo.sumocfg")})
bad["structures"] = [dict(bridge, edge="canal_9_in")]
bad_file = os.path.join(work, "bad_edge.json")
json.dump(bad, open(bad_file, "w"))
bad_out = os.path.join(work, "bad_edge_out")
run = subprocess.run([vwsim, "run", bad_file, "--quiet", "--out", bad_out], capture_output=True, text=True)
check(run.returncode != 0 and "/structures/0/edge" in run.stderr and "canal_9_in" in run.stderr,
      f"a structure on a missing edge was not reported with its path: rc {run.returncode}, {run.stderr}")
check(not os.path.exists(bad_out), "the failed run wrote outputs")

print(f"bridge: {len(held_types)} tall vessels passed at {sorted(t for t, _ in passed.values())}, "
      f"queue {sorted(queue)}; lock: out at {out_of_lock}; summary {summary['structures']}")
if failures:
    sys.exit(f"{len(failures)} check(s) failed")
print("structures end-to-end: OK")
