#!/usr/bin/python3
"""End to end (issue 6, "done when"): scenarios/ownship_coastal.json on the Chesapeake chart net,
about 90 vessels under way with AIS, two AIS shore stations and a fully equipped own ship, streams
NMEA (own ship's sensors), !AIVDO (own ship's transponder) and !AIVDM (what the shore stations
and the own ship receive) to ONE UDP port; a real gpsd reads that port and gpspipe -w records
gpsd's JSON while the run goes at 10x real time.

Checks, independently of our C++ code (truth.csv of the run, the chart's own GeoJSON):
- gpsd's TPV lat/lon of the own ship equal truth.csv within the DGPS error budget;
- gpsd's AIS position reports (types 1, 2, 3, 18) come from >= 50 distinct MMSIs; each report's
  position is the truth of one vessel (always the same vessel for one MMSI) at the UTC second
  the report stamps (the step's truth moved along its course and speed over ground to that whole
  second: the run starts at a fraction of a second), within the AIS resolution (1/10000 minute),
  and that second lies within the reporting delay (0..4 s, +1 step) before gpsd handed the
  report to us;
- the depth sounder's DBT/DPT (nmea.log) and gpsd's TPV depth equal the chart depth (DRVAL1 of
  the depth area under the transducer, point-in-polygon here) minus the transducer depth.
usage: check_ownship_coastal_run.py VWSIM OUT_DIR SOURCE_DIR
"""
import calendar
import csv
import json
import math
import os
import shutil
import socket
import subprocess
import sys
import time

vwsim, out_dir, source_dir = sys.argv[1:4]
shutil.rmtree(out_dir, ignore_errors=True)
os.makedirs(out_dir)
OWN = "ownship"
DURATION_S = 180
REAL_TIME_FACTOR = 10.0
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from check_list import check, failures  # noqa: E402
from ground_track import moved_along_ground_track  # noqa: E402


def unused_port(kind):
    """A port nobody holds now (the kernel picks it), so parallel runs do not collide."""
    with socket.socket(socket.AF_INET, kind) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def seconds_of_iso(iso):
    whole = calendar.timegm(time.strptime(iso[:19], "%Y-%m-%dT%H:%M:%S"))
    frac = iso[19:].rstrip("Z")
    return whole + (float(frac) if frac else 0.0)


def metres_between(lat0, lon0, lat1, lon1):
    dn = (lat1 - lat0) * 111132.9
    de = (lon1 - lon0) * 111319.5 * math.cos(math.radians(lat0))
    return math.hypot(dn, de)


# --- the scenario, with absolute paths and one free UDP port for everything -------------------
udp_port, gpsd_port = unused_port(socket.SOCK_DGRAM), unused_port(socket.SOCK_STREAM)
scenario_path = os.path.join(source_dir, "scenarios/ownship_coastal.json")
scenario = json.load(open(scenario_path))
scenario_dir = os.path.dirname(scenario_path)
scenario["sumo"]["net"] = os.path.normpath(os.path.join(scenario_dir, scenario["sumo"]["net"]))
scenario["sumo"]["routes"] = [os.path.normpath(os.path.join(scenario_dir, r)) for r in scenario["sumo"]["routes"]]
chart_file = os.path.normpath(os.path.join(scenario_dir, scenario["sensors"]["depth"]["chart"]))
scenario["sensors"]["depth"]["chart"] = chart_file
scenario["sensors"]["world_segments"]["chart"] = chart_file
udp_outputs = [o for o in scenario["sensors"]["outputs"] if o["type"] == "udp"]
udp_outputs.append(scenario["ais"]["own_ship"]["output"]["udp"])
udp_outputs += [st["ais"]["output"]["udp"] for st in scenario["shore_stations"].values()]
check(len(udp_outputs) == 4, f"expected 4 UDP outputs (sensors, own ship AIS, 2 stations), got {len(udp_outputs)}")
check(len({o["port"] for o in udp_outputs}) == 1, "the scenario should stream everything to one UDP port")
for o in udp_outputs:
    o["port"] = udp_port
scenario["time"]["duration_s"] = DURATION_S
scenario_file = os.path.join(out_dir, "scenario.json")
json.dump(scenario, open(scenario_file, "w"), indent=2)
sounder = next(e for e in scenario["sensors"]["vessels"][OWN] if e["type"] == "depth_sounder")

