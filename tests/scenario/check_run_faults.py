#!/usr/bin/python3
"""Faults during a run (docs/faults.md), with real SUMO runs of a scenario that writes every kind
of output: truth.csv, AIS logs (own ship, shore station), an NMEA log, a radar pcap and PPI PNG.
  1. A complete run renames every output from NAME.partial to NAME.
  2. SIGTERM, SIGINT, SIGHUP mid-run: the run ends after its step, exit 128 + signal number,
     summary.json "complete": false naming the signal, only NAME.partial files, flushed (the truth
     log ends with a whole line).
  3. A full disk (a small tmpfs when this user may mount one, else a file-size limit): exit 1, an
     error naming the file, summary.json "complete": false, only NAME.partial files.
  4. A bad sensors/ais/radar section leaves nothing behind, not even the output folder.
usage: check_run_faults.py VWSIM WORK_DIR SOURCE_DIR
"""
import json
import os
import resource
import shutil
import signal
import subprocess
import sys
import time

vwsim, work, source = sys.argv[1:4]
source = os.path.abspath(source)
work = os.path.abspath(work)
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
failures = []


def check(ok, message):
    print(("ok   " if ok else "FAIL ") + message)
    if not ok:
        failures.append(message)


def absolute(base, path):
    return os.path.normpath(os.path.join(base, path))


def all_outputs_scenario():
    """The radar scenario on the Chesapeake chart (one shore radar, pcap and a PPI picture of
    revolution 1, no UDP), with an AIS own ship and shore station and an NMEA log beside."""
    scenarios = os.path.join(source, "scenarios")
    s = json.load(open(os.path.join(scenarios, "radar_chesapeake.json")))
    s["sumo"]["net"] = absolute(scenarios, s["sumo"]["net"])
    s["sumo"]["routes"] = [absolute(scenarios, r) for r in s["sumo"]["routes"]]
    s["radar"]["world"] = absolute(scenarios, s["radar"]["world"])
    s["radar"].pop("effects", None)
    site = s["radar"]["sites"][0]
    site.update({"udp": False, "pcap": "radar.pcap", "ppi_revolutions": [1]})
    site.setdefault("parameters", {})["range_cells"] = 256
    s["radar"]["sites"] = [site]
    own = s["radar"]["vessels"][0]["vessel_id"]
    s["radar"]["vessels"] = []
    s["ais"] = {"own_ship": {"vessel": own, "output": {"udp": False, "log_file": "ais/own.log"}}}
    s["shore_stations"] = {"shore": {
        "position": {"lat_deg": site["lat_deg"], "lon_deg": site["lon_deg"]},
        "antenna_height_m": 30,
        "ais": {"receiver": True, "base_station_mmsi": 3669001,
                "output": {"udp": False, "log_file": "ais_shore.log"}}}}
    s["sensors"] = {"outputs": [{"type": "log", "file": "nmea.log"}],
                    "vessels": {own: [{"type": "gps"}, {"type": "gyro_compass"}]}}
    s["time"]["duration_s"] = 3600
    path = os.path.join(work, "all_outputs.json")
    json.dump(s, open(path, "w"), indent=1)
    return path


def outputs_in(folder):
    found = []
    for root, _, names in os.walk(folder):
        found += [os.path.relpath(os.path.join(root, n), folder) for n in names]
    return sorted(found)


def start(scenario, out, duration_s, limit_bytes=None, quiet=True):
    def limit():
        if limit_bytes:
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit_bytes, limit_bytes))
    return subprocess.Popen([vwsim, "run", scenario, "--out", out, "--duration", str(duration_s)]
                            + (["--quiet"] if quiet else []),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=limit)


def summary_of(out):
    path = os.path.join(out, "summary.json")
    return json.load(open(path)) if os.path.isfile(path) else None


def only_partial(out, case):
    files = outputs_in(out)
    final = [f for f in files if not f.endswith(".partial") and f != "summary.json"]
    check(not final, f"{case}: no output under its final name ({final or 'none'})")
    return files


scenario = all_outputs_scenario()
KINDS = ["truth.csv", "ais/own.log", "ais_shore.log", "nmea.log", "radar.pcap",
         "radar_western_shore_rev1.png"]

