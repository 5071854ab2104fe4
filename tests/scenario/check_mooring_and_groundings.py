#!/usr/bin/python3
"""Mooring dwell and grounding counts, end to end with real SUMO.

1. The demo waterway with "mooring": {"dwell_s": D}: every trip that ended has dwell_s = D (to a
   step), and truth.csv shows the vessel fast at one place, speed 0, for that time after arriving.
2. The feeder OD table on the Chesapeake net converted for 2.5 m, its recorded depths taken out
   (so nothing keeps the feeders off the shallows; its world file is found beside the net): every
   grounding reported lies, by an independent point-in-polygon test on the world file's depth and land
   areas (GDAL/OGR), in an area shallower than the vessel's draught or on land; the demo net
   (no chart) reports no grounding check at all.
3. A world file that does not exist is a configuration error naming /world.
usage: check_mooring_and_groundings.py VWSIM OUT_DIR SOURCE_DIR
"""
import collections
import csv
import json
import os
import shutil
import subprocess
import sys

from osgeo import ogr

vwsim, out_dir, source_dir = sys.argv[1:4]
shutil.rmtree(out_dir, ignore_errors=True)
os.makedirs(out_dir)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from check_list import check, failures  # noqa: E402


def run(scenario, name, expect_ok=True):
    path = os.path.join(out_dir, name + ".json")
    json.dump(scenario, open(path, "w"), indent=1)
    out = os.path.join(out_dir, name)
    r = subprocess.run([vwsim, "run", path, "--out", out, "--quiet"], capture_output=True, text=True)
    if expect_ok and r.returncode != 0:
        sys.exit(f"vwsim {name} failed ({r.returncode}): {r.stderr}")
    return r, out


# 1. Mooring on the demo waterway.
dwell_s = 240.0
demo = {
    "name": "moor", "sumo": {"config": os.path.join(source_dir, "sumo_net/demo/demo.sumocfg")},
    "time": {"duration_s": 1500}, "seed": 1, "mooring": {"dwell_s": dwell_s},
}
_, out = run(demo, "moor")
summary = json.load(open(os.path.join(out, "summary.json")))
trips = summary["trips"]
check(len(trips) >= 3, f"only {len(trips)} trips ended")
check(summary["grounding_chart"] == "", "the demo net has no chart, yet groundings were checked")
rows = collections.defaultdict(list)
for row in csv.DictReader(open(os.path.join(out, "truth.csv"))):
    rows[row["id"]].append(row)
for trip in trips:
    check(abs(trip["dwell_s"] - dwell_s) <= 1.0, f"{trip['id']}: dwell {trip['dwell_s']} s, asked {dwell_s}")
    arrived_t = trip["depart_s"] + trip["travel_s"]
    fast = [r for r in rows[trip["id"]] if float(r["t_s"]) > arrived_t + 1.0]
    check(len(fast) >= dwell_s - 2, f"{trip['id']}: {len(fast)} truth rows while moored")
    positions = {(r["x_m"], r["y_m"]) for r in fast}
    check(len(positions) == 1, f"{trip['id']}: moved while moored ({len(positions)} positions)")
    check(all(float(r["sog_mps"]) == 0.0 for r in fast), f"{trip['id']}: speed while moored")
check(summary["vessels_moored_at_end"] + summary["vessels_under_way_at_end"] + summary["vessels_arrived"]
      == summary["vessels_departed"], "departed vessels do not add up")

# 2. Groundings on the Chesapeake chart. The committed scenarios keep every vessel in water deep
# enough for it (routing by depth, the departure check): to see groundings, run the feeder table
# on the net converted for 2.5 m with its recorded depths taken out (nothing is then restricted or
# refused, places snap to the nearest junction, feeders depart in 3.6-5.4 m of water). Its world
# file is found beside the net.
charts = os.path.join(source_dir, "sumo_net/charts")
world = os.path.join(out_dir, "US4MD81M.world.json")
os.symlink(os.path.join(charts, "US4MD81M.world.json"), world)
blind_net = os.path.join(out_dir, "US4MD81M.net.xml")
with open(os.path.join(charts, "US4MD81M.net.xml")) as src, open(blind_net, "w") as dst:
    dst.writelines(line for line in src if 'key="vw.' not in line)
table = json.load(open(os.path.join(charts, "demand/chesapeake_od_feeders.od.json")))
table["net"] = blind_net
json.dump(table, open(os.path.join(out_dir, "blind.od.json"), "w"))
blind_routes = os.path.join(out_dir, "blind.rou.xml")
r = subprocess.run([vwsim, "demand", os.path.join(out_dir, "blind.od.json"), "--out", blind_routes],
                   capture_output=True, text=True)
check(r.returncode == 0, f"vwsim demand on the blind net failed: {r.stderr}")
chesapeake = {"name": "blind", "sumo": {"net": blind_net, "routes": [blind_routes]},
              "time": {"duration_s": 900}, "seed": 1}
_, out = run(chesapeake, "chesapeake")
summary = json.load(open(os.path.join(out, "summary.json")))
check(os.path.samefile(summary["grounding_chart"], world), f"chart checked: {summary['grounding_chart']}")
# Without recorded depths nothing is refused for its draught; the departure turn check may still
# refuse a route through a polyline corner of this net (a hull's turning circle, not a depth).
depth_refusals = [w for w in summary["warning_messages"]
                  if "refused at departure" in w and "turns at a radius" not in w]
check(not depth_refusals, f"a net without recorded depths refused a vessel: {depth_refusals}")
events = summary["grounding_events"]
check(summary["groundings"] >= 1 and len(events) == min(100, summary["groundings"]),
      f"groundings {summary['groundings']}, events {len(events)}")
chart_source = ogr.Open(world)  # keep: the layer dies with its data source
layer = chart_source.GetLayer(0)


def chart_at(x, y):
    """Shallowest DRVAL1 of the depth areas at (x, y), or 'land'."""
    point = ogr.Geometry(ogr.wkbPoint)
    point.AddPoint_2D(x, y)
    layer.SetSpatialFilter(point)
    depths, land = [], False
    for feature in layer:
        if not feature.GetGeometryRef().Contains(point):
            continue
        cls = feature.GetField("class")
        if cls == "LNDARE":
            land = True
        elif cls in ("DEPARE", "DRGARE"):
            depths.append(feature.GetField("DRVAL1"))
    layer.SetSpatialFilter(None)
    return "land" if land else (min(depths) if depths else None)


for e in events:
    charted = chart_at(e["x_m"], e["y_m"])
    if e["depth_m"] == "land":
        check(charted == "land", f"{e}: reported on land, chart says {charted}")
    else:
        check(charted not in (None, "land") and abs(charted - e["depth_m"]) < 1e-6 and charted < e["draft_m"],
              f"{e}: chart says {charted}")

# 3. A missing world file.
bad = dict(demo, world="no_such.world.json")
r, _ = run(bad, "bad_world", expect_ok=False)
check(r.returncode != 0 and "/world" in r.stderr and "no_such.world.json" in r.stderr,
      f"missing world file not reported: {r.returncode} {r.stderr}")

if failures:
    sys.exit("\n".join(failures[:30]))
print(f"mooring: {len(trips)} trips moored {dwell_s:.0f} s; groundings: {len(events)} checked against the chart")
