#!/usr/bin/python3
"""End-to-end (issue 19, "depth on the net"): the feeder OD table on the Chesapeake chart
converted with deep-draught classes keeps every vessel in water deep enough for it.

1. `vwsim demand` gives the committed route file (stale check).
2. SUMO's own tools: sumolib reads every edge's vw.least_depth_m / vw.vertical_clearance_m and
   its permissions; every vessel's route (duarouter with --restriction-params) uses only edges
   deep and high enough for its vType's params, and those params are draught + under-keel
   clearance and air draught + 1 m of the library type. duarouter itself, given a feeder trip
   between the two ends of the bay, routes it only over deep edges, and without the restriction
   it would take a shallower way (so the restriction is what keeps it deep).
3. The scenario runs the hour: 0 groundings, nobody refused, all 50 departed; every position of
   a vessel deeper than 5 m in truth.csv lies inside the world file's depth areas with DRVAL1 at
   least its draught (GDAL/OGR, independently of vwsim's grounding check).
usage: check_od_feeders_depth.py VWSIM WORK_DIR SOURCE_DIR
"""
import collections
import csv
import json
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import sumolib
from osgeo import ogr

vwsim, work, source = sys.argv[1:4]
source = os.path.abspath(source)
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from check_list import check, failures  # noqa: E402

charts = os.path.join(source, "sumo_net/charts")
net_file = os.path.join(charts, "US4MD81M_deep.net.xml")
world_file = os.path.join(charts, "US4MD81M_deep.world.json")
table_file = os.path.join(charts, "demand/chesapeake_od_feeders.od.json")
scenario_file = os.path.join(source, "scenarios/chesapeake_od_feeders.json")
library = {}
for name in os.listdir(os.path.join(source, "scenarios/vessel_types")):
    t = json.load(open(os.path.join(source, "scenarios/vessel_types", name)))
    library[t["name"]] = t


def depth_needed(draft):
    return round(draft + max(0.5, 0.1 * draft), 2)


# 1. The committed route file is current.
routes = os.path.join(work, "od.rou.xml")
r = subprocess.run([vwsim, "demand", table_file, "--out", routes], capture_output=True, text=True)
check(r.returncode == 0, f"vwsim demand failed: {r.stderr}")
committed = os.path.join(charts, "demand/chesapeake_od_feeders.rou.xml")
check(open(routes).read() == open(committed).read(),
      "sumo_net/charts/demand/chesapeake_od_feeders.rou.xml is stale: regenerate it (docs/demand.md)")

# 2. The net's attributes through sumolib, and the routes over them.
net = sumolib.net.readNet(net_file)
edges = [e for e in net.getEdges() if e.getFunction() != "internal"]
least = {e.getID(): float(e.getParam("vw.least_depth_m")) for e in edges}
clearance = {e.getID(): float(e.getParam("vw.vertical_clearance_m")) for e in edges
             if e.getParam("vw.vertical_clearance_m") is not None}
for e in edges:
    check(e.allows("ship") and e.getLanes()[0].allows("ship"), f"{e.getID()} does not allow ships")
    check(least[e.getID()] >= 2.5, f"{e.getID()}: least depth {least[e.getID()]} below the net's draft")
check(max(least.values()) >= 18.2, f"no edge in the 18.2 m trough: deepest {max(least.values())}")
# Vertical clearance: the deep net passes the Bay Bridge where the chart gives no clearance; the
# 2.5 m net passes under its Eastern Channel span: sumolib reads the span's VERCLR from the edge.
shallow_net = sumolib.net.readNet(os.path.join(charts, "US4MD81M.net.xml"))
spans = [e for e in shallow_net.getEdges() if e.getParam("vw.vertical_clearance_m") is not None]
check(len(spans) == 2 and {e.getParam("bridge") for e in spans} == {"Eastern Channel"},
      f"edges with a clearance: {[(e.getID(), e.getParam('bridge')) for e in spans]}")
