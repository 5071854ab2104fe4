#!/usr/bin/python3
"""End to end: `vwsim score` on a real run (real SUMO, the Chesapeake chart net).

The run's own truth.csv scored as tracks is perfect; copies a script perturbs score as their
perturbation says (a 40 m offset gives positional accuracy 40 m, every track duplicated gives
ambiguity 2, half the vessels dropped gives their share of completeness, random false tracks
give spuriousness N_false / (N_false + N_true), swapped track numbers count as changes). The
same truth written as NMEA TLL/TTM (every sentence parsed by pynmea2) and as ASTERIX CAT010 and
CAT062 pcaps (decoded by tshark, no malformed field, values agree) scores perfect within the
formats' resolution; a truncated pcap is scored up to the break and says so; bad input gives
errors naming the file.
usage: check_score.py VWSIM OUT_DIR SOURCE_DIR
"""
import csv
import json
import math
import os
import random
import shutil
import struct
import subprocess
import sys

vwsim, out, source = sys.argv[1:4]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
failures = []
R = 6371008.8  # the scorer's local plane (src/score/local_plane.cpp)
START_UTC = 1781078400.0  # the scenario's default start_utc, 2026-06-10T08:00:00Z


def check(cond, msg):
    if not cond:
        failures.append(msg)
        print("FAIL:", msg)


def run(args, expect=0):
    p = subprocess.run([vwsim] + args, capture_output=True, text=True)
    if p.returncode != expect:
        failures.append(f"{args}: exit {p.returncode}, expected {expect}\n{p.stdout}\n{p.stderr}")
        print("FAIL:", failures[-1])
    return p


def score(name, tracks, *extra):
    d = os.path.join(out, name)
    # Plots only for the first scoring: gnuplot is the slow part and is checked once.
    plots = [] if name == "truth" else ["--no-plots"]
    run(["score", run_dir, "--tracks", *tracks, "--out", d, *plots, *extra])
    with open(os.path.join(d, "score.json")) as f:
        return json.load(f)


def near(a, b, tol, what):
    check(a is not None and abs(a - b) <= tol, f"{what}: {a}, expected {b} ± {tol}")


run_dir = os.path.join(out, "run")
run(["run", os.path.join(source, "tests/score/data/score_run.json"), "--out", run_dir, "--quiet"])
with open(os.path.join(run_dir, "truth.csv")) as f:
    truth = list(csv.DictReader(f))
fields = list(truth[0].keys())
vessels = sorted({r["id"] for r in truth})
check(len(vessels) >= 5, f"only {len(vessels)} vessels in the run")


def write_csv(name, rows):
    path = os.path.join(out, name)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)
    return path


# 1. The truth itself: perfect.
s = score("truth", [os.path.join(run_dir, "truth.csv")])
siap = s["siap"]
check(siap["completeness"] == 1.0, f"truth: completeness {siap['completeness']}")
check(siap["ambiguity"] == 1.0, f"truth: ambiguity {siap['ambiguity']}")
check(siap["spuriousness"] == 0.0, f"truth: spuriousness {siap['spuriousness']}")
near(siap["positional_accuracy_m"], 0.0, 1e-9, "truth: positional accuracy")
near(siap["velocity_accuracy_mps"], 0.0, 1e-9, "truth: velocity accuracy")
check(siap["track_number_changes"] == 0, "truth: track number changes")
check(siap["longest_track_segment"] == 1.0, "truth: longest segment")
near(s["gospa"]["mean_m"], 0.0, 1e-9, "truth: GOSPA")
near(s["ospa"]["mean_m"], 0.0, 1e-9, "truth: OSPA")
check(siap["counts"]["truth_steps"] == len(truth), "truth: every truth row is a truth step")
check(s["partial"] is False, "truth: partial")
types = {r["type"] for r in truth}
check(set(s["by_type"]) == types, f"by_type {set(s['by_type'])} != {types}")
for png in ["score_over_time.png", "gospa_ospa.png", "position_error.png"]:
    path = os.path.join(out, "truth", png)
    check(os.path.exists(path) and open(path, "rb").read(8) == b"\x89PNG\r\n\x1a\n", f"{png} missing")
with open(os.path.join(out, "truth", "score_over_time.csv")) as f:
    over_time = list(csv.DictReader(f))
check(len(over_time) == s["time"]["steps"], "score_over_time.csv has a row per step")
# Same inputs, same score, byte for byte.
first = open(os.path.join(out, "truth", "score.json"), "rb").read()
run(["score", run_dir, "--tracks", os.path.join(run_dir, "truth.csv"), "--out", os.path.join(out, "truth"), "--no-plots"])
check(open(os.path.join(out, "truth", "score.json"), "rb").read() == first, "score.json differs between two scorings")

