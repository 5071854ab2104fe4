#!/usr/bin/python3
"""End to end: vwsim runs scenarios/radar_chesapeake.json (real SUMO on the Chesapeake Bay chart
net, the chart world from enc2sumo) for a few revolutions: two shore radar sites and one ship
radar stream ASTERIX CAT240 over UDP to a socket opened here, and into pcaps. Checks: every radar
ran, summary counters add up (sent + dropped = datagrams), what arrived here per SIC is what the
pcap holds, tshark decodes every pcap frame as CAT240 with no malformed mark, each revolution
has 4096 spokes in ACP order, PPI pictures exist, and a second run gives identical pcaps.
usage: check_radar_scenario.py VWSIM ENC2SUMO OUT_DIR SOURCE_DIR
"""
import hashlib
import json
import os
import shutil
import socket
import struct
import subprocess
import sys
import threading

vwsim, enc2sumo, out_dir, source_dir = sys.argv[1:5]
shutil.rmtree(out_dir, ignore_errors=True)
os.makedirs(out_dir)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from check_list import check, failures  # noqa: E402


world = os.path.join(source_dir, "sumo_net", "charts", "US4MD81M.world.json")
if not os.path.exists(world):  # the committed world was removed: convert the chart here
    chart = os.path.join(source_dir, "tests", "data", "charts", "US4MD81M.000")
    subprocess.run([enc2sumo, chart, "--out", os.path.join(out_dir, "chart"), "--name", "US4MD81M",
                    "--draft-m", "2.5"], check=True, capture_output=True)
    world = os.path.join(out_dir, "chart", "US4MD81M.world.json")

rx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
# A revolution arrives as a burst of datagrams: the receive buffer must hold seconds of video.
# SO_RCVBUF is capped by net.core.rmem_max (4 MiB on a stock Debian 12); as root, SO_RCVBUFFORCE
# is not, so the check does not depend on a sysctl someone set by hand.
SO_RCVBUFFORCE = getattr(socket, "SO_RCVBUFFORCE", 33)  # Linux <asm-generic/socket.h>
try:
    rx.setsockopt(socket.SOL_SOCKET, SO_RCVBUFFORCE, 64 << 20)
except PermissionError:
    rx.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 64 << 20)
rx.bind(("127.0.0.1", 0))
rx.settimeout(0.5)
port = rx.getsockname()[1]
received = {}  # SIC -> payloads
stop = False


def receive():
    while not stop:
        try:
            data = rx.recv(65536)
        except socket.timeout:
            continue
        received.setdefault(data[6], []).append(data)  # CAT, LEN(2), FSPEC(2), I240/010 SAC, SIC


scenario_file = os.path.join(source_dir, "scenarios", "radar_chesapeake.json")
scenario = json.load(open(scenario_file))
base = os.path.dirname(scenario_file)
scenario["sumo"]["net"] = os.path.normpath(os.path.join(base, scenario["sumo"]["net"]))
scenario["sumo"]["routes"] = [os.path.normpath(os.path.join(base, r)) for r in scenario["sumo"]["routes"]]
scenario["radar"]["world"] = world
for r in scenario["radar"]["sites"] + scenario["radar"]["vessels"]:
    r["udp"]["port"] = port
case = os.path.join(out_dir, "radar_case.json")
json.dump(scenario, open(case, "w"), indent=1)


def run(out):
    r = subprocess.run([vwsim, "run", case, "--out", out, "--duration", "15", "--quiet"], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"vwsim failed ({r.returncode}): {r.stderr}")
    return json.load(open(os.path.join(out, "summary.json")))


thread = threading.Thread(target=receive)
thread.start()
summary = run(os.path.join(out_dir, "run1"))
import time
time.sleep(1.0)
stop = True
thread.join()


def pcap_payloads(path):
    data = open(path, "rb").read()
    out, offset = [], 24
    while offset + 16 <= len(data):
        sec, usec, incl, _ = struct.unpack_from("<IIII", data, offset)
        out.append((sec + usec * 1e-6, data[offset + 16 + 42: offset + 16 + incl]))
        offset += 16 + incl
    return out


