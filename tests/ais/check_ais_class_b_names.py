#!/usr/bin/python3
"""End to end: every class B vessel gets its name in a real gpsd with its default type 24 merging.

gpsd pairs a type 24 part B with the part A of the same MMSI received before it and reports the
name with it; a part B sent before its part A, or lost, leaves the vessel without a name. Here
every vessel type of the demo waterway is class B (CS and SO), a shore station streams !AIVDM to
a real gpsd over UDP (paced at 20x real time so no datagram is lost), and every class B MMSI
whose static data the station's log holds must be named by gpsd, with the name the log's part A
carries (decoded independently by libais). Also counts that the parts of each cycle share one
channel and part B follows part A within a minute.
usage: check_ais_class_b_names.py VWSIM OUT_DIR SOURCE_DIR
"""
import json
import os
import shutil
import socket
import subprocess
import sys
import threading
import time

import ais  # libais (python3-libais), independent of our encoder

vwsim, out_dir, source_dir = sys.argv[1:4]
shutil.rmtree(out_dir, ignore_errors=True)
os.makedirs(out_dir)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from check_list import check, failures  # noqa: E402


def free_port(kind):
    s = socket.socket(socket.AF_INET, kind)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


udp_port, gpsd_port = free_port(socket.SOCK_DGRAM), free_port(socket.SOCK_STREAM)
scenario = {
    "name": "class_b_names",
    "sumo": {"config": os.path.relpath(os.path.join(source_dir, "sumo_net/demo/demo.sumocfg"), out_dir)},
    "time": {"step_length_s": 1.0, "duration_s": 300},
    "seed": 11,
    "ais": {"vessel_types": {t: {"class": c} for t, c in [
        ("inland_motor_cargo", "B-SO"), ("passenger_rhine", "B-SO"), ("push_convoy", "B-CS"),
        ("recreational", "B-CS"), ("tug", "B-CS")]}},
    "shore_stations": {"south": {
        "position": {"lat_deg": 51.2050, "lon_deg": 6.7150}, "antenna_height_m": 30,
        "ais": {"receiver": True, "output": {"udp": {"host": "127.0.0.1", "port": udp_port},
                                             "log_file": "ais_south.log"}}}},
}
scenario_file = os.path.join(out_dir, "scenario.json")
json.dump(scenario, open(scenario_file, "w"), indent=2)

gpsd = subprocess.Popen(["gpsd", "-N", "-n", "-S", str(gpsd_port), f"udp://127.0.0.1:{udp_port}"],
                        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
reports = []
stop = threading.Event()
connected = threading.Event()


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
    connected.set()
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
            if m.get("class") == "AIS":
                reports.append(m)


reader = threading.Thread(target=read_gpsd)
reader.start()
check(connected.wait(10), "gpsd did not accept a client")
time.sleep(0.5)
run = subprocess.run([vwsim, "run", scenario_file, "--out", os.path.join(out_dir, "run"), "--quiet",
                      "--real-time", "20"], capture_output=True, text=True, timeout=120)
time.sleep(1.0)
stop.set()
reader.join()
gpsd.terminate()
gpsd.wait()
check(run.returncode == 0, f"vwsim failed: {run.stderr}")

# The log, decoded by libais: each class B MMSI's part A name, and the order and channels.
log = os.path.join(out_dir, "run", "ais_south.log")
lines = open(log).read().split("\n") if os.path.exists(log) else []
check(lines, "no AIS log written")
names, part_a_at, channel_of_a, complete = {}, {}, {}, set()
part_b_total, order_ok, same_channel = 0, 0, 0
for line in lines:
    body = line[line.find("!"):] if "!" in line else ""
    fields = body.split(",")
    if len(fields) < 7 or fields[1] != "1":
        continue
    stamp = float(line.split("c:")[1].split("*")[0].split(",")[0]) if "c:" in line else 0.0
    try:
        m = ais.decode(fields[5], int(fields[6][0]))
    except Exception:  # other message types
        continue
    if m.get("id") != 24:
        continue
    mmsi = m["mmsi"]
    if m["part_num"] == 0:
        names[mmsi] = m["name"].rstrip("@ ")
        part_a_at[mmsi] = stamp
        channel_of_a[mmsi] = fields[4]
    elif mmsi in part_a_at:  # a part B whose part A the station received
        complete.add(mmsi)
        part_b_total += 1
        order_ok += 0 <= stamp - part_a_at[mmsi] <= 60
        same_channel += fields[4] == channel_of_a[mmsi]

named = {r["mmsi"]: r["shipname"] for r in reports if r.get("type") == 24 and r.get("shipname")}
class_b = {r["mmsi"] for r in reports if r.get("type") == 18}
print(f"{len(class_b)} class B vessels heard by gpsd, {len(complete)} with both static parts received, "
      f"gpsd named {len(named)}")
check(len(class_b) >= 20, f"only {len(class_b)} class B vessels in gpsd's reports")
check(len(complete) >= 20, f"only {len(complete)} class B vessels with both static parts received")
for mmsi in sorted(complete):
    check(named.get(mmsi) == names[mmsi], f"gpsd gives MMSI {mmsi} the name {named.get(mmsi)!r}, the log says {names[mmsi]!r}")
check(order_ok == part_b_total and same_channel == part_b_total,
      f"of {part_b_total} part B: {order_ok} within 60 s after part A, {same_channel} on part A's channel")
if failures:
    print(f"{len(failures)} failures")
    sys.exit(1)
print("every class B vessel named")
