#!/usr/bin/python3
"""Soak benchmark: a long run of a scenario, with vwsim's resident memory (VmRSS) sampled against
simulated time. Prints RSS at 1/4, 1/2, 3/4 and the end of the run and the growth per simulated
hour over each half: memory that levels off grows (much) less in the second half than in the first.
No time is asserted; the figures go to docs/performance.md.

usage: soak_bench.py VWSIM [--scenario FILE] [--hours H] [--out DIR]
  default scenario: scenarios/ais_demo.json (AIS with two shore stations and an own ship) of this
  checkout, 24 simulated hours. The flows of its route files end after an hour, so the benchmark
  runs a copy whose flows go on for the whole run (vessels keep departing and arriving).
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import threading
import time

here = os.path.dirname(os.path.abspath(__file__))
source = os.path.dirname(os.path.dirname(here))
parser = argparse.ArgumentParser()
parser.add_argument("vwsim")
parser.add_argument("--scenario", default=os.path.join(source, "scenarios", "ais_demo.json"))
parser.add_argument("--hours", type=float, default=24.0)
parser.add_argument("--out", default=None)
args = parser.parse_args()

duration_s = args.hours * 3600.0
work = tempfile.mkdtemp(prefix="vw_soak_")
out = args.out or os.path.join(work, "out")
shutil.rmtree(out, ignore_errors=True)


def endless_copy(scenario_file):
    """The scenario with net and routes given directly, the flows' end moved to the run's end."""
    s = json.load(open(scenario_file))
    base = os.path.dirname(os.path.abspath(scenario_file))
    sumo = s["sumo"]
    if "config" in sumo:
        config = os.path.normpath(os.path.join(base, sumo.pop("config")))
        text = open(config).read()
        net = re.search(r'<net-file value="([^"]+)"', text).group(1)
        routes = re.search(r'<route-files value="([^"]+)"', text).group(1).split(",")
        sumo["net"] = os.path.join(os.path.dirname(config), net)
        sumo["routes"] = [os.path.join(os.path.dirname(config), r) for r in routes]
    else:
        sumo["net"] = os.path.normpath(os.path.join(base, sumo["net"]))
        sumo["routes"] = [os.path.normpath(os.path.join(base, r)) for r in sumo["routes"]]
    endless = []
    for i, r in enumerate(sumo["routes"]):
        text = re.sub(r'(<flow [^>]*\bend=")[^"]*"', lambda m: m.group(1) + f'{duration_s:.0f}"',
                      open(r).read())
        endless.append(os.path.join(work, f"endless_{i}.rou.xml"))
        open(endless[-1], "w").write(text)
    sumo["routes"] = endless
    s.setdefault("time", {})["duration_s"] = duration_s
    path = os.path.join(work, "soak.json")
    json.dump(s, open(path, "w"), indent=1)
    return path


scenario = endless_copy(args.scenario)
env = dict(os.environ)
env.setdefault("SUMO_HOME", "/usr/share/sumo")
proc = subprocess.Popen([args.vwsim, "run", scenario, "--out", out, "--duration",
                         str(duration_s)], stderr=subprocess.PIPE, stdout=subprocess.PIPE,
                        env=env)

# vwsim prints "t = T / D s simulated" every 2 s of wall time; each line is paired with VmRSS.
samples = []  # (simulated s, RSS MiB)
progress = re.compile(rb"t = (\d+) / \d+ s simulated")


def rss_mib(pid):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return None


def read_progress():
    buffer = b""
    while True:
        chunk = proc.stderr.read1(4096)
        if not chunk:
            return
        *lines, buffer = (buffer + chunk).split(b"\r")
        for line in lines:
            match = progress.search(line)
            rss = rss_mib(proc.pid) if match else None
            if rss is not None:
                samples.append((float(match.group(1)), rss))


reader = threading.Thread(target=read_progress, daemon=True)
wall0 = time.monotonic()
reader.start()
stdout = proc.stdout.read()
proc.wait()
reader.join(timeout=5)
wall_s = time.monotonic() - wall0
if proc.returncode != 0 or len(samples) < 8 or samples[-1][0] < 0.9 * duration_s:
    sys.exit(f"soak run failed (exit {proc.returncode}, {len(samples)} samples): "
             f"{stdout.decode(errors='replace')}")


def rss_at(t_s):
    """The last sample at or before simulated time t_s."""
    best = samples[0]
    for s in samples:
        if s[0] <= t_s:
            best = s
    return best


print(f"soak: {os.path.basename(args.scenario)}, {args.hours:g} simulated h in {wall_s:.0f} s wall, "
      f"{len(samples)} RSS samples")
for label, fraction in (("1/4", 0.25), ("1/2", 0.5), ("3/4", 0.75), ("end", 1.0)):
    t, rss = rss_at(fraction * duration_s)
    print(f"  RSS at {label:>3} ({t / 3600.0:6.2f} h): {rss:8.1f} MiB")
first = rss_at(0.5 * duration_s)[1] - rss_at(0.05 * duration_s)[1]
second = rss_at(duration_s)[1] - rss_at(0.5 * duration_s)[1]
hours_first = 0.45 * args.hours
print(f"  growth, first half (from 5 %): {first / hours_first:+.3f} MiB per simulated h")
print(f"  growth, second half:           {second / (0.5 * args.hours):+.3f} MiB per simulated h")
print(f"  peak RSS: {max(r for _, r in samples):.1f} MiB")
summary = json.load(open(os.path.join(out, "summary.json")))
print(f"  vessels departed {summary['vessels_departed']}, arrived {summary['vessels_arrived']}, "
      f"under way at the end {summary['vessels_under_way_at_end']}")
shutil.rmtree(work, ignore_errors=True)