# 2. Offset 40 m north (in the scorer's plane: 40 m exactly).
offset = [dict(r, lat_deg="%.10f" % (float(r["lat_deg"]) + 40.0 / (R * math.pi / 180.0))) for r in truth]
s = score("offset", [write_csv("offset.csv", offset)])
near(s["siap"]["positional_accuracy_m"], 40.0, 0.01, "offset: positional accuracy")
check(s["siap"]["completeness"] == 1.0, "offset: completeness")

# 3. Every track duplicated (the copy with its own id).
dup = truth + [dict(r, id=r["id"] + "_copy") for r in truth]
s = score("duplicated", [write_csv("duplicated.csv", dup)])
check(s["siap"]["ambiguity"] == 2.0, f"duplicated: ambiguity {s['siap']['ambiguity']}")
check(s["siap"]["spuriousness"] == 0.0, "duplicated: spuriousness")

# 4. Half the vessels dropped: completeness = their share of truth rows.
kept = set(vessels[::2])
half = [r for r in truth if r["id"] in kept]
s = score("half", [write_csv("half.csv", half)])
near(s["siap"]["completeness"], len(half) / len(truth), 1e-12, "half: completeness")
check(s["siap"]["latency_s"]["never_tracked"] == len(vessels) - len(kept), "half: never tracked")

# 5. Random false tracks 20 km south of everything, one report each at a truth time.
rng = random.Random(5)
times = sorted({r["t_s"] for r in truth})
false_rows = []
for k in range(300):
    false_rows.append(dict(truth[0], t_s=rng.choice(times), id=f"false{k}",
                           lat_deg="%.8f" % (float(truth[0]["lat_deg"]) - 0.2 - rng.random() * 0.05),
                           lon_deg="%.8f" % (float(truth[0]["lon_deg"]) + rng.random() * 0.05)))
s = score("false", [write_csv("false.csv", truth + false_rows)])
near(s["siap"]["spuriousness"], len(false_rows) / (len(false_rows) + len(truth)), 1e-12, "false: spuriousness")

