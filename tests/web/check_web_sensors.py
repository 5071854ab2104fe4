#!/usr/bin/python3
"""The web station's sensor endpoints end to end (docs/web-station.md): `vwsim run --web 0` on
the Chesapeake radar scenario with an AIS shore station (web_sensors_run.py), paced 4x.
- GET /api/ais lists the station; /api/ais?station=NAME answers without a token, and with a
  wrong one (read-only, as /api/state); an unknown station is HTTP 404;
- every target's last report is one the station's log holds (vessels, a base station, an aid) (decoded here by libais,
  python3-ais: same MMSI, same position, same second), and the truth at the report's time has
  the vessel within the AIS quantisation and one step's run of it; age_s is the state's UTC
  minus the report's, it grows between reports; nothing is lost while the vessels report;
- GET /api/radar lists both radars (the video one with video, the model one without);
  /api/radar/ID's revolution grows by one per rotation period; video.png is a PNG of
  image_px x image_px pixels whose revolution is the one announced; the model radar has no
  video (404) but tracks;
- the video radar's confirmed tracks are near vessels of the truth;
- summary.json "web" "sensors" counts the AIS messages and the revolutions.
usage: check_web_sensors.py VWSIM OUT_DIR SOURCE_DIR
"""
import json
import math
import os
import shutil
import struct
import subprocess
import sys
import time
import urllib.error
import urllib.request

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from check_list import check, failures  # noqa: E402
from web_run import WebRun, truth_rows  # noqa: E402
from ground_track import moved_along_ground_track  # noqa: E402
from web_sensors_run import AID_MMSI, AIS_STATION, BASE_STATION_MMSI, write_sensor_scenario  # noqa: E402

vwsim, out, source = sys.argv[1:4]
source = os.path.abspath(source)
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
DURATION_S = 60
run_out = os.path.join(out, "run")
run = WebRun(vwsim, write_sensor_scenario(source, os.path.join(out, "sensors.json"), DURATION_S),
             run_out, 4)
R = 6371008.8


def metres(lat1, lon1, lat2, lon2):
    dn = math.radians(lat2 - lat1) * R
    de = math.radians(lon2 - lon1) * R * math.cos(math.radians(lat1))
    return math.hypot(dn, de)


def get_bytes(path):
    with urllib.request.urlopen(run.base + path, timeout=10) as r:
        return r.status, dict(r.headers), r.read()


# The sensors are connected once the run loop is built (after the URL is printed).
run.wait_for(lambda st: st["t_s"] >= 1)
status, stations = run.get("/api/ais")
check(status == 200 and [s["name"] for s in stations.get("stations", [])] == [AIS_STATION],
      f"GET /api/ais lists the station: {status} {stations}")
status, body = run.get("/api/ais?station=nowhere")
check(status == 404 and "nowhere" in str(body), f"an unknown station: 404 ({status} {body})")

# Samples of the station's picture, each with the state's UTC it is aged against.
samples = []
radar_samples = []
deadline = time.monotonic() + 120
while time.monotonic() < deadline and (len(samples) < 12 or len(radar_samples) < 8):
    status, state = run.get("/api/state")
    if status == 200:
        start_utc = state["utc_s"] - state["t_s"]
    s1, ais_now = run.get(f"/api/ais?station={AIS_STATION}")
    if s1 == 200 and ais_now["targets"]:
        samples.append(ais_now)
    s2, radar_now = run.get("/api/radar/western_shore")
    if s2 == 200 and radar_now["revolution"] >= 0:
        radar_samples.append((time.monotonic(), radar_now))
    time.sleep(1.0)
check(len(samples) >= 12, f"{len(samples)} AIS pictures with targets")
check(len(radar_samples) >= 8, f"{len(radar_samples)} radar answers with a complete revolution")

status, body = run.get(f"/api/ais?station={AIS_STATION}&token=wrong")
check(status == 200 and "targets" in body, f"read-only: a wrong token changes nothing ({status})")
status, body = run.get(f"/api/ais?station={AIS_STATION}", {"Authorization": "Bearer " + "0" * 32})
check(status == 200, f"read-only: a wrong bearer token changes nothing ({status})")

status, radars = run.get("/api/radar")
by_id = {r["id"]: r for r in radars.get("radars", [])}
check(set(by_id) == {"western_shore", "kent_island"}, f"GET /api/radar lists both radars: {radars}")
check(by_id.get("western_shore", {}).get("video") is True, "western_shore has video")
check(by_id.get("kent_island", {}).get("video") is False, "kent_island (model mode) has none")

