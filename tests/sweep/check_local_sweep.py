#!/usr/bin/python3
"""End to end: `vwsim sweep` on one machine with real SUMO.

The 12-run sweep over traffic density and seed runs with --jobs 2; summary.csv is checked
against every run's own summary.json and truth.csv; more traffic means more departures; the
seed changes the traffic. Then: resume (a deleted result is rerun, the others kept), the same
sweep with --jobs 1, interrupted by SIGINT after three runs and resumed, gives bit-identical
outputs, a failing and a timed-out run are marked while
the others go on (exit status 1), and bad sweep files give errors naming file and JSON path.
usage: check_local_sweep.py VWSIM OUT_DIR SOURCE_DIR
"""
import csv
import json
import os
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sweep_test_util as u  # noqa: E402

vwsim, out, source = sys.argv[1:4]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)


def sweep(*args):
    return subprocess.run([vwsim, "sweep", *args], capture_output=True, text=True)


sweep_file = os.path.join(out, "density.json")
u.write_density_sweep(sweep_file, source)
a = os.path.join(out, "jobs2")
r = sweep(sweep_file, "--jobs", "2", "--out", a)
if r.returncode != 0:
    sys.exit(f"sweep failed ({r.returncode}): {r.stdout}{r.stderr}")
check("[" in r.stderr and "12/12 runs" in r.stderr, f"no progress bar on stderr: {r.stderr!r}")
rows = u.read_csv(os.path.join(a, "summary.csv"))
check(len(rows) == 12, f"{len(rows)} rows")
by_case = {}
for row in rows:
    check(row["status"] == "ok", f"{row['run']}: {row['status']} {row['error']}")
    s = json.load(open(os.path.join(a, "runs", row["run"], "summary.json")))
    scenario = json.load(open(os.path.join(a, "runs", row["run"], "scenario.json")))
    check(scenario["sumo"]["extra_args"][1] == row["traffic_scale"], f"{row['run']}: scale not applied")
    check(scenario["seed"] == int(row["seed"]), f"{row['run']}: seed not applied")
    check(int(row["vessels_departed"]) == s["vessels_departed"], f"{row['run']}: departed differs")
    check(int(row["vessels_arrived"]) == len(s["trips"]), f"{row['run']}: arrived != trips")
    with open(os.path.join(a, "runs", row["run"], "truth.csv")) as f:
        ids = {t["id"] for t in csv.DictReader(f)}
    check(len(ids) == s["vessels_departed"], f"{row['run']}: {len(ids)} vessels in truth")
    if s["trips"]:
        mean = sum(t["travel_s"] for t in s["trips"]) / len(s["trips"])
        check(abs(float(row["travel_time_mean_s"]) - mean) < 1e-6, f"{row['run']}: travel time mean")
    by_case[(float(row["traffic_scale"]), int(row["seed"]))] = int(row["vessels_departed"])
for seed in range(1, 5):
    d = [by_case[(scale, seed)] for scale in (0.5, 1.0, 2.0)]
    check(d[0] < d[1] < d[2], f"seed {seed}: departures {d} do not grow with traffic scale")
truth_by_seed = {u.sweep_checksums(a)[f"run_{i:04d}"]["truth.csv"] for i in range(8, 12)}
check(len(truth_by_seed) == 4, "the seed does not change the traffic")

# Resume: finished runs are kept, a run without its complete summary is run again.
csv_before = open(os.path.join(a, "summary.csv"), "rb").read()
kept_truth = os.path.join(a, "runs", "run_0000", "truth.csv")
mtime = os.stat(kept_truth).st_mtime_ns
os.remove(os.path.join(a, "runs", "run_0005", "summary.json"))
r = sweep(sweep_file, "--jobs", "2", "--out", a)
check(r.returncode == 0, f"resume failed: {r.stderr}")
check("11 kept from before, 1 to run" in r.stderr, f"resume did not keep 11 runs: {r.stderr}")
check(os.stat(kept_truth).st_mtime_ns == mtime, "a finished run was run again")
check(open(os.path.join(a, "summary.csv"), "rb").read() == csv_before, "summary changed after resume")

# Interrupted (Ctrl-C) after a few runs, then resumed; and --jobs 1 gives the same bits as
# --jobs 2.
def complete_runs(d):
    n = 0
    for run in os.listdir(os.path.join(d, "runs")) if os.path.isdir(os.path.join(d, "runs")) else []:
        try:
            n += json.load(open(os.path.join(d, "runs", run, "summary.json")))["complete"] is True
        except (OSError, ValueError):
            pass
    return n


