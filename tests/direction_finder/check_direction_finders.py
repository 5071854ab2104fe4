#!/usr/bin/python3
"""End to end: VHF direction finders on a real run (real SUMO, the demo waterway, AIS on).

Reads the DF logs with its own parser (checksum, fields), takes the truth position of each sender
at the burst's time (truth.csv for ships, mapped to MMSIs through the AIS log decoded by libais;
the scenario for the base station and the aid) and checks every bearing against the WGS 84
geodesic bearing (Vincenty, written here) within 5 σ, the error statistics against the configured
bias and σ, that the DF with a range takes exactly the bursts within it, the scheduled voice calls,
the UDP datagrams on a real socket, the same bytes for the same seed, and bad input refused before
any output exists."""
import bisect
import json
import math
import os
import shutil
import socket
import subprocess
import sys
import threading

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_list import check, failures  # noqa: E402
from df_log import geodesic, parse_df_log, wrap180  # noqa: E402

vwsim, out, source = sys.argv[1:4]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
START_UTC = 1781078400.0  # the scenario's default start_utc, 2026-06-10T08:00:00Z
scenario_path = os.path.join(source, "tests/direction_finder/data/df_demo.json")
with open(scenario_path) as f:
    scenario = json.load(f)


def run(scenario_file, run_dir, expect=0):
    p = subprocess.run([vwsim, "run", scenario_file, "--out", run_dir, "--quiet"],
                       capture_output=True, text=True)
    check(p.returncode == expect, f"{scenario_file}: exit {p.returncode}, expected {expect}\n"
          f"{p.stdout}\n{p.stderr}")
    return p


# --- a UDP listener for north_df, on a port of our own ---
sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
sock.bind(("127.0.0.1", 0))
sock.settimeout(0.5)
port = sock.getsockname()[1]
datagrams = []
stop = threading.Event()


def listen():
    while not stop.is_set():
        try:
            datagrams.append(sock.recv(2048))
        except socket.timeout:
            pass


listener = threading.Thread(target=listen)
listener.start()
local = json.loads(json.dumps(scenario))
local["sumo"]["config"] = os.path.normpath(os.path.join(os.path.dirname(scenario_path), scenario["sumo"]["config"]))
local["direction_finders"][1]["udp"]["port"] = port
local_path = os.path.join(out, "df_demo.json")
with open(local_path, "w") as f:
    json.dump(local, f)
run_dir = os.path.join(out, "run")
run(local_path, run_dir)
stop.set()
listener.join()

south = parse_df_log(os.path.join(run_dir, "df_south_df.log"))
north = parse_df_log(os.path.join(run_dir, "df/north.log"))
with open(os.path.join(run_dir, "summary.json")) as f:
    summary = json.load(f)

# truth.csv: per vessel, rows (t_s, lat, lon) in time order.
truth = {}
with open(os.path.join(run_dir, "truth.csv")) as f:
    header = f.readline().strip().split(",")
    it, ii, ila, ilo = (header.index(k) for k in ("t_s", "id", "lat_deg", "lon_deg"))
    for line in f:
        c = line.strip().split(",")
        truth.setdefault(c[ii], []).append((float(c[it]), float(c[ila]), float(c[ilo])))


def truth_at(vessel, t_s):
    rows = truth[vessel]
    times = [r[0] for r in rows]
    k = bisect.bisect_right(times, t_s)
    if k == 0 or k == len(rows):
        return None
    (t0, a0, o0), (t1, a1, o1) = rows[k - 1], rows[k]
    w = (t_s - t0) / (t1 - t0)
    return a0 + w * (a1 - a0), o0 + w * (o1 - o0)


# MMSI → vessel: the first position report libais decodes, matched with the nearest truth.
p = subprocess.run(["/usr/bin/python3", os.path.join(source, "tests/ais/ais_libais_decode.py"),
                    os.path.join(run_dir, "ais_south.log")], capture_output=True, text=True)
check(p.returncode == 0, f"libais decode: {p.stderr}")
vessel_of = {}
for line in p.stdout.splitlines():
    m = json.loads(line)
    if m.get("id") not in (1, 2, 3, 18) or m["mmsi"] in vessel_of:
        continue
    t = m["c"] - START_UTC
    best = min(((abs(geodesic(m["y"], m["x"], *pos)[1]), v) for v in truth
                if (pos := truth_at(v, t)) is not None), default=(1e9, None))
    if best[0] < 50.0:
        vessel_of[m["mmsi"]] = best[1]