# The PNG of the announced revolution.
s, announced = run.get("/api/radar/western_shore")
status, headers, png = get_bytes("/api/radar/western_shore/video.png")
check(status == 200 and headers.get("Content-Type") == "image/png" and png[:8] == b"\x89PNG\r\n\x1a\n",
      f"video.png is a PNG ({status} {headers.get('Content-Type')})")
width, height = struct.unpack(">II", png[16:24])
check(width == height == announced["image_px"], f"{width}x{height} pixels, image_px {announced['image_px']}")
check(int(headers.get("X-Revolution", -1)) >= announced["revolution"],
      f"the PNG's revolution {headers.get('X-Revolution')} is the announced {announced['revolution']} or newer")
s, model = run.get("/api/radar/kent_island")
try:
    status = get_bytes("/api/radar/kent_island/video.png")[0]
except urllib.error.HTTPError as e:
    status = e.code
check(status == 404, f"the model-mode radar has no video: {status}")
s, missing = run.get("/api/radar/nothing")
check(s == 404, f"an unknown radar: 404 ({s})")

code, stdout, stderr = run.finish()
check(code == 0, f"the web run ends normally (exit {code}): {stderr[-2000:]}")

# What the station's log holds, decoded by libais.
p = subprocess.run(["/usr/bin/python3", os.path.join(source, "tests/ais/ais_libais_decode.py"),
                    os.path.join(run_out, "ais_annapolis.log")], capture_output=True, text=True)
check(p.returncode == 0, f"libais decodes the station's log: {p.stderr}")
logged = {}
for line in p.stdout.splitlines():
    m = json.loads(line)
    if m.get("id") in (1, 2, 3, 4, 18, 19, 21):
        logged.setdefault(m["mmsi"], []).append(m)

truth = truth_rows(os.path.join(run_out, "truth.csv"))
truth_by = {(r["t_s"], r["id"]): r for r in truth}
summary = json.load(open(os.path.join(run_out, "summary.json")))

compared = 0
for sample in samples:
    for t in sample["targets"]:
        check(abs(t["age_s"] - max(0.0, sample["utc_s"] - t["report_utc_s"])) < 1e-6,
              f"{t['mmsi']}: age is the state's UTC minus the report's")
        same = [m for m in logged.get(t["mmsi"], [])
                if m["c"] == math.floor(t["report_utc_s"]) and abs(m["y"] - t["lat_deg"]) < 1e-6
                and abs(m["x"] - t["lon_deg"]) < 1e-6]
        check(same, f"{t['mmsi']} at {t['report_utc_s']}: the report is in the station's log")
        kind = {4: "base_station", 21: "aid"}.get(same[0]["id"], "vessel") if same else None
        check(t["kind"] == kind, f"{t['mmsi']}: kind {t['kind']}, its message says {kind}")
        if t["kind"] == "vessel":
            check(t["vessel_id"] != "" and not t["lost"], f"{t['mmsi']}: a vessel's, not lost: {t}")
        compared += 1
# The base station reports every 10 s; the aid every 3 min in fixed slots of the UTC frame, so
# a real-time run (its start is the wall clock's) hears it in this minute only sometimes.
fixed = {t["mmsi"]: t for t in samples[-1]["targets"] if t["kind"] != "vessel"}
check(fixed.get(BASE_STATION_MMSI, {}).get("kind") == "base_station",
      f"the base station (type 4) is in the picture: {fixed}")
aid_heard = any(m["c"] <= samples[-1]["utc_s"] for m in logged.get(AID_MMSI, []))
if aid_heard:
    check(fixed.get(AID_MMSI, {}).get("kind") == "aid" and
          fixed.get(AID_MMSI, {}).get("name") == "WEB TEST BUOY" and
          fixed.get(AID_MMSI, {}).get("aid_type") == 24,
          f"the aid (type 21) the log has is in the picture: {fixed}")
print(f"check_web_sensors: the aid {'was' if aid_heard else 'was not'} heard in the run")
check(compared >= 20, f"{compared} targets compared with the log")

