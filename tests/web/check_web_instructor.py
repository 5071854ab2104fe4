#!/usr/bin/python3
"""The instructor's events, new vessels and `vwsim view` end to end (docs/web-station.md), with
real SUMO and real sockets, on the default scenario with one shore radar, paced 10x real time.
- POST /api/events: without the token 403; an event the scenario's parser refuses gets 400 with
  the text `vwsim run` prints for the same event written into the scenario (same file, same
  /events/N), and nothing is added; a take-over is sent to the helm API; a wind change and a
  radar failure and a GPS failure of a vessel type are accepted (202) and applied at the next step;
- one path: the web run's truth equals, to the printed digit, a second run's (no web station)
  with the same three events scheduled in the scenario at the t_s summary.json recorded for them,
  and differs from a run without them (the wind moves the vessels);
- the GPS failure: no RMC of those vessels in nmea.log while it lasts, RMC before and after;
- the radar failure: no CAT240 datagram in the pcap during the failure (UTC from summary.json),
  summary.json counts the spokes lost; the radar sends again afterwards;
- POST /api/vessels: unknown type or edge 400; a vessel of a library type from/to two edges is
  inserted through SUMO, shows in /api/state and in truth.csv, and in summary.json;
- summary.json events.added records both events as the scenario's events array would hold them;
- vwsim view RUN_DIR: /api/state?t_s= gives truth.csv's rows at that t (within 1 m; between two
  logged times the earlier), POST refused (405), GET /api/info lists the logged times; a run dir
  whose summary says complete:false, or with a NAME.partial file, is refused with a message.
usage: check_web_instructor.py VWSIM OUT_DIR SOURCE_DIR
"""
import json
import math
import os
import shutil
import struct
import subprocess
import sys
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from check_list import check, failures  # noqa: E402
from web_run import WebRun, request, truth_rows, write_scenario  # noqa: E402

vwsim, out, source = sys.argv[1:4]
source = os.path.abspath(source)
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
DURATION_S = 120
RADAR = {
    "defaults": {"band": "X", "max_range_m": 3000, "range_cells": 256, "rotation_period_s": 2.0},
    "sites": [{"id": "quay_radar", "x_m": 2500, "y_m": 8000, "sac": 1, "sic": 1,
               "parameters": {"antenna_height_m": 20}, "pcap": "radar_quay.pcap"}],
}


# The demo's tugs carry a GPS sending RMC once a second into nmea.log.
SENSORS = {"outputs": [{"type": "log", "file": "nmea.log"}],
           "vessel_types": {"tug": [{"type": "gps", "grade": "standard", "sentences": ["RMC"]}]}}
gps_failure = {"sensor_failure": {"vessel_type": "tug", "sensor": "gps", "mode": "dropout",
                                  "duration_s": 20}}


def scenario_file(name, events=None):
    path = write_scenario(source, os.path.join(out, name), DURATION_S, events)
    s = json.load(open(path))
    s["radar"] = RADAR
    s["sensors"] = SENSORS
    json.dump(s, open(path, "w"), indent=1)
    return path


def run_plain(scenario, run_out):
    r = subprocess.run([vwsim, "run", scenario, "--out", run_out, "--quiet"], capture_output=True,
                       text=True)
    check(r.returncode == 0, f"{scenario}: {r.stderr[-1500:]}")
    return r


web_scenario = scenario_file("web.json")
web_out = os.path.join(out, "web")
run = WebRun(vwsim, web_scenario, web_out, 10)
bearer = {"Authorization": "Bearer " + run.token}
wind = {"weather": {"wind": {"speed_mps": 20, "towards_deg": 90}}}
radar_failure = {"radar_failure": {"radar": "quay_radar", "duration_s": 20}}

run.wait_for(lambda s: s["t_s"] >= 10)
status, body = run.post("/api/events", wind)
check(status == 403, f"an event without the token: 403 (got {status} {body})")
bad = {"weather": {"wind": {"speed_mps": 20, "towards_deg": 90}, "ramp_s": -5}}
status, bad_answer = run.post("/api/events", bad, bearer)
check(status == 400 and "/events/0/weather/ramp_s" in bad_answer.get("error", ""),
      f"a negative ramp: 400 naming /events/0/weather/ramp_s (got {status} {bad_answer})")
