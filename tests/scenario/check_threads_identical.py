#!/usr/bin/python3
"""The worker thread changes nothing: a scenario run with `--threads 1` (everything on one
thread) and with `--threads 2` (pilots, models and outputs beside SUMO's calls) writes the same
files byte for byte, and the same summary apart from the host's timings.
usage: check_threads_identical.py VWSIM OUT_DIR SCENARIO DURATION_S
"""
import hashlib
import json
import os
import shutil
import subprocess
import sys

vwsim, out_dir, scenario, duration = sys.argv[1:5]


def run(threads):
    out = os.path.join(out_dir, f"threads_{threads}")
    shutil.rmtree(out, ignore_errors=True)
    args = [vwsim, "run", "--out", out, "--quiet", "--duration", duration, "--threads", threads]
    if scenario != "default":
        args.insert(2, scenario)
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"vwsim --threads {threads} failed ({r.returncode}): {r.stderr}")
    files = {}
    for root, _, names in os.walk(out):
        for name in names:
            path = os.path.join(root, name)
            if name != "summary.json":
                files[os.path.relpath(path, out)] = hashlib.sha256(open(path, "rb").read()).hexdigest()
    # Output paths in the summary name the run's own folder.
    summary = json.loads(open(os.path.join(out, "summary.json")).read().replace(out, "OUT"))
    for host_figure in ("wall_time_s", "timing"):
        summary.pop(host_figure)
    return files, summary


serial_files, serial_summary = run("1")
parallel_files, parallel_summary = run("2")
failures = []
if serial_summary["vessels_departed"] < 10:
    failures.append(f"only {serial_summary['vessels_departed']} vessels: nothing to compare")
if "truth.csv" not in serial_files:
    failures.append("no truth.csv")
if serial_files != parallel_files:
    differing = sorted(k for k in set(serial_files) | set(parallel_files)
                       if serial_files.get(k) != parallel_files.get(k))
    failures.append(f"files differ between --threads 1 and 2: {differing}")
if serial_summary != parallel_summary:
    keys = [k for k in serial_summary if serial_summary[k] != parallel_summary.get(k)]
    failures.append(f"summary differs in {keys}")
if failures:
    sys.exit("\n".join(failures))
print(f"identical: {len(serial_files)} files, {serial_summary['vessels_departed']} vessels, "
      f"{serial_summary['truth_rows']} truth rows")