# Positions against the truth: a report received at report_utc_s (its slot) carries the fix of
# the slot's whole UTC second (or the second before, for a report deferred past its step): the
# truth of the step it was composed in moved along its ground track to that second (the run
# starts at a fraction of a second; tests/ground_track.py); within the field's 1/10000 minute.
near = 0
for sample in samples[-4:]:
    for t in sample["targets"]:
        if t["kind"] != "vessel":
            continue
        errors = []
        for fix_utc in (math.floor(t["report_utc_s"]), math.floor(t["report_utc_s"]) - 1):
            fix_t = fix_utc - start_utc
            for step_t in (float(math.floor(fix_t)), float(math.floor(fix_t)) + 1.0):
                r = truth_by.get((step_t, t["vessel_id"]))
                if r and abs(fix_t - step_t) < 1.0:
                    fix = moved_along_ground_track(r["lat_deg"], r["lon_deg"], r["sog_mps"], r["cog_deg"],
                                                   fix_t - step_t)
                    errors.append(metres(*fix, t["lat_deg"], t["lon_deg"]))
        check(errors, f"{t['vessel_id']} is in truth.csv within a second of {t['report_utc_s']}")
        if not errors:
            continue
        check(min(errors) < 0.3, f"{t['mmsi']} ({t['vessel_id']}) received at {t['report_utc_s']:.3f}: "
              f"{min(errors):.2f} m from the truth at its fix")
        near += 1
check(near >= 5, f"{near} AIS positions compared with the truth")

# Age grows between reports: the same report seen twice is older the second time.
grew = 0
for a, b in zip(samples, samples[1:]):
    old = {t["mmsi"]: t for t in a["targets"]}
    for t in b["targets"]:
        o = old.get(t["mmsi"])
        if o and o["report_utc_s"] == t["report_utc_s"] and b["utc_s"] > a["utc_s"]:
            check(t["age_s"] > o["age_s"], f"{t['mmsi']}: age {o['age_s']} then {t['age_s']}")
            grew += 1
        if o:
            check(t["report_utc_s"] >= o["report_utc_s"], f"{t['mmsi']}: reports do not go back")
check(grew >= 1, f"{grew} targets seen ageing between two pictures")

# Revolutions: one per rotation period (2.5 s) of simulated time.
revs = [r["revolution"] for _, r in radar_samples]
check(all(b >= a for a, b in zip(revs, revs[1:])) and revs[-1] > revs[0],
      f"revolutions go on: {revs}")
first, last = radar_samples[0][1], radar_samples[-1][1]
if last["t_s"] > first["t_s"]:
    rate = (last["revolution"] - first["revolution"]) / (last["t_s"] - first["t_s"])
    check(abs(rate - 1 / 2.5) < 0.05, f"{rate:.3f} revolutions per simulated second (1/2.5)")
check(abs(first["max_range_m"] - 10000) < 1e-6 and abs(first["lat_deg"] - 38.98752) < 1e-4,
      f"the radar's place and range: {first['lat_deg']} {first['lon_deg']} {first['max_range_m']}")

# Vessels of the truth within the video radar's range are tracked: a confirmed track within
# 150 m of each of most of them (the scenario's rain, sea clutter and interference make false
# tracks too: those are not counted here).
final = radar_samples[-1][1]
confirmed = [t for t in final["tracks"] if t["confirmed"]]
rows = [r for r in truth if abs(r["t_s"] - math.floor(final["t_s"])) < 1e-6]
in_range = [r for r in rows if 300 < metres(first["lat_deg"], first["lon_deg"], r["lat_deg"], r["lon_deg"]) < 9000]
tracked = [r["id"] for r in in_range
           if any(metres(r["lat_deg"], r["lon_deg"], t["lat_deg"], t["lon_deg"]) < 150 for t in confirmed)]
check(len(in_range) >= 2 and len(tracked) >= len(in_range) - 1,
      f"vessels in range tracked: {tracked} of {[r['id'] for r in in_range]}")
check(model and len(model["tracks"]) >= 1, f"the model-mode radar has tracks: {model and len(model['tracks'])}")

web = summary.get("web", {}).get("sensors", {})
check(web.get("ais_messages", 0) >= compared / 4, f"summary.json web.sensors: {web}")
check(web.get("radar_revolutions", 0) >= 20, f"revolutions completed counted: {web}")
check(web.get("radar_revolutions_drawn", 0) >= 1, f"revolutions drawn counted: {web}")

print(f"{len(failures)} failed checks" if failures else "web sensors: all checks passed")
sys.exit(1 if failures else 0)