status, body = run.post("/api/events", {"weather": {"rain_cells": [{"x_m": 0}]}}, bearer)
check(status == 400 and "rain_cells/0" in body.get("error", ""), f"a bad rain cell: 400 ({body})")
status, body = run.post("/api/events", {"radar_failure": {"radar": "nope"}}, bearer)
check(status == 400 and "unknown radar 'nope'" in body.get("error", "") and "quay_radar" in
      body.get("error", ""), f"an unknown radar: 400 naming the known ones ({body})")
status, body = run.post("/api/events", {"take_over": {"vessel": "x"}}, bearer)
check(status == 400 and "/helm" in body.get("error", ""), f"a take-over: sent to the helm API ({body})")
status, body = run.post("/api/events", {"t_s": 1, **wind}, bearer)
check(status == 400 and "not after the run's time" in body.get("error", ""), f"a past t_s: 400 ({body})")

status, body = run.post("/api/events", wind, bearer)
check(status == 202 and body.get("json_path") == "/events/0", f"the wind change: 202 ({body})")
run.wait_for(lambda s: s["t_s"] >= 25)
status, body = run.post("/api/events?token=" + run.token, radar_failure)
check(status == 202 and body.get("json_path") == "/events/1", f"the radar failure: 202 ({body})")

run.wait_for(lambda s: s["t_s"] >= 35)
status, body = run.post("/api/events", {"sensor_failure": {"vessel_type": "tug", "sensor": "gpz",
                                                           "mode": "dropout"}}, bearer)
check(status == 400 and "unknown sensor 'gpz'" in body.get("error", ""), f"an unknown sensor: 400 ({body})")
status, body = run.post("/api/events", gps_failure, bearer)
check(status == 202 and body.get("json_path") == "/events/2", f"the GPS failure: 202 ({body})")

# A new vessel: the first and last edges of a route of the demo's.
run.wait_for(lambda s: s["t_s"] >= 60)
status, body = run.post("/api/vessels", {"type": "no_such_type", "from": "river_1_down",
                                         "to": "river_3_down"}, bearer)
check(status == 400 and "unknown vessel type 'no_such_type'" in body.get("error", "") and
      "inland_motor_cargo" in body.get("error", ""), f"an unknown type: 400 ({body})")
status, body = run.post("/api/vessels", {"type": "inland_motor_cargo", "route": ["no_edge"]}, bearer)
check(status == 400 and "unknown edge 'no_edge'" in body.get("error", ""), f"an unknown edge: 400 ({body})")
status, body = run.post("/api/vessels", {"type": "inland_motor_cargo", "from": "river_1_down",
                                         "to": "river_3_down"})
check(status == 403, f"a vessel without the token: 403 ({status})")
status, body = run.post("/api/vessels", {"type": "inland_motor_cargo", "from": "river_1_down",
                                         "to": "river_3_down"}, bearer)
check(status == 202 and body.get("id") == "web.0", f"the new vessel: 202 web.0 ({body})")
seen = run.wait_for(lambda s: any(v["id"] == "web.0" for v in s["vessels"]), 30)
check(seen is not None, "web.0 shows in /api/state")
if seen:
    v = next(v for v in seen["vessels"] if v["id"] == "web.0")
    check(v["type"] == "inland_motor_cargo" and v["control"] == "pilot", f"web.0 sails under its pilot: {v}")
status, desk = run.get("/api/instructor")
check(status == 200 and [e.get("status") for e in desk["log"]] == ["applied"] * 3 + ["inserted"],
      f"the instructor's log: {desk}")
code, _, stderr = run.finish()
check(code == 0, f"the web run ends normally: {stderr[-2000:]}")

summary = json.load(open(os.path.join(web_out, "summary.json")))
added = summary["events"].get("added", [])
check([a["json_path"] for a in added] == ["/events/0", "/events/1", "/events/2"],
      f"summary.json events.added: {added}")
check(all(a["from"] == "web station" for a in added), "each added event says where it came from")
check(summary["events"]["applied"] == 3, f"the three events applied: {summary['events']}")
check([v["id"] for v in summary.get("vessels_added", [])] == ["web.0"] and
      summary["vessels_added"][0]["status"] == "inserted", f"vessels_added: {summary.get('vessels_added')}")