shallow_world = ogr.Open(os.path.join(charts, "US4MD81M.world.json"))  # keep: the layer dies with it
world_bridges = shallow_world.GetLayer(0)
world_bridges.SetAttributeFilter("class = 'BRIDGE' AND OBJNAM = 'Eastern Channel'")
verclr = {f.GetField("VERCLR") for f in world_bridges}
for e in spans:
    check({float(e.getParam("vw.vertical_clearance_m"))} == verclr,
          f"{e.getID()}: clearance {e.getParam('vw.vertical_clearance_m')}, chart {verclr}")
root = ET.parse(routes).getroot()
vtypes = {}
for vt in root.findall("vType"):
    params = {p.get("key"): p.get("value") for p in vt.findall("param")}
    t = library[params["vw.type"]]
    check(float(params["vw.least_depth_m"]) == depth_needed(t["draft_m"]),
          f"vType {vt.get('id')}: vw.least_depth_m {params['vw.least_depth_m']}")
    check(abs(float(params["vw.vertical_clearance_m"]) - (t["air_draft_m"] + 1.0)) < 1e-6,
          f"vType {vt.get('id')}: vw.vertical_clearance_m {params['vw.vertical_clearance_m']}")
    vtypes[vt.get("id")] = (float(params["vw.least_depth_m"]), float(params["vw.vertical_clearance_m"]))
vehicles = root.findall("vehicle")
check(len(vehicles) == 50, f"{len(vehicles)} vessels, 50 wanted")
types = collections.Counter(v.get("type") for v in vehicles)
check(types["coastal_feeder"] == 10, f"types {dict(types)}: a fifth should be feeders")
for v in vehicles:
    need_depth, need_height = vtypes[v.get("type")]
    for e in v.find("route").get("edges").split():
        check(least[e] >= need_depth, f"{v.get('id')} routed over {e} ({least[e]} m < {need_depth} m)")
        check(clearance.get(e, 1e9) >= need_height, f"{v.get('id')} routed under {e} ({clearance.get(e)} m)")

# duarouter on its own: a feeder trip between two deep edges whose shortest way (sumolib,
# unrestricted) crosses shallower water; with the restriction duarouter must keep it deep.
feeder_need = depth_needed(library["coastal_feeder"]["draft_m"])
parent = {}


def find(j):
    while parent.setdefault(j, j) != j:
        j = parent[j]
    return j


for e in edges:
    if least[e.getID()] >= feeder_need:
        parent[find(e.getFromNode().getID())] = find(e.getToNode().getID())
parts = collections.Counter(find(j) for j in list(parent))
main_part = parts.most_common(1)[0][0]
deep_edges = sorted(e.getID() for e in edges
                    if least[e.getID()] >= feeder_need and find(e.getFromNode().getID()) == main_part)
pair = None
for a in deep_edges:
    for b in deep_edges:
        path, _ = net.getShortestPath(net.getEdge(a), net.getEdge(b))
        if path and min(least[e.getID()] for e in path) < feeder_need:
            pair = (a, b)
            break
    if pair:
        break
check(pair is not None, "no two deep edges whose shortest way is shallow: the restriction cannot be tested")
trips = os.path.join(work, "feeder.trips.xml")
with open(trips, "w") as f:
    f.write(f'<routes>\n  <vType id="feeder" vClass="ship">\n'
            f'    <param key="vw.least_depth_m" value="{feeder_need}"/>\n  </vType>\n'
            f'  <trip id="f" type="feeder" depart="0" from="{pair[0]}" to="{pair[1]}"/>\n</routes>\n')


def duarouter(restricted):
    out = os.path.join(work, f"feeder_{restricted}.rou.xml")
    args = ["duarouter", "--net-file", net_file, "--route-files", trips, "--output-file", out,
            "--no-step-log", "--write-license", "false"]
    if restricted:
        args += ["--restriction-params", "vw.least_depth_m"]
    r = subprocess.run(args, capture_output=True, text=True)
    check(r.returncode == 0, f"duarouter failed: {r.stderr}")
    return ET.parse(out).getroot().find("vehicle/route").get("edges").split()