# 1. A complete run: every kind of output, renamed.
out = os.path.join(work, "complete")
run = start(scenario, out, 12)
_, err = run.communicate(timeout=300)
check(run.returncode == 0, f"complete run: exit 0 (got {run.returncode}: {err.strip()[-300:]})")
files = outputs_in(out)
for kind in KINDS:
    check(kind in files, f"complete run: {kind} written under its final name")
check(not [f for f in files if f.endswith(".partial")], f"complete run: no .partial left ({files})")
check((summary_of(out) or {}).get("complete") is True, "complete run: summary.json complete")

# 2. Stop signals: a long run, stopped once its outputs are being written.
for sig in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP):
    name = signal.Signals(sig).name
    out = os.path.join(work, name)
    run = start(scenario, out, 3600)
    truth = os.path.join(out, "truth.csv.partial")
    deadline = time.monotonic() + 240
    while time.monotonic() < deadline and run.poll() is None:
        if os.path.isfile(truth) and os.path.getsize(truth) > 20000 and os.path.isfile(
                os.path.join(out, "radar_western_shore_rev1.png.partial")):
            break
        time.sleep(0.2)
    run.send_signal(sig)
    try:
        _, err = run.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        run.kill()
        _, err = run.communicate()
        check(False, f"{name}: vwsim did not stop within 60 s")
        continue
    check(run.returncode == 128 + sig, f"{name}: exit {128 + sig} (got {run.returncode})")
    check(name in err, f"{name}: the message names the signal ({err.strip()[-200:]})")
    summary = summary_of(out) or {}
    check(summary.get("complete") is False and name in summary.get("error", ""),
          f"{name}: summary.json complete false, error '{summary.get('error')}'")
    check(summary.get("steps", 0) < 3600, f"{name}: stopped early ({summary.get('steps')} steps)")
    files = only_partial(out, name)
    for kind in ("truth.csv", "ais/own.log", "ais_shore.log", "nmea.log", "radar.pcap"):
        check(kind + ".partial" in files, f"{name}: {kind}.partial kept")
    with open(truth, "rb") as f:
        data = f.read()
    rows = data.count(b"\n") - 1
    check(data.endswith(b"\n") and rows > 0, f"{name}: truth.csv.partial flushed, whole lines ({rows} rows)")

# 3. A full disk.
disk = os.path.join(work, "small_disk")
os.makedirs(disk)
mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=512k", "tmpfs", disk],
                         capture_output=True).returncode == 0
try:
    out = os.path.join(disk, "run")
    run = start(scenario, out, 3600, limit_bytes=None if mounted else 512 * 1024)
    _, err = run.communicate(timeout=300)
    how = "a 512 KiB tmpfs" if mounted else "a 512 KiB file-size limit"
    check(run.returncode == 1, f"full disk ({how}): exit 1 (got {run.returncode})")
    reason = "No space left on device" if mounted else "File too large"
    check(reason in err and ".partial" in err,
          f"full disk: the error names the file and '{reason}' ({err.strip()[-300:]})")
    summary = summary_of(out) or {}
    check(summary.get("complete") is False and reason in summary.get("error", ""),
          f"full disk: summary.json complete false, error '{summary.get('error', '')[:120]}'")
    only_partial(out, "full disk")
finally:
    if mounted:
        subprocess.run(["umount", disk])

# 4. A bad late section: nothing created.
s = json.load(open(scenario))
s["sensors"]["vessels"][s["ais"]["own_ship"]["vessel"]][0]["rate_hz"] = 1e-12
bad = os.path.join(work, "bad_sensor.json")
json.dump(s, open(bad, "w"))
out = os.path.join(work, "bad_sensor_out")
run = start(bad, out, 10)
_, err = run.communicate(timeout=120)
check(run.returncode == 1 and "bad_sensor.json" in err and "rate_hz" in err,
      f"bad sensor section: exit 1 naming the file and the key ({err.strip()[-200:]})")
check(not os.path.exists(out), f"bad sensor section: no output folder ({outputs_in(out)})")

if failures:
    sys.exit(f"{len(failures)} failures")
print("run faults: OK")
