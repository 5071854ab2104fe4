#!/usr/bin/env python3
"""Detection rate of the runabouts by range band, video mode against model mode, same radar.

Runs tests/radar/data/small_craft_mode_sweep.json (the western shore radar of
scenarios/radar_processing_small_craft.json in `video` and in `model` mode, sea state 1 and 4,
no rain, 180 s), decodes its CAT010 plots with tshark and counts, per runabout and revolution,
whether a plot lay within GATE_M of the runabout's truth at the plot's time; the rate per range
band from the radar goes to OUT_DIR/small_craft_detection.csv and stdout.
usage: small_craft_detection_by_range.py VWSIM SOURCE_DIR OUT_DIR [--sweep FILE]
"""
import argparse
import bisect
import csv
import json
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from cat010_records import cat010_records  # noqa: E402

GATE_M = 150.0
BANDS_KM = [(0.5, 1.5), (1.5, 2.5), (2.5, 3.5), (3.5, 5.0)]
RADAR = "western_shore"

parser = argparse.ArgumentParser()
parser.add_argument("vwsim")
parser.add_argument("source_dir")
parser.add_argument("out_dir")
parser.add_argument("--sweep")
args = parser.parse_args()
sweep_file = args.sweep or os.path.join(args.source_dir, "tests", "radar", "data", "small_craft_mode_sweep.json")
sweep_dir = os.path.join(args.out_dir, "sweep")
subprocess.run([args.vwsim, "sweep", sweep_file, "--out", sweep_dir, "--jobs", "1", "--quiet"], check=True)


def metres(lat0, lon0, lat, lon):
    k = math.pi / 180 * 6371000.0
    return (lon - lon0) * k * math.cos(lat0 * math.pi / 180), (lat - lat0) * k


def plots(path):
    """(time of day s, lat, lon) of every plot report (000 = 1 without a track number)."""
    return [(float(rec["asterix.010_140_VALUE"]), float(rec["asterix.010_041_LAT"]), float(rec["asterix.010_041_LON"]))
            for rec in cat010_records(path, 8610)
            if rec.get("asterix.010_000_VALUE") == "1" and "asterix.010_161_TRK" not in rec
            and "asterix.010_041_LAT" in rec]


rows = []
with open(os.path.join(sweep_dir, "summary.csv")) as f:
    cases = list(csv.DictReader(f))
for case in cases:
    if case["status"] != "ok":
        raise SystemExit(f"{case['run']}: {case['status']} {case['error']}")
    run_dir = os.path.join(sweep_dir, "runs", case["run"])
    scenario = json.load(open(os.path.join(run_dir, "scenario.json")))
    site = scenario["radar"]["sites"][0]
    mode, sea_state = site["processing"]["mode"], scenario["radar"]["effects"]["sea_state"]
    period = scenario["radar"]["defaults"]["rotation_period_s"]
    start_tod = 8 * 3600.0  # the scenarios' start_utc 08:00:00Z
    truth = {}
    with open(os.path.join(run_dir, "truth.csv")) as t:
        for r in csv.DictReader(t):
            if r["id"].startswith("runabout"):
                truth.setdefault(r["id"], []).append((float(r["t_s"]), float(r["lat_deg"]), float(r["lon_deg"])))
    pl = sorted((tod - start_tod, lat, lon) for tod, lat, lon in plots(os.path.join(run_dir, f"plots_{RADAR}.pcap")))
    times = [p[0] for p in pl]
    counts = {b: [0, 0] for b in BANDS_KM}
    for vid, track in truth.items():
        t_of = [x[0] for x in track]
        for k in range(int(track[0][0] / period) + 1, int(track[-1][0] / period)):
            t0, t1 = k * period, (k + 1) * period
            i = min(bisect.bisect_left(t_of, 0.5 * (t0 + t1)), len(track) - 1)
            x, y = metres(site["lat_deg"], site["lon_deg"], track[i][1], track[i][2])
            band = next((b for b in BANDS_KM if b[0] <= math.hypot(x, y) / 1000 < b[1]), None)
            if band is None:
                continue
            seen = False
            for tp, lat, lon in pl[bisect.bisect_left(times, t0):bisect.bisect_left(times, t1)]:
                j = min(bisect.bisect_left(t_of, tp), len(track) - 1)
                ax, ay = metres(track[j][1], track[j][2], lat, lon)
                if math.hypot(ax, ay) < GATE_M:
                    seen = True
                    break
            counts[band][0] += 1
            counts[band][1] += seen
    for b, (n, hit) in counts.items():
        rows.append({"mode": mode, "sea_state": sea_state, "band_km": f"{b[0]}-{b[1]}", "scans": n,
                     "detected": hit, "rate": round(hit / n, 3) if n else ""})

with open(os.path.join(args.out_dir, "small_craft_detection.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
for r in rows:
    print(",".join(str(v) for v in r.values()))