b = os.path.join(out, "jobs1")
p = subprocess.Popen([vwsim, "sweep", sweep_file, "--jobs", "1", "--out", b, "--quiet"],
                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
deadline = time.time() + 60
while time.time() < deadline and complete_runs(b) < 3:
    time.sleep(0.05)
p.send_signal(signal.SIGINT)
stdout, stderr = p.communicate(timeout=30)
kept = complete_runs(b)
check(p.returncode == 130 and "interrupted" in stdout, f"interrupt: {p.returncode} {stdout} {stderr}")
check(3 <= kept < 12, f"{kept} runs finished before the interrupt")
r = sweep(sweep_file, "--jobs", "1", "--out", b)
check(r.returncode == 0, f"jobs 1 failed: {r.stderr}")
check(f"{kept} kept from before, {12 - kept} to run" in r.stderr, f"resume after interrupt: {r.stderr}")
check(open(os.path.join(b, "summary.csv"), "rb").read() == csv_before, "summary.csv differs with --jobs 1")
ca, cb = u.sweep_checksums(a), u.sweep_checksums(b)
check(ca == cb, "run outputs differ between --jobs 1 and --jobs 2")
check(all("truth.csv" in c for c in ca.values()), "checksums miss truth.csv")

# A demand scale that is no number is refused before any run (vwsim checks --scale itself).
scale_file = os.path.join(out, "bad_scale.json")
json.dump({"base": os.path.join(source, "scenarios", "sweep_base_density.json"),
           "parameters": [{"name": "traffic_scale", "pointer": "/sumo/extra_args/1",
                           "values": [1, "lots"]}]}, open(scale_file, "w"))
r = sweep(scale_file, "--jobs", "2", "--out", os.path.join(out, "bad_scale"))
check(r.returncode == 1 and "bad_scale.json" in r.stderr and "/sumo/extra_args/1" in r.stderr,
      f"a bad --scale is refused naming the sweep file: {r.stderr}")
check(not os.path.exists(os.path.join(out, "bad_scale", "runs", "run_0000", "truth.csv")),
      "no run started for a bad --scale")

# A run that fails (SUMO rejects the argument) and one that times out: the others go on.
bad_file = os.path.join(out, "failing.json")
json.dump({"base": os.path.join(source, "scenarios", "sweep_base_density.json"),
           "set": {"/time/duration_s": 120},
           "parameters": [{"name": "depart_offset", "pointer": "/sumo/extra_args/3",
                           "values": [300, "lots", 200]}]}, open(bad_file, "w"))
c = os.path.join(out, "failing")
r = sweep(bad_file, "--jobs", "2", "--out", c)
check(r.returncode == 1, f"exit status {r.returncode} with a failed run")
rows = {x["depart_offset"]: x for x in u.read_csv(os.path.join(c, "summary.csv"))}
check(rows["300"]["status"] == "ok" and rows["200"]["status"] == "ok", f"the other runs: {rows}")
check(rows["lots"]["status"] == "failed" and rows["lots"]["error"], f"failed run: {rows['lots']}")
check(rows["lots"]["vessels_departed"] == "", "a failed run has metrics")

slow_file = os.path.join(out, "slow.json")
json.dump({"base": os.path.join(source, "scenarios", "sweep_base_density.json"),
           "set": {"/time/duration_s": 3600},
           "parameters": [{"pointer": "/seed", "values": [1]}], "timeout_s": 1}, open(slow_file, "w"))
d = os.path.join(out, "slow")
r = sweep(slow_file, "--out", d)
check(r.returncode == 1, f"exit status {r.returncode} with a timed-out run")
row = u.read_csv(os.path.join(d, "summary.csv"))[0]
check(row["status"] == "timeout" and "1 s" in row["error"], f"timed-out run: {row}")

# Bad sweep files: the error names the file and the JSON path; nothing runs.
for name, params, path in (
        ("nowhere", [{"pointer": "/environment/rain/mm_per_h", "values": [1]}], "/parameters/0/pointer"),
        ("empty_grid", [{"pointer": "/seed", "grid": {"from": 3, "to": 1, "step": 1}}], "/parameters/0/grid/to"),
        ("empty_list", [{"pointer": "/seed", "values": []}], "/parameters/0/values")):
    f = os.path.join(out, name + ".json")
    json.dump({"base": os.path.join(source, "scenarios", "sweep_base_density.json"), "parameters": params},
              open(f, "w"))
    r = sweep(f, "--out", os.path.join(out, name))
    check(r.returncode == 1 and f"{f}: {path}" in r.stderr, f"{name}: {r.returncode} {r.stderr}")
    check(not os.path.exists(os.path.join(out, name)), f"{name}: a bad sweep created its output")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("local sweep: 12 runs ok, resume, interrupt + resume, --jobs 1 == --jobs 2, failures marked, "
      "bad input named")
