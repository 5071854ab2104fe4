#!/usr/bin/python3
"""End to end: the scenario's scheduled events in real SUMO runs of the own-ship sensor scenario
(scenarios/sensors_own_ship.json, its sinks replaced by one NMEA log), run once without and once
with events, checked from the outputs alone:
  - a GPS dropout of the own ship stops GGA in the NMEA log for its interval (sentences parsed
    with pynmea2), and GGA comes back after it;
  - a wind change (20 m/s towards east, ramped over 20 s) changes the drift of every inland
    motor cargo vessel in truth.csv by wind_weight x the change of wind; before it the two runs'
    truth is identical;
  - a take-over with rudder 20 deg turns the vessel at the model's steady rate of turn (what
    `vwsim maneuver --test turn --rudder-deg 20` gives at the vessel's speed), and the vessel
    turns although its route is straight;
  - the hand-back returns it to its route (cross-track error back below 10 m, edges advance);
  - a take-over of a vessel that never departs waits: counted in summary.json and warned;
  - an unknown sensor in an event stops vwsim with the file and the JSON path;
  - with pilots and models on the worker thread (--threads 2) the outputs are the same bytes.
usage: check_scheduled_events.py VWSIM OUT_DIR SOURCE_DIR
"""
import csv
import datetime
import json
import math
import os
import shutil
import statistics
import subprocess
import sys

import pynmea2

vwsim, out, source = sys.argv[1:4]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)


OWN = "start_U_D_inland_motor_cargo.0"
TURNER = "start_U_D_inland_motor_cargo.1"
DROPOUT = (100.0, 160.0)
WIND_T, WIND_RAMP = 200.0, 20.0
TAKE_OVER, HAND_BACK = 250.0, 550.0
DURATION = 900

base = json.load(open(os.path.join(source, "scenarios", "sensors_own_ship.json")))
base["sumo"]["config"] = os.path.join(source, "sumo_net", "demo", "demo.sumocfg")
base["time"]["duration_s"] = DURATION
base["sensors"]["outputs"] = [{"type": "log", "file": "nmea.log"}]
with_events = json.loads(json.dumps(base))
with_events["events"] = [
    {"t_s": DROPOUT[0], "sensor_failure": {"vessel": OWN, "sensor": "gps", "mode": "dropout",
                                           "duration_s": DROPOUT[1] - DROPOUT[0]}},
    {"t_s": WIND_T, "weather": {"wind": {"speed_mps": 20.0, "towards_deg": 90.0}, "ramp_s": WIND_RAMP}},
    {"t_s": TAKE_OVER, "take_over": {"vessel": TURNER, "rudder_deg": 20}},
    {"t_s": HAND_BACK, "hand_back": {"vessel": TURNER}},
    {"t_s": 300, "take_over": {"vessel": "no_such_vessel", "heading_deg": 90}},
]


def run(name, scenario, *options):
    path = os.path.join(out, name + ".json")
    json.dump(scenario, open(path, "w"), indent=2)
    d = os.path.join(out, name)
    r = subprocess.run([vwsim, "run", path, "--out", d, "--quiet", *options], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"vwsim run {name} failed ({r.returncode}): {r.stderr}")
    rows = list(csv.DictReader(open(os.path.join(d, "truth.csv"))))
    return d, json.load(open(os.path.join(d, "summary.json"))), rows


# Bad input ends vwsim before it runs, naming the file and the JSON path.
bad = json.loads(json.dumps(base))
bad["events"] = [{"t_s": 5, "sensor_failure": {"vessel": OWN, "sensor": "gpz", "mode": "dropout"}}]
bad_path = os.path.join(out, "bad.json")
json.dump(bad, open(bad_path, "w"))
r = subprocess.run([vwsim, "run", bad_path, "--out", os.path.join(out, "bad")], capture_output=True, text=True)
check(r.returncode != 0 and f"bad.json: /events/0/sensor_failure/sensor: unknown sensor 'gpz' on vessel '{OWN}'"
      in r.stderr, f"bad event: exit {r.returncode}, {r.stderr.strip()}")