# --- a real gpsd on our UDP port; gpspipe -w stamps each JSON object with the wall clock -------
gpsd = subprocess.Popen(["gpsd", "-N", "-n", "-S", str(gpsd_port), f"udp://127.0.0.1:{udp_port}"],
                        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
deadline = time.time() + 10.0
while time.time() < deadline:  # gpspipe gives up at once when gpsd does not listen yet
    try:
        socket.create_connection(("127.0.0.1", gpsd_port), timeout=0.2).close()
        break
    except OSError:
        time.sleep(0.1)
pipe_file = os.path.join(out_dir, "gpspipe.txt")
gpspipe = subprocess.Popen(["gpspipe", "-w", "-uu", "-o", pipe_file, f"127.0.0.1:{gpsd_port}"])
time.sleep(1.0)
run_dir = os.path.join(out_dir, "run")
run = subprocess.run([vwsim, "run", scenario_file, "--out", run_dir, "--quiet", "--real-time", str(REAL_TIME_FACTOR)],
                     capture_output=True, text=True)
time.sleep(1.0)
gpsd.terminate()  # gpspipe sees the end of its stream, writes out what it holds and exits
gpsd.wait(timeout=5)
try:
    gpspipe.wait(timeout=5)
except subprocess.TimeoutExpired:
    gpspipe.kill()
if run.returncode != 0:
    sys.exit(f"vwsim failed ({run.returncode}): {run.stderr}")
reports = []  # (wall-clock seconds of receipt, gpsd JSON object), from "DATE TIME SEC.USEC: {...}"
for line in open(pipe_file, errors="replace"):
    stamp, _, text = line.partition(": ")
    try:
        reports.append((float(stamp.split()[-1]), json.loads(text)))
    except (ValueError, IndexError):
        continue  # gpsd 3.22 writes some ATT objects with a stray comma

summary = json.load(open(os.path.join(run_dir, "summary.json")))
start_utc = summary["real_time"]["start_utc_s"]
check(summary["warnings"] == 0, f"warnings: {summary.get('warning_messages')}")
check(summary["collisions"] == 0, f"collisions: {[e for e in summary['encounters'] if e['kind'] == 'collision'][:5]}")
ais_summary = summary["observers"]["ais"]
check(ais_summary["transponders"]["base_stations"] == 2, f"base stations: {ais_summary['transponders']}")

truth_by_t = {}  # whole second -> {id: row}
with open(os.path.join(run_dir, "truth.csv")) as f:
    for r in csv.DictReader(f):
        truth_by_t.setdefault(round(float(r["t_s"])), {})[r["id"]] = r
own_truth = {t: rows[OWN] for t, rows in truth_by_t.items() if OWN in rows}
under_way = sum(1 for r in truth_by_t.get(1, {}).values() if float(r["sog_mps"]) > 0.5)
check(under_way >= 50, f"only {under_way} vessels under way at t = 1 s")
tpvs = [m for _, m in reports if m.get("class") == "TPV" and "lat" in m and m.get("time")]
ais = [(w, m) for w, m in reports if m.get("class") == "AIS" and m.get("type") in (1, 2, 3, 18)]
print(f"gpsd: {len(reports)} objects, {len(tpvs)} TPV, {len(ais)} AIS position reports; "
      f"{len(truth_by_t)} truth steps, {under_way} vessels under way")

# --- own ship: gpsd TPV against the truth ------------------------------------------------------
DGPS_SIGMA_M = math.hypot(0.7, 0.3)  # per axis, gps_receiver.cpp grade "dgps"
budget_m = 5.0 * DGPS_SIGMA_M * math.sqrt(2.0) + 0.2  # 5 sigma radial + NMEA 0.0001' resolution
tpv_errors = []
for m in tpvs:
    since_start = seconds_of_iso(m["time"]) - start_utc
    t = round(since_start)
    if t not in own_truth or abs(since_start - t) > 0.006:
        continue  # GGA/RMC carry hundredths of a second: fixes at whole simulation seconds
    r = own_truth[t]
    tpv_errors.append(metres_between(float(r["lat_deg"]), float(r["lon_deg"]), m["lat"], m["lon"]))
print(f"own ship: {len(tpv_errors)} TPV fixes matched; max error {max(tpv_errors, default=float('nan')):.2f} m, "
      f"budget {budget_m:.2f} m")
check(len(tpv_errors) >= DURATION_S // 2, f"only {len(tpv_errors)} gpsd fixes matched the truth; "
      f"gpsd stderr: {gpsd.stderr.read().decode()[-300:]}")
check(all(e <= budget_m for e in tpv_errors), f"gpsd position error above {budget_m:.1f} m: {max(tpv_errors, default=0):.2f}")
check(math.sqrt(sum(e * e for e in tpv_errors) / max(1, len(tpv_errors))) > 0.1,
      "own ship position errors implausibly small: is the GPS error model on?")

# --- AIS: every position report is one vessel's truth at its time stamp ------------------------
AIS_UNIT_DEG = 1.0 / 600000.0  # 1/10000 minute
RESOLUTION_M = 0.5 * AIS_UNIT_DEG * 111132.9 * math.sqrt(2.0) + 0.01  # half a unit on each axis
MAX_DELAY_S = 4.0 + 1.0  # random access up to 4 s after the fix, outputs one step behind
# Half a wall second of scheduling at 10x, plus the pacer's worst lag on a loaded host.
SLACK_S = (0.5 + summary["real_time"]["max_lag_s"]) * REAL_TIME_FACTOR
# The pacer starts at the first step: its wall clock (= UTC) then reads start_utc + first_t.
first_t = min(truth_by_t)
vessel_of_mmsi, misfits, delays = {}, [], []
for wall, m in ais:
    if m["lat"] == 91 * 600000 or m["lon"] == 181 * 600000 or m.get("second", 60) >= 60:
        continue  # position or time stamp not available
    lat, lon = m["lat"] * AIS_UNIT_DEG, m["lon"] * AIS_UNIT_DEG
    t_received = first_t + (wall - start_utc - first_t) * REAL_TIME_FACTOR
    best = None  # (error_m, t, id)
    for t in range(math.floor(t_received - MAX_DELAY_S - 2 * SLACK_S), math.ceil(t_received + SLACK_S) + 1):
        if t not in truth_by_t:
            continue
        # The fix second of a report composed at step t: the whole UTC second of its slot
        # within the step (t, t + 1], so the second at or just after the step's UTC.
        step_utc = start_utc + t
        fix_utc = next((w for w in (math.floor(step_utc), math.floor(step_utc) + 1)
                        if w % 60 == m["second"] and w <= math.ceil(step_utc + 1 - 1e-6) - 1), None)
        if fix_utc is None:
            continue
        for vid, r in truth_by_t[t].items():
            if abs(float(r["lat_deg"]) - lat) > 1e-3:
                continue
            r_lat, r_lon = moved_along_ground_track(float(r["lat_deg"]), float(r["lon_deg"]), float(r["sog_mps"]),
                                                    float(r["cog_deg"]), fix_utc - step_utc)
            e = metres_between(r_lat, r_lon, lat, lon)
            if best is None or e < best[0]:
                best = (e, fix_utc - start_utc, vid)
    if best is None or best[0] > RESOLUTION_M:
        misfits.append(f"MMSI {m['mmsi']} type {m['type']} second {m['second']} received at t={t_received:.1f}: "
                       f"nearest truth {best}")
        continue
    vessel_of_mmsi.setdefault(m["mmsi"], set()).add(best[2])
    delays.append(t_received - best[1])
print(f"AIS: {len(delays)} reports matched to the truth from {len(vessel_of_mmsi)} MMSIs, {len(misfits)} not; "
      f"delay {min(delays, default=0):.1f}..{max(delays, default=0):.1f} s (resolution {RESOLUTION_M:.2f} m)")
check(len(vessel_of_mmsi) >= 50, f"AIS position reports of only {len(vessel_of_mmsi)} MMSIs matched the truth")
check(not misfits, f"{len(misfits)} AIS reports match no vessel's truth, e.g. {misfits[:3]}")
two_vessels = {k: v for k, v in vessel_of_mmsi.items() if len(v) > 1}
check(not two_vessels, f"MMSIs whose reports are the truth of different vessels: {list(two_vessels.items())[:3]}")
own_mmsi = scenario["ais"]["vessels"][OWN]["mmsi"]
check(vessel_of_mmsi.get(own_mmsi) == {OWN}, f"own ship MMSI {own_mmsi} (!AIVDO) not matched to the own ship")
late = [d for d in delays if not (-SLACK_S <= d <= MAX_DELAY_S + SLACK_S)]
check(len(late) <= len(delays) // 100, f"{len(late)} AIS reports outside the reporting delay, e.g. {late[:5]}")


# --- the chart depth under the own ship, from the chart's GeoJSON -------------------------------
def load_areas(path):
    """(kind priority, DRVAL1, bbox, rings) of LNDARE (3), DRGARE (2), DEPARE (1) polygons."""
    areas = []
    for f in json.load(open(path))["features"]:
        p, g = f["properties"], f["geometry"]
        prio = {"LNDARE": 3, "DRGARE": 2, "DEPARE": 1}.get(p.get("class"))
        if prio is None or g["type"] != "Polygon" or (prio < 3 and "DRVAL1" not in p):
            continue
        xs = [c[0] for c in g["coordinates"][0]]
        ys = [c[1] for c in g["coordinates"][0]]
        areas.append((prio, p.get("DRVAL1", 0.0), (min(xs), min(ys), max(xs), max(ys)), g["coordinates"]))
    return areas


def in_rings(rings, x, y):
    inside = False
    for ring in rings:
        for (x0, y0), (x1, y1) in zip(ring, ring[1:]):
            if (y0 > y) != (y1 > y) and x < x0 + (y - y0) * (x1 - x0) / (y1 - y0):
                inside = not inside
    return inside


AREAS = load_areas(chart_file)


def chart_depth(x, y):
    """DRVAL1 of the area under (x, y): land first, then dredged, then the shallowest; None on land."""
    best = None
    for prio, drval1, (x0, y0, x1, y1), rings in AREAS:
        if x0 <= x <= x1 and y0 <= y <= y1 and in_rings(rings, x, y):
            if best is None or prio > best[0] or (prio == best[0] and drval1 < best[1]):
                best = (prio, drval1)
    return None if best is None or best[0] == 3 else best[1]


transducer_depth_m = sounder["transducer_depth_m"]
forward_m = sounder.get("transducer_forward_m", 0.0)
draft_m = json.load(open(os.path.join(source_dir, "scenarios/vessel_types/tug.json")))["draft_m"]
expected_below = {}  # whole second -> depth below the transducer (None: no bottom / boundary)
for t, r in own_truth.items():
    h = math.radians(float(r["heading_deg"]))
    x, y = float(r["x_m"]) + forward_m * math.sin(h), float(r["y_m"]) + forward_m * math.cos(h)
    # The sounder reads the true pose; 2 m from an area boundary covers truth.csv's rounding.
    around = {chart_depth(x + dx, y + dy) for dx, dy in ((0, 0), (2, 0), (-2, 0), (0, 2), (0, -2))}
    if len(around) == 1 and None not in around:
        expected_below[t] = around.pop() - transducer_depth_m
DEPTH_BUDGET_M = 5 * 0.1 + 0.05  # 5 sigma of the sounder's white noise + 0.1 m resolution
compared, depths_seen = 0, set()
for line in open(os.path.join(run_dir, "nmea.log")):
    stamp, sentence = line.split(" ", 1)
    if not sentence.startswith(("$SDDBT", "$SDDPT")):
        continue
    t = round(seconds_of_iso(stamp) - start_utc)
    if t not in expected_below:
        continue
    fields = sentence.split("*")[0].split(",")
    measured = float(fields[3] if fields[0] == "$SDDBT" else fields[1])
    compared += 1
    depths_seen.add(expected_below[t])
    check(abs(measured - expected_below[t]) <= DEPTH_BUDGET_M,
          f"t={t}: {fields[0][3:]} {measured} m, chart {expected_below[t] + transducer_depth_m} m - transducer "
          f"{transducer_depth_m} m = {expected_below[t]:.2f} m")
    if fields[0] == "$SDDPT":
        check(abs(float(fields[2]) - (transducer_depth_m - draft_m)) < 1e-6, f"DPT offset {fields[2]}")
gpsd_depths = 0
for m in tpvs:
    t = math.floor(seconds_of_iso(m["time"]) - start_utc + 1e-3)
    if "depth" not in m or t not in expected_below or t - 1 not in expected_below:
        continue
    # gpsd keeps the latest DBT: the one of this second or of the one before.
    gpsd_depths += 1
    check(min(abs(m["depth"] - expected_below[k]) for k in (t, t - 1)) <= DEPTH_BUDGET_M,
          f"gpsd depth {m['depth']} m at t={t}, chart gives {expected_below[t]:.2f} m below the transducer")
print(f"depth: {compared} DBT/DPT and {gpsd_depths} gpsd TPV depths compared with the chart "
      f"(charted depths seen: {sorted(d + transducer_depth_m for d in depths_seen)})")
check(compared >= DURATION_S, f"only {compared} DBT/DPT sentences compared with the chart")
check(len(depths_seen) >= 2, f"the own ship saw only the charted depths {depths_seen}: the check needs a change of area")
check(gpsd_depths >= DURATION_S // 2, f"only {gpsd_depths} gpsd TPV depths compared with the chart")

if failures:
    print("FAILED:\n  " + "\n  ".join(failures[:20]))
    sys.exit(1)
print("ok")
