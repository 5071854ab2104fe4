#!/usr/bin/python3
"""End to end: radar processing on the Chesapeake radar scenario (real SUMO, the chart world).
A copy of scenarios/radar_chesapeake.json gets a "processing" key per radar: the western shore
site extracts plots from its video, the Kent Island site draws them from the truth (model), the
ferry's radar extracts from its video and reports ARPA targets (TTM/TLL). Checks: CAT010 plots
and tracks arrive over UDP as the pcap holds them; tshark decodes every CAT010 frame with no
malformed or expert mark; the plots lie within the radar's resolution of a vessel of truth.csv
(range cell or pulse, half the beam across, half the hull along); confirmed tracks follow the
vessels and keep their numbers; the tracks CSV has the columns of truth.csv; pynmea2 parses
every TTM/TLL and each TLL is a track of the CSV, TTM numbers are 1-99 and unique among live
tracks, the same sentences arrive over UDP (nmea_udp); a second run gives the same bytes.
usage: check_radar_processing.py VWSIM ENC2SUMO OUT_DIR SOURCE_DIR
"""
import bisect
import collections
import hashlib
import json
import math
import os
import shutil
import socket
import struct
import subprocess
import sys
import threading
import xml.etree.ElementTree as ET

vwsim, enc2sumo, out_dir, source_dir = sys.argv[1:5]
source_dir = os.path.abspath(source_dir)
shutil.rmtree(out_dir, ignore_errors=True)
os.makedirs(out_dir)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from check_list import check, failures  # noqa: E402
from cat010_records import cat010_records  # noqa: E402

DURATION_S = 60
C = 299792458.0

world = os.path.join(source_dir, "sumo_net", "charts", "US4MD81M.world.json")
if not os.path.exists(world):
    chart = os.path.join(source_dir, "tests", "data", "charts", "US4MD81M.000")
    subprocess.run([enc2sumo, chart, "--out", os.path.join(out_dir, "chart"), "--name", "US4MD81M",
                    "--draft-m", "2.5"], check=True, capture_output=True)
    world = os.path.join(out_dir, "chart", "US4MD81M.world.json")

rx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
rx.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4 << 20)
rx.bind(("127.0.0.1", 0))
rx.settimeout(0.5)
port = rx.getsockname()[1]
received = collections.defaultdict(list)  # SIC -> payloads
stop = False
# The ship radar's TTM/TLL over UDP (nmea_udp), one sentence per datagram.
nmea_rx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
nmea_rx.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4 << 20)
nmea_rx.bind(("127.0.0.1", 0))
nmea_rx.settimeout(0.5)
nmea_port = nmea_rx.getsockname()[1]
nmea_datagrams = []


def receive_nmea():
    while not stop:
        try:
            nmea_datagrams.append(nmea_rx.recv(65536))
        except socket.timeout:
            continue


def receive():
    while not stop:
        try:
            data = rx.recv(65536)
        except socket.timeout:
            continue
        # CAT, LEN(2), then the first record: FSPEC (1+ octets), I010/010 SAC, SIC.
        fspec_end = 3
        while data[fspec_end] & 1:
            fspec_end += 1
        received[data[fspec_end + 2]].append(data)


scenario_file = os.path.join(source_dir, "scenarios", "radar_chesapeake.json")
scenario = json.load(open(scenario_file))
base = os.path.dirname(scenario_file)
scenario["sumo"]["net"] = os.path.normpath(os.path.join(base, scenario["sumo"]["net"]))
routes = [os.path.normpath(os.path.join(base, r)) for r in scenario["sumo"]["routes"]]
scenario["sumo"]["routes"] = routes
scenario["radar"]["world"] = world
sites = {r["id"]: r for r in scenario["radar"]["sites"]}
ship = scenario["radar"]["vessels"][0]
for r in scenario["radar"]["sites"] + scenario["radar"]["vessels"]:
    r["udp"] = False  # no video over UDP: this test is about plots and tracks
    r.pop("pcap", None)
    r.pop("ppi_revolutions", None)
sites["western_shore"]["processing"] = {
    "mode": "video", "udp": {"host": "127.0.0.1", "port": port}, "pcap": "plots_western_shore.pcap",
    "tracks_csv": "tracks_western_shore.csv"}
