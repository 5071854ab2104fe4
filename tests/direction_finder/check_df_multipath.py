#!/usr/bin/python3
"""End to end: the direction finders' multipath near land on the Chesapeake chart (real SUMO,
scenarios/df_chesapeake.json: two DFs, runabouts sailing out from 100-300 m off the shore and in
open water, AIS class A).

Reads both DF logs with df_log's parser, finds each AIS bearing's sender from its MMSI (the
scenario's) and its truth position at the burst's time (truth.csv), computes the sender's distance
to the nearest shore itself from the world file (the documented shore classes: land areas,
coastlines, shoreline constructions), and checks the documented σ model: every bearing within
5 σ(d) of the WGS 84 geodesic bearing plus the bias, σ(d) = √(σ² + σ_mp(d)²) with
σ_mp(d) = multipath_sigma_deg · (1 − d / multipath_land_m) for d < multipath_land_m; the reported
σ equals σ(d); the errors near land spread as σ(d) predicts and wider than in open water; and
summary.json's multipath_bearings counts the bearings whose sender was nearer than
multipath_land_m."""
import bisect
import json
import math
import os
import shutil
import subprocess
import sys

import numpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_list import check, failures  # noqa: E402
from df_log import geodesic, parse_df_log, wrap180  # noqa: E402

vwsim, out, source = sys.argv[1:4]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
START_UTC_DAY_S = 8 * 3600.0  # the scenario default start_utc, 08:00:00Z
MULTIPATH_LAND_M, MULTIPATH_SIGMA_DEG = 500.0, 5.0  # the defaults (docs/scenario.md)
scenario_path = os.path.join(source, "scenarios", "df_chesapeake.json")
with open(scenario_path) as f:
    scenario = json.load(f)
run_dir = os.path.join(out, "run")
p = subprocess.run([vwsim, "run", scenario_path, "--out", run_dir, "--quiet"], capture_output=True, text=True)
check(p.returncode == 0, f"vwsim run: exit {p.returncode}\n{p.stdout}\n{p.stderr}")
if p.returncode != 0:
    sys.exit(1)
with open(os.path.join(run_dir, "summary.json")) as f:
    summary = json.load(f)["observers"]["direction_finders"]
check(summary["multipath"] == "on", f"multipath: {summary['multipath']}")

# --- the shore, from the world file: every segment of the documented classes' lines and rings ---
SHORE_CLASSES = {"LNDARE", "COALNE", "SLCONS", "DYKCON", "DAMCON", "GATCON", "PONTON", "FLODOC",
                 "HULKES", "CAUSWY"}


def lines_of(g):
    kind = g.get("type")
    if kind in ("Polygon", "MultiLineString"):
        return g["coordinates"]
    if kind == "MultiPolygon":
        return [ring for polygon in g["coordinates"] for ring in polygon]
    if kind == "LineString":
        return [g["coordinates"]]
    if kind == "GeometryCollection":
        return [line for part in g["geometries"] for line in lines_of(part)]
    return []


with open(os.path.join(os.path.dirname(scenario_path), scenario["world"])) as f:
    world = json.load(f)
segments = [(a[0], a[1], b[0], b[1]) for feature in world["features"]
            if feature.get("geometry") and feature.get("properties", {}).get("class") in SHORE_CLASSES
            for line in lines_of(feature["geometry"]) for a, b in zip(line, line[1:]) if a[:2] != b[:2]]
ax, ay, bx, by = numpy.array(segments).T
sx, sy = bx - ax, by - ay
check(len(segments) > 1000, f"{len(segments)} shore segments in the world file")


def shore_distance_m(x, y):
    t = numpy.clip(((x - ax) * sx + (y - ay) * sy) / (sx * sx + sy * sy), 0.0, 1.0)
    return float(numpy.min(numpy.hypot(ax + t * sx - x, ay + t * sy - y)))


# --- truth.csv: per vessel (t_s, lat, lon, x, y) in time order ---
truth = {}
with open(os.path.join(run_dir, "truth.csv")) as f:
    header = f.readline().strip().split(",")
    cols = [header.index(k) for k in ("t_s", "lat_deg", "lon_deg", "x_m", "y_m")]
    i_id = header.index("id")
    for line in f:
        c = line.strip().split(",")
        truth.setdefault(c[i_id], []).append(tuple(float(c[k]) for k in cols))


def truth_at(vessel, t_s):
    rows = truth[vessel]
    k = bisect.bisect_right([r[0] for r in rows], t_s)
    if k == 0 or k == len(rows):
        return None
    r0, r1 = rows[k - 1], rows[k]
    w = (t_s - r0[0]) / (r1[0] - r0[0])
    return tuple(a + w * (b - a) for a, b in zip(r0[1:], r1[1:]))


vessel_of = {v["mmsi"]: vessel for vessel, v in scenario["ais"]["vessels"].items()}


def sigma_model_deg(sigma_deg, d_m):
    mp = MULTIPATH_SIGMA_DEG * (1.0 - d_m / MULTIPATH_LAND_M) if d_m < MULTIPATH_LAND_M else 0.0
    return math.sqrt(sigma_deg ** 2 + mp ** 2)


