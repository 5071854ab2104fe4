#!/usr/bin/python3
"""End to end, real time: each AIS sentence leaves at its slot's time, not in a burst per step.

vwsim runs the dense demo waterway (83 vessels, two shore stations, an own ship) with
`--real-time` for 25 s; every receiver streams to one UDP socket of this script, tag blocks on.
Each datagram's arrival is taken on the wall clock; libais (python3-ais) decodes it. The slot of
a report is known exactly when its SOTDMA state carries the slot number (slot time-out 2, 4, 6):
slot start = the c: tag's minute + slot number x 60/2250 s. Checked:
  (a) arrival - slot start: median < 0.3 s, and none earlier than 50 ms before its slot (a
      datagram sent when the step is judged, before its slot, or at the step's end, fails);
  (b) the datagrams of a step are spread over it: no tenth of the step (counted from the run's
      start UTC) gets 40 % of all arrivals (one burst per step would put nearly all in one);
  (c) c: is the UTC second of the slot, and the time stamp of a class A report is that second
      too (its fix), so arrival - fix second has a median under 1 s; the logs carry the same
      tagged lines as the UDP streams (and the slots after the run's end, which UDP does not
      send); nothing was dropped.
The thresholds leave room for a loaded machine (a step late by a few hundred ms still passes)
but not for a burst at the step's end (median >= 0.5 s) or before the slots.
usage: check_ais_slot_timing.py VWSIM OUT_DIR SOURCE_DIR
"""
import collections
import json
import os
import shutil
import socket
import statistics
import subprocess
import sys
import threading
import time

import ais  # libais (python3-ais), independent of our encoder

vwsim, out_dir, source_dir = sys.argv[1:4]
shutil.rmtree(out_dir, ignore_errors=True)
os.makedirs(out_dir)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from check_list import check, failures  # noqa: E402

SLOT_S = 60.0 / 2250.0
DURATION_S = 25

sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 8 << 20)
sock.bind(("127.0.0.1", 0))
sock.settimeout(0.2)
port = sock.getsockname()[1]

scenario = json.load(open(os.path.join(source_dir, "scenarios", "ais_dense.json")))
scenario["sumo"]["config"] = os.path.abspath(os.path.join(source_dir, "sumo_net/demo/dense/dense.sumocfg"))
scenario["time"]["duration_s"] = DURATION_S
udp = {"host": "127.0.0.1", "port": port, "tag_block": True}
for station in ("south", "north"):
    scenario["shore_stations"][station]["ais"]["output"]["udp"] = udp
scenario["ais"]["own_ship"]["output"]["udp"] = udp
scenario_file = os.path.join(out_dir, "scenario.json")
json.dump(scenario, open(scenario_file, "w"), indent=2)

datagrams = []  # (arrival UTC, text)
stop = threading.Event()


def receive():
    while True:
        try:
            data = sock.recv(65536)
        except socket.timeout:
            if stop.is_set():
                return
            continue
        datagrams.append((time.time(), data.decode("ascii")))


reader = threading.Thread(target=receive)
reader.start()
run_dir = os.path.join(out_dir, "run")
r = subprocess.run([vwsim, "run", scenario_file, "--real-time", "1", "--out", run_dir, "--quiet"],
                   capture_output=True, text=True, env=dict(os.environ, SUMO_HOME=os.environ.get(
                       "SUMO_HOME", "/usr/share/sumo")))
stop.set()
reader.join()
if r.returncode != 0:
    sys.exit(f"vwsim failed ({r.returncode}): {r.stderr}")
summary = json.load(open(os.path.join(run_dir, "summary.json")))
start_utc = summary["real_time"]["start_utc_s"]  # the UTC of simulated time 0


def parse(text):
    """A datagram → (source, c, [sentences]); every line carries its tag block."""
    source, c, sentences = None, None, []
    for line in text.split("\r\n"):
        if not line:
            continue
        end = line.index("\\", 1)
        tag = dict(f.split(":", 1) for f in line[1:end].split("*")[0].split(","))
        source, c = tag["s"], int(tag["c"])
        sentences.append(line[end + 1:])
    return source, c, sentences


def decode(sentences):
    payload = "".join(s.split(",")[5] for s in sentences)
    fill = int(sentences[-1].split(",")[6].split("*")[0])
    return ais.decode(payload, fill)


udp_lines = collections.Counter()
reports = []  # dicts: arrival, c, msg, source
for arrival, text in datagrams:
    source, c, sentences = parse(text)
    udp_lines.update(line for line in text.split("\r\n") if line)
    reports.append({"arrival": arrival, "c": c, "msg": decode(sentences), "source": source})