truth = truth_rows(os.path.join(web_out, "truth.csv"))
check(any(r["id"] == "web.0" for r in truth), "web.0 is in truth.csv")
t_add = min((r["t_s"] for r in truth if r["id"] == "web.0"), default=0.0) - 1.0

# One path: the same events scheduled in the scenario give the same truth (up to the new vessel).
events = [a["event"] for a in added]
check(all("t_s" in e for e in events), f"the recorded events carry their t_s: {events}")
reference_out = os.path.join(out, "reference")
run_plain(scenario_file("reference.json", events), reference_out)
ref = {(r["t_s"], r["id"]): r for r in truth_rows(os.path.join(reference_out, "truth.csv"))}
compared = 0
for r in truth:
    if r["t_s"] > t_add:
        continue
    y = ref.get((r["t_s"], r["id"]))
    same = y is not None and all(r[k] == y[k] for k in ("x_m", "y_m", "heading_deg", "speed_mps"))
    if not same:
        check(False, f"t={r['t_s']} {r['id']}: the web run {r} vs the scheduled events {y}")
        break
    compared += 1
check(compared > 100, f"{compared} truth rows equal to the run with the events scheduled")
calm_out = os.path.join(out, "calm")
run_plain(scenario_file("calm.json"), calm_out)
calm = {(r["t_s"], r["id"]): r for r in truth_rows(os.path.join(calm_out, "truth.csv"))}
t_wind = added[0]["t_s"] if added else 0
moved = max((math.hypot(r["x_m"] - calm[(r["t_s"], r["id"])]["x_m"], r["y_m"] - calm[(r["t_s"], r["id"])]["y_m"])
             for r in truth if (r["t_s"], r["id"]) in calm and t_wind + 20 <= r["t_s"] <= t_add), default=0)
check(moved > 1.0, f"the wind moved the vessels: up to {moved:.2f} m from the calm run")
before = max((math.hypot(r["x_m"] - calm[(r["t_s"], r["id"])]["x_m"], r["y_m"] - calm[(r["t_s"], r["id"])]["y_m"])
              for r in truth if (r["t_s"], r["id"]) in calm and r["t_s"] <= t_wind), default=1)
check(before == 0, f"before the wind change the runs are equal ({before} m)")

# The radar failure in the radar's pcap and summary.
radar = summary["observers"]["radar"]["radars"]["quay_radar"]
check(radar.get("spokes_lost_to_failure", 0) > 0, f"spokes lost to the failure: {radar}")


def pcap_times(path):
    data = open(path, "rb").read()
    times, offset = [], 24
    while offset + 16 <= len(data):
        sec, usec, incl, _ = struct.unpack_from("<IIII", data, offset)
        times.append(sec + usec * 1e-6)
        offset += 16 + incl
    return times


times = pcap_times(os.path.join(web_out, "radar_quay.pcap"))
if added and len(added) > 1:
    t0 = summary["real_time"]["start_utc_s"] + added[1]["t_s"]
    inside = [t for t in times if t0 + 1.0 < t < t0 + 19.0]
    check(not inside, f"no datagram during the radar failure ({len(inside)} found)")
    check(any(t > t0 + 21.0 for t in times) and any(t < t0 for t in times),
          "datagrams before and after the failure")
    ratio = radar["spokes_lost_to_failure"] / radar["spokes"]
    check(abs(ratio - 20.0 / (summary["sim_time_s"] - 1)) < 0.05,
          f"the lost spokes are 20 s of the run's sweep: {ratio:.3f}")

# ---- vwsim view ------------------------------------------------------------------------------


