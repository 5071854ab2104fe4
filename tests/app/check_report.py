#!/usr/bin/python3
"""End to end: `vwsim report` on a run and on a sweep with real SUMO and real gnuplot.

Every PNG is a valid PNG of the expected size (signature, IHDR, CRCs, the zlib stream inflates
to height·(1 + width·bytes per pixel)) and not blank; the data gnuplot drew is checked against
the run's own truth.csv and summary.json (every truth row in the tracks, vessel-seconds of the
density map, the travel time histogram counts every trip) and against summary.csv (the mean
line of a sweep plot). A folder that is neither a run nor a sweep is an error.
usage: check_report.py VWSIM OUT_DIR SOURCE_DIR
"""
import collections
import csv
import json
import math
import os
import shutil
import struct
import subprocess
import sys
import zlib

vwsim, out, source = sys.argv[1:4]
if shutil.which("gnuplot") is None:
    print("skipped: vwsim report needs gnuplot (Debian: gnuplot-nox)")
    sys.exit(77)
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)


def check_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        return failures.append(f"{path}: not a PNG")
    pos, idat, ihdr = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        crc = struct.unpack(">I", data[pos + 8 + n:pos + 12 + n])[0]
        check(zlib.crc32(kind + body) == crc, f"{path}: bad CRC in {kind}")
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    width, height, depth, colour = ihdr[:4]
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[colour]
    raw = zlib.decompress(idat)
    check(len(raw) == height * (1 + width * channels * depth // 8), f"{path}: pixel data size")
    check(width >= 600 and height >= 600, f"{path}: {width}x{height}")
    check(len(set(raw)) > 20, f"{path}: looks blank")


def rows(path):
    return [line.split() for line in open(path)]


run = os.path.join(out, "run")
r = subprocess.run([vwsim, "run", "--out", run, "--duration", "900", "--quiet"], capture_output=True, text=True)
if r.returncode != 0:
    sys.exit(f"run failed: {r.stderr}")
r = subprocess.run([vwsim, "report", run], capture_output=True, text=True)
check(r.returncode == 0, f"report failed: {r.stdout}{r.stderr}")
rep = os.path.join(run, "report")
for name in ("tracks", "density", "under_way", "travel_time", "waiting_time"):
    p = os.path.join(rep, name + ".png")
    check(os.path.exists(p), f"{name}.png missing")
    if os.path.exists(p):
        check_png(p)
truth = list(csv.DictReader(open(os.path.join(run, "truth.csv"))))
summary = json.load(open(os.path.join(run, "summary.json")))
vessels = {t["id"] for t in truth}
track_rows = rows(os.path.join(rep, "tracks.0.dat"))
check(sum(1 for x in track_rows if x) == len(truth), "tracks do not hold every truth row")
check(sum(1 for x in track_rows if not x) == len(vessels), "not one track per vessel")
cells = [float(x[2]) for x in rows(os.path.join(rep, "density.0.dat")) if x and x[2] != "NaN"]
check(abs(sum(cells) - len(truth) * 1.0) < 1e-6, f"density holds {sum(cells)} vessel-seconds, truth {len(truth)}")
hist = rows(os.path.join(rep, "travel_time.0.dat"))
check(sum(float(x[1]) for x in hist if x) == len(summary["trips"]) > 0, "travel time histogram misses trips")
longest = max(t["travel_s"] for t in summary["trips"]) / 60.0
check(max(float(x[0]) + float(x[2]) / 2 for x in hist) >= longest - 1e-6, "histogram does not reach the longest trip")
per_t = collections.Counter(float(t["t_s"]) for t in truth)
busy = {float(x[0]): float(x[1]) for x in rows(os.path.join(rep, "under_way.0.dat")) if x}
check(busy == per_t, "vessels under way differ from truth")

# A sweep: metric against parameter, the mean line equals the summary.csv means.
sweep_file = os.path.join(out, "sweep.json")
json.dump({"base": os.path.join(source, "scenarios", "sweep_base_density.json"),
           "set": {"/time/duration_s": 300},
           "parameters": [{"name": "traffic_scale", "pointer": "/sumo/extra_args/1", "values": [0.5, 2]},
                          {"name": "seed", "pointer": "/seed", "values": [1, 2]}]}, open(sweep_file, "w"))
sweep = os.path.join(out, "sweep")
r = subprocess.run([vwsim, "sweep", sweep_file, "--jobs", "2", "--out", sweep, "--quiet"], capture_output=True, text=True)
check(r.returncode == 0, f"sweep failed: {r.stderr}")
r = subprocess.run([vwsim, "report", sweep], capture_output=True, text=True)
check(r.returncode == 0, f"sweep report failed: {r.stderr}")
table = list(csv.DictReader(open(os.path.join(sweep, "summary.csv"))))
for param in ("traffic_scale", "seed"):
    for metric in ("vessels_departed", "vessels_arrived", "vessels_under_way_max", "travel_time_mean_s"):
        stem = os.path.join(sweep, "report", f"{metric}_vs_{param}")
        check(os.path.exists(stem + ".png"), f"{stem}.png missing")
        if not os.path.exists(stem + ".png"):
            continue
        check_png(stem + ".png")
        means = {float(x[0]): float(x[1]) for x in rows(stem + ".1.dat") if x}
        for value, mean in means.items():
            vals = [float(t[metric]) for t in table if float(t[param]) == value]
            check(math.isclose(mean, sum(vals) / len(vals)), f"{stem}: mean at {value}")
        check(len(means) == 2, f"{stem}: {len(means)} parameter values")

r = subprocess.run([vwsim, "report", out], capture_output=True, text=True)
check(r.returncode == 1 and "neither a run" in r.stderr, f"report of a plain folder: {r.returncode} {r.stderr}")
if failures:
    print("\n".join(failures))
    sys.exit(1)
print(f"report: run plots and sweep plots valid, data matches truth.csv, summary.json, summary.csv")
