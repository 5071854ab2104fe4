#!/usr/bin/python3
"""End to end: the score of the radar processing falls as the clutter rises. Runs three corners
of the clutter sweep (tests/radar/data/clutter_corners_sweep.json: sea state 1 without rain, sea
state 6 without rain, and sea state 1 with 64 mm/h over the runabouts east of the western shore
radar; 90 s each, real SUMO) through tests/bench/radar_clutter_score_sweep.py, which scores each
radar's CAT010 pcap with `vwsim score`, and checks that in video mode the sea state alone and
the rain alone each lower the completeness of the runabouts (about 2 m² of RCS, 1-4 km out,
inside the sea clutter and the rain) and the completeness and raise GOSPA, that the
fixed-target map dropped plots of the charted aids in all corners, and that model mode loses
completeness with the sea state and with the rain too (its rain: attenuation, rain clutter and
its false plots, docs/radar-processing.md §3).
usage: check_clutter_trend.py VWSIM SOURCE_DIR OUT_DIR"""
import csv
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from check_list import check, failures  # noqa: E402

vwsim, source, out = sys.argv[1:4]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
p = subprocess.run(["/usr/bin/python3", os.path.join(source, "tests/bench/radar_clutter_score_sweep.py"),
                    vwsim, source, out, "--no-plot",
                    "--sweep", os.path.join(source, "tests/radar/data/clutter_corners_sweep.json")],
                   capture_output=True, text=True)
check(p.returncode == 0, f"sweep: exit {p.returncode}\n{p.stdout}\n{p.stderr}")
if p.returncode != 0:
    sys.exit(1)
with open(os.path.join(out, "clutter_scores.csv")) as f:
    rows = list(csv.DictReader(f))
by = {(r["radar"], float(r["sea_state"]), float(r["rain_mm_h"])): r for r in rows}
check(len(rows) == 6, f"{len(rows)} rows, expected 3 corners x 2 radars")
calm, sea, rain = (by[("western_shore", 1.0, 0.0)], by[("western_shore", 6.0, 0.0)],
                   by[("western_shore", 1.0, 64.0)])
for r in rows:
    print({k: r[k] for k in ("radar", "sea_state", "rain_mm_h", "completeness", "runabout_completeness",
                             "spuriousness", "gospa_mean_m", "detected_cells", "fixed_target_plots")})


def value(r, key):
    return float(r[key])


for r, what in ((sea, "sea state 6"), (rain, "64 mm/h of rain")):
    check(value(r, "detected_cells") > value(calm, "detected_cells"),
          f"video: no more cells detected with {what} than in the calm")
    check(value(calm, "runabout_completeness") > value(r, "runabout_completeness") + 0.2,
          f"video: the runabouts' completeness {calm['runabout_completeness']} (calm) against "
          f"{r['runabout_completeness']} ({what}) does not fall by 0.2")
    check(value(calm, "completeness") > value(r, "completeness") + 0.05,
          f"video: completeness {calm['completeness']} (calm) against {r['completeness']} ({what}) "
          "does not fall by 0.05")
    check(value(calm, "gospa_mean_m") < value(r, "gospa_mean_m"),
          f"video: GOSPA {calm['gospa_mean_m']} m (calm) against {r['gospa_mean_m']} m ({what})")
for r in (calm, sea, rain):
    check(value(r, "fixed_target_plots") > 0, f"video, sea state {r['sea_state']}: no plot at a charted aid dropped")
model_calm, model_rough = by[("kent_island", 1.0, 0.0)], by[("kent_island", 6.0, 0.0)]
model_rain = by[("kent_island", 1.0, 64.0)]
check(value(model_calm, "completeness") > value(model_rough, "completeness") + 0.05,
      f"model: completeness {model_calm['completeness']} (calm) against {model_rough['completeness']} (rough)")
check(value(model_calm, "completeness") > value(model_rain, "completeness") + 0.05,
      f"model: completeness {model_calm['completeness']} (calm) against {model_rain['completeness']} (64 mm/h)")
check(value(model_calm, "runabout_completeness") > value(model_rain, "runabout_completeness") + 0.2,
      f"model: the runabouts' completeness {model_calm['runabout_completeness']} (calm) against "
      f"{model_rain['runabout_completeness']} (64 mm/h) does not fall by 0.2")
if failures:
    print(f"{len(failures)} failures")
    sys.exit(1)
print("clutter trend end to end: ok")
