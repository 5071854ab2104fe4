#!/usr/bin/python3
"""The AIS coverage of a station as an independent check of `vwsim score --coverage ais:STATION`:
decodes the station's log (tag block `c:` = reception time) with python3-ais (fragments joined),
gives each truth vessel the MMSI heard nearest its position in position reports (not the
scorer's MMSI rule), and counts the truth rows that had a message from their vessel within
[t - window, t].
usage: ais_receptions.py LOG TRUTH_CSV START_UTC_S WINDOW_S  → JSON on stdout
"""
import bisect
import collections
import csv
import json
import math
import sys

import ais

log, truth_csv, start_utc, window = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
heard = collections.defaultdict(list)  # MMSI -> reception times (simulation s)
positions = []  # (t, mmsi, lat, lon)
parts = {}
for line in open(log):
    line = line.strip()
    tag, _, sentence = line.rpartition("\\")
    if not sentence.startswith("!AIVDM"):
        continue
    t = float([x for x in tag.replace("*", ",").split(",") if x.startswith("c:")][0][2:]) - start_utc
    f = sentence.split("*")[0].split(",")
    total, number, seq, payload, fill = int(f[1]), int(f[2]), f[3], f[5], int(f[6])
    key = (seq, f[4])
    if number == 1:
        parts[key] = (t, payload)
    elif key in parts:
        parts[key] = (parts[key][0], parts[key][1] + payload)
    if number != total or key not in parts:
        continue
    t0, whole = parts.pop(key)
    m = ais.decode(whole, fill)
    heard[m["mmsi"]].append(t0)
    if m.get("id") in (1, 2, 3, 18) and abs(m.get("y", 91)) <= 90:
        positions.append((t0, m["mmsi"], m["y"], m["x"]))

truth = collections.defaultdict(list)  # id -> [(t, lat, lon)]
rows = list(csv.DictReader(open(truth_csv)))
for r in rows:
    truth[r["id"]].append((float(r["t_s"]), float(r["lat_deg"]), float(r["lon_deg"])))


def metres(a, b, c, d):
    k = math.pi / 180 * 6371000.0
    return math.hypot((c - a) * k, (d - b) * k * math.cos(a * math.pi / 180))


votes = collections.defaultdict(collections.Counter)  # id -> MMSI -> reports within 100 m
for t, mmsi, lat, lon in positions:
    best = None
    for vid, track in truth.items():
        times = [x[0] for x in track]
        i = min(max(bisect.bisect_left(times, t), 0), len(track) - 1)
        d = metres(lat, lon, track[i][1], track[i][2])
        if d < 100 and (best is None or d < best[0]):
            best = (d, vid)
    if best:
        votes[best[1]][mmsi] += 1
mmsi_of = {vid: c.most_common(1)[0][0] for vid, c in votes.items()}
for times in heard.values():
    times.sort()
covered = 0
for r in rows:
    times = heard.get(mmsi_of.get(r["id"]), [])
    t = float(r["t_s"])
    i = bisect.bisect_right(times, t + 1e-3)
    covered += i > 0 and times[i - 1] >= t - window
print(json.dumps({"vessels_heard": len(mmsi_of), "covered_truth_rows": covered, "truth_rows": len(rows)}))
