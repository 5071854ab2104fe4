#!/usr/bin/python3
"""End-to-end: scenarios/bay_dense.json (more than 200 vessels on straight tracks that cross in
open water, sumo_net/bay) with real SUMO, checked from truth.csv independently of the
simulator's counters: no two hulls ever overlap, the open-water rules acted, and the closest
points of approach are printed as a histogram (per pair that came within 2 km: its least
midships distance, also in units of the distance the rules keep between the two hulls).
usage: check_bay_run.py VWSIM WORK_DIR SOURCE_DIR [DURATION_S]
"""
import collections
import csv
import json
import math
import os
import shutil
import subprocess
import sys

vwsim, work, source = sys.argv[1:4]
duration_s = sys.argv[4] if len(sys.argv) > 4 else None
source = os.path.abspath(source)
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from check_list import check, failures  # noqa: E402

RANGE_M = 2000.0
scenario_file = os.path.join(source, "scenarios/bay_dense.json")
command = [vwsim, "run", scenario_file, "--quiet", "--out", work]
if duration_s:
    command += ["--duration", duration_s]
run = subprocess.run(command, capture_output=True, text=True)
check(run.returncode == 0, f"vwsim run failed: {run.stderr}")
summary = json.load(open(os.path.join(work, "summary.json")))
check(summary["complete"], "run incomplete")

types = {}
for name in os.listdir(os.path.join(source, "scenarios/vessel_types")):
    t = json.load(open(os.path.join(source, "scenarios/vessel_types", name)))
    types[t["name"]] = t


def hull_corners(x, y, heading_deg, length, beam):
    h = math.radians(heading_deg)
    fx, fy = math.sin(h), math.cos(h)  # forward
    sx, sy = math.cos(h), -math.sin(h)  # starboard
    return [(x + fx * a * length / 2 + sx * b * beam / 2, y + fy * a * length / 2 + sy * b * beam / 2)
            for a, b in ((1, 1), (1, -1), (-1, -1), (-1, 1))]


def overlap(p, q):
    """Separating axis test of two convex quadrilaterals."""
    for poly in (p, q):
        for i in range(4):
            ex, ey = poly[(i + 1) % 4][0] - poly[i][0], poly[(i + 1) % 4][1] - poly[i][1]
            nx, ny = -ey, ex
            pa = [nx * v[0] + ny * v[1] for v in p]
            qa = [nx * v[0] + ny * v[1] for v in q]
            if max(pa) < min(qa) or max(qa) < min(pa):
                return False
    return True


rows_at = collections.defaultdict(list)
under_way_max = 0
with open(os.path.join(work, "truth.csv")) as f:
    for r in csv.DictReader(f):
        rows_at[r["t_s"]].append((r["id"], r["type"], float(r["x_m"]), float(r["y_m"]), float(r["heading_deg"])))
closest = {}  # pair -> least midships distance
overlaps = set()
for t, rows in rows_at.items():
    under_way_max = max(under_way_max, len(rows))
    grid = collections.defaultdict(list)
    for k, row in enumerate(rows):
        grid[(int(row[2] // RANGE_M), int(row[3] // RANGE_M))].append(k)
    for k, a in enumerate(rows):
        cx, cy = int(a[2] // RANGE_M), int(a[3] // RANGE_M)
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for m in grid.get((cx + dx, cy + dy), []):
                    if m <= k:
                        continue
                    b = rows[m]
                    d = math.hypot(a[2] - b[2], a[3] - b[3])
                    if d > RANGE_M:
                        continue
                    pair = tuple(sorted((a[0], b[0])))
                    closest[pair] = min(closest.get(pair, math.inf), d)
                    ta, tb = types[a[1]], types[b[1]]
                    if d < 0.5 * (ta["length_m"] + tb["length_m"]) and overlap(
                            hull_corners(a[2], a[3], a[4], ta["length_m"], ta["beam_m"]),
                            hull_corners(b[2], b[3], b[4], tb["length_m"], tb["beam_m"])):
                        overlaps.add(pair)

type_of = {}
for rows in rows_at.values():
    for row in rows:
        type_of[row[0]] = row[1]


def safe_m(a, b):
    """The crossing distance the open-water rules keep (src/traffic/colreg.cpp)."""
    la, lb = types[type_of[a]]["length_m"], types[type_of[b]]["length_m"]
    return 0.5 * (la + lb) + max(30.0, 0.5 * max(la, lb))


print(f"vessels under way: at most {under_way_max}; pairs within {RANGE_M:.0f} m: {len(closest)}")
print(f"summary: collisions {summary['collisions']}, near misses {summary['near_misses']}, "
      f"behaviours {json.dumps(summary.get('behaviours', {}), sort_keys=True)}")
edges_m = [0, 50, 100, 200, 300, 500, 1000, 2000]
print("closest point of approach (midships), pairs:")
for lo, hi in zip(edges_m, edges_m[1:]):
    n = sum(1 for d in closest.values() if lo <= d < hi)
    print(f"  {lo:5d}-{hi:5d} m: {n:5d} {'#' * min(n // 5, 80)}")
ratios = [0, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 4.0, math.inf]
print("closest point of approach / crossing distance kept by the rules, pairs:")
for lo, hi in zip(ratios, ratios[1:]):
    n = sum(1 for p, d in closest.items() if lo <= d / safe_m(*p) < hi)
    print(f"  {lo:4.2f}-{hi:4.2f}: {n:5d} {'#' * min(n // 5, 80)}")

check(under_way_max >= 200, f"only {under_way_max} vessels under way at once")
check(not overlaps, f"{len(overlaps)} pairs of hulls overlapped: {sorted(overlaps)[:5]}")
check(summary["collisions"] == 0, f"summary counts {summary['collisions']} collisions")
check(summary.get("behaviours", {}).get("colreg_encounters", 0) > 0, "the open-water rules never acted")
if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
print("bay run checks passed")
