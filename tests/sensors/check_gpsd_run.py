#!/usr/bin/python3
"""End to end: the own ship of scenarios/sensors_own_ship.json streams NMEA over UDP into a
real gpsd, and over our TCP server and IEC 61162-450 multicast into consumers of this script.

Checks, independently of our C++ code:
- gpsd's TPV lat/lon equal truth.csv's lat_deg/lon_deg within the DGPS error budget;
- the TCP consumer received a contiguous, byte-identical run of the NMEA log;
- every IEC 61162-450 datagram starts with UdPbC, carries a valid tag block (s:, n:, checksum);
- the starboard laser ranges equal the distance from the truth pose to the quay segment;
- the same seed gives a byte-identical NMEA log (two fast runs).
usage: check_gpsd_run.py VWSIM OUT_DIR SOURCE_DIR
"""
import calendar
import csv
import json
import math
import os
import shutil
import socket
import struct
import subprocess
import sys
import threading
import time

vwsim, out_dir, source_dir = sys.argv[1:4]
shutil.rmtree(out_dir, ignore_errors=True)
os.makedirs(out_dir)
OWN = "start_U_D_inland_motor_cargo.0"
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from check_list import check, failures  # noqa: E402


def free_port(kind):
    s = socket.socket(socket.AF_INET, kind)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def utc_of(iso):
    """Seconds since the epoch of 'YYYY-MM-DDThh:mm:ss[.fff]Z'."""
    whole = calendar.timegm(time.strptime(iso[:19], "%Y-%m-%dT%H:%M:%S"))
    frac = iso[19:].rstrip("Z")
    return whole + (float(frac) if frac else 0.0)


def nmea_ok(line):
    body, _, cs = line.strip()[1:].partition("*")
    x = 0
    for ch in body:
        x ^= ord(ch)
    return len(cs) == 2 and int(cs, 16) == x


udp_port, gpsd_port, tcp_port, mc_port = (free_port(socket.SOCK_DGRAM), free_port(socket.SOCK_STREAM),
                                          free_port(socket.SOCK_STREAM), free_port(socket.SOCK_DGRAM))
scenario = json.load(open(os.path.join(source_dir, "scenarios/sensors_own_ship.json")))
scenario["sumo"]["config"] = os.path.relpath(os.path.join(source_dir, "sumo_net/demo/demo.sumocfg"), out_dir)
scenario["time"]["duration_s"] = 120
for o in scenario["sensors"]["outputs"]:
    if o["type"] == "udp":
        o["port"] = udp_port
    elif o["type"] == "tcp":
        o["port"] = tcp_port
    elif o["type"] == "iec61162_450":
        o["port"] = mc_port
scenario_file = os.path.join(out_dir, "scenario.json")
json.dump(scenario, open(scenario_file, "w"), indent=2)

