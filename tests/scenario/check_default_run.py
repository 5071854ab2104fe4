#!/usr/bin/python3
"""End-to-end check of `vwsim run` on the embedded default scenario with real SUMO.

Reads truth.csv and summary.json independently of our C++ code and checks that every vessel
moved continuously and physically plausibly along connected route edges, that heading rate
equals the logged rate of turn, that >= 20 vessels are under way, and that vessels either
arrived at a route end or are still under way.
usage: check_default_run.py VWSIM OUT_DIR SOURCE_DIR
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

vwsim, out_dir, source_dir = sys.argv[1:4]
shutil.rmtree(out_dir, ignore_errors=True)
run = subprocess.run([vwsim, "run", "--out", out_dir, "--quiet"], capture_output=True, text=True)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from check_list import check, failures  # noqa: E402


if run.returncode != 0:
    sys.exit(f"vwsim failed ({run.returncode}): {run.stderr}")
print(run.stdout.strip())

summary = json.load(open(os.path.join(out_dir, "summary.json")))
check(summary["complete"] is True, "summary not complete")
check(summary["warnings"] == 0, f"warnings: {summary['warning_messages']}")
check(summary["sim_time_s"] == 3600.0, f"sim_time_s {summary['sim_time_s']}")
timing = summary["timing"]
check(0 < timing["traffic_us_per_vessel_step"] <= timing["pilot_and_model_us_per_vessel_step"],
      f"the traffic decisions are part of the pilots' and models' time: {timing}")
check(not os.path.exists(os.path.join(out_dir, "truth.csv.partial")), "partial truth left")

net = sumolib.net.readNet(os.path.join(source_dir, "sumo_net/demo/demo.net.xml"))
max_speed = {"inland_motor_cargo": 5.0, "push_convoy": 4.0, "passenger_rhine": 6.0, "tug": 6.5,
             "recreational": 7.5}

tracks = collections.defaultdict(list)
under_way = collections.Counter()
with open(os.path.join(out_dir, "truth.csv")) as f:
    for r in csv.DictReader(f):
        for k in ("t_s", "x_m", "y_m", "lat_deg", "lon_deg", "heading_deg", "speed_mps", "sog_mps",
                  "rot_degps", "rudder_deg", "rpm", "cross_track_m"):
            r[k] = float(r[k])
        tracks[r["id"]].append(r)
        under_way[r["t_s"]] += 1

rows = sum(len(t) for t in tracks.values())
check(rows == summary["truth_rows"], f"{rows} rows but summary says {summary['truth_rows']}")
check(summary["vessels_departed"] == len(tracks), "departed count differs from vessels in truth")
busy = [under_way[float(t)] for t in range(600, 3601)]
check(min(busy) >= 20, f"only {min(busy)} vessels under way at some time between 600 and 3600 s")

route_ends = {n.getID() for n in net.getNodes() if len(n.getOutgoing()) <= 1}
arrived = 0
cross_tracks = []
for vid, rs in tracks.items():
    for a, b in zip(rs, rs[1:]):
        dt = b["t_s"] - a["t_s"]
        check(abs(dt - 1.0) < 1e-6, f"{vid}: gap in truth at t={a['t_s']}")
        step = math.hypot(b["x_m"] - a["x_m"], b["y_m"] - a["y_m"])
        check(step <= max_speed[a["type"]] * dt + 0.3, f"{vid}: jump of {step:.1f} m at t={b['t_s']}")
        check(abs(step - b["sog_mps"] * dt) < 0.01, f"{vid}: sog {b['sog_mps']} but moved {step:.3f} m")
        dpsi = (b["heading_deg"] - a["heading_deg"] + 180.0) % 360.0 - 180.0
        # The heading change over a step lies between the rates of turn at its two ends
        # (the rate of turn changes smoothly within one second).
        low = min(a["rot_degps"], b["rot_degps"]) * dt
        high = max(a["rot_degps"], b["rot_degps"]) * dt
        # Fast hulls (a tug's T is ~5 s) change their rate of turn within the step.
        slack = 0.002 + 0.02 * (high - low) + 0.05 * max(abs(low), abs(high))
        check(low - slack <= dpsi <= high + slack,
              f"{vid}: heading changed {dpsi:.4f} deg, rot {low:.4f}..{high:.4f} at t={b['t_s']}")
        check(abs(b["rudder_deg"]) <= 45.0 + 1e-6, f"{vid}: rudder {b['rudder_deg']}")
        check(abs(b["lat_deg"] - a["lat_deg"]) < 1e-3 and 50.5 < b["lat_deg"] < 51.8,
              f"{vid}: implausible latitude {b['lat_deg']}")
    cross_tracks += [abs(r["cross_track_m"]) for r in rs]
    # Edges are visited in route order, each next edge connected to the previous one.
    edges = [rs[0]["edge"]]
    for r in rs[1:]:
        if r["edge"] != edges[-1]:
            edges.append(r["edge"])
    for e1, e2 in zip(edges, edges[1:]):
        outgoing = {e.getID() for e in net.getEdge(e1).getOutgoing()}
        check(e2 in outgoing, f"{vid}: went from {e1} to unconnected {e2}")
    if rs[-1]["t_s"] < 3600.0:
        arrived += 1
        end = net.getEdge(edges[-1]).getToNode()
        check(end.getID() in route_ends, f"{vid}: left the simulation at {end.getID()}, not a route end")
        ex, ey = end.getCoord()
        dist = math.hypot(rs[-1]["x_m"] - ex, rs[-1]["y_m"] - ey)
        check(dist < 150.0, f"{vid}: arrived {dist:.0f} m from the end of its route")
check(arrived == summary["vessels_arrived"], f"{arrived} vessels left but summary says {summary['vessels_arrived']}")
check(arrived >= 20, f"only {arrived} vessels arrived in an hour")

cross_tracks.sort()
median = cross_tracks[len(cross_tracks) // 2]
p99 = cross_tracks[int(0.99 * len(cross_tracks))]
print(f"vessels {len(tracks)}, arrived {arrived}, rows {rows}, under way min {min(busy)} "
      f"max {max(busy)}, cross-track median {median:.1f} m p99 {p99:.1f} m max {cross_tracks[-1]:.1f} m")
# Lanes are 40-55 m wide: ships keep near the lane centre except in the demo net's 110-120°
# junction turns into the canal and the harbour, tighter than a 110-185 m hull can turn.
check(median < 15.0, f"median cross-track {median:.1f} m")
check(p99 < 80.0, f"99th percentile cross-track {p99:.1f} m")
check(cross_tracks[-1] < 300.0, f"max cross-track {cross_tracks[-1]:.1f} m")

for f in failures[:30]:
    print("FAIL:", f)
if failures:
    sys.exit(f"{len(failures)} checks failed")
print("all checks passed")