# 6. Two vessels' track numbers swapped halfway (both present then): two changes.
both = [t for t in times if sum(1 for r in truth if r["t_s"] == t and r["id"] in vessels[:2]) == 2]
mid = both[len(both) // 2]
swap = {vessels[0]: vessels[1], vessels[1]: vessels[0]}
swapped = [dict(r, id=swap.get(r["id"], r["id"])) if float(r["t_s"]) >= float(mid) else r for r in truth]
s = score("swapped", [write_csv("swapped.csv", swapped)])
check(s["siap"]["track_number_changes"] == 2, f"swapped: {s['siap']['track_number_changes']} changes")
check(s["gospa"]["switches_sum"] == 2, f"swapped: GOSPA switches {s['gospa']['switches_sum']}")


# 7. NMEA TLL (+TTM for speed and course) with our log's time stamp; pynmea2 must parse them.
def nmea(body):
    c = 0
    for ch in body:
        c ^= ord(ch)
    return "$%s*%02X" % (body, c)


def ddmm(value, lon):
    a = abs(value)
    d = int(a)
    m = (a - d) * 60
    return ("%03d%08.5f" if lon else "%02d%08.5f") % (d, m), ("E" if value >= 0 else "W") if lon else ("N" if value >= 0 else "S")


def iso(t):
    import datetime
    return datetime.datetime.fromtimestamp(START_UTC + t, datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%S.%f")[:-3] + "Z"


number = {v: k + 1 for k, v in enumerate(vessels)}
lines = []
for r in truth:
    t = float(r["t_s"])
    hhmmss = iso(t)[11:22].replace(":", "")
    lat, ns = ddmm(float(r["lat_deg"]), False)
    lon, ew = ddmm(float(r["lon_deg"]), True)
    n = "%02d" % number[r["id"]]
    lines.append(iso(t) + " " + nmea(f"RATLL,{n},{lat},{ns},{lon},{ew},{r['id'][:10]},{hhmmss},T,"))
    kn = float(r["sog_mps"]) * 3600 / 1852
    lines.append(iso(t) + " " + nmea(f"RATTM,{n},,,T,{kn:.2f},{float(r['cog_deg']):.1f},T,,,N,{r['id'][:10]},T,,{hhmmss},A"))
nmea_path = os.path.join(out, "arpa.log")
open(nmea_path, "w").write("\r\n".join(lines) + "\r\n")
try:
    import pynmea2
    for line in lines:
        pynmea2.parse(line.split(" ", 1)[1], check=True)
except ImportError:
    print("note: pynmea2 not installed, the TLL/TTM sentences are not cross-checked")
s = score("nmea", [nmea_path])
check(s["siap"]["completeness"] == 1.0, f"nmea: completeness {s['siap']['completeness']}")
near(s["siap"]["positional_accuracy_m"], 0.0, 0.02, "nmea: positional accuracy (1e-5 minute)")
near(s["siap"]["velocity_accuracy_mps"], 0.0, 0.1, "nmea: velocity accuracy (0.01 kn, 0.1°)")
check(s["siap"]["spuriousness"] == 0.0, "nmea: spuriousness")


# 8. ASTERIX CAT010 and CAT062 pcaps of the truth; tshark decodes them.
def pcap(path, blocks):
    with open(path, "wb") as f:
        f.write(struct.pack("<IHHiIII", 0xA1B2C3D4, 2, 4, 0, 0, 65535, 1))
        for t, payload in blocks:
            udp = struct.pack(">HHHH", 8600, 8600, 8 + len(payload), 0) + payload
            ip = struct.pack(">BBHHHBBH4s4s", 0x45, 0, 20 + len(udp), 0, 0, 64, 17, 0, bytes([127, 0, 0, 1]), bytes([127, 0, 0, 1]))
            frame = b"\0" * 12 + b"\x08\x00" + ip + udp
            sec = int(START_UTC + t)
            usec = int(round((START_UTC + t - sec) * 1e6))
            f.write(struct.pack("<IIII", sec, usec, len(frame), len(frame)) + frame)


def velocity(r):
    sog, cog = float(r["sog_mps"]), math.radians(float(r["cog_deg"]))
    return sog * math.sin(cog), sog * math.cos(cog)


def cat010(r):
    tod = round((START_UTC + float(r["t_s"])) % 86400 * 128)
    vx, vy = velocity(r)
    rec = bytes([0xF9, 0x60]) + struct.pack(">BBBB", 1, 1, 1, 0) + tod.to_bytes(3, "big")
    rec += struct.pack(">ii", round(float(r["lat_deg"]) / 180 * 2**31), round(float(r["lon_deg"]) / 180 * 2**31))
    rec += struct.pack(">hhH", round(vx * 16), round(vy * 16), number[r["id"]])
    return rec


def cat062(r):
    tod = round((START_UTC + float(r["t_s"])) % 86400 * 128)
    vx, vy = velocity(r)
    rec = bytes([0x9B, 0x0C]) + struct.pack(">BB", 2, 3) + tod.to_bytes(3, "big")
    rec += struct.pack(">ii", round(float(r["lat_deg"]) / 180 * 2**25), round(float(r["lon_deg"]) / 180 * 2**25))
    rec += struct.pack(">hhHB", round(vx * 4), round(vy * 4), number[r["id"]], 0)
    return rec


def blocks(cat, make):
    by_time = {}
    for r in truth:
        by_time.setdefault(float(r["t_s"]), []).append(make(r))
    outb = []
    for t in sorted(by_time):
        recs = b"".join(by_time[t])
        outb.append((t, bytes([cat]) + struct.pack(">H", 3 + len(recs)) + recs))
    return outb


have_tshark = shutil.which("tshark") is not None
for cat, make, tol in [(10, cat010, 0.02), (62, cat062, 0.6)]:
    path = os.path.join(out, f"cat{cat:03d}.pcap")
    pcap(path, blocks(cat, make))
    if have_tshark:
        tn = f"asterix.{cat:03d}_161_TRK" if cat == 10 else "asterix.062_040_VALUE"
        lat = f"asterix.{cat:03d}_041_LAT" if cat == 10 else "asterix.062_105_LAT"
        p = subprocess.run(["tshark", "-r", path, "-d", "udp.port==8600,asterix", "-T", "fields", "-e", tn, "-e", lat,
                            "-Y", "_ws.malformed || _ws.expert.severity >= warning"], capture_output=True, text=True)
        check(p.returncode == 0 and p.stdout.strip() == "", f"cat{cat}: tshark finds malformed packets: {p.stdout[:300]} {p.stderr[:300]}")
        p = subprocess.run(["tshark", "-r", path, "-d", "udp.port==8600,asterix", "-T", "fields", "-E", "occurrence=a",
                            "-E", "aggregator=;", "-e", tn, "-e", lat], capture_output=True, text=True)
        decoded = []
        for line in p.stdout.splitlines():
            if not line.strip():
                continue
            tns, lats = line.split("\t")
            decoded += list(zip(tns.split(";"), lats.split(";")))
        check(len(decoded) == len(truth), f"cat{cat}: tshark decoded {len(decoded)} records of {len(truth)}")
        by_number = {}
        for r in truth:
            by_number.setdefault(str(number[r["id"]]), []).append(float(r["lat_deg"]))
        for tnum, la in decoded[:50]:
            check(any(abs(float(la) - x) < 1e-5 for x in by_number.get(str(int(tnum, 0)), [])), f"cat{cat}: tshark track {tnum} lat {la} not in the truth")
    s = score(f"cat{cat}", [path])
    check(s["siap"]["completeness"] == 1.0, f"cat{cat}: completeness {s['siap']['completeness']}")
    near(s["siap"]["positional_accuracy_m"], 0.0, tol, f"cat{cat}: positional accuracy (format resolution)")
    near(s["siap"]["velocity_accuracy_mps"], 0.0, 0.2, f"cat{cat}: velocity accuracy")
    check(s["tracks"][0]["format"] == "pcap", f"cat{cat}: format")

# 9. A truncated pcap: scored up to the break, and the score says so.
data = open(os.path.join(out, "cat010.pcap"), "rb").read()
cut = os.path.join(out, "cut.pcap")
open(cut, "wb").write(data[: len(data) * 2 // 3])
s = score("cut", [cut])
check(s["partial"] is True and s["partial_where"] and "cut.pcap" in s["partial_where"][0] and "byte" in s["partial_where"][0],
      f"cut: partial {s['partial']} {s['partial_where']}")
check(0.4 < s["siap"]["completeness"] < 0.9, f"cut: completeness {s['siap']['completeness']}")

# 10. Coverage of the radar scenario's sites (10 km circles): fewer truths count.
s_all = score("cov_all", [os.path.join(run_dir, "truth.csv")], "--coverage", "all")
s_radar = score("cov_radar", [os.path.join(run_dir, "truth.csv")], "--scenario",
                os.path.join(source, "scenarios/radar_chesapeake.json"))
check(s_radar["coverage"]["rule"] == "radar" and len(s_radar["coverage"]["circles"]) == 3, f"coverage: {s_radar['coverage']}")
check(0 < s_radar["siap"]["counts"]["truth_steps"] <= s_all["siap"]["counts"]["truth_steps"], "coverage: truth steps")
check(s_radar["siap"]["completeness"] == 1.0, "coverage: completeness")

# 10b. Coverage of chosen sensors. radar:ID is that site's viewshed: within its circle, never
# more truth-steps than the circle; a site far from every vessel covers nothing and says so.
s_ws = score("cov_ws", [os.path.join(run_dir, "truth.csv")], "--scenario",
             os.path.join(source, "scenarios/radar_chesapeake.json"), "--coverage", "radar:western_shore")
check(s_ws["coverage"]["rule"] == "radar:western_shore", f"coverage rule: {s_ws['coverage']['rule']}")
check(0 < s_ws["siap"]["counts"]["truth_steps"] <= s_radar["siap"]["counts"]["truth_steps"],
      f"viewshed: {s_ws['siap']['counts']['truth_steps']} truth steps, circles {s_radar['siap']['counts']['truth_steps']}")
check(s_ws["siap"]["completeness"] == 1.0 and "by_type" in s_ws and len(s_ws["by_type"]) > 0, "viewshed: by_type table")
far = json.load(open(os.path.join(source, "scenarios/radar_chesapeake.json")))
base = os.path.join(source, "scenarios")
far["sumo"]["net"] = os.path.normpath(os.path.join(base, far["sumo"]["net"]))
far["sumo"]["routes"] = [os.path.normpath(os.path.join(base, r)) for r in far["sumo"]["routes"]]
far["radar"]["world"] = os.path.normpath(os.path.join(base, far["radar"]["world"]))
far["radar"]["sites"][1]["lat_deg"] = 38.5  # Kent Island moved 50 km south: no vessel in range
far_path = os.path.join(out, "far_site.json")
json.dump(far, open(far_path, "w"))
p = run(["score", run_dir, "--tracks", os.path.join(run_dir, "truth.csv"), "--scenario", far_path,
         "--coverage", "radar:western_shore,radar:kent_island", "--out", os.path.join(out, "far"), "--no-plots"])
check("radar:kent_island covers no truth" in p.stderr, f"far site: no warning: {p.stderr}")
p = run(["score", run_dir, "--tracks", os.path.join(run_dir, "truth.csv"), "--scenario", far_path,
         "--coverage", "radar:nowhere", "--out", os.path.join(out, "nowhere"), "--no-plots"], expect=1)
check("radar:nowhere" in p.stderr and "far_site.json" in p.stderr, f"unknown radar: {p.stderr}")
check(not os.path.exists(os.path.join(out, "nowhere", "score.json")), "unknown radar: a score.json was written")

# 10c. ais:STATION is what the station received in the run: a copy of the run with a shore
# station (6.5 km range, some vessels in it, some not); its log decoded by python3-ais gives, per truth step, whether a message
# from that vessel came within the last 30 s: the scorer must count exactly those truth-steps.
ais_case = json.load(open(os.path.join(source, "tests/score/data/score_run.json")))
sbase = os.path.join(source, "tests/score/data")
ais_case["sumo"]["net"] = os.path.normpath(os.path.join(sbase, ais_case["sumo"]["net"]))
ais_case["sumo"]["routes"] = [os.path.normpath(os.path.join(sbase, r)) for r in ais_case["sumo"]["routes"]]
ais_case["ais"] = {}  # every vessel gets a transponder
ais_case["shore_stations"] = {"annapolis": {
    "position": {"lat_deg": 38.96, "lon_deg": -76.40}, "antenna_height_m": 20,
    "ais": {"receiver": True, "base_station_mmsi": 3669001, "max_range_km": 6.5,
            "output": {"udp": False, "log_file": "ais_annapolis.log"}}}}
ais_path = os.path.join(out, "ais_case.json")
json.dump(ais_case, open(ais_path, "w"))
ais_run = os.path.join(out, "ais_run")
run(["run", ais_path, "--out", ais_run, "--quiet"])
run(["score", ais_run, "--tracks", os.path.join(ais_run, "truth.csv"), "--scenario", ais_path,
     "--coverage", "ais:annapolis", "--out", os.path.join(out, "cov_ais"), "--no-plots"])
s_ais = json.load(open(os.path.join(out, "cov_ais", "score.json")))
decoder = os.path.join(source, "tests/score/ais_receptions.py")
log = os.path.join(ais_run, "ais_annapolis.log")
r = subprocess.run(["/usr/bin/python3", decoder, log, os.path.join(ais_run, "truth.csv"), str(START_UTC), "30"],
                   capture_output=True, text=True)
check(r.returncode == 0, f"python3-ais on {log}: {r.stderr[-800:]}")
if r.returncode == 0:
    e = json.loads(r.stdout)
    check(e["vessels_heard"] > 0 and 0 < e["covered_truth_rows"] < e["truth_rows"], f"ais: {e}")
    check(s_ais["siap"]["counts"]["truth_steps"] == e["covered_truth_rows"],
          f"ais coverage: the scorer counts {s_ais['siap']['counts']['truth_steps']} truth-steps, "
          f"python3-ais on the log gives {e['covered_truth_rows']}")
    check(s_ais["coverage"]["rule"] == "ais:annapolis", f"ais rule {s_ais['coverage']['rule']}")

# 11. Bad input: clear errors naming the file; tracks outside the run's time: a warning.
bad = os.path.join(out, "bad.txt")
open(bad, "w").write("not tracks\n")
p = run(["score", run_dir, "--tracks", bad, "--out", os.path.join(out, "bad")], expect=1)
check("bad.txt" in p.stderr and "unknown tracks format" in p.stderr, f"bad: {p.stderr}")
check(not os.path.exists(os.path.join(out, "bad", "score.json")), "bad: a score.json was written")
broken = os.path.join(out, "broken.csv")
open(broken, "w").write("t_s,id,lat_deg,lon_deg\n1,a,38.9,-76.4\n2,a,38.9,west\n3,a,38.9,-76.4\n")
p = run(["score", run_dir, "--tracks", broken, "--out", os.path.join(out, "broken")], expect=1)
check("broken.csv: line 3" in p.stderr, f"broken: {p.stderr}")
late = [dict(r, t_s="%.3f" % (float(r["t_s"]) + 7200)) for r in truth]
late_path = write_csv("late.csv", late)
p = run(["score", run_dir, "--tracks", late_path, "--out", os.path.join(out, "late")])
check("late.csv" in p.stderr and "outside the run's time" in p.stderr, f"late: {p.stderr}")
p = run(["score", run_dir, "--out", os.path.join(out, "none")], expect=2)
check("--tracks" in p.stderr, f"no tracks: {p.stderr}")

if failures:
    print(f"{len(failures)} failures")
    sys.exit(1)
print("vwsim score: all checks passed")
