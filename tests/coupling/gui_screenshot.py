#!/usr/bin/python3
"""End-to-end: `vwsim run --gui` drives sumo-gui (under Xvfb here) over TraCI; an external
client takes a screenshot of the view, which must show the waterway and the vessels.
usage: gui_screenshot.py VWSIM OUT_DIR
"""
import json
import os
import shutil
import socket
import subprocess
import sys
import zlib
import struct

import traci

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from traci_connect import connect_traci  # noqa: E402

vwsim, out_dir = sys.argv[1:3]
shutil.rmtree(out_dir, ignore_errors=True)
os.makedirs(out_dir)
with socket.socket() as s:
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
sim = subprocess.Popen(["xvfb-run", "-a", "-s", "-screen 0 1280x1024x24", vwsim, "run", "--gui",
                        "--traci-port", str(port), "--duration", "60", "--out",
                        os.path.join(out_dir, "run"), "--quiet"])
connect_traci(port, sim, "sumo-gui's TraCI port", wait_s=30.0)
traci.setOrder(2)
for _ in range(30):
    traci.simulationStep()
view = traci.gui.getIDList()[0]
vessels = traci.vehicle.getIDList()
traci.gui.trackVehicle(view, vessels[0])
picture = os.path.join(out_dir, "view.png")
traci.gui.screenshot(view, picture)
traci.simulationStep()  # sumo-gui writes the screenshot at the next step
traci.simulationStep()
traci.close()
rc = sim.wait(timeout=120)


def png_pixels(path):
    """Decode an 8-bit RGB(A) PNG with the standard library: returns (width, height, rows)."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, width, height, channels = 8, b"", 0, 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            channels = {2: 3, 6: 4}[colour]
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for x in range(stride):
            a = line[x - channels] if x >= channels else 0
            b = prev[x]
            c = prev[x - channels] if x >= channels else 0
            if f == 1: line[x] = (line[x] + a) & 255
            elif f == 2: line[x] = (line[x] + b) & 255
            elif f == 3: line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, channels, rows


failures = []
summary = json.load(open(os.path.join(out_dir, "run", "summary.json")))
if rc != 0 or not summary["complete"]:
    failures.append(f"vwsim exit {rc}, summary complete {summary['complete']}")
if not os.path.exists(picture):
    failures.append("no screenshot written")
else:
    w, h, ch, rows = png_pixels(picture)
    counts = {}
    for row in rows:
        for x in range(0, w * ch, ch):
            counts[row[x:x + 3]] = counts.get(row[x:x + 3], 0) + 1
    background = max(counts.values())
    drawn = 1.0 - background / (w * h)
    print(f"screenshot {w}x{h}: {100 * drawn:.1f} % drawn over the background, {len(counts)} colours, "
          f"{len(vessels)} vessels under way")
    # A blank or failed view is all background; lanes, banks and ships cover part of it.
    if w < 100 or h < 100 or drawn < 0.001:
        failures.append(f"the screenshot looks blank ({100 * drawn:.2f} % drawn, {w}x{h})")
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