deep_route = duarouter(True)
free_route = duarouter(False)
check(all(least[e] >= feeder_need for e in deep_route), f"duarouter took shallow edges: {deep_route}")
check(min(least[e] for e in free_route) < feeder_need,
      "without --restriction-params the feeder's way is as deep: the restriction was not tested")

# 3. The hour.
out = os.path.join(work, "out")
r = subprocess.run([vwsim, "run", scenario_file, "--out", out, "--quiet"], capture_output=True, text=True)
check(r.returncode == 0, f"vwsim run failed: {r.stderr}")
summary = json.load(open(os.path.join(out, "summary.json")))
check(os.path.samefile(summary["grounding_chart"], world_file), f"chart checked: {summary['grounding_chart']}")
check(summary["groundings"] == 0, f"{summary['groundings']} groundings: {summary['grounding_events'][:5]}")
# Routing by depth leaves no vessel to the depth check, and the network has no hairpin junction
# left (links leaving a node together are joined, docs/enc2sumo.md), so nobody is refused.
check(summary["vessels_refused"] == 0,
      f"{summary['vessels_refused']} refused: {[w for w in summary['warning_messages'] if 'refused' in w][:3]}")
check(summary["vessels_departed"] == 50, f"{summary['vessels_departed']} departed")
check(summary["collisions"] == 0, f"{summary['collisions']} collisions: {[e for e in summary['encounters'] if e['kind'] == 'collision'][:5]}")
print(f"hour: {summary['vessels_departed']} departed, 0 refused, "
      f"{summary['collisions']} collisions, {summary['near_misses']} near misses")

# Positions of the deep-draught vessels against the world file's depth areas.
world = ogr.Open(world_file)  # keep: the layer dies with its data source
layer = world.GetLayer(0)
vessel_type = {v.get("id"): v.get("type") for v in vehicles}
positions = collections.defaultdict(list)
for row in csv.DictReader(open(os.path.join(out, "truth.csv"))):
    positions[row["id"]].append((float(row["x_m"]), float(row["y_m"])))
deep_water = {}
for draft in sorted({library[t]["draft_m"] for t in vtypes if library[t]["draft_m"] > 5.0}):
    union = ogr.Geometry(ogr.wkbMultiPolygon)
    layer.ResetReading()
    for f in layer:
        if f.GetField("layer") == "depth_area" and f.GetField("DRVAL1") is not None \
                and f.GetField("DRVAL1") >= draft:
            union = union.Union(f.GetGeometryRef())
    deep_water[draft] = union
checked = 0
for vid, pts in positions.items():
    draft = library[vessel_type[vid]]["draft_m"]
    if draft <= 5.0:
        continue
    cloud = ogr.Geometry(ogr.wkbMultiPoint)
    for x, y in pts:
        p = ogr.Geometry(ogr.wkbPoint)
        p.AddPoint_2D(x, y)
        cloud.AddGeometry(p)
    if not cloud.Within(deep_water[draft]):
        outside = cloud.Difference(deep_water[draft])
        check(False, f"{vid} ({vessel_type[vid]}, {draft} m): {outside.GetGeometryCount() or 1} "
                     f"positions outside water of {draft} m, e.g. {outside.ExportToWkt()[:120]}")
    checked += len(pts)
check(checked > 10000, f"only {checked} positions of deep vessels checked")
print(f"{len(vehicles)} vessels routed by depth; {summary['vessels_departed']} departed, "
      f"{summary['groundings']} groundings; {checked} positions of vessels deeper than 5 m in "
      f"charted water at least their draught deep")
if failures:
    sys.exit(f"{len(failures)} checks failed")
print("all checks passed")