sites["kent_island"]["processing"] = {
    "mode": "model", "udp": {"host": "127.0.0.1", "port": port}, "pcap": "plots_kent_island.pcap",
    "tracks_csv": "tracks_kent_island.csv"}
ship["processing"] = {"mode": "video", "udp": False, "clusters": {"min_range_m": 60}, "pcap": "plots_ship.pcap",
                      "tracks_csv": "tracks_ship.csv", "nmea_log": "arpa_ship.nmea",
                      "nmea_udp": {"host": "127.0.0.1", "port": nmea_port}}
case = os.path.join(out_dir, "processing_case.json")
json.dump(scenario, open(case, "w"), indent=1)


def run(out):
    r = subprocess.run([vwsim, "run", case, "--out", out, "--duration", str(DURATION_S), "--quiet"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"vwsim failed ({r.returncode}): {r.stderr}")
    return json.load(open(os.path.join(out, "summary.json")))


thread = threading.Thread(target=receive, daemon=True)
thread.start()
nmea_thread = threading.Thread(target=receive_nmea, daemon=True)
nmea_thread.start()
run1 = os.path.join(out_dir, "run1")
summary = run(run1)
import time  # noqa: E402
time.sleep(1.0)
stop = True
thread.join()
nmea_thread.join()

# Truth: positions per vessel over time, hull lengths from the routes' vTypes.
lengths = {}
for rf in routes:
    for vt in ET.parse(rf).getroot().iter("vType"):
        lengths[vt.get("id")] = float(vt.get("length"))
truth = collections.defaultdict(list)  # id -> [(t, lat, lon)]
vessel_length = {}
with open(os.path.join(run1, "truth.csv")) as f:
    header = f.readline().strip().split(",")
    col = {n: i for i, n in enumerate(header)}
    for line in f:
        v = line.strip().split(",")
        truth[v[col["id"]]].append((float(v[col["t_s"]]), float(v[col["lat_deg"]]), float(v[col["lon_deg"]])))
        vessel_length[v[col["id"]]] = lengths.get(v[col["type"]], 100.0)


def metres(lat1, lon1, lat2, lon2):
    k = math.pi / 180 * 6371000.0
    return math.hypot((lat2 - lat1) * k, (lon2 - lon1) * k * math.cos(lat1 * math.pi / 180))


def truth_at(vid, t):
    rows = truth[vid]
    times = [r[0] for r in rows]
    i = bisect.bisect_left(times, t)
    if i == 0 or i == len(rows):
        if i == len(rows) and rows and t - rows[-1][0] < 1.01:
            return rows[-1][1:]
        if i == 0 and rows and rows[0][0] - t < 1.01:
            return rows[0][1:]
        return None
    (t0, a0, o0), (t1, a1, o1) = rows[i - 1], rows[i]
    w = (t - t0) / (t1 - t0)
    return a0 + w * (a1 - a0), o0 + w * (o1 - o0)


def nearest_vessel(t, lat, lon, own_ship=None):
    """(distance, id) of the vessel nearest (lat, lon) at t; a ship radar's own ship is none of
    its targets (what it plots near itself is sea clutter)."""
    best = (1e18, None)
    for vid in truth:
        if vid == own_ship:
            continue
        p = truth_at(vid, t)
        if p is not None:
            best = min(best, (metres(lat, lon, p[0], p[1]), vid))
    return best


def pcap_payloads(path):
    data = open(path, "rb").read()
    out, offset = [], 24
    while offset + 16 <= len(data):
        sec, usec, incl, _ = struct.unpack_from("<IIII", data, offset)
        out.append(data[offset + 16 + 42: offset + 16 + incl])
        offset += 16 + incl
    return out


start_tod = 8 * 3600.0  # start_utc 2026-06-10T08:00:00Z (the scenario's default)
def records(path, udp_port):
    """Per record: dict of its CAT010 fields (tshark); checks every frame decodes cleanly."""
    decode = ["-d", f"udp.port=={udp_port},asterix"]
    verbose = subprocess.run(["tshark", "-r", path] + decode + ["-V"], capture_output=True, text=True).stdout
    flagged = "Malformed" in verbose or any(
        f"[Severity level: {level}]" in verbose for level in ("Note", "Warning", "Error"))
    check(not flagged, f"{path}: tshark flags malformed frames or expert notes")
    cats = subprocess.run(["tshark", "-r", path] + decode + ["-T", "fields", "-e", "asterix.category"],
                          capture_output=True, text=True).stdout.split()
    frames = pcap_payloads(path)
    check(len(cats) >= len(frames) and set(cats) == {"10"}, f"{path}: not every frame decodes as CAT010")
    return cat010_records(path, udp_port), len(frames)


radars = summary["observers"]["radar"]["radars"]
check(set(radars) == {"western_shore", "kent_island", "ferry_1.ferry_1"}, f"radars: {sorted(radars)}")
cases = {"western_shore": ("plots_western_shore.pcap", port, 1), "kent_island": ("plots_kent_island.pcap", port, 2),
         "ferry_1.ferry_1": ("plots_ship.ferry_1.pcap", 8610, 10)}
report = []
for name, (pcap, udp_port, sic) in cases.items():
    m = radars[name]
    proc = m.get("processing", {})
    check(proc.get("plots", 0) > 0, f"{name}: no plots ({proc})")
    path = os.path.join(run1, pcap)
    check(os.path.exists(path), f"{name}: {pcap} missing")
    if not os.path.exists(path):
        continue
    frames = pcap_payloads(path)
    check(len(frames) == proc.get("cat010_datagrams"), f"{name}: pcap {len(frames)} frames, {proc.get('cat010_datagrams')} datagrams")
    if udp_port == port:
        got = received.get(sic, [])
        check(proc["udp_sent"] + proc["udp_dropped"] == proc["cat010_datagrams"], f"{name}: sent + dropped != datagrams")
        check(len(got) == proc["udp_sent"], f"{name}: received {len(got)}, sent {proc['udp_sent']}")
        check(got == frames[:len(got)], f"{name}: received datagrams differ from the pcap")
    recs, _ = records(path, udp_port)
    check(all(int(r.get("asterix.010_010_SIC", "-1"), 0) == sic for r in recs), f"{name}: wrong SIC")
    p = dict(scenario["radar"]["defaults"])
    p.update((sites.get(name) or ship).get("parameters", {}))
    cell_m = p.get("max_range_m", 10000) / p.get("range_cells", 1024)
    resolution = max(cell_m, C * p.get("pulse_length_ns", 250) * 1e-9 / 2)
    lam = C / (9.41e9 if p.get("band", "X") == "X" else 3.05e9)
    beam = 1.2 * lam / p.get("antenna_length_m", 2.4)
    plots = [r for r in recs if r.get("asterix.010_000_VALUE") == "1" and "asterix.010_161_TRK" not in r]
    tracks = [r for r in recs if "asterix.010_161_TRK" in r and r.get("asterix.010_170_CNF") == "0"]
    check(len(plots) > 0, f"{name}: no plot reports")
    own_ship = name.split(".")[0] if name.startswith("ferry") else None
    near, matched, per_vessel = 0, 0, collections.Counter()
    for r in plots:
        t = float(r["asterix.010_140_VALUE"]) - start_tod
        lat, lon = float(r["asterix.010_041_LAT"]), float(r["asterix.010_041_LON"])
        rng = float(r["asterix.010_040_RHO"])
        d, vid = nearest_vessel(t, lat, lon, own_ship)
        if vid is None:
            continue
        # Within the resolution: a range cell or the pulse, half the beam across, the hull's
        # half length along (the echo is the near face), and the motion in one step.
        tol = resolution + rng * beam / 2 + vessel_length[vid] / 2 + 8.0
        if d < 3 * tol:
            matched += 1
            near += d < tol
            per_vessel[vid] += d < tol
    # The ship radar's nearest vessel (a feeder 35 m astern of the ferry's stern) lies in the sea
    # clutter around it, which the extractor drops with it as an area echo, and it sees mostly
    # the coast: it is held to the same accuracy but not to a number of vessels seen.
    check(near >= 0.8 * matched, f"{name}: {near} of {matched} plots near a vessel within the resolution")
    if not name.startswith("ferry"):
        check(len([v for v, n in per_vessel.items() if n >= 5]) >= 2,
              f"{name}: fewer than 2 vessels with plots: {dict(per_vessel)}")
    numbers = collections.defaultdict(collections.Counter)
    track_near = 0
    for r in tracks:
        t = float(r["asterix.010_140_VALUE"]) - start_tod
        d, vid = nearest_vessel(t, float(r["asterix.010_041_LAT"]), float(r["asterix.010_041_LON"]), own_ship)
        rng = float(r["asterix.010_040_RHO"])
        if vid is not None and d < resolution + rng * beam / 2 + vessel_length[vid] / 2 + 20:
            track_near += 1
            numbers[vid][r["asterix.010_161_TRK"]] += 1
    check(len(tracks) > 0, f"{name}: no confirmed track reports")
    # Tracks on vessels mostly keep one number (a long hull can give a second plot and track).
    for vid, c in numbers.items():
        top = c.most_common(1)[0][1]
        check(top >= 0.6 * sum(c.values()), f"{name}: {vid} tracked under numbers {dict(c)}")
    csv_path = os.path.join(run1, "tracks_" + ("ship.ferry_1" if name.startswith("ferry") else name) + ".csv")
    check(os.path.exists(csv_path), f"{name}: {csv_path} missing")
    if os.path.exists(csv_path):
        lines = open(csv_path).read().splitlines()
        check(lines[0] == "t_s,id,x_m,y_m,lat_deg,lon_deg,sog_mps,cog_deg", f"{name}: CSV header {lines[0]}")
        updates = [r for r in tracks if r.get("asterix.010_170_TRE") == "0"]
        check(len(lines) - 1 == len(updates), f"{name}: CSV rows {len(lines) - 1}, track updates {len(updates)}")
    report.append(f"{name}: {len(plots)} plots ({near} of {matched} near a vessel), {len(tracks)} track reports "
                  f"({track_near} near), vessels tracked {sorted(numbers)}")

# ARPA targets of the ship radar: every line through pynmea2 (checksum checked).
nmea_path = os.path.join(run1, "arpa_ship.ferry_1.nmea")
check(os.path.exists(nmea_path), "arpa_ship.ferry_1.nmea missing")
if os.path.exists(nmea_path):
    script = (
        "import pynmea2, sys, json\n"
        "for line in open(sys.argv[1]):\n"
        "    s = line.strip().split(' ', 1)[1]\n"
        "    m = pynmea2.parse(s, check=True)\n"
        "    ts = m.timestamp\n"
        "    tod = ts.hour * 3600 + ts.minute * 60 + ts.second + ts.microsecond * 1e-6\n"
        "    d = {'type': m.sentence_type, 'n': int(m.target_number), 't': ts.isoformat(), 'tod': tod}\n"
        "    if m.sentence_type == 'TLL': d['lat'], d['lon'], d['st'] = m.latitude, m.longitude, m.target_status\n"
        "    print(json.dumps(d))\n")
    r = subprocess.run(["/usr/bin/python3", "-c", script, nmea_path], capture_output=True, text=True)
    check(r.returncode == 0, f"pynmea2 failed: {r.stderr[-2000:]}")
    decoded = [json.loads(line) for line in r.stdout.splitlines()]
    lines = open(nmea_path).read().splitlines()
    check(len(decoded) == len(lines) and len(lines) > 0, f"pynmea2 decoded {len(decoded)} of {len(lines)} lines")
    check({d["type"] for d in decoded} <= {"TTM", "TLL"}, "other sentences in the ARPA log")
    tll = [d for d in decoded if d["type"] == "TLL"]
    ttm = [d for d in decoded if d["type"] == "TTM"]
    check(len(tll) == len(ttm), f"{len(ttm)} TTM but {len(tll)} TLL")
    # Each TLL is a track of the ship radar's tracks CSV (same time and position); a CSV track
    # keeps one TTM number, numbers are 1…99, and no two tracks hold one number at once.
    # (Clutter tracks at one spot minutes apart share a position: the time tells them apart.)
    csv_rows = collections.defaultdict(list)  # position to 3 decimals → (lat, lon, t, track id)
    spans = collections.defaultdict(lambda: [1e18, -1e18])  # track id → first, last t_s
    for line in open(os.path.join(run1, "tracks_ship.ferry_1.csv")).read().splitlines()[1:]:
        v = line.split(",")
        csv_rows[(round(float(v[4]), 3), round(float(v[5]), 3))].append(
            (float(v[4]), float(v[5]), start_tod + float(v[0]), int(v[1])))
        spans[int(v[1])][0] = min(spans[int(v[1])][0], float(v[0]))
        spans[int(v[1])][1] = max(spans[int(v[1])][1], float(v[0]))
    tracking = [d for d in tll if d["st"] == "T"]  # "L": the last report, not in the CSV
    number_of = collections.defaultdict(set)  # CSV track → TTM numbers
    near = 0
    for d in tracking:
        ids = [i for da in (-0.001, 0, 0.001) for do in (-0.001, 0, 0.001)
               for a, o, tod, i in csv_rows.get((round(d["lat"] + da, 3), round(d["lon"] + do, 3)), [])
               if abs(a - d["lat"]) < 1e-5 and abs(o - d["lon"]) < 1e-5 and abs(tod - d["tod"]) < 0.006]
        near += bool(ids)
        for i in ids[:1]:
            number_of[i].add(d["n"])
    check(len(tracking) > 0 and near == len(tracking), f"TLL: {near} of {len(tracking)} match a track of the CSV")
    check(all(len(n) == 1 for n in number_of.values()), f"a track changed its TTM number: {dict(number_of)}")
    check(all(1 <= d["n"] <= 99 for d in decoded), "a TTM/TLL target number outside 1…99")
    holders = collections.defaultdict(list)
    for i, n in number_of.items():
        holders[next(iter(n))].append(spans[i])
    overlap = [n for n, ss in holders.items()
               if any(a[0] <= b[1] and b[0] <= a[1] for k, a in enumerate(ss) for b in ss[k + 1:])]
    check(not overlap, f"TTM numbers {overlap} held by two live tracks at once")
    # The UDP datagrams are the log's sentences, in order, each parsed by pynmea2.
    sentences = [line.split(" ", 1)[1] for line in lines]
    got = [d.decode("ascii").rstrip("\r\n") for d in nmea_datagrams]
    check(got == sentences, f"nmea_udp: {len(got)} datagrams, the log has {len(sentences)} sentences "
          f"(first differing: {next((a, b) for a, b in zip(got + [''], sentences + ['']) if a != b) if got != sentences else ''})")
    check(all(d.endswith(b"\r\n") and d.count(b"$") == 1 for d in nmea_datagrams), "a datagram is not one CRLF sentence")
    udp_script = ("import pynmea2, sys\n"
                  "n = 0\n"
                  "for line in sys.stdin:\n"
                  "    pynmea2.parse(line.strip(), check=True); n += 1\n"
                  "print(n)\n")
    r = subprocess.run(["/usr/bin/python3", "-c", udp_script], input="\n".join(got), capture_output=True, text=True)
    check(r.returncode == 0 and r.stdout.strip() == str(len(got)), f"pynmea2 on the UDP datagrams: {r.stderr[-500:]}")
    proc = summary["observers"]["radar"]["radars"]
    ship_metrics = next((v["processing"] for k, v in proc.items() if "ferry_1" in k and "processing" in v), {})
    check(ship_metrics.get("nmea_udp_sent") == len(sentences), f"nmea_udp_sent {ship_metrics.get('nmea_udp_sent')}")
    report.append(f"ship ARPA: {len(lines)} sentences ({len(got)} over UDP), {near} of {len(tll)} TLL match "
                  f"the tracks CSV, {len(number_of)} tracks numbered")

# Same scenario and seed: the same bytes.
run2 = os.path.join(out_dir, "run2")
run(run2)
for f in ["plots_western_shore.pcap", "plots_kent_island.pcap", "plots_ship.ferry_1.pcap",
          "tracks_western_shore.csv", "tracks_kent_island.csv", "tracks_ship.ferry_1.csv", "arpa_ship.ferry_1.nmea"]:
    a, b = (os.path.join(d, f) for d in (run1, run2))
    same = os.path.exists(a) and os.path.exists(b) and \
        hashlib.sha256(open(a, "rb").read()).digest() == hashlib.sha256(open(b, "rb").read()).digest()
    check(same, f"{f} differs between two runs")

if failures:
    print("\n".join(failures))
    print("\n".join(report))
    sys.exit(1)
print("radar processing: " + "; ".join(report))
