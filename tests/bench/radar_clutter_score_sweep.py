#!/usr/bin/env python3
"""Score of the reference radar processing against sea state and rain rate.

Runs the sweep scenarios/radar_processing_clutter_sweep.json (sea state 1, 3, 5 x rain 0, 4,
16 mm/h over the Bay Bridge channel, on scenarios/radar_chesapeake_processing.json), scores
each radar's CAT010 pcap with `vwsim score` against the run's truth (coverage: by default the
viewshed of the radar whose SAC/SIC the pcap carries), writes OUT_DIR/clutter_scores.csv and a
PNG plot (gnuplot).
usage: radar_clutter_score_sweep.py VWSIM SOURCE_DIR OUT_DIR [PNG]
"""
import csv
import json
import os
import subprocess
import sys

vwsim, source_dir, out_dir = sys.argv[1:4]
png = sys.argv[4] if len(sys.argv) > 4 else os.path.join(out_dir, "clutter_scores.png")
sweep_file = os.path.join(source_dir, "scenarios", "radar_processing_clutter_sweep.json")
sweep_dir = os.path.join(out_dir, "sweep")
RADARS = [("western_shore", "video"), ("kent_island", "model")]

subprocess.run([vwsim, "sweep", sweep_file, "--out", sweep_dir, "--jobs", "1", "--quiet"], check=True)

rows = []
with open(os.path.join(sweep_dir, "summary.csv")) as f:
    for case in csv.DictReader(f):
        if case["status"] != "ok":
            sys.exit(f"{case['run']}: {case['status']} {case['error']}")
        run_dir = os.path.join(sweep_dir, "runs", case["run"])
        rain = json.load(open(os.path.join(run_dir, "scenario.json")))["radar"]["effects"]["rain_cells"]
        radars = json.load(open(os.path.join(run_dir, "summary.json")))["observers"]["radar"]["radars"]
        rain_mm_h = rain[0]["rate_mm_h"] if rain else 0
        for radar, mode in RADARS:
            score_dir = os.path.join(run_dir, "score_" + radar)
            subprocess.run([vwsim, "score", run_dir, "--tracks", os.path.join(run_dir, f"plots_{radar}.pcap"),
                            "--scenario", os.path.join(run_dir, "scenario.json"), "--out", score_dir,
                            "--no-plots"], check=True, capture_output=True)
            s = json.load(open(os.path.join(score_dir, "score.json")))
            siap = s["siap"]
            rows.append({"run": case["run"], "sea_state": case["sea_state"], "rain_mm_h": rain_mm_h,
                         "radar": radar, "mode": mode,
                         "completeness": round(siap["completeness"], 4),
                         "ambiguity": round(siap["ambiguity"] or 0, 4),
                         "spuriousness": round(siap["spuriousness"] or 0, 4),
                         "positional_accuracy_m": round(siap["positional_accuracy_m"] or 0, 2),
                         "track_number_changes": siap["track_number_changes"],
                         "gospa_mean_m": round(s["gospa"]["mean_m"], 1),
                         "coverage": s["coverage"]["rule"],
                         "truth_steps": siap["counts"]["truth_steps"],
                         "false_track_steps": siap["counts"]["false_track_steps"],
                         "detected_cells": radars[radar]["processing"].get("detected_cells", ""),
                         "false_plots": radars[radar]["processing"].get("false_plots", "")})

with open(os.path.join(out_dir, "clutter_scores.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
for r in rows:
    print(",".join(str(v) for v in r.values()))

# The plot: gnuplot (Debian gnuplot-nox, as vwsim report), data and script kept beside the PNG.
measures = [("completeness", "completeness"), ("spuriousness", "spuriousness"),
            ("positional_accuracy_m", "positional accuracy (m)"), ("gospa_mean_m", "GOSPA mean (m)")]
rains = sorted({r["rain_mm_h"] for r in rows})
base = os.path.splitext(png)[0]
gp = [f"set terminal pngcairo size 1600,700 font ',9' noenhanced", f"set output '{png}'",
      f"set multiplot layout {len(RADARS)},{len(measures)}", "set grid", "set xlabel 'sea state (Douglas)'",
      "set key top left", "set xtics 1"]
for radar, mode in RADARS:
    for key, label in measures:
        dat = os.path.join(out_dir, f"{radar}_{key}.dat")
        with open(dat, "w") as f:
            for rain in rains:
                f.write(f"# rain {rain} mm/h\n")
                for r in sorted((r for r in rows if r["radar"] == radar and r["rain_mm_h"] == rain),
                                key=lambda r: int(r["sea_state"])):
                    f.write(f"{r['sea_state']} {r[key]}\n")
                f.write("\n\n")
        gp.append(f"set title '{radar} ({mode}): {label}'")
        gp.append("plot " + ", ".join(f"'{dat}' index {k} with linespoints pt 7 title 'rain {rain} mm/h'"
                                      for k, rain in enumerate(rains)))
gp.append("unset multiplot")
with open(base + ".gp", "w") as f:
    f.write("\n".join(gp) + "\n")
subprocess.run(["gnuplot", base + ".gp"], check=True)
print("plot:", png)