base_dir, base_summary, base_rows = run("without_events", base)
ev_dir, ev_summary, ev_rows = run("with_events", with_events)
# Pilots, models and outputs on the worker thread: the same outputs, byte for byte.
threads_dir, _, _ = run("with_events_threads_2", with_events, "--threads", "2")
for name in ("truth.csv", "nmea.log"):
    same = open(os.path.join(ev_dir, name), "rb").read() == open(os.path.join(threads_dir, name), "rb").read()
    check(same, f"{name} differs between --threads 1 and --threads 2")

# Counters and the warning of the event that waited.
events = ev_summary.get("events", {})
check(events.get("applied") == 4, f"events applied: {events}")
check(events.get("waiting") == 1, f"events waiting: {events}")
check(any("no_such_vessel" in m for m in ev_summary["warning_messages"]),
      f"no warning for the waiting event: {ev_summary['warning_messages']}")
check("events" not in base_summary or base_summary["events"].get("applied", 0) == 0, "events in the base run")

# GPS dropout: no GGA of the own ship stamped inside the interval, GGA before and after.
start_utc = datetime.datetime(2026, 6, 10, 8, 0, 0, tzinfo=datetime.timezone.utc).timestamp()
gga_times = []
for line in open(os.path.join(ev_dir, "nmea.log")):
    stamp, sentence = line.strip().split(" ", 1)
    if sentence[3:6] != "GGA":
        continue
    msg = pynmea2.parse(sentence)
    if isinstance(msg, pynmea2.types.talker.GGA):
        utc = datetime.datetime.strptime(stamp, "%Y-%m-%dT%H:%M:%S.%fZ").replace(tzinfo=datetime.timezone.utc)
        gga_times.append(utc.timestamp() - start_utc)
        check(msg.gps_qual > 0, f"GGA without a fix at {stamp}: {sentence}")
inside = [t for t in gga_times if DROPOUT[0] <= t < DROPOUT[1]]
check(not inside, f"{len(inside)} GGA sentences during the dropout, first at t = {inside[:1]}")
check(any(DROPOUT[0] - 5 <= t < DROPOUT[0] for t in gga_times), "no GGA just before the dropout")
check(any(DROPOUT[1] <= t < DROPOUT[1] + 5 for t in gga_times), "GGA did not come back after the dropout")
base_gga = sum(1 for line in open(os.path.join(base_dir, "nmea.log")) if "GGA," in line)
check(base_gga - len(gga_times) == DROPOUT[1] - DROPOUT[0],
      f"GGA: {base_gga} without events, {len(gga_times)} with: expected 60 fewer")
print(f"GPS dropout: {base_gga} GGA without events, {len(gga_times)} with, none in [{DROPOUT[0]}, {DROPOUT[1]}) s")


def by_time(rows):
    out = {}
    for r in rows:
        out.setdefault(float(r["t_s"]), {})[r["id"]] = r
    return out


base_t, ev_t = by_time(base_rows), by_time(ev_rows)
# Identical until the first event that moves vessels (the wind at 200 s; a dropout moves nothing).
early = [t for t in base_t if t <= WIND_T]
check(all(base_t[t] == ev_t.get(t) for t in early), "truth differs before the wind change")


def drift(r):
    """Ground velocity minus velocity through the water: w_d current + w_w wind (east, north)."""
    sog, cog, stw, hdg = (float(r[k]) for k in ("sog_mps", "cog_deg", "speed_mps", "heading_deg"))
    return (sog * math.sin(math.radians(cog)) - stw * math.sin(math.radians(hdg)),
            sog * math.cos(math.radians(cog)) - stw * math.cos(math.radians(hdg)))


def median_drift(times_by_id, t0, t1):
    east, north = [], []
    for t, rows in times_by_id.items():
        if not t0 <= t < t1:
            continue
        for vid, r in rows.items():
            if r["type"] != "inland_motor_cargo" or vid == TURNER or abs(float(r["rot_degps"])) > 0.05:
                continue
            e, n = drift(r)
            east.append(e)
            north.append(n)
    return statistics.median(east), statistics.median(north), len(east)