radars = summary["observers"]["radar"]["radars"]
check(set(radars) == {"western_shore", "kent_island", "ferry_1.ferry_1"}, f"radars: {sorted(radars)}")
sics = {"western_shore": 1, "kent_island": 2, "ferry_1.ferry_1": 10}
pcaps = {"western_shore": "radar_western_shore.pcap", "kent_island": "radar_kent_island.pcap",
         "ferry_1.ferry_1": "radar_ship.ferry_1.pcap"}
for name, m in radars.items():
    check(m["revolutions"] >= 4, f"{name}: {m['revolutions']} revolutions")
    check(m["udp_sent"] + m["udp_dropped"] == m["datagrams"], f"{name}: sent + dropped != datagrams")
    check(m["ppi_pictures"] == 1, f"{name}: no PPI picture")
    png = os.path.join(out_dir, "run1", f"radar_{name}_rev4.png")
    check(os.path.exists(png) and open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n", f"{name}: {png} not a PNG")
    frames = pcap_payloads(os.path.join(out_dir, "run1", pcaps[name]))
    check(len(frames) == m["datagrams"], f"{name}: pcap {len(frames)} frames, {m['datagrams']} datagrams")
    got = received.get(sics[name], [])
    check(len(got) == m["udp_sent"], f"{name}: received {len(got)}, sent {m['udp_sent']}")
    check(got == [f[1] for f in frames][:len(got)], f"{name}: received datagrams differ from the pcap")

    # tshark: no malformed frames; CAT240 fields per frame.
    path = os.path.join(out_dir, "run1", pcaps[name])
    decode = ["-d", f"udp.port=={port},asterix"]
    verbose = subprocess.run(["tshark", "-r", path] + decode + ["-V"], capture_output=True, text=True).stdout
    # Expert notes of severity Chat are no fault of the data (a port that the kernel picked in
    # 33434-33534 reads as "possible traceroute"); notes, warnings and errors are.
    flagged = "Malformed" in verbose or any(
        f"[Severity level: {level}]" in verbose for level in ("Note", "Warning", "Error"))
    check(not flagged, f"{name}: tshark flags malformed frames")
    fields = subprocess.run(["tshark", "-r", path] + decode + ["-T", "fields", "-e", "asterix.category", "-e",
                             "asterix.240_010_SIC", "-e", "asterix.240_000_VALUE", "-e", "asterix.240_041_STARTAZ",
                             "-e", "asterix.240_049_NBCELLS"], capture_output=True, text=True).stdout.splitlines()
    check(len(fields) == len(frames), f"{name}: tshark decoded {len(fields)} of {len(frames)} frames")
    spoke, summaries, bad = 0, 0, 0
    for line in fields:
        cat, sic, kind, az, cells = (line.split("\t") + [""] * 5)[:5]
        if cat != "240" or int(sic, 0) != sics[name]:
            bad += 1
            continue
        if kind == "1":
            summaries += 1
            spoke = 0
            continue
        bad += abs(float(az) - spoke * 360.0 / 4096) > 1e-3
        spoke += 1
    check(bad == 0, f"{name}: {bad} frames with a wrong category, SIC or azimuth order")
    check(summaries == m["revolutions"] + (1 if m["spokes"] % 4096 else 0), f"{name}: {summaries} summaries")

# Same scenario and seed: the same bytes.
run(os.path.join(out_dir, "run2"))
for name, f in pcaps.items():
    a = hashlib.sha256(open(os.path.join(out_dir, "run1", f), "rb").read()).hexdigest()
    b = hashlib.sha256(open(os.path.join(out_dir, "run2", f), "rb").read()).hexdigest()
    check(a == b, f"{name}: pcap differs between two runs")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print(f"radar scenario: {len(radars)} radars, " + ", ".join(f"{n} {m['revolutions']} rev {m['datagrams']} datagrams" for n, m in radars.items()))