check(len(reports) > 200, f"only {len(reports)} AIS messages arrived")

# (c) the logs hold the same tagged lines as the streams (the c: tags say the slot's second).
log_lines = collections.Counter()
for name in ("ais_south.log", "ais_north.log", "ais_own_ship.log"):
    for line in open(os.path.join(run_dir, name), encoding="ascii", newline="").read().split("\r\n"):
        if line:
            log_lines[line] += 1
# The logs also hold the slots after the run's end (random access), which UDP never sends.
end_utc = start_utc + DURATION_S
only_udp, only_log = udp_lines - log_lines, log_lines - udp_lines
check(not only_udp, f"{sum(only_udp.values())} lines on UDP are not in the logs: {list(only_udp)[:3]}")
check(all(int(line.split("c:")[1].split("*")[0]) >= int(end_utc) for line in only_log),
      f"lines of the run missing on UDP: {[line for line in only_log][:3]}")
unsent = 0
for name, rx in summary["observers"]["ais"]["receivers"].items():
    release = rx.get("udp", {}).get("slot_release", {})
    check(release.get("dropped_queue_full", -1) == 0, f"{name}: release queue {release}")
    check(rx["udp"]["dropped"] == 0, f"{name}: UDP dropped {rx['udp']}")
    unsent += release.get("unsent_after_end", 0)
check((unsent == 0) == (not only_log) and sum(only_log.values()) >= unsent,
      f"{unsent} datagrams unsent after the end, {sum(only_log.values())} lines only in the logs")


# The reports whose slot is known exactly.
timed = []
for rep in reports:
    m = rep["msg"]
    if "slot_number" in m and m["id"] in (1, 2, 4):
        slot_start = rep["c"] // 60 * 60 + m["slot_number"] * SLOT_S
        timed.append(dict(rep, slot=slot_start))
check(len(timed) > 50, f"only {len(timed)} reports with a slot number")
for t in timed:
    check(int(t["slot"] + 1e-6) == t["c"], f"c:{t['c']} is not the second of slot time {t['slot']:.3f}: {t['msg']}")
    if t["msg"]["id"] == 4:  # a base station report carries the UTC of its slot
        check(t["msg"]["second"] == t["c"] % 60, f"type 4 second {t['msg']['second']} vs c:{t['c']}")

# (a) on time: not before the slot, soon after it.
delays = sorted(t["arrival"] - t["slot"] for t in timed)
median_delay = statistics.median(delays) if delays else 99.0
check(median_delay < 0.3, f"median arrival - slot start {median_delay:.3f} s (want < 0.3 s)")
check(not delays or delays[0] > -0.05, f"a datagram arrived {-delays[0]:.3f} s before its slot")
for rep in reports:  # every datagram: not before the second its c: tag names
    check(rep["arrival"] > rep["c"] - 0.05, f"arrived at {rep['arrival']:.3f}, before its c:{rep['c']}")

# (b) spread over the step: where in its step (1 s from start_utc on) each datagram arrives.
# Sent per step in one burst, nearly all would fall into one tenth of the step.
phase_bins = collections.Counter(int((rep["arrival"] - start_utc) % 1.0 * 10) for rep in reports)
fullest = max(phase_bins.values()) / len(reports) if reports else 1.0
check(fullest < 0.4, f"{fullest:.0%} of the datagrams arrive in one tenth of the step: {sorted(phase_bins.items())}")
check(len(phase_bins) >= 8, f"datagrams arrive in only {len(phase_bins)} tenths of the step")

# (c) the fix second: a class A report's time stamp is its slot's second.
fix_delays = []
for rep in reports:
    m = rep["msg"]
    if m["id"] in (1, 2, 3):
        check(m["timestamp"] == rep["c"] % 60, f"time stamp {m['timestamp']} vs c:{rep['c']}: {m}")
        fix_delays.append(rep["arrival"] - rep["c"])
median_fix = statistics.median(fix_delays) if fix_delays else 99.0
check(median_fix < 0.8, f"median arrival - fix second {median_fix:.3f} s")

print(f"  {len(reports)} messages, {len(timed)} with a slot number; arrival - slot start: median "
      f"{median_delay * 1000:.0f} ms, min {delays[0] * 1000:.0f} ms, max {delays[-1] * 1000:.0f} ms; "
      f"arrival - fix second: median {median_fix:.2f} s; fullest tenth of the step {fullest:.0%}; "
      f"{len(only_log)} log lines after the end")
if failures:
    sys.exit(f"{len(failures)} check(s) failed")
print("AIS slot timing in real time: OK")
