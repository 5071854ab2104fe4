#!/usr/bin/python3
"""End-to-end (issue 19): the embedded default scenario (the README's first command), one hour
with seeds 1, 2 and 3 and real SUMO: no collisions, every near miss named by the behaviour
that had the pair (or how they met), the counters in summary.json consistent with its
encounter log, and no warnings (every vessel type can make its route's turns on the demo net).
Prints the near misses per seed and per behaviour.
usage: check_default_seeds.py VWSIM WORK_DIR
"""
import collections
import json
import os
import shutil
import subprocess
import sys

vwsim, work = sys.argv[1:3]
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from check_list import check, failures  # noqa: E402

BEHAVIOURS = {"head_on", "overtaking", "crossing_give_way", "merging", "colreg_head_on",
              "colreg_crossing", "colreg_overtaking", "following", "held_at_structure",
              "none_opposite_lanes", "none_crossing", "none_same_direction", "none"}

shutil.rmtree(work, ignore_errors=True)
for seed in (1, 2, 3):
    out = os.path.join(work, f"seed{seed}")
    run = subprocess.run([vwsim, "run", "--quiet", "--seed", str(seed), "--duration", "3600",
                          "--out", out], capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit(f"seed {seed}: vwsim failed ({run.returncode}): {run.stderr}")
    s = json.load(open(os.path.join(out, "summary.json")))
    check(s["complete"] is True and s["sim_time_s"] == 3600.0, f"seed {seed}: run not complete")
    check(s["seed"] == seed, f"seed {seed}: summary says seed {s['seed']}")
    check(s["warnings"] == 0, f"seed {seed}: warnings {s['warning_messages']}")
    check(s["collisions"] == 0, f"seed {seed}: {s['collisions']} collisions: "
          + str([e for e in s["encounters"] if e["kind"] == "collision"][:5]))
    logged = [e for e in s["encounters"] if e["kind"] == "near_miss"]
    by = collections.Counter(e["behaviour"] for e in logged)
    for e in logged:
        check(e["behaviour"] in BEHAVIOURS, f"seed {seed}: near miss at {e['t_s']} s named "
              f"{e['behaviour']!r}")
        check(len(e["edges"]) == 2 and all(e["edges"]), f"seed {seed}: near miss without edges")
    if s["near_misses"] <= 100:  # the log keeps the first 100
        check(len(logged) == s["near_misses"], f"seed {seed}: {s['near_misses']} near misses, "
              f"{len(logged)} in the log")
        check(dict(by) == s["behaviours"]["near_misses_by_behaviour"],
              f"seed {seed}: near_misses_by_behaviour {s['behaviours']['near_misses_by_behaviour']}"
              f" but the log has {dict(by)}")
    print(f"seed {seed}: {s['vessels_departed']} vessels, collisions {s['collisions']}, near "
          f"misses {s['near_misses']} {dict(sorted(by.items()))}")

for f in failures[:30]:
    print("FAIL:", f)
if failures:
    sys.exit(f"{len(failures)} checks failed")
print("all checks passed")
