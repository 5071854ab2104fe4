#!/usr/bin/python3
"""End-to-end (issue 19): the traffic of the committed 20-site coastal surveillance scenario
(scenarios/coastal_surveillance_20_sites.json: 1,881 tugs and recreational craft in columns
123 m apart on the Chesapeake chart net) for the scenario's own duration with real SUMO: no
collisions, every vessel departed, every near miss named by a behaviour. The radars, AIS and
sensors are left out of the run (a copy of the scenario without them): they do not steer the
traffic, and the 20 radars would make the run take many minutes.
With a duration (3600: the hour, beyond the scenario's own 600 s) it checks the collisions at
the merges and crossings only: none of them may be another behaviour's than keeping distance
(`following`: stopped hulls drifting in the queues, docs/traffic-behaviours.md "Merging").
usage: check_coastal_surveillance_run.py VWSIM WORK_DIR SOURCE_DIR [DURATION_S]
"""
import json
import os
import re
import shutil
import subprocess
import sys

vwsim, work, source = sys.argv[1:4]
hour = len(sys.argv) > 4
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from check_list import check, failures  # noqa: E402

scenarios = os.path.join(os.path.abspath(source), "scenarios")
scenario_file = os.path.join(scenarios, "coastal_surveillance_20_sites.json")
scenario = json.load(open(scenario_file))
for key in ("radar", "ais", "shore_stations", "sensors"):
    scenario.pop(key, None)
scenario["sumo"]["net"] = os.path.normpath(os.path.join(scenarios, scenario["sumo"]["net"]))
scenario["sumo"]["routes"] = [os.path.join(scenarios, r) for r in scenario["sumo"]["routes"]]
if hour:
    scenario["time"]["duration_s"] = float(sys.argv[4])
routes_text = "".join(open(r).read() for r in scenario["sumo"]["routes"])
vessels = len(re.findall(r"<vehicle ", routes_text))

shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
traffic_only = os.path.join(work, "coastal_surveillance_traffic.json")
json.dump(scenario, open(traffic_only, "w"), indent=1)
out = os.path.join(work, "out")
run = subprocess.run([vwsim, "run", traffic_only, "--quiet", "--out", out],
                     capture_output=True, text=True)
if run.returncode != 0:
    sys.exit(f"vwsim failed ({run.returncode}): {run.stderr}")
s = json.load(open(os.path.join(out, "summary.json")))
duration_s = float(scenario["time"]["duration_s"])
check(s["complete"] is True and s["sim_time_s"] == duration_s,
      f"run not complete: {s['sim_time_s']} of {duration_s} s")
check(s["vessels_departed"] == vessels and s["vessels_refused"] == 0,
      f"{s['vessels_departed']} of {vessels} vessels departed, {s['vessels_refused']} refused")
collisions = [e for e in s["encounters"] if e["kind"] == "collision"]
if hour:
    at_junctions = [e for e in collisions if e["behaviour"] != "following"]
    check(not at_junctions, f"{len(at_junctions)} collisions not in a queue: {at_junctions[:5]}")
else:
    check(s["collisions"] == 0, f"{s['collisions']} collisions, by behaviour "
          f"{s['behaviours']['collisions_by_behaviour']}: " + str(collisions[:5]))
near = [e for e in s["encounters"] if e["kind"] == "near_miss"]
for e in near:
    check(e["behaviour"] and len(e["edges"]) == 2 and all(e["edges"]),
          f"near miss at {e['t_s']} s without behaviour or edges: {e}")
print(f"{s['vessels_departed']} vessels, {duration_s:.0f} s: collisions {s['collisions']} "
      f"{s['behaviours']['collisions_by_behaviour']}, near "
      f"misses {s['near_misses']} {s['behaviours']['near_misses_by_behaviour']}, overtakings "
      f"started {s['behaviours']['overtakings_started']}, least hull clearance "
      f"{s['min_hull_clearance_m']:.1f} m")

for f in failures[:30]:
    print("FAIL:", f)
if failures:
    sys.exit(f"{len(failures)} checks failed")
print("all checks passed")
