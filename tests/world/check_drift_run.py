#!/usr/bin/python3
"""End-to-end check that water current and wind move the vessels in `vwsim run` (real SUMO).

Runs the demo net twice: (1) a uniform current plus a uniform wind, (2) a river current along
the demo river's axis with a visible bank decay. From truth.csv alone, the velocity over
ground of every step (position difference) minus the velocity through the water (speed along
the heading, averaged over the step's two ends) must equal w_d*current + w_w*wind, with the
hull weights read from the type files and the river profile recomputed here independently.
Headings in truth.csv and the scenario's towards_deg are from true north (docs/frames.md),
positions are the net's grid: the meridian convergence that turns one into the other is
computed here with GDAL/OSR from the net's projection, independently of vwsim.
usage: check_drift_run.py VWSIM OUT_DIR SOURCE_DIR
"""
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
os.makedirs(out_dir)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from check_list import check, failures  # noqa: E402
from grid_convergence import convergence_of_net  # noqa: E402


convergence_deg = convergence_of_net(os.path.join(source_dir, "sumo_net/demo/demo.net.xml"))


def towards(speed, deg, x, y):
    """A flow of `speed` towards `deg` from true north, in the grid at (x, y)."""
    a = math.radians(deg + convergence_deg(x, y))
    return speed * math.sin(a), speed * math.cos(a)


weights = {}
for name in os.listdir(os.path.join(source_dir, "scenarios/vessel_types")):
    t = json.load(open(os.path.join(source_dir, "scenarios/vessel_types", name)))
    d = t.get("drift", {})
    weights[t["name"]] = (d.get("current_weight", 1.0), d.get("wind_weight", 0.0))


def run(name, environment):
    scenario = {"name": name, "sumo": {"config": os.path.join(source_dir, "sumo_net/demo/demo.sumocfg")},
                "time": {"step_length_s": 1.0, "duration_s": 300, "model_substep_s": 0.1},
                "seed": 3, "environment": environment}
    path = os.path.join(out_dir, name + ".json")
    json.dump(scenario, open(path, "w"))
    out = os.path.join(out_dir, name)
    r = subprocess.run([vwsim, "run", path, "--out", out, "--quiet"], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"vwsim failed ({r.returncode}): {r.stderr}")
    summary = json.load(open(os.path.join(out, "summary.json")))
    check(summary["warnings"] == 0, f"{name}: warnings {summary.get('warning_messages')}")
    tracks = {}
    with open(os.path.join(out, "truth.csv")) as f:
        for row in csv.DictReader(f):
            tracks.setdefault(row["id"], []).append(row)
    steps = []  # (type, midpoint, residual east, residual north)
    for rows in tracks.values():
        for a, b in zip(rows, rows[1:]):
            dt = float(b["t_s"]) - float(a["t_s"])
            ge = (float(b["x_m"]) - float(a["x_m"])) / dt
            gn = (float(b["y_m"]) - float(a["y_m"])) / dt
            mid = (0.5 * (float(a["x_m"]) + float(b["x_m"])), 0.5 * (float(a["y_m"]) + float(b["y_m"])))
            # Headings are true: turn them into the grid of the positions.
            gamma = convergence_deg(*mid)
            we = 0.5 * sum(float(r["speed_mps"]) * math.sin(math.radians(float(r["heading_deg"]) + gamma))
                           for r in (a, b))
            wn = 0.5 * sum(float(r["speed_mps"]) * math.cos(math.radians(float(r["heading_deg"]) + gamma))
                           for r in (a, b))
            # Steady: speed and rate of turn nearly constant over the step, so the two-end average
            # of the water velocity is exact to well below a millimetre per second.
            steady = (abs(float(b["speed_mps"]) - float(a["speed_mps"])) < 0.02 and
                      abs(float(b["rot_degps"]) - float(a["rot_degps"])) < 0.02)
            steps.append((a["type"], mid, ge - we, gn - wn, (float(a["x_m"]), float(a["y_m"])),
                          (float(b["x_m"]), float(b["y_m"])), steady))
    check(len(steps) > 1000, f"{name}: only {len(steps)} vessel steps")
    return steps


# 1. Uniform current and wind.
steps = run("uniform", {"current": {"speed_mps": 0.4, "towards_deg": 100.0},
                        "wind": {"speed_mps": 8.0, "towards_deg": 210.0}})