fixed = {2111001: (51.2050, 6.7150), 992111001: (51.2500, 6.7000)}
check(len(vessel_of) >= 2, f"MMSIs mapped to vessels: {vessel_of}")


def sender_at(mmsi, day_s):
    if mmsi in fixed:
        return fixed[mmsi]
    v = vessel_of.get(mmsi)
    return truth_at(v, day_s - 8 * 3600) if v else None


def errors(rows, station, bias, sigma, tolerance_sigmas=5.0):
    lat0, lon0 = station
    out_errors = []
    for r in rows:
        pos = sender_at(r["mmsi"], r["day_s"])
        if pos is None:
            continue
        az, _ = geodesic(lat0, lon0, *pos)
        e = wrap180(r["bearing"] - az)
        check(abs(e - bias) <= tolerance_sigmas * sigma,
              f"{r}: bearing {r['bearing']} vs geodesic {az:.2f} (bias {bias}, σ {sigma})")
        out_errors.append(e)
    return out_errors


# south_df: every burst of the run (all senders are well within 60 km).
ais_bursts = [r for r in south if r["channel"] in "AB"]
transmitted = summary["observers"]["ais"]["transmitted"]
check(len(ais_bursts) == transmitted, f"south_df took {len(ais_bursts)} AIS bearings, "
      f"the AIS system transmitted {transmitted}")
check(all(r["mmsi"] is not None and r["sigma"] == 1.5 and r["station"] == "south_df" for r in ais_bursts),
      "south_df reports MMSI and σ 1.5 on AIS bursts")
e = errors(ais_bursts, (51.2050, 6.7150), 0.5, 1.5)
check(len(e) >= 0.95 * len(ais_bursts), f"truth found for {len(e)} of {len(ais_bursts)} bursts")
mean = sum(e) / len(e)
sd = math.sqrt(sum((x - mean) ** 2 for x in e) / (len(e) - 1))
print(f"south_df: {len(e)} of {len(ais_bursts)} AIS bearings checked, mean error {mean:.3f}° (bias 0.5), sd {sd:.3f}° (σ 1.5)")
check(abs(mean - 0.5) < 4 * 1.5 / math.sqrt(len(e)) + 0.05, f"mean error {mean}")
check(abs(sd - 1.5) < 0.15 * 1.5, f"sd {sd}")
check(sorted(r["day_s"] for r in south) == [r["day_s"] for r in south], "south_df log in time order")

# north_df (range 8 km, no MMSI): exactly the bursts whose sender is within range, as south_df
# saw them; senders within 20 m of the limit are left out (sphere vs ellipsoid).
expected, borderline = 0, 0
for r in ais_bursts:
    pos = sender_at(r["mmsi"], r["day_s"])
    if pos is None:
        borderline += 1
        continue
    d = geodesic(51.3000, 6.6900, *pos)[1]
    if abs(d - 8000.0) < 20.0:
        borderline += 1
    elif d < 8000.0:
        expected += 1
north_ais = [r for r in north if r["channel"] in "AB"]
check(expected <= len(north_ais) <= expected + borderline and 0 < len(north_ais) < len(ais_bursts),
      f"north_df: {len(north_ais)} bearings, expected {expected} (+{borderline} borderline) of "
      f"{len(ais_bursts)}")
check(all(r["mmsi"] is None for r in north), "north_df reports no MMSI")
check(summary["observers"]["direction_finders"]["stations"]["north_df"]["bearings"] == len(north),
      "summary counts north_df's bearings")
print(f"north_df: {len(north_ais)} AIS bearings within 8 km (expected {expected}, {borderline} borderline)")

# Voice calls: the two scheduled ones at 08:01:00.50 and 08:03:20 from the own ship, and drawn
# calls that each point at some vessel.
voice = [r for r in south if r["channel"] == "V"]
own = "start_U_D_inland_motor_cargo.0"
for t_s in (60.5, 200.0):
    hits = [r for r in voice if abs(r["day_s"] - (8 * 3600 + t_s)) < 0.006]
    check(len(hits) == 1, f"one voice bearing at t = {t_s} s, got {hits}")
    pos = truth_at(own, t_s)
    if hits and pos:
        az, _ = geodesic(51.2050, 6.7150, *pos)
        check(abs(wrap180(hits[0]["bearing"] - az) - 0.5) <= 6.0, f"voice call at {t_s}: {hits[0]} vs {az}")
