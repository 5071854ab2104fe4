#!/usr/bin/python3
"""End-to-end: an origin-destination table becomes SUMO routes (vwsim demand, duarouter) and a
run on the converted Chesapeake Bay chart (with deep-draught classes) carries exactly the
requested traffic between the requested places, moved by the vessel model, without a grounding;
a type deeper than any edge of a net is refused with the JSON path of the type.
usage: check_od_demand.py VWSIM WORK_DIR SOURCE_DIR
"""
import collections
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import sumolib

vwsim, work, source = sys.argv[1:4]
source = os.path.abspath(source)
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from check_list import check, failures  # noqa: E402


table_file = os.path.join(source, "sumo_net/charts/demand/US4MD81M.od.json")
table = json.load(open(table_file))
routes = os.path.join(work, "od.rou.xml")
run = subprocess.run([vwsim, "demand", table_file, "--out", routes], capture_output=True, text=True)
check(run.returncode == 0, f"vwsim demand failed: {run.stderr}")
net_file = os.path.join(source, "sumo_net/charts/US4MD81M_deep.net.xml")
net = sumolib.net.readNet(net_file)

# The committed route file is what this table gives today.
check(open(routes).read() == open(os.path.join(source, "sumo_net/charts/demand/US4MD81M.rou.xml")).read(),
      "sumo_net/charts/demand/US4MD81M.rou.xml is stale: regenerate it (docs/demand.md)")


def nearest_node(lat, lon):
    x, y = net.convertLonLat2XY(lon, lat)
    return min(net.getNodes(), key=lambda n: math.dist(n.getCoord(), (x, y))).getID()


# The place nodes as an independent check would find them (needs pyproj for sumolib's
# conversion; without it, take the nodes from the route file's first and last edges).
vehicles = ET.parse(routes).getroot().findall("vehicle")
per_row = collections.Counter()
types_per_row = collections.defaultdict(collections.Counter)
ends_per_row = collections.defaultdict(set)
for v in vehicles:
    row = int(next(p.get("value") for p in v.findall("param") if p.get("key") == "vw.od_row"))
    edges = v.find("route").get("edges").split()
    per_row[row] += 1
    types_per_row[row][v.get("type")] += 1
    # Every type of a row has its own two ends: the nearest junctions it may use.
    ends_per_row[(row, v.get("type"))].add((net.getEdge(edges[0]).getFromNode().getID(),
                                            net.getEdge(edges[-1]).getToNode().getID()))
    depart = float(v.get("depart"))
    r = table["rows"][row]
    check(r.get("begin_s", 0) <= depart < r.get("end_s", 3600), f"{v.get('id')} departs at {depart}")
for i, r in enumerate(table["rows"]):
    wanted = round(r["vessels_per_hour"] * (r["end_s"] - r["begin_s"]) / 3600)
    check(per_row[i] == wanted, f"row {i}: {per_row[i]} vessels, {wanted} requested")
    for t in types_per_row[i]:
        check(len(ends_per_row[(i, t)]) == 1, f"row {i}, {t}: vessels start or end at different places")
    mix = r.get("type_mix", table["type_mix"])
    check(set(types_per_row[i]) <= set(mix), f"row {i}: types {dict(types_per_row[i])} not in the mix")
# Rows between the same two places in opposite directions start where the other ends.
for t in types_per_row[0]:
    check(ends_per_row[(0, t)] == {tuple(reversed(e)) for e in ends_per_row[(1, t)]},
          f"bay_south<->bay_north not mirrored for {t}")

# Run it on the chart with the vessel model.
scenario = os.path.join(work, "ches.json")
json.dump({"name": "ches", "sumo": {"net": net_file, "routes": [routes]},
           "time": {"duration_s": 3600}}, open(scenario, "w"))
out = os.path.join(work, "out")
run = subprocess.run([vwsim, "run", scenario, "--out", out, "--quiet"], capture_output=True, text=True)
check(run.returncode == 0, f"vwsim run failed: {run.stderr}")
summary = json.load(open(os.path.join(out, "summary.json")))
check(summary["vessels_departed"] == len(vehicles), f"{summary['vessels_departed']} of {len(vehicles)} departed")
check(summary["warnings"] == 0, f"warnings {summary['warning_messages']}")
check(summary["groundings"] == 0 and summary["vessels_refused"] == 0,
      f"{summary['groundings']} groundings, {summary['vessels_refused']} refused")
check(summary["collisions"] == 0,
      f"{summary['collisions']} collisions: {[e for e in summary['encounters'] if e['kind'] == 'collision'][:5]}")
tracks = collections.defaultdict(list)
for r in csv.DictReader(open(os.path.join(out, "truth.csv"))):
    tracks[r["id"]].append((float(r["x_m"]), float(r["y_m"]), float(r["cross_track_m"])))
for vid, t in tracks.items():
    moved = math.dist(t[0][:2], t[-1][:2])
    check(moved > 1000.0 or len(t) < 600, f"{vid} moved only {moved:.0f} m in {len(t)} s")
    for a, b in zip(t, t[1:]):
        check(math.dist(a[:2], b[:2]) < 12.0, f"{vid} jumped")
    # A 149 m feeder overshoots a sharp turn of the deep-water network by about its length (the
    # water there is deep enough for it: check_od_feeders_depth.py checks every position).
    check(max(abs(p[2]) for p in t) < 200.0, f"{vid} left its lane by {max(abs(p[2]) for p in t):.0f} m")

# Bad input: a row naming a place that does not exist.
bad = dict(table, net=net_file)
bad["rows"] = [dict(table["rows"][0], to="atlantis")]
bad_file = os.path.join(work, "bad.od.json")
json.dump(bad, open(bad_file, "w"))
run = subprocess.run([vwsim, "demand", bad_file, "--out", os.path.join(work, "bad.rou.xml")],
                     capture_output=True, text=True)
check(run.returncode == 1 and "/rows/0/to" in run.stderr and "atlantis" in run.stderr,
      f"unknown place not reported clearly: {run.returncode} {run.stderr}")
check(not os.path.exists(os.path.join(work, "bad.rou.xml")), "routes written for a bad table")

# Bad input: the table on the net converted for 2.5 m only: no edge is deep enough for the first
# deep type of the table's mix (coastal_feeder, 8.5 m: 9.35 m needed, the deepest edge 5.4 m).
shallow = dict(table, net=os.path.join(source, "sumo_net/charts/US4MD81M.net.xml"))
json.dump(shallow, open(bad_file, "w"))
run = subprocess.run([vwsim, "demand", bad_file, "--out", os.path.join(work, "bad.rou.xml")],
                     capture_output=True, text=True)
check(run.returncode == 1 and "/type_mix/coastal_feeder" in run.stderr
      and "deep and high enough" in run.stderr and "--deep-draft-m 8.5" in run.stderr, f"too deep a type not reported clearly: {run.stderr}")
check(not os.path.exists(os.path.join(work, "bad.rou.xml")), "routes written for a type too deep")
print(f"{len(vehicles)} vessels over {len(table['rows'])} rows, all departed; "
      f"{len(tracks)} tracks checked")
if failures:
    sys.exit(f"{len(failures)} checks failed")
print("all checks passed")