def rms(values):
    return math.sqrt(sum(v * v for v in values) / len(values))


near_all, far_all = [], []
for station in scenario["direction_finders"]:
    sid, sigma, bias = station["id"], station["sigma_deg"], station.get("bias_deg", 0.0)
    lat0, lon0 = station["position"]["lat_deg"], station["position"]["lon_deg"]
    rows = parse_df_log(os.path.join(run_dir, f"df_{sid}.log"))
    stats = summary["stations"][sid]
    check(len(rows) == stats["bearings"], f"{sid}: {len(rows)} log lines, summary {stats['bearings']}")
    near, far, borderline, multipath, unknown = [], [], 0, 0, 0
    for r in rows:
        vessel = vessel_of.get(r["mmsi"])
        pos = truth_at(vessel, r["day_s"] - START_UTC_DAY_S) if vessel else None
        if pos is None:
            unknown += 1
            continue
        lat, lon, x, y = pos
        d = shore_distance_m(x, y)
        az, range_m = geodesic(lat0, lon0, lat, lon)
        # The DF takes the sender where it was at its step (≤ 1 step of ≤ 3 m/s from the burst's
        # position): the spread in bearing that gives, and in σ_mp through d.
        slack_deg = math.degrees(3.0 / range_m)
        predicted = sigma_model_deg(sigma, d)
        e = wrap180(r["bearing"] - az) - bias
        check(abs(e) <= 5.0 * predicted + slack_deg + 0.05,
              f"{sid}: {r}: error {e:.2f}° beyond 5σ(d) = 5 × {predicted:.2f}° (d = {d:.0f} m)")
        if abs(d - MULTIPATH_LAND_M) < 3.0:
            borderline += 1
            continue
        multipath += d < MULTIPATH_LAND_M
        check(abs(r["sigma"] - predicted) <= 0.05 + MULTIPATH_SIGMA_DEG * 3.0 / MULTIPATH_LAND_M,
              f"{sid}: {r}: reported σ {r['sigma']} vs the model's {predicted:.2f}° at d = {d:.0f} m")
        if range_m < 1000.0:
            continue  # the step's position matters at short range: kept out of the statistics
        (near if d < MULTIPATH_LAND_M else far).append((e, predicted, d))
    check(unknown == 0, f"{sid}: {unknown} bearings without a sender in the truth")
    check(abs(stats["multipath_bearings"] - multipath) <= borderline,
          f"{sid}: summary multipath_bearings {stats['multipath_bearings']}, senders nearer than "
          f"{MULTIPATH_LAND_M:.0f} m: {multipath} (+ {borderline} within 3 m of it)")
    print(f"{sid}: {len(rows)} bearings, {multipath} with the sender nearer than {MULTIPATH_LAND_M:.0f} m "
          f"to the shore (summary: {stats['multipath_bearings']}), {len(near)} near and {len(far)} far "
          "beyond 1 km range")
    near_all += near
    far_all += far

# The spread: observed rms error against the rms of the model's σ(d), near land and in open water,
# and near land split into its nearer and farther halves.
check(len(near_all) >= 100 and len(far_all) >= 300, f"{len(near_all)} near, {len(far_all)} far bearings")
near_all.sort(key=lambda g: g[2])
half = len(near_all) // 2
groups = {"near land (< 500 m)": near_all, "open water (≥ 500 m)": far_all,
          "nearer half": near_all[:half], "farther half": near_all[half:]}
observed = {}
for name, g in groups.items():
    if len(g) < 20:
        check(False, f"{name}: only {len(g)} bearings")
        continue
    obs, model = rms([e for e, _, _ in g]), rms([s for _, s, _ in g])
    z = rms([e / s for e, s, _ in g])
    observed[name] = obs
    print(f"{name}: {len(g)} bearings, rms error {obs:.2f}° (model {model:.2f}°), rms of error/σ(d) {z:.3f}")
    # rms of n normal draws: relative standard error 1/√(2n); 4 of them, plus 5 % for the model's
    # own slack (the step's position).
    tolerance = 4.0 / math.sqrt(2 * len(g)) + 0.05
    check(abs(z - 1.0) <= tolerance, f"{name}: rms of error/σ(d) {z:.3f}, expected 1 ± {tolerance:.3f}")
if len(observed) == len(groups):
    check(observed["near land (< 500 m)"] > 1.5 * observed["open water (≥ 500 m)"],
          f"near land the errors are not wider: rms {observed['near land (< 500 m)']:.2f}° against "
          f"{observed['open water (≥ 500 m)']:.2f}° in open water")
    check(observed["nearer half"] > observed["farther half"],
          f"nearer the shore the errors are not wider: {observed['nearer half']:.2f}° vs "
          f"{observed['farther half']:.2f}°")

if failures:
    print(f"{len(failures)} failures")
    sys.exit(1)
print("direction finder multipath end to end: ok")