worst, worst_steady, mean_error = 0.0, 0.0, [0.0, 0.0]
for vtype, mid, re, rn, _, _, steady in steps:
    wd, ww = weights[vtype]
    current = towards(0.4, 100.0, *mid)
    wind = towards(8.0, 210.0, *mid)
    ee = wd * current[0] + ww * wind[0]
    en = wd * current[1] + ww * wind[1]
    error = math.hypot(re - ee, rn - en)
    worst = max(worst, error)
    if steady:
        worst_steady = max(worst_steady, error)
    mean_error[0] += (re - ee) / len(steps)
    mean_error[1] += (rn - en) / len(steps)
check(worst_steady < 0.004, f"uniform: steady steps off w_d*current + w_w*wind by {worst_steady:.4f} m/s")
check(worst < 0.025, f"uniform: some step off w_d*current + w_w*wind by {worst:.4f} m/s")
check(math.hypot(*mean_error) < 0.002, f"uniform: mean drift error {mean_error} m/s")
print(f"uniform: {len(steps)} vessel steps, worst drift error {worst:.4f} m/s (steady steps {worst_steady:.4f})")

# 2. River current along the demo river (down lanes, upstream to downstream).
net = sumolib.net.readNet(os.path.join(source_dir, "sumo_net/demo/demo.net.xml"))
axis = []
for e in ("river_1_down", "river_2_down", "river_3_down"):
    for p in net.getEdge(e).getLanes()[0].getShape():
        if not axis or math.hypot(p[0] - axis[-1][0], p[1] - axis[-1][1]) > 1e-6:
            axis.append((p[0], p[1]))
river = {"axis": [list(p) for p in axis], "km_at_start": 0.0,
         "speed_by_km": {"km": [0.0, 8.0, 17.0], "speed_mps": [0.6, 1.2, 0.8]},
         "fairway_half_width_m": 20.0, "bank_distance_m": 200.0, "bank_exponent": 0.5}
km_at = [0.0]
for p, q in zip(axis, axis[1:]):
    km_at.append(km_at[-1] + math.hypot(q[0] - p[0], q[1] - p[1]) / 1000.0)


def interp(x, xs, ys):
    if x <= xs[0]:
        return ys[0]
    for i in range(1, len(xs)):
        if x <= xs[i]:
            return ys[i - 1] + (x - xs[i - 1]) / (xs[i] - xs[i - 1]) * (ys[i] - ys[i - 1])
    return ys[-1]


def river_flow(x, y):
    best = None
    last = len(axis) - 2
    for i in range(last + 1):
        (ax, ay), (bx, by) = axis[i], axis[i + 1]
        ex, ey = bx - ax, by - ay
        t = ((x - ax) * ex + (y - ay) * ey) / (ex * ex + ey * ey)
        t = max(t, 0.0) if i > 0 else t
        t = min(t, 1.0) if i < last else t
        d = math.hypot(x - ax - t * ex, y - ay - t * ey)
        if best is None or d < best[0]:
            length = math.hypot(ex, ey)
            tc = min(max(t, 0.0), 1.0)
            best = (d, km_at[i] + tc * (km_at[i + 1] - km_at[i]), ex / length, ey / length)
    d, km, ue, un = best
    f = 1.0 if d <= 20.0 else (0.0 if d >= 200.0 else ((200.0 - d) / 180.0) ** 0.5)
    v = interp(km, river["speed_by_km"]["km"], river["speed_by_km"]["speed_mps"]) * f
    return v * ue, v * un, d


steps = run("river", {"current": {"river": river}, "wind": {"speed_mps": 0.0}})
worst, worst_steady, used, decayed = 0.0, 0.0, 0, 0
for vtype, mid, re, rn, a, b, steady in steps:
    fa, fb = river_flow(*a), river_flow(*b)
    if math.hypot(fa[0] - fb[0], fa[1] - fb[1]) > 0.01:
        continue  # the flow changes within the step (an axis vertex): no sharp expectation
    wd, _ = weights[vtype]
    fm = river_flow(*mid)
    error = math.hypot(re - wd * fm[0], rn - wd * fm[1])
    worst = max(worst, error)
    if steady:
        worst_steady = max(worst_steady, error)
    used += 1
    if fm[2] > 40.0:  # off the fairway (20 m): the bank decay acts
        decayed += 1
check(used > 0.8 * len(steps), f"river: only {used} of {len(steps)} steps comparable")
check(worst_steady < 0.004, f"river: steady steps off the river profile by {worst_steady:.4f} m/s")
check(worst < 0.025, f"river: some step off the river profile by {worst:.4f} m/s")
check(decayed > 100, f"river: only {decayed} steps off the fairway, the bank decay is not exercised")
print(f"river: {used} vessel steps compared, {decayed} off the fairway, worst error {worst:.4f} m/s (steady {worst_steady:.4f})")

if failures:
    print("\n".join(failures[:20]))
    sys.exit(1)
print("drift end-to-end: OK")