# Wind of the base scenario: 6 m/s towards 60 deg; inland motor cargo w_w = 0.02.
w_w = 0.02
old = (6.0 * math.sin(math.radians(60)), 6.0 * math.cos(math.radians(60)))
e0, n0, k0 = median_drift(ev_t, 120, WIND_T)
e1, n1, k1 = median_drift(ev_t, WIND_T + WIND_RAMP + 2, TAKE_OVER)
eb, nb, kb = median_drift(base_t, WIND_T + WIND_RAMP + 2, TAKE_OVER)
print(f"drift east/north before {e0:.3f}/{n0:.3f} m/s, after {e1:.3f}/{n1:.3f} m/s "
      f"(without events {eb:.3f}/{nb:.3f}); rows {k0}, {k1}, {kb}")
check(abs((e1 - e0) - w_w * (20.0 - old[0])) < 0.03, f"east drift changed by {e1 - e0:.3f} m/s")
check(abs((n1 - n0) - w_w * (0.0 - old[1])) < 0.03, f"north drift changed by {n1 - n0:.3f} m/s")
check(abs(eb - e0) < 0.03, f"east drift changed without a wind event: {e0:.3f} → {eb:.3f}")

# Take-over: rudder 20 deg, then the steady rate of turn of the model.
turner = {float(r["t_s"]): r for r in ev_rows if r["id"] == TURNER}
base_turner = {float(r["t_s"]): r for r in base_rows if r["id"] == TURNER}
after = [turner[t] for t in sorted(turner) if TAKE_OVER + 30 <= t < HAND_BACK]
check(all(abs(float(r["rudder_deg"]) - 20.0) < 1e-6 for r in after), "rudder not at 20 deg during the take-over")
settled = [float(turner[t]["rot_degps"]) for t in sorted(turner) if HAND_BACK - 30 <= t < HAND_BACK]
speed = statistics.mean(float(turner[t]["speed_mps"]) for t in sorted(turner) if HAND_BACK - 30 <= t < HAND_BACK)
m = subprocess.run([vwsim, "maneuver", "--vessel", "inland_motor_cargo", "--test", "turn", "--rudder-deg", "20",
                    "--speed-mps", f"{speed:.3f}"], capture_output=True, text=True)
expected_rot = json.loads(m.stdout)["steady_rot_degps"]
print(f"take-over: rate of turn {statistics.mean(settled):.3f} deg/s at {speed:.2f} m/s, "
      f"model's steady rate {expected_rot:.3f} deg/s; without the event "
      f"{max(abs(float(r['rot_degps'])) for t, r in base_turner.items() if TAKE_OVER + 30 <= t < HAND_BACK):.3f} deg/s at most")
check(abs(statistics.mean(settled) - expected_rot) < 0.05 * abs(expected_rot),
      f"rate of turn {statistics.mean(settled)} deg/s, the model's steady rate is {expected_rot}")
heading_change = sum(float(turner[t]["rot_degps"]) for t in sorted(turner) if TAKE_OVER <= t < HAND_BACK)
check(heading_change > 360.0, f"the vessel turned only {heading_change:.0f} deg under 20 deg rudder")

# Hand-back: the pilot brings the vessel back to its route and it goes on along it.
back = [turner[t] for t in sorted(turner) if t >= HAND_BACK]
returned = [float(r["t_s"]) for r in back if abs(float(r["cross_track_m"])) < 10.0 and abs(float(r["rot_degps"])) < 0.2]
check(bool(returned), "the vessel never came back within 10 m of its route after the hand-back")
if returned:
    edges_after = [r["edge"] for r in back if float(r["t_s"]) >= returned[0]]
    print(f"hand-back at {HAND_BACK} s: back on its route at {returned[0]} s "
          f"(cross-track at hand-back {float(turner[HAND_BACK]['cross_track_m']):.0f} m), then on edges "
          f"{sorted(set(edges_after))}")
    distance = 0.0
    for a, b in zip(back, back[1:]):
        distance += math.hypot(float(b["x_m"]) - float(a["x_m"]), float(b["y_m"]) - float(a["y_m"]))
    check(distance > 200.0, f"moved only {distance:.0f} m after the hand-back")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("scheduled events: all checks passed")