class View:
    def __init__(self, run_dir, extra=()):
        self.process = subprocess.Popen([vwsim, "view", run_dir, "--web", "0", *extra],
                                        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        self.lines = []
        self.base = None
        ready = threading.Event()

        def read():
            for line in self.process.stderr:
                self.lines.append(line)
                if "read-only at " in line:
                    self.base = line.split("read-only at ", 1)[1].split()[0].rstrip("/")
                    ready.set()
            ready.set()
        threading.Thread(target=read, daemon=True).start()
        ready.wait(60)

    def stop(self):
        self.process.terminate()
        self.process.wait(10)


view = View(web_out)
check(view.base is not None, f"vwsim view serves: {''.join(view.lines)}")
if view.base:
    status, info = request(view.base + "/api/info")
    logged = sorted({r["t_s"] for r in truth})
    check(status == 200 and info["replay"]["times_s"] == logged, "the replay's times are truth.csv's")
    R = 6371008.8
    worst, n = 0.0, 0
    for t in (logged[0], logged[len(logged) // 2], logged[-1], logged[5] + 0.5):
        status, state = request(view.base + f"/api/state?t_s={t}")
        t_row = max(x for x in logged if x <= t + 1e-9)
        check(status == 200 and state["t_s"] == t_row, f"t_s={t}: the state of {t_row} ({state.get('t_s')})")
        rows = {r["id"]: r for r in truth if r["t_s"] == t_row}
        check(len(state["vessels"]) == len(rows), f"t={t_row}: {len(state['vessels'])} vessels, truth {len(rows)}")
        for v in state["vessels"]:
            r = rows[v["id"]]
            dn = math.radians(v["lat_deg"] - r["lat_deg"]) * R
            de = math.radians(v["lon_deg"] - r["lon_deg"]) * R * math.cos(math.radians(r["lat_deg"]))
            worst = max(worst, math.hypot(dn, de))
            check(abs(v["heading_deg"] - r["heading_deg"]) < 1e-3 and v["type"] == r["type"], f"{v['id']}: as truth")
            n += 1
    check(n > 10 and worst < 1.0, f"{n} replayed positions within 1 m of truth.csv (worst {worst:.4f} m)")
    status, body = request(view.base + "/api/vessels/web.0/helm", b'{"rudder_deg": 5}')
    check(status == 405 and "read-only" in str(body), f"an order to a replay: 405 ({status} {body})")
    status, body = request(view.base + "/api/events", json.dumps(wind).encode())
    check(status == 405, f"an event to a replay: 405 ({status})")
    view.stop()

incomplete = os.path.join(out, "incomplete")
shutil.copytree(web_out, incomplete)
s = json.load(open(os.path.join(incomplete, "summary.json")))
s["complete"] = False
s["error"] = "stopped by SIGINT"
json.dump(s, open(os.path.join(incomplete, "summary.json"), "w"))
r = subprocess.run([vwsim, "view", incomplete, "--web", "0"], capture_output=True, text=True, timeout=30)
check(r.returncode != 0 and "did not finish" in r.stderr, f"an incomplete run is refused: {r.stderr}")
partial = os.path.join(out, "partial")
shutil.copytree(web_out, partial)
shutil.move(os.path.join(partial, "truth.csv"), os.path.join(partial, "truth.csv.partial"))
r = subprocess.run([vwsim, "view", partial, "--web", "0"], capture_output=True, text=True, timeout=30)
check(r.returncode != 0 and "truth.csv.partial" in r.stderr, f"a .partial file is refused: {r.stderr}")

# The GPS failure in nmea.log: no RMC of the tugs while it lasts (stamped with the run's UTC).
if len(added) > 2:
    import datetime
    t0 = summary["real_time"]["start_utc_s"] + added[2]["t_s"]

    def stamp(line):
        return datetime.datetime.strptime(line.split()[0], "%Y-%m-%dT%H:%M:%S.%fZ").replace(
            tzinfo=datetime.timezone.utc).timestamp()
    stamps = [stamp(line) for line in open(os.path.join(web_out, "nmea.log")) if "RMC" in line]
    check(not [t for t in stamps if t0 + 0.5 < t < t0 + 19.5], "no RMC during the GPS failure")
    check(any(t < t0 for t in stamps) and any(t > t0 + 20.5 for t in stamps),
          f"RMC before and after the GPS failure ({len(stamps)} sentences)")

# The same refusal text from `vwsim run` for the event written into the scenario.
s = json.load(open(web_scenario))
s["events"] = [{"t_s": 10, **bad}]
json.dump(s, open(web_scenario, "w"), indent=1)
r = subprocess.run([vwsim, "run", web_scenario, "--out", os.path.join(out, "bad"), "--quiet"],
                   capture_output=True, text=True)
check(r.returncode != 0 and bad_answer.get("error", "?") in r.stderr,
      f"vwsim run prints the API's text '{bad_answer.get('error')}' ({r.stderr.strip()})")

print(f"{len(failures)} failed checks" if failures else "web instructor: all checks passed")
sys.exit(1 if failures else 0)