# --- a real gpsd reading our UDP port -----------------------------------------------------------
gpsd = subprocess.Popen(["gpsd", "-N", "-n", "-S", str(gpsd_port), f"udp://127.0.0.1:{udp_port}"],
                        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
tpvs, tcp_bytes, datagrams = [], bytearray(), []
stop = threading.Event()


def read_gpsd():
    for _ in range(100):
        try:
            s = socket.create_connection(("127.0.0.1", gpsd_port), timeout=0.2)
            break
        except OSError:
            time.sleep(0.1)
    else:
        return
    s.sendall(b'?WATCH={"enable":true,"json":true}\n')
    s.settimeout(0.5)
    buf = b""
    while not stop.is_set():
        try:
            chunk = s.recv(65536)
        except socket.timeout:
            continue
        if not chunk:
            break
        buf += chunk
        *lines, buf = buf.split(b"\n")
        for line in lines:
            try:
                m = json.loads(line)
            except ValueError:
                continue
            if m.get("class") == "TPV" and "lat" in m:
                tpvs.append(m)


def read_tcp():
    while not stop.is_set():
        try:
            s = socket.create_connection(("127.0.0.1", tcp_port), timeout=0.2)
            break
        except OSError:
            time.sleep(0.05)
    else:
        return
    s.settimeout(0.5)
    while True:
        try:
            chunk = s.recv(65536)
        except socket.timeout:
            if stop.is_set():
                break
            continue
        if not chunk:
            break
        tcp_bytes.extend(chunk)


def read_multicast():
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    s.bind(("239.192.0.4", mc_port))
    s.setsockopt(socket.IPPROTO_IP, socket.IP_ADD_MEMBERSHIP,
                 struct.pack("4s4s", socket.inet_aton("239.192.0.4"), socket.inet_aton("127.0.0.1")))
    s.settimeout(0.5)
    while not stop.is_set():
        try:
            datagrams.append(s.recv(4096))
        except socket.timeout:
            continue


threads = [threading.Thread(target=f, daemon=True) for f in (read_gpsd, read_tcp, read_multicast)]
for t in threads:
    t.start()
time.sleep(1.0)  # gpsd and the consumers are listening before the first sentence
run_dir = os.path.join(out_dir, "paced")
run = subprocess.run([vwsim, "run", scenario_file, "--out", run_dir, "--quiet", "--real-time", "10"],
                     capture_output=True, text=True)
time.sleep(1.0)
stop.set()
for t in threads:
    t.join(timeout=3)
gpsd.terminate()
gpsd.wait(timeout=5)
if run.returncode != 0:
    sys.exit(f"vwsim failed ({run.returncode}): {run.stderr}")

summary = json.load(open(os.path.join(run_dir, "summary.json")))
start_utc = summary["real_time"]["start_utc_s"]
nav = summary["observers"]["navigation_sensors"]
check(nav["sentences"] > 0, "no sentences")
check(summary["warnings"] == 0, f"warnings: {summary['warning_messages']}")

truth = {}
hulls = {}
dims = {}
for name in os.listdir(os.path.join(source_dir, "scenarios/vessel_types")):
    d = json.load(open(os.path.join(source_dir, "scenarios/vessel_types", name)))
    dims[d["name"]] = (d["length_m"], d["beam_m"])
with open(os.path.join(run_dir, "truth.csv")) as f:
    for r in csv.DictReader(f):
        t = round(float(r["t_s"]))
        hulls.setdefault(t, []).append(r)
        if r["id"] == OWN:
            truth[t] = r

# --- gpsd positions against the truth -------------------------------------------------------------
DGPS_SIGMA_M = math.hypot(0.7, 0.3)  # per axis, gps_receiver.cpp grade "dgps"
budget_m = 5.0 * DGPS_SIGMA_M * math.sqrt(2.0) + 0.2  # 5σ radial + NMEA 0.0001' resolution
errors = []
for m in tpvs:
    iso = m.get("time")
    if not iso:
        continue
    utc = utc_of(iso)
    t = round(utc - start_utc)
    # GGA/RMC carry hundredths of a second: the fix of a whole simulation second.
    if t not in truth or abs(utc - start_utc - t) > 0.006:
        continue
    r = truth[t]
    lat0, lon0 = float(r["lat_deg"]), float(r["lon_deg"])
    dn = (m["lat"] - lat0) * 111132.9
    de = (m["lon"] - lon0) * 111319.5 * math.cos(math.radians(lat0))
    errors.append(math.hypot(dn, de))
print(f"gpsd: {len(tpvs)} TPV, {len(errors)} matched to truth; "
      f"max error {max(errors, default=float('nan')):.2f} m, budget {budget_m:.2f} m")
check(len(errors) >= 50, f"only {len(errors)} gpsd fixes matched the truth (TPVs: {len(tpvs)}); "
      f"gpsd stderr: {gpsd.stderr.read().decode()[-500:]}")
check(all(e <= budget_m for e in errors), f"gpsd position error above {budget_m:.1f} m: {max(errors, default=0):.2f}")
rms = math.sqrt(sum(e * e for e in errors) / max(1, len(errors)))
check(rms > 0.1, f"position errors implausibly small (rms {rms:.3f} m): is the error model on?")

# --- the TCP consumer got a byte-identical part of the log -----------------------------------------
log_lines = [l.split(" ", 1)[1] for l in open(os.path.join(run_dir, "nmea.log")).read().splitlines()]
wire = "".join(l + "\r\n" for l in log_lines)
tcp_text = tcp_bytes.decode("ascii", errors="replace")
print(f"tcp: {len(tcp_bytes)} bytes; log: {len(wire)} bytes; multicast: {len(datagrams)} datagrams")
check(len(tcp_bytes) > 1000, f"TCP consumer got only {len(tcp_bytes)} bytes")
check(tcp_text in wire and wire.endswith(tcp_text), "TCP stream is not the tail of the NMEA log")
check(all(nmea_ok(l) for l in log_lines), "a logged sentence has a bad checksum")
check(all(len(l) + 2 <= 82 for l in log_lines), "a sentence is longer than 82 characters")

# --- IEC 61162-450 datagrams -------------------------------------------------------------------------
check(len(datagrams) > 100, f"only {len(datagrams)} IEC 61162-450 datagrams")
last_n = None
for d in datagrams[:2000]:
    ok = d.startswith(b"UdPbC\0\\")
    text = d[6:].decode("ascii", errors="replace")
    tag, _, sentence = text[1:].partition("\\")
    body, _, cs = tag.partition("*")
    x = 0
    for ch in body:
        x ^= ord(ch)
    fields = dict(p.split(":", 1) for p in body.split(","))
    ok = ok and len(cs) == 2 and int(cs, 16) == x and "s" in fields and "n" in fields
    ok = ok and len(fields["s"]) == 6 and fields["s"][:2].isalpha() and fields["s"][2:].isdigit()
    ok = ok and nmea_ok(sentence)
    if not ok:
        check(False, f"bad IEC 61162-450 datagram {d!r}")
        break
    n = int(fields["n"])
    if last_n is not None and n != last_n % 999 + 1:
        check(False, f"tag block line count jumped {last_n} -> {n}")
        break
    last_n = n

# --- the starboard laser against the quay segment --------------------------------------------------
(qx1, qy1, qx2, qy2) = scenario["sensors"]["world_segments"][0]


def ray_to_segment(ox, oy, dx, dy, ax, ay, bx, by):
    ex, ey = bx - ax, by - ay
    den = dx * ey - dy * ex
    if abs(den) < 1e-12:
        return None
    wx, wy = ax - ox, ay - oy
    t = (wx * ey - wy * ex) / den
    u = (wx * dy - wy * dx) / den
    return t if t >= 0 and 0 <= u <= 1 else None


compared = 0
for line in open(os.path.join(run_dir, "nmea.log")):
    stamp, sentence = line.split(" ", 1)
    if ",laser_stb," not in sentence or ",A*" not in sentence:
        continue
    tf = utc_of(stamp) - start_utc
    t = round(tf)
    if abs(tf - t) > 2e-3:
        continue  # whole simulation seconds only: the truth is logged at the steps
    r = truth.get(t)
    if not r:
        continue
    h = math.radians(float(r["heading_deg"]))
    ox = float(r["x_m"]) + 5.7 * math.cos(h)
    oy = float(r["y_m"]) - 5.7 * math.sin(h)
    expected = ray_to_segment(ox, oy, math.sin(h + math.pi / 2), math.cos(h + math.pi / 2), qx1, qy1, qx2, qy2)
    measured = float(sentence.split(",")[4])
    if expected is None:
        continue
    compared += 1
    check(abs(measured - expected) < 0.15, f"t={t}: laser range {measured} m, truth {expected:.2f} m")
print(f"laser_stb: {compared} ranges compared with the quay segment")
check(compared >= 5, f"only {compared} laser ranges to the quay")

# --- determinism: the same seed, the same bytes ------------------------------------------------------
logs = []
for k in (1, 2):
    d = os.path.join(out_dir, f"repeat{k}")
    rr = subprocess.run([vwsim, "run", scenario_file, "--out", d, "--quiet", "--duration", "60"],
                        capture_output=True, text=True)
    check(rr.returncode == 0, f"repeat {k} failed: {rr.stderr}")
    logs.append(open(os.path.join(d, "nmea.log"), "rb").read() if rr.returncode == 0 else b"")
check(len(logs[0]) > 0 and logs[0] == logs[1], "two runs with the same seed gave different NMEA logs")

# --- bad input: a clear error naming the scenario path, nothing run ----------------------------------
def bad_run(edit, expected):
    bad = json.loads(json.dumps(scenario))
    edit(bad)
    path = os.path.join(out_dir, "bad.json")
    json.dump(bad, open(path, "w"))
    rr = subprocess.run([vwsim, "run", path, "--out", os.path.join(out_dir, "bad"), "--quiet", "--duration", "5"],
                        capture_output=True, text=True)
    check(rr.returncode != 0 and expected in rr.stderr, f"bad input: expected '{expected}' in: {rr.stderr.strip()}")


bad_run(lambda b: b["sensors"]["vessels"][OWN][0].update(grade="rtk"), f"/sensors/vessels/{OWN}/0/grade")
bad_run(lambda b: b["sensors"]["vessels"][OWN][1].update(rate_hz=0), f"/sensors/vessels/{OWN}/1/rate_hz")
busy = socket.socket()
busy.bind(("127.0.0.1", 0))
busy.listen()
bad_run(lambda b: b["sensors"]["outputs"][1].update(port=busy.getsockname()[1]), "/sensors/outputs/1")
busy.close()

if failures:
    print("FAILED:\n  " + "\n  ".join(failures[:20]))
    sys.exit(1)
print("ok")