drawn = len(voice) - 2
df_metrics = summary["observers"]["direction_finders"]
check(df_metrics["voice_calls"] == len(voice) and drawn > 0, f"voice calls {len(voice)}, {df_metrics}")
for r in voice:
    t = r["day_s"] - 8 * 3600
    bearings = [geodesic(51.2050, 6.7150, *pos)[0] for v in truth if (pos := truth_at(v, t))]
    check(any(abs(wrap180(r["bearing"] - b) - 0.5) <= 6.0 for b in bearings),
          f"voice bearing {r} points at no vessel")
# Drawn calls: a Poisson count; the mean is the vessel-steps of the run (truth has one row per
# vessel and step) times 20 per hour.
vessel_steps = sum(len(rows) for rows in truth.values())
expected_drawn = vessel_steps * 20.0 / 3600.0
check(abs(drawn - expected_drawn) <= 4 * math.sqrt(expected_drawn),
      f"drawn voice calls {drawn}, expected {expected_drawn:.1f} ± {4 * math.sqrt(expected_drawn):.1f}")
print(f"voice calls: 2 scheduled, {drawn} drawn at 20 per vessel-hour (mean {expected_drawn:.1f})")

# UDP: one datagram per north_df sentence, the log's sentences byte for byte.
with open(os.path.join(run_dir, "df/north.log"), "rb") as f:
    logged = [line.split(b" ", 1)[1].rstrip(b"\n") + b"\r\n" for line in f]  # CR LF on the wire
check(datagrams == logged, f"UDP: {len(datagrams)} datagrams, log {len(logged)} sentences")

# pynmea2 reads the sentence as a proprietary one.
import pynmea2  # noqa: E402
msg = pynmea2.parse(logged[0].decode().strip())
check(getattr(msg, "manufacturer", None) == "VWD", f"pynmea2: {msg!r}")

# Determinism: the same seed gives the same bytes; another seed other bearings.
again = os.path.join(out, "again")
local["direction_finders"][1]["udp"] = False
with open(local_path, "w") as f:
    json.dump(local, f)
run(local_path, again)
for name in ("df_south_df.log", "df/north.log"):
    with open(os.path.join(run_dir, name), "rb") as a, open(os.path.join(again, name), "rb") as b:
        check(a.read() == b.read(), f"{name}: two runs with the same seed differ")
local["seed"] = 8
with open(local_path, "w") as f:
    json.dump(local, f)
other = os.path.join(out, "other_seed")
run(local_path, other)
with open(os.path.join(run_dir, "df_south_df.log"), "rb") as a, \
        open(os.path.join(other, "df_south_df.log"), "rb") as b:
    check(a.read() != b.read(), "another seed gives other bearings")

# Bad input: refused with the JSON path, before any output exists.
for path, change, words in [
        ("/direction_finders/0/sigma_deg", lambda s: s["direction_finders"][0].update(sigma_deg=45), "30"),
        ("/direction_finders/1/id", lambda s: s["direction_finders"][1].update(id="south_df"), "twice"),
        ("/direction_finders/0/id", lambda s: s["direction_finders"][0].update(id="a,b"), "character"),
        ("/voice_calls/scheduled/0/vessel", lambda s: s["voice_calls"]["scheduled"][0].pop("vessel"), "missing"),
        ("/voice_calls/scheduled/1/vessel", lambda s: s["voice_calls"]["scheduled"][1].update(vessel="nobody"),
         "never produces"),
        ("/direction_finders/0/log_file", lambda s: s["direction_finders"][0].update(log_file="../x.log"), "climbs")]:
    bad = json.loads(json.dumps(local))
    change(bad)
    bad_path = os.path.join(out, "bad.json")
    with open(bad_path, "w") as f:
        json.dump(bad, f)
    bad_dir = os.path.join(out, "bad_run")
    shutil.rmtree(bad_dir, ignore_errors=True)
    p = run(bad_path, bad_dir, expect=1)
    check(path in p.stderr and words in p.stderr, f"{path}: error names it: {p.stderr!r}")
    check(not os.path.exists(bad_dir) or not os.listdir(bad_dir), f"{path}: outputs exist: "
          f"{os.listdir(bad_dir) if os.path.exists(bad_dir) else ''}")

if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
print("direction finders: all checks passed")
