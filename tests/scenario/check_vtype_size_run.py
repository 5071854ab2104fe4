#!/usr/bin/python3
"""A route file whose vTypes are shorter than their vessel types (docs/scenario.md, "SUMO's
vTypes"), real SUMO: the Chesapeake radar traffic with its route file's feeder, tanker and ferry
given the sizes an older generator wrote (90, 180 and 70 m where the library's are 149, 183 and
170 m). SUMO inserted the feeder departing behind the ferry into the ferry's hull. Now:
1. summary.json warns of exactly these three vTypes, each with the library's length and width;
2. no collision and no near miss in the first 300 s;
3. truth.csv is byte for byte that of the committed route file, which has the library's sizes.
usage: check_vtype_size_run.py VWSIM OUT_DIR SOURCE_DIR
"""
import json
import os
import re
import shutil
import subprocess
import sys

vwsim, out_dir, source_dir = sys.argv[1:4]
source_dir = os.path.abspath(source_dir)
shutil.rmtree(out_dir, ignore_errors=True)
os.makedirs(out_dir)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from check_list import check, failures  # noqa: E402

DURATION_S = 300
ROUTES = os.path.join(source_dir, "tests", "radar", "data", "US4MD81M_radar.rou.xml")
OLD_SIZES_M = {"coastal_feeder": (90, 14), "tanker": (180, 30), "ferry": (70, 16)}


def library_size_m(vessel_type):
    with open(os.path.join(source_dir, "scenarios", "vessel_types", vessel_type + ".json")) as f:
        t = json.load(f)
    return t["length_m"], t["beam_m"]


def routes_with_old_sizes():
    text = open(ROUTES).read()
    for vtype, (length, width) in OLD_SIZES_M.items():
        text, n = re.subn(rf'(<vType id="{vtype}"[^>]*?) length="[^"]*" width="[^"]*"',
                          rf'\1 length="{length}" width="{width}"', text)
        if n != 1:
            sys.exit(f"{ROUTES}: no vType {vtype} with length and width")
    path = os.path.join(out_dir, "old_sizes.rou.xml")
    open(path, "w").write(text)
    return path


def traffic_only(routes, name):
    """scenarios/radar_chesapeake.json without its sensors and outputs, on these routes."""
    s = json.load(open(os.path.join(source_dir, "scenarios", "radar_chesapeake.json")))
    for key in ("radar", "ais", "shore_stations", "sensors", "direction_finders", "outputs"):
        s.pop(key, None)
    s["sumo"]["net"] = os.path.join(source_dir, "sumo_net", "charts", "US4MD81M.net.xml")
    s["sumo"]["routes"] = [routes]
    path = os.path.join(out_dir, name + ".json")
    json.dump(s, open(path, "w"), indent=2)
    return path


def run(scenario, name):
    out = os.path.join(out_dir, name)
    r = subprocess.run([vwsim, "run", scenario, "--out", out, "--quiet", "--duration",
                        str(DURATION_S)], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"vwsim {name} failed ({r.returncode}): {r.stderr}")
    return out, json.load(open(os.path.join(out, "summary.json")))


old_out, old = run(traffic_only(routes_with_old_sizes(), "old_sizes"), "old_sizes")
new_out, new = run(traffic_only(ROUTES, "library_sizes"), "library_sizes")

messages = old["warning_messages"]
warned = sorted(re.findall(r"SUMO vType '([a-z_]+)' is", " ".join(messages)))
check(warned == sorted(OLD_SIZES_M), f"warnings name the vTypes {warned}, "
      f"expected {sorted(OLD_SIZES_M)}: {messages}")
for vtype in OLD_SIZES_M:
    length, beam = library_size_m(vtype)
    fix = f'length="{length:g}" width="{beam:g}"'
    check(any(f"'{vtype}'" in m and fix in m for m in messages),
          f"no warning of {vtype} gives {fix}: {messages}")
check(new["warning_messages"] == [], f"the committed route file warns: {new['warning_messages']}")
for name, s in (("old sizes", old), ("library sizes", new)):
    check(s["collisions"] == 0 and s["near_misses"] == 0,
          f"{name}: {s['collisions']} collisions, {s['near_misses']} near misses in "
          f"{DURATION_S} s")
same = open(os.path.join(old_out, "truth.csv"), "rb").read() == \
    open(os.path.join(new_out, "truth.csv"), "rb").read()
check(same, "truth.csv of the old sizes differs from that of the library's sizes")
print(f"{len(messages)} warnings, collisions {old['collisions']}/{new['collisions']}, "
      f"truth identical: {same}")
sys.exit(1 if failures else 0)
